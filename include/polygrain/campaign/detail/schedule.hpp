// SPDX-License-Identifier: MIT
// Private: what every executor needs to know before it runs anything: which states a slice needs, which of them the
// store already holds (validated), and which probes are still missing, in longest-first order.
#pragma once

#include <algorithm>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "polygrain/campaign/campaign_options.hpp"
#include "polygrain/campaign/campaign_record.hpp"
#include "polygrain/campaign/campaign_store.hpp"
#include "polygrain/campaign/campaign_summary.hpp"
#include "polygrain/campaign/campaign_task.hpp"
#include "polygrain/campaign/result_io.hpp"
#include "polygrain/campaign/task_slice.hpp"

namespace polygrain::campaign::detail {

/// The stored preparation of a state: its record and, when loaded, its checkpoint.
template <class S>
struct stored_state {
  std::optional<campaign_record> record;
  protocol::preparation_report<S> report;
  bool failed = false;  ///< the preparation stopped with a numerical_error (recorded; its probes are not applicable)
  bool relaxed() const { return record && !failed && report.relaxation.converged; }
};

/// The state's preparation from the store, validated (a bad record is rejected there and the state is missing).
template <class Campaign>
stored_state<typename Campaign::scalar_type> find_state(Campaign const& c, campaign_store& store, std::size_t s) {
  stored_state<typename Campaign::scalar_type> out;
  auto const& t = c.preparation_of(s);
  out.record = store.find_preparation(c.states()[s].label, c.fingerprint(t), c.task_id(t));
  if (out.record) {
    out.report = read_preparation_report<typename Campaign::scalar_type>(*out.record);
    out.failed = out.record->text("failure") != "-";
  }
  return out;
}

/// The checkpoint of a stored state; when it does not match its record, the state's folder is rejected, `st` is
/// reset to missing and the result is empty.
template <class Campaign, class S>
std::string checkpoint_or_reject(Campaign const& c, campaign_store& store, std::size_t s, stored_state<S>& st) {
  try {
    return store.checkpoint(c.states()[s].label, *st.record);
  } catch (io_error const& e) {
    store.reject_state(c.states()[s].label, e.what());
    st = {};
    return {};
  }
}

/// States the run needs: those whose preparation is in the slice, and (unless preparations_only) those with a probe
/// in it.
template <class Campaign>
std::vector<bool> needed_states(Campaign const& c, campaign_options const& o) {
  std::vector<bool> need(c.states().size(), false);
  for (auto const& t : c.tasks())
    if (o.slice.contains(t.index) && (!o.preparations_only || !t.is_probe())) need[t.state] = true;
  return need;
}

/// The slice's probes of state s that the store does not hold (validated), by task index.
template <class Campaign>
std::vector<std::size_t> missing_probes(Campaign const& c, campaign_store& store, std::size_t s, task_slice const& slice,
                                        std::size_t* done = nullptr) {
  std::vector<std::size_t> out;
  for (auto const& t : c.tasks()) {
    if (!t.is_probe() || t.state != s || !slice.contains(t.index)) continue;
    if (store.find(c.record_path(t), c.fingerprint(t), c.task_id(t))) {
      if (done) ++*done;
    } else {
      out.push_back(t.index);
    }
  }
  return out;
}

/// The slice's probes of the stored state s still to run, by task index, with the state's checkpoint read into
/// `checkpoint`. None when the run is preparations_only, the state has no directions, every probe is stored (counted
/// in sum.already_done), or it did not relax (its probes are not applicable: counted in sum.not_probed and logged).
/// When its checkpoint does not match its record, the state's folder is rejected and `st` reset: the caller then
/// prepares the state again (and calls this once more).
template <class Campaign, class Log>
std::vector<std::size_t> probes_to_run(Campaign const& c, campaign_store& store, std::size_t s, campaign_options const& o,
                                       stored_state<typename Campaign::scalar_type>& st, std::string& checkpoint,
                                       campaign_summary& sum, Log&& log) {
  if (o.preparations_only || c.states()[s].directions.empty()) return {};
  if (!st.relaxed()) {
    std::size_t n = 0;
    for (auto const& t : c.tasks()) n += t.is_probe() && t.state == s && o.slice.contains(t.index);
    if (n > 0)
      log(c.states()[s].label + (st.failed ? " failed in its preparation (" + st.record->text("failure") + ")"
                                           : std::string(" did not relax")) +
          ": its " + std::to_string(n) + " probe(s) are not run");
    sum.not_probed += n;
    return {};
  }
  std::size_t stored = 0;
  auto missing = missing_probes(c, store, s, o.slice, &stored);
  if (!missing.empty() && checkpoint.empty()) {
    checkpoint = checkpoint_or_reject(c, store, s, st);
    if (!st.record) return {};  // the folder went aside with its probes: nothing of it counts as done
  }
  sum.already_done += stored;
  return missing;
}

/// The record of a probe's outcome, as the store keeps it.
template <class Campaign>
campaign_record probe_record(Campaign const& c, campaign_task const& t,
                             probe_outcome<typename Campaign::scalar_type> const& o) {
  campaign_record r(c.fingerprint(t), c.task_id(t));
  write_probe_result(r, o.result, o.failure);
  return r;
}

/// `tasks` sorted by decreasing cost (stable: equal costs keep the task order), the longest first.
template <class Cost>
void longest_first(std::vector<std::size_t>& tasks, Cost&& cost) {
  std::stable_sort(tasks.begin(), tasks.end(), [&](std::size_t a, std::size_t b) { return cost(a) > cost(b); });
}

}  // namespace polygrain::campaign::detail
