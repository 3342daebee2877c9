// SPDX-License-Identifier: MIT
// composite_law<Parts...>: a contact law made of parts (contact_law_part.hpp) held by value and applied in
// order, with a history that aggregates the parts' histories and stores nothing for the parts without one.
#pragma once

#include <cstddef>
#include <tuple>
#include <type_traits>
#include <utility>

#include "polygrain/contact/contact_force.hpp"
#include "polygrain/contact/contact_geometry.hpp"
#include "polygrain/contact/contact_kinematics.hpp"
#include "polygrain/contact/contact_law.hpp"
#include "polygrain/contact/contact_law_part.hpp"
#include "polygrain/contact/contact_rates.hpp"

namespace polygrain::contact {

namespace detail {

// One base per part, tagged by its index so that equal history types stay distinct bases. An empty history
// gets an empty slot, so that the empty-base optimisation makes an all-empty composite history empty too
// (a struct of empty *members* would not be: each member takes a byte).
template <std::size_t I, class H, bool = std::is_empty_v<H>>
struct history_slot {
  H value{};
};
template <std::size_t I, class H>
struct history_slot<I, H, true> {};

template <class Indices, class... Hs>
struct history_slots;
template <std::size_t... Is, class... Hs>
struct history_slots<std::index_sequence<Is...>, Hs...> : history_slot<Is, Hs>... {};

}  // namespace detail

/// A ContactLaw assembled from parts. The call starts from a zero contact_force and lets each part add its
/// contribution, in the order of the template arguments: put the normal parts first, because a tangential
/// part reads fn_elastic for its Coulomb cap. No virtual calls; only the combination named is instantiated.
///
/// history_type is an aggregate of the parts' histories (trivially copyable; history_type{} = every part
/// fresh; empty when every part's history is empty). Read a part's history with part_history<I>(h).
template <class... Parts>
class composite_law {
  static_assert(sizeof...(Parts) >= 1, "composite_law: needs at least one part");
  static_assert((check_contact_law_part<Parts>() && ...));

  template <std::size_t I>
  using part_t = std::tuple_element_t<I, std::tuple<Parts...>>;
  template <std::size_t I>
  using part_history_t = typename part_t<I>::history_type;

 public:
  using scalar_type = typename part_t<0>::scalar_type;
  static_assert((std::is_same_v<typename Parts::scalar_type, scalar_type> && ...),
                "composite_law: all parts must have the same scalar_type");

  struct history_type : detail::history_slots<std::index_sequence_for<Parts...>, typename Parts::history_type...> {};

  explicit composite_law(Parts... parts) : m_parts(std::move(parts)...) {}

  contact_force<scalar_type> operator()(contact_geometry<scalar_type> const& g,
                                        contact_kinematics<scalar_type> const& k, history_type& h,
                                        scalar_type dt) const {
    contact_force<scalar_type> f{};
    apply(g, k, h, dt, f, std::index_sequence_for<Parts...>{});
    return f;
  }

  /// Part I (e.g. part<1>() of paper_law is its cundall_strack).
  template <std::size_t I>
  part_t<I> const& part() const noexcept {
    return std::get<I>(m_parts);
  }
  template <std::size_t I>
  part_t<I>& part() noexcept {
    return std::get<I>(m_parts);
  }

  /// The history of part I inside a composite history (parts with an empty history have none to read).
  template <std::size_t I>
  static part_history_t<I>& part_history(history_type& h) noexcept {
    static_assert(!std::is_empty_v<part_history_t<I>>, "composite_law::part_history: part I keeps no history");
    return static_cast<detail::history_slot<I, part_history_t<I>>&>(h).value;
  }
  template <std::size_t I>
  static part_history_t<I> const& part_history(history_type const& h) noexcept {
    static_assert(!std::is_empty_v<part_history_t<I>>, "composite_law::part_history: part I keeps no history");
    return static_cast<detail::history_slot<I, part_history_t<I>> const&>(h).value;
  }

