// SPDX-License-Identifier: MIT
// The contract of a contact-law *part* (docs/concepts/contact_law.md, "Parts"): a building block that adds
// its contribution to a contact_force. composite_law chains parts into a law that models ContactLaw.
#pragma once

#include <type_traits>
#include <utility>

#include "polygrain/contact/contact_force.hpp"
#include "polygrain/contact/contact_geometry.hpp"
#include "polygrain/contact/contact_kinematics.hpp"

namespace polygrain::contact {

namespace detail {

template <class P, class = void>
struct part_has_types : std::false_type {};
template <class P>
struct part_has_types<P, std::void_t<typename P::scalar_type, typename P::history_type>> : std::true_type {};

template <class P, class = void>
struct part_has_contribute : std::false_type {};
template <class P>
struct part_has_contribute<P, std::void_t<decltype(std::declval<P const&>().contribute(
                                  std::declval<contact_geometry<typename P::scalar_type> const&>(),
                                  std::declval<contact_kinematics<typename P::scalar_type> const&>(),
                                  std::declval<typename P::history_type&>(), std::declval<typename P::scalar_type>(),
                                  std::declval<contact_force<typename P::scalar_type>&>()))>> : std::true_type {};

// Optional metadata: `static constexpr bool has_friction` / `cohesive` in the part; false when absent.
template <class P, class = void>
struct part_has_friction : std::false_type {};
template <class P>
struct part_has_friction<P, std::void_t<decltype(P::has_friction)>> : std::bool_constant<P::has_friction> {};
template <class P, class = void>
struct part_is_cohesive : std::false_type {};
template <class P>
struct part_is_cohesive<P, std::void_t<decltype(P::cohesive)>> : std::bool_constant<P::cohesive> {};

// Optional swap rule: `history_type swap_history(history_type const&) const`; identity when absent.
template <class P, class = void>
struct has_swap_history : std::false_type {};
template <class P>
struct has_swap_history<
    P, std::void_t<decltype(std::declval<P const&>().swap_history(std::declval<typename P::history_type const&>()))>>
    : std::true_type {};

}  // namespace detail

/// True when P models ContactLawPart.
template <class P>
inline constexpr bool is_contact_law_part_v = [] {
  if constexpr (detail::part_has_types<P>::value)
    return std::is_floating_point_v<typename P::scalar_type> &&
           std::is_trivially_copyable_v<typename P::history_type> &&
           std::is_default_constructible_v<typename P::history_type> && detail::part_has_contribute<P>::value;
  else
    return false;
}();

/// Fails to compile, with one message per unmet requirement, unless P models ContactLawPart.
template <class P>
constexpr bool check_contact_law_part() {
  static_assert(detail::part_has_types<P>::value,
                "ContactLawPart: needs nested types scalar_type and history_type (empty_history for none)");
  if constexpr (detail::part_has_types<P>::value) {
    static_assert(std::is_floating_point_v<typename P::scalar_type>,
                  "ContactLawPart: scalar_type must be a floating-point type");
    static_assert(std::is_trivially_copyable_v<typename P::history_type> &&
                      std::is_default_constructible_v<typename P::history_type>,
                  "ContactLawPart: history_type must be trivially copyable and default-constructible");
    static_assert(detail::part_has_contribute<P>::value,
                  "ContactLawPart: needs a const member contribute(contact_geometry<S> const&, "
                  "contact_kinematics<S> const&, history_type&, S dt, contact_force<S>& f)");
  }
  return true;
}

}  // namespace polygrain::contact
