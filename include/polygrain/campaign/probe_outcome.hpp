// SPDX-License-Identifier: MIT
// probe_outcome<S>: what the probe task of a campaign produces: the probe's result, or, when the sample broke
// during it (numerical_error: a load beyond the yield surface near failure), a result with NaN strains and the reason.
#pragma once

#include <string>

#include "polygrain/protocol/probe_result.hpp"

namespace polygrain::campaign {

template <class S = double>
struct probe_outcome {
  protocol::probe_result<S> result;
  std::string failure;  ///< empty when the probe ran to its end

  bool failed() const noexcept { return !failure.empty(); }
};

}  // namespace polygrain::campaign
