// SPDX-License-Identifier: MIT
// simulation_state<S, History, IntegratorState>: the dynamic state of a simulation, by value: what a checkpoint
// holds (engine/checkpoint.hpp) and what simulation::state() / restore() hand over. Not the shapes, not the
// policies (law, integrator, boundary driver, broad phase), not the caches rebuilt from the state.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "polygrain/contact/contact_table.hpp"
#include "polygrain/core/body_store.hpp"
#include "polygrain/core/vec2.hpp"

namespace polygrain::engine {

template <class S, class History, class IntegratorState>
struct simulation_state {
  S time{};                        ///< simulated time
  std::uint64_t steps{};           ///< steps taken
  bool initialized{};              ///< the integrator has its initial accelerations (the first step was taken)
  std::optional<vec2<S>> gravity;  ///< the body-force field, if set
  body_store<S> bodies;            ///< every column, the accumulated forces of the last step included
  std::vector<IntegratorState> integrator_state;  ///< per body, e.g. Gear's higher derivatives
  contact::contact_table<History> contacts;       ///< contact keys and the law's history of each
};

}  // namespace polygrain::engine