  /// The rates of the contact (contact_rates.hpp; docs/concepts/contact_law.md, "Optional: rates"): the sum of
  /// the parts' rates(), since the parts add their forces (parallel springs and dashpots add stiffnesses and
  /// rates). Present only when **every** part has rates(): a part without them (a user's Hertz spring, say)
  /// has a stiffness the composite cannot know, and counting it as 0 would make the time-step advisor
  /// optimistic. For paper_law it is {kn, kt, γn, γt}; for frictionless_law {kn, 0, γn, 0}.
  template <bool every_part_has_rates = (has_rates_v<Parts> && ...),
            std::enable_if_t<every_part_has_rates, int> = 0>
  contact_rates<scalar_type> rates() const {
    contact_rates<scalar_type> sum{};
    std::apply(
        [&sum](Parts const&... parts) {
          auto add = [&sum](contact_rates<scalar_type> const& r) {
            sum.kn += r.kn;
            sum.kt += r.kt;
            sum.gamma_n += r.gamma_n;
            sum.gamma_t += r.gamma_t;
          };
          (add(parts.rates()), ...);
        },
        m_parts);
    return sum;
  }

  /// The history of the same contact seen with i and j exchanged: each part's swap_history if it has one,
  /// the identity otherwise (right for scalar histories along n̂ or t̂, which flip with the frame).
  history_type swap_history(history_type const& h) const {
    history_type out = h;
    swap_parts(h, out, std::index_sequence_for<Parts...>{});
    return out;
  }

  /// The same law in another scalar type (every part must provide with_scalar<T>()).
  template <class T>
  auto with_scalar() const -> composite_law<decltype(std::declval<Parts const&>().template with_scalar<T>())...> {
    return rebind<T>(std::index_sequence_for<Parts...>{});
  }

 private:
  template <std::size_t... Is>
  void apply(contact_geometry<scalar_type> const& g, contact_kinematics<scalar_type> const& k, history_type& h,
             scalar_type dt, contact_force<scalar_type>& f, std::index_sequence<Is...>) const {
    (apply_part<Is>(g, k, h, dt, f), ...);
  }

  template <std::size_t I>
  void apply_part(contact_geometry<scalar_type> const& g, contact_kinematics<scalar_type> const& k, history_type& h,
                  scalar_type dt, contact_force<scalar_type>& f) const {
    if constexpr (std::is_empty_v<part_history_t<I>>) {
      part_history_t<I> none{};  // stateless: a fresh object each call is all the part can observe
      std::get<I>(m_parts).contribute(g, k, none, dt, f);
    } else {
      std::get<I>(m_parts).contribute(g, k, part_history<I>(h), dt, f);
    }
  }

  template <std::size_t... Is>
  void swap_parts(history_type const& in, history_type& out, std::index_sequence<Is...>) const {
    (swap_part<Is>(in, out), ...);
  }

  template <std::size_t I>
  void swap_part(history_type const& in, history_type& out) const {
    if constexpr (!std::is_empty_v<part_history_t<I>> && detail::has_swap_history<part_t<I>>::value)
      part_history<I>(out) = std::get<I>(m_parts).swap_history(part_history<I>(in));
  }

  template <class T, std::size_t... Is>
  auto rebind(std::index_sequence<Is...>) const {
    return composite_law<decltype(std::get<Is>(m_parts).template with_scalar<T>())...>(
        std::get<Is>(m_parts).template with_scalar<T>()...);
  }

  std::tuple<Parts...> m_parts;
};

/// A composite has friction if a part declares it (cundall_strack does), and is cohesive if a part is.
template <class... Parts>
struct contact_law_traits<composite_law<Parts...>> {
  static constexpr bool cohesive = (detail::part_is_cohesive<Parts>::value || ...);
  static constexpr bool has_friction = (detail::part_has_friction<Parts>::value || ...);
};

}  // namespace polygrain::contact
