// SPDX-License-Identifier: MIT
// The integrator contract (docs/concepts/integrator.md): C++17 detection traits, one readable static_assert per
// requirement in check_integrator<I>(), and a C++20 concept on top where available.
#pragma once

#include <type_traits>
#include <utility>
#include <vector>

#include "polygrain/core/body_store.hpp"

namespace polygrain::integrate {

// The engine loop every model must fit (one force evaluation per step, so contact history is committed once):
//
//   clear f, τ; compute forces at the initial state;  i.initialize(bodies, aux, dt);
//   each step:  i.predict(bodies, aux, dt);           // x, θ, v, ω → predicted state at t + dt (old forces)
//               clear f, τ; compute forces (and commit contact history) at the predicted state;
//               i.correct(bodies, aux, dt);           // finish the step with the new forces
//
// `aux` is a std::vector<I::per_body_type> that the engine keeps beside the body_store, at the same size
// (new bodies get a value-initialised per_body_type). Bodies with inv_mass == 0 (inv_inertia == 0) have
// prescribed translation (rotation): they move with their v (ω) and are never accelerated.

namespace detail {

template <class I, class = void>
struct has_integrator_types : std::false_type {};
template <class I>
struct has_integrator_types<I, std::void_t<typename I::scalar_type, typename I::per_body_type>> : std::true_type {};

// `order` must be a static constant expression of type int. A non-static member named `order` is rejected
// before I::order is used as a template argument (GCC makes that a hard error rather than a substitution failure).
template <class I, class = void>
struct has_static_order_member : std::false_type {};
template <class I>
struct has_static_order_member<I, std::void_t<decltype(&I::order)>>
    : std::bool_constant<!std::is_member_pointer_v<decltype(&I::order)>> {};

template <class I, class = void>
struct is_constant_order : std::false_type {};
template <class I>
struct is_constant_order<I, std::void_t<std::integral_constant<int, I::order>>>
    : std::is_same<std::remove_cv_t<decltype(I::order)>, int> {};

template <class I, bool = has_static_order_member<I>::value>
struct has_order : std::false_type {};
template <class I>
struct has_order<I, true> : is_constant_order<I> {};

template <class I>
using bodies_of = body_store<typename I::scalar_type>;
template <class I>
using aux_of = std::vector<typename I::per_body_type>;

template <class I, class = void>
struct has_initialize : std::false_type {};
template <class I>
struct has_initialize<
    I, std::void_t<decltype(std::declval<I&>().initialize(std::declval<bodies_of<I>&>(), std::declval<aux_of<I>&>(),
                                                          std::declval<typename I::scalar_type>()))>> : std::true_type {
};

template <class I, class = void>
struct has_predict : std::false_type {};
template <class I>
struct has_predict<
    I, std::void_t<decltype(std::declval<I&>().predict(std::declval<bodies_of<I>&>(), std::declval<aux_of<I>&>(),
                                                       std::declval<typename I::scalar_type>()))>> : std::true_type {};

template <class I, class = void>
struct has_correct : std::false_type {};
template <class I>
struct has_correct<
    I, std::void_t<decltype(std::declval<I&>().correct(std::declval<bodies_of<I>&>(), std::declval<aux_of<I>&>(),
                                                       std::declval<typename I::scalar_type>()))>> : std::true_type {};

template <class I, bool = has_integrator_types<I>::value>
struct is_integrator_impl : std::false_type {};
template <class I>
struct is_integrator_impl<I, true>
    : std::bool_constant<std::is_floating_point_v<typename I::scalar_type> &&
                         std::is_default_constructible_v<typename I::per_body_type> &&
                         std::is_copy_constructible_v<typename I::per_body_type> && std::is_copy_constructible_v<I> &&
                         has_order<I>::value && has_initialize<I>::value && has_predict<I>::value &&
                         has_correct<I>::value> {};

template <class I, bool = has_order<I>::value>
struct order_is_positive : std::false_type {};
template <class I>
struct order_is_positive<I, true> : std::bool_constant<(I::order >= 1)> {};

}  // namespace detail

/// True when I models Integrator (docs/concepts/integrator.md).
template <class I>
inline constexpr bool is_integrator_v = detail::is_integrator_impl<I>::value&& detail::order_is_positive<I>::value;

/// Fails to compile, with one message per unmet requirement, unless I models Integrator.
template <class I>
constexpr bool check_integrator() {
  static_assert(detail::has_integrator_types<I>::value,
                "Integrator: needs nested types scalar_type and per_body_type (an empty struct if there is no "
                "auxiliary state per body)");
  static_assert(detail::has_order<I>::value,
                "Integrator: needs `static constexpr int order` (the global order of accuracy, checked by the "
                "convergence test)");
  if constexpr (detail::has_order<I>::value)
    static_assert(detail::order_is_positive<I>::value, "Integrator: order must be >= 1");
  static_assert(std::is_copy_constructible_v<I>, "Integrator: must be copyable (a cloned simulation copies it)");
  if constexpr (detail::has_integrator_types<I>::value) {
    static_assert(std::is_floating_point_v<typename I::scalar_type>,
                  "Integrator: scalar_type must be a floating-point type (float, double, long double)");
    static_assert(std::is_default_constructible_v<typename I::per_body_type>,
                  "Integrator: per_body_type must be default-constructible; per_body_type{} is a new body's state");
    static_assert(std::is_copy_constructible_v<typename I::per_body_type>,
                  "Integrator: per_body_type must be copyable (clones and checkpoints copy it)");
    static_assert(detail::has_initialize<I>::value,
                  "Integrator: needs i.initialize(body_store<S>&, std::vector<per_body_type>&, S dt), called once "
                  "after the forces of the initial state are known");
    static_assert(detail::has_predict<I>::value,
                  "Integrator: needs i.predict(body_store<S>&, std::vector<per_body_type>&, S dt): advance x, theta, "
                  "v, omega to the predicted state at t + dt with the previous forces");
    static_assert(detail::has_correct<I>::value,
                  "Integrator: needs i.correct(body_store<S>&, std::vector<per_body_type>&, S dt): finish the step "
                  "with the forces computed at the predicted state");
  }
  return true;
}

#if defined(__cpp_concepts)
template <class I>
concept Integrator = is_integrator_v<I>;
#endif

}  // namespace polygrain::integrate
