// SPDX-License-Identifier: MIT
// campaign_summary: what one run of an executor did.
#pragma once

#include <cstddef>

namespace polygrain::campaign {

struct campaign_summary {
  std::size_t tasks = 0;          ///< tasks in the slice
  std::size_t already_done = 0;   ///< found complete in the store
  std::size_t prepared = 0;       ///< preparations run now (including states a slice's probes needed)
  std::size_t probed = 0;         ///< probes run now
  std::size_t failed_probes = 0;  ///< of those, probes whose sample broke (NaN strains, recorded)
  std::size_t not_probed = 0;     ///< probes of states that did not relax: not applicable, never run
  std::size_t rejected = 0;       ///< store files that could not be used and were moved aside
  double seconds = 0;
};

}  // namespace polygrain::campaign
