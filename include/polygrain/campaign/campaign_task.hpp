// SPDX-License-Identifier: MIT
// campaign_task: one unit of a campaign's work, the thing an executor schedules: the preparation of a state, or one
// probe from it. Each is a pure function of its inputs (docs/campaigns.md), so any executor gives the same bits.
#pragma once

#include <cstddef>
#include <string>

namespace polygrain::campaign {

struct campaign_task {
  enum class kind : unsigned char {
    preparation,  ///< prepare_state on a fresh laboratory → the state's checkpoint and preparation record
    probe,        ///< one probe from the state's checkpoint → a probe_result
  };
  kind what = kind::preparation;
  std::size_t index = 0;      ///< position in campaign::tasks(): preparations first (state order), then the probes
  std::size_t state = 0;      ///< into campaign::states()
  std::size_t direction = 0;  ///< probes: into the state's directions

  bool is_probe() const noexcept { return what == kind::probe; }
};

}  // namespace polygrain::campaign
