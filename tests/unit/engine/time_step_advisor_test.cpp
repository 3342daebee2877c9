// SPDX-License-Identifier: MIT
// engine::rates_of for any law with the optional rates() member (docs/concepts/contact_law.md, "Optional:
// rates"): the paper's law gives exactly the numbers of the former paper_law overload, frictionless_law and any
// composite whose parts all have rates() give the sum of the parts', contact_rates is still reachable as
// engine::contact_rates, and the engine's detection follows contact::has_rates_v. The compile-time failure on a
// law without rates() is tests/compile_fail/rates_of_law_without_rates.cpp.
#include <cmath>
#include <limits>
#include <type_traits>

#include "catch.hpp"
#include "polygrain/contact/composite_law.hpp"
#include "polygrain/contact/contact_rates.hpp"
#include "polygrain/contact/frictionless_law.hpp"
#include "polygrain/contact/paper_law.hpp"
#include "polygrain/engine/energy_ledger.hpp"
#include "polygrain/engine/simulation.hpp"
#include "polygrain/engine/time_step_advisor.hpp"
#include "polygrain/integrate/velocity_verlet.hpp"
#include "support/two_squares.hpp"

namespace contact = polygrain::contact;
namespace engine = polygrain::engine;
namespace integrate = polygrain::integrate;

namespace {

// The same value, bit for bit: == would let −0 equal +0. (Not memcmp: long double has padding bytes.)
template <class S>
bool same_bits(contact::contact_rates<S> const& a, contact::contact_rates<S> const& b) {
  S const x[4] = {a.kn, a.kt, a.gamma_n, a.gamma_t}, y[4] = {b.kn, b.kt, b.gamma_n, b.gamma_t};
  for (int k = 0; k < 4; ++k)
    if (!(x[k] == y[k] && std::signbit(x[k]) == std::signbit(y[k]))) return false;
  return true;
}

// The former overload `rates_of(paper_law<S> const&)`, copied verbatim: the generic rates_of must match it.
template <class S>
contact::contact_rates<S> former_paper_rates(contact::paper_law<S> const& law) {
  return {law.template part<0>().kn(), law.template part<1>().kt(), law.template part<2>().gamma_n(),
          law.template part<2>().gamma_t()};
}

// A user part with rates(): a constant extra stiffness and dashpot, to show that a composite sums its parts'.
struct extra_spring {
  using scalar_type = double;
  using history_type = contact::empty_history;
  double k = 0.5, g = 0.25;
  void contribute(contact::contact_geometry<double> const& geo, contact::contact_kinematics<double> const& kin,
                  history_type&, double, contact::contact_force<double>& f) const {
    f.fn_elastic += k * geo.area / geo.length;
    f.fn += k * geo.area / geo.length + g * kin.m_eff * kin.vn;
  }
  contact::contact_rates<double> rates() const { return {k, 0, g, 0}; }
};

// The same part without rates(): the composite must then have none either.
struct extra_spring_without_rates {
  using scalar_type = double;
  using history_type = contact::empty_history;
  void contribute(contact::contact_geometry<double> const&, contact::contact_kinematics<double> const&,
                  history_type&, double, contact::contact_force<double>&) const {}
};

}  // namespace

TEST_CASE("rates_of: the paper's law gives bit for bit the numbers of the former overload", "[engine][advisor]") {
  double const inf = std::numeric_limits<double>::infinity();
  for (auto const& law : {contact::make_paper_law<double>(1.0, 0.33, 0.25, 10.0, 2.0),
                          contact::make_paper_law<double>(160e6, 52.8e6, 0.25, 1.0 / 0.1e-4, 1.0 / 0.5e-4, 1e-12),
                          contact::make_paper_law<double>(3.0, 0.0, 0.0, 0.0, 0.0),
                          contact::make_paper_law(contact::paper_law_parameters<double>{}),
                          contact::make_no_slip(contact::make_paper_law<double>(2.0, 1.5, inf, 0.5, 0.25))}) {
    auto const r = engine::rates_of(law);
    static_assert(std::is_same_v<decltype(r), contact::contact_rates<double> const>);
    CAPTURE(r.kn, r.kt, r.gamma_n, r.gamma_t);
    CHECK(same_bits(r, former_paper_rates(law)));
  }
  auto const f = contact::make_paper_law<float>(1.5f, 0.7f, 0.25f, 3.0f, 0.1f);
  CHECK(same_bits(engine::rates_of(f), former_paper_rates(f)));
  auto const l = contact::make_paper_law<long double>(1.5L, 0.7L, 0.25L, 3.0L, 0.1L);
  CHECK(same_bits(engine::rates_of(l), former_paper_rates(l)));
}

