// SPDX-License-Identifier: MIT
// campaign_results<S> and read_results(): a complete campaign read back from its store for the analysis: per state
// its preparation report, its folder (the recorder's files) and its probe results in direction order.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "polygrain/campaign/campaign_store.hpp"
#include "polygrain/campaign/result_io.hpp"

namespace polygrain::campaign {

template <class S = double>
struct campaign_results {
  struct state {
    protocol::preparation_report<S> preparation;
    std::filesystem::path folder;  ///< the state's folder in the store: the recorder's files are there
    /// In direction order; empty when the state did not relax (its probes are not applicable).
    std::vector<protocol::probe_result<S>> probes;
    std::string failure;  ///< why the preparation stopped (numerical_error), empty when it ran to its end
    bool relaxed() const noexcept { return failure.empty() && preparation.relaxation.converged; }
  };
  std::vector<state> states;  ///< in campaign::states() order
};

/// Every result of `c` from `store`: io_error naming the first file that is missing or cannot be used (run the
/// campaign, or check it with status_of, first). Reads only; never moves a file.
template <class Campaign>
campaign_results<typename Campaign::scalar_type> read_results(Campaign const& c, campaign_store const& store) {
  using S = typename Campaign::scalar_type;
  campaign_results<S> out;
  out.states.resize(c.states().size());
  for (auto const& t : c.tasks()) {
    auto& st = out.states[t.state];
    if (t.is_probe() && !st.relaxed()) continue;  // preparations come first in tasks()
    auto const rec = store.get(c.record_path(t), c.fingerprint(t), c.task_id(t));
    if (!t.is_probe()) {
      st.preparation = read_preparation_report<S>(rec);
      if (rec.text("failure") != "-") st.failure = rec.text("failure");
      st.folder = store.path(c.states()[t.state].label);
    } else {
      st.probes.push_back(read_probe_result<S>(rec));
    }
  }
  return out;
}

}  // namespace polygrain::campaign
