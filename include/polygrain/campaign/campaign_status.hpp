// SPDX-License-Identifier: MIT
// campaign_status and status_of(): the merge/complete check of a campaign's store: which tasks are done, which are
// missing, which are not applicable (the probes of a state that did not relax or whose preparation failed). What a
// user runs after the slices of a batch job, before the analysis (docs/cluster.md). Reads only.
#pragma once

#include <string>
#include <vector>

#include "polygrain/campaign/campaign_store.hpp"
#include "polygrain/campaign/result_io.hpp"
#include "polygrain/campaign/task_slice.hpp"

namespace polygrain::campaign {

struct campaign_status {
  std::size_t tasks = 0, done = 0, not_applicable = 0;
  std::vector<std::string> missing;  ///< task ids, in task order (including those whose file is unusable)
  std::size_t unusable = 0;          ///< files found truncated, corrupt or foreign (left in place: a run moves them aside)

  bool complete() const noexcept { return missing.empty(); }
};

/// Checks every task of `slice` against the store: each record parsed and verified, nothing moved (safe beside a
/// running campaign). Checkpoints are checked by the run that needs them, not here.
template <class Campaign>
campaign_status status_of(Campaign const& c, campaign_store const& store, task_slice const& slice = {}) {
  using file_state = campaign_store::file_state;
  slice.validate();
  campaign_status st;
  std::vector<file_state> prepared(c.states().size(), file_state::missing);
  std::vector<bool> applicable(c.states().size(), false);
  for (std::size_t s = 0; s < c.states().size(); ++s) {
    auto const& t = c.preparation_of(s);
    prepared[s] = store.inspect(c.record_path(t), c.fingerprint(t), c.task_id(t));
    if (prepared[s] == file_state::good) {
      auto const r = store.get(c.record_path(t), c.fingerprint(t), c.task_id(t));
      applicable[s] = r.text("failure") == "-" && read_preparation_report<typename Campaign::scalar_type>(r).relaxation.converged;
    }
  }
  for (auto const& t : c.tasks()) {
    if (!slice.contains(t.index)) continue;
    ++st.tasks;
    file_state f = prepared[t.state];
    if (t.is_probe() && f == file_state::good) {
      if (!applicable[t.state]) {
        ++st.not_applicable;
        continue;
      }
      f = store.inspect(c.record_path(t), c.fingerprint(t), c.task_id(t));
    } else if (t.is_probe()) {
      f = file_state::missing;  // its state is not there (or not usable) yet
    }
    if (f == file_state::good) {
      ++st.done;
    } else {
      st.missing.push_back(c.task_id(t));
      if (f == file_state::unusable) ++st.unusable;
    }
  }
  return st;
}

}  // namespace polygrain::campaign
