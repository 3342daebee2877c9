// SPDX-License-Identifier: MIT
// Private: the argument checks every integrator of the library runs once per call (not per body): a finite,
// positive dt and an auxiliary array of the same size as the body store.
#pragma once

#include <cmath>
#include <cstddef>

#include "polygrain/core/error.hpp"
#include "polygrain/detail/format.hpp"

namespace polygrain::integrate::detail {

template <class S>
void check_step(char const* where, S dt, std::size_t bodies, std::size_t aux) {
  if (!(dt > 0) || !std::isfinite(dt))
    throw invalid_argument(polygrain::detail::concat(where, ": time step dt = ", dt, " must be finite and > 0"));
  if (bodies != aux)
    throw invalid_argument(polygrain::detail::concat(where, ": the auxiliary array has ", aux, " entries for ", bodies,
                                                     " bodies; the engine must resize it with the body store"));
}

}  // namespace polygrain::integrate::detail