TEST_CASE("rates_of: frictionless_law and composites sum their parts' rates", "[engine][advisor]") {
  auto const fl = contact::make_frictionless_law<double>(4.0, 7.0, 1e-9);
  auto const r = engine::rates_of(fl);
  CHECK(r.kn == 4.0);
  CHECK(r.kt == 0.0);
  CHECK(r.gamma_n == 7.0);
  CHECK(r.gamma_t == 0.0);
  // Each library part reports its share.
  CHECK(same_bits(contact::overlap_area_normal<double>(4.0).rates(), contact::contact_rates<double>{4.0, 0, 0, 0}));
  CHECK(same_bits(contact::cundall_strack<double>(2.0, 0.3).rates(), contact::contact_rates<double>{0, 2.0, 0, 0}));
  CHECK(same_bits(contact::viscous_damping<double>(5.0, 6.0).rates(), contact::contact_rates<double>{0, 0, 5.0, 6.0}));
  // A user part with rates() adds to them; one without removes rates() from the composite.
  using with_extra = contact::composite_law<contact::overlap_area_normal<double>, contact::cundall_strack<double>,
                                            contact::viscous_damping<double>, extra_spring>;
  with_extra const law(contact::overlap_area_normal<double>(4.0), contact::cundall_strack<double>(2.0, 0.3),
                       contact::viscous_damping<double>(5.0, 6.0), extra_spring{});
  auto const s = engine::rates_of(law);
  CHECK(s.kn == 4.5);
  CHECK(s.kt == 2.0);
  CHECK(s.gamma_n == 5.25);
  CHECK(s.gamma_t == 6.0);
  STATIC_REQUIRE(contact::has_rates_v<with_extra>);
  STATIC_REQUIRE_FALSE(contact::has_rates_v<extra_spring_without_rates>);
  STATIC_REQUIRE_FALSE(
      contact::has_rates_v<contact::composite_law<contact::overlap_area_normal<double>, extra_spring_without_rates>>);
  STATIC_REQUIRE(contact::is_contact_law_v<
                 contact::composite_law<contact::overlap_area_normal<double>, extra_spring_without_rates>>);
  STATIC_REQUIRE_FALSE(contact::has_rates_v<int>);
}

TEST_CASE("rates_of: contact_rates is still engine::contact_rates, and feeds the advisor and the ledger",
          "[engine][advisor]") {
  STATIC_REQUIRE(std::is_same_v<engine::contact_rates<double>, contact::contact_rates<double>>);
  // The advisor from a frictionless law's rates: no tangential stiffness, so only kn and γn enter. Two unit
  // squares (m = 1) in contact: ω² = kn·(1/m + 1/m) = 2 kn for the normal mode.
  using sim_type = polygrain::simulation<contact::frictionless_law<double>, integrate::velocity_verlet<double>>;
  sim_type sim(polygrain_test::two_squares<double>(-0.01, 0.0), contact::make_frictionless_law<double>(1.0, 0.0));
  auto const advice = sim.advise_time_step(engine::rates_of(sim.law()));
  CAPTURE(advice.summary());
  REQUIRE(advice.from_contacts);
  CHECK(advice.omega_max == Approx(std::sqrt(2.0)).epsilon(1e-5));
  CHECK(advice.gamma_max == 0);
  engine::energy_ledger<double> ledger(engine::rates_of(sim.law()));  // kt = 0 is allowed: no tangential spring
  sim.step(0.01);
  CHECK_NOTHROW(ledger.observe(sim, 0.01));
}
