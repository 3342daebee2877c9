// SPDX-License-Identifier: MIT
// prepared_state<S>: what the preparation task of a campaign state produces: the preparation report, the
// checkpoint every probe of the state starts from, and the files the campaign's recorder wrote of the prepared
// laboratory (contacts, positions, ... whatever the analysis needs and a checkpoint does not hold).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "polygrain/protocol/prepare_state.hpp"

namespace polygrain::campaign {

template <class S = double>
struct prepared_state {
  protocol::preparation_report<S> report;
  std::string checkpoint;                                   ///< Sim::save() of the prepared laboratory
  std::vector<std::pair<std::string, std::string>> files;   ///< (file name, contents) from the recorder
  /// Empty when the preparation ran to its end; else why it stopped (numerical_error: the sample broke). A failed
  /// preparation is stored like any other, without checkpoint or recorder files, and its probes are not applicable.
  std::string failure;

  /// The final relaxation converged: the state is an equilibrium and may be probed (docs/model.md erratum 24).
  bool relaxed() const noexcept { return failure.empty() && report.relaxation.converged; }
};

}  // namespace polygrain::campaign
