// SPDX-License-Identifier: MIT
// The contact-law contract (docs/concepts/contact_law.md): C++17 detection traits, one readable
// static_assert per requirement in check_contact_law<L>(), and a C++20 concept on top where available.
#pragma once

#include <type_traits>
#include <utility>

#include "polygrain/contact/contact_force.hpp"
#include "polygrain/contact/contact_geometry.hpp"
#include "polygrain/contact/contact_kinematics.hpp"
#include "polygrain/contact/contact_rates.hpp"

namespace polygrain::contact {

/// Metadata of a law that the engine and the conformance kit read. Specialise for your law when a default
/// does not hold.
template <class Law>
struct contact_law_traits {
  static constexpr bool cohesive = false;     ///< may fn be negative (attraction)?
  static constexpr bool has_friction = true;  ///< does a Coulomb bound |ft_elastic| ≤ μ fn_elastic apply?
};

namespace detail {

template <class L, class = void>
struct has_nested_types : std::false_type {};
template <class L>
struct has_nested_types<L, std::void_t<typename L::scalar_type, typename L::history_type>> : std::true_type {};

template <class L, class = void>
struct has_force_call : std::false_type {};
template <class L>
struct has_force_call<
    L, std::void_t<decltype(std::declval<L const&>()(
           std::declval<contact_geometry<typename L::scalar_type> const&>(),
           std::declval<contact_kinematics<typename L::scalar_type> const&>(),
           std::declval<typename L::history_type&>(), std::declval<typename L::scalar_type>()))>>
    : std::is_same<decltype(std::declval<L const&>()(
                       std::declval<contact_geometry<typename L::scalar_type> const&>(),
                       std::declval<contact_kinematics<typename L::scalar_type> const&>(),
                       std::declval<typename L::history_type&>(), std::declval<typename L::scalar_type>())),
                   contact_force<typename L::scalar_type>> {};

template <class L, bool = has_nested_types<L>::value>
struct is_contact_law_impl : std::false_type {};
template <class L>
struct is_contact_law_impl<L, true>
    : std::bool_constant<std::is_floating_point_v<typename L::scalar_type> &&
                         std::is_trivially_copyable_v<typename L::history_type> &&
                         std::is_default_constructible_v<typename L::history_type> && has_force_call<L>::value> {};

}  // namespace detail

template <class L>
inline constexpr bool is_contact_law_v = detail::is_contact_law_impl<L>::value;

namespace detail {

// Optional rates: `contact_rates<scalar_type> rates() const`. Any other return type is not the member.
template <class L, class = void>
struct has_rates_member : std::false_type {};
template <class L>
struct has_rates_member<L, std::void_t<typename L::scalar_type, decltype(std::declval<L const&>().rates())>>
    : std::is_same<decltype(std::declval<L const&>().rates()), contact_rates<typename L::scalar_type>> {};

}  // namespace detail

/// True when L (a law, or a part of a composite_law) reports its linear(ised) rates through the optional member
/// `contact_rates<S> rates() const` (docs/concepts/contact_law.md, "Optional: rates"). engine::rates_of(law)
/// needs it; the engine's blow-up guard uses kt from it when present.
template <class L>
inline constexpr bool has_rates_v = detail::has_rates_member<L>::value;

/// Fails to compile, with one message per unmet requirement, unless L models ContactLaw.
template <class L>
constexpr bool check_contact_law() {
  static_assert(detail::has_nested_types<L>::value,
                "ContactLaw: needs nested types scalar_type and history_type (use an empty struct for no history)");
  if constexpr (detail::has_nested_types<L>::value) {
    static_assert(std::is_floating_point_v<typename L::scalar_type>,
                  "ContactLaw: scalar_type must be a floating-point type (float, double, long double)");
    static_assert(std::is_trivially_copyable_v<typename L::history_type>,
                  "ContactLaw: history_type must be trivially copyable (the engine copies and checkpoints it)");
    static_assert(std::is_default_constructible_v<typename L::history_type>,
                  "ContactLaw: history_type must be default-constructible; history_type{} is a fresh contact");
    static_assert(detail::has_force_call<L>::value,
                  "ContactLaw: needs a const call law(contact_geometry<S> const&, contact_kinematics<S> const&, "
                  "history_type&, S dt) returning contact_force<S>");
  }
  return true;
}

#if defined(__cpp_concepts)
template <class L>
concept ContactLaw = is_contact_law_v<L>;
#endif

}  // namespace polygrain::contact
