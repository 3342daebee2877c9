// SPDX-License-Identifier: MIT
// Private: detection of the optional boundary-driver hooks, so that a driver implements only what it needs
// and a scene pays for none of the hooks its driver lacks.
#pragma once

#include <type_traits>
#include <utility>

namespace polygrain::engine::detail {

template <class B, class Sim, class = void>
struct has_begin_step : std::false_type {};
template <class B, class Sim>
struct has_begin_step<B, Sim, std::void_t<decltype(std::declval<B&>().begin_step(std::declval<Sim&>()))>>
    : std::true_type {};

template <class B, class Sim, class = void>
struct has_add_forces : std::false_type {};
template <class B, class Sim>
struct has_add_forces<B, Sim, std::void_t<decltype(std::declval<B&>().add_forces(std::declval<Sim&>()))>>
    : std::true_type {};

}  // namespace polygrain::engine::detail
