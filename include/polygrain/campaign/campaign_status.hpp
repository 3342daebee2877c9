// SPDX-License-Identifier: MIT
// campaign_status and status_of(): the merge/complete check of a campaign's store: which tasks are done, which are
// missing, which are not applicable (the probes of a state that did not relax). What a user runs after the slices of
// a batch job, before the analysis (docs/cluster.md).
#pragma once

#include <string>
#include <vector>

#include "polygrain/campaign/campaign_store.hpp"
#include "polygrain/campaign/detail/schedule.hpp"
#include "polygrain/campaign/task_slice.hpp"

namespace polygrain::campaign {

struct campaign_status {
  std::size_t tasks = 0, done = 0, not_applicable = 0;
  std::vector<std::string> missing;  ///< task ids, in task order
  std::size_t rejected = 0;          ///< unusable files found (moved aside: their tasks are in `missing`)

  bool complete() const noexcept { return missing.empty(); }
};

/// Checks every task of `slice` against the store (each record parsed and verified; checkpoints by size and checksum).
template <class Campaign>
campaign_status status_of(Campaign const& c, campaign_store& store, task_slice const& slice = {}) {
  campaign_status st;
  std::size_t const rejected0 = store.rejected();
  std::vector<detail::stored_state<typename Campaign::scalar_type>> states(c.states().size());
  for (std::size_t s = 0; s < c.states().size(); ++s) {
    states[s] = detail::find_state(c, store, s);
    if (states[s].record) detail::checkpoint_or_reject(c, store, s, states[s]);
  }
  for (auto const& t : c.tasks()) {
    if (!slice.contains(t.index)) continue;
    ++st.tasks;
    auto const& s = states[t.state];
    if (!t.is_probe()) {
      if (s.record) ++st.done;
      else st.missing.push_back(c.task_id(t));
    } else if (s.record && !s.relaxed()) {
      ++st.not_applicable;
    } else if (s.record && store.find(c.record_path(t), c.fingerprint(t), c.task_id(t))) {
      ++st.done;
    } else {
      st.missing.push_back(c.task_id(t));
    }
  }
  st.rejected = store.rejected() - rejected0;
  return st;
}

}  // namespace polygrain::campaign
