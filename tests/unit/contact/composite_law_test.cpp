// SPDX-License-Identifier: MIT
// composite_law, paper_law and frictionless_law: the composite equals a hand-computed force step by step,
// histories are aggregates of the parts' (empty when all parts keep none), parameters from the paper's
// dimensionless groups, the Calvetti mode, traits and the contract.
#include "polygrain/contact/composite_law.hpp"

#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>

#include "catch.hpp"
#include "polygrain/contact/contact_law.hpp"
#include "polygrain/contact/frictionless_law.hpp"
#include "polygrain/contact/paper_law.hpp"
#include "polygrain/core/error.hpp"

namespace pc = polygrain::contact;
using Catch::Matchers::Contains;

namespace {

pc::contact_geometry<double> geom(double area, double length) {
  pc::contact_geometry<double> g;
  g.normal = polygrain::vec2<double>(0.6, 0.8);
  g.tangent = polygrain::perp(g.normal);
  g.area = area;
  g.length = length;
  return g;
}

pc::contact_kinematics<double> kin(double vn, double vt, double m) {
  pc::contact_kinematics<double> k;
  k.vn = vn;
  k.vt = vt;
  k.m_eff = m;
  return k;
}

}  // namespace

static_assert(pc::check_contact_law<pc::paper_law<double>>());
static_assert(pc::check_contact_law<pc::paper_law<float>>());
static_assert(pc::check_contact_law<pc::frictionless_law<long double>>());
static_assert(pc::is_contact_law_v<pc::composite_law<pc::overlap_area_normal<double>>>);
static_assert(pc::contact_law_traits<pc::paper_law<double>>::has_friction);
static_assert(!pc::contact_law_traits<pc::paper_law<double>>::cohesive);
static_assert(!pc::contact_law_traits<pc::frictionless_law<double>>::has_friction);
#if defined(__cpp_concepts)
static_assert(pc::ContactLaw<pc::paper_law<double>>);
#endif

TEST_CASE("contact: paper_law equals the hand-computed force of corrected Eq. (dm2)", "[contact]") {
  // kn = 1000, kt = 400, μ = 0.5, γn = 3, γt = 2; m = 0.25, A = 0.02, L_c = 0.5: F_n^e = 40, cap 20.
  auto const law = pc::make_paper_law(1000.0, 400.0, 0.5, 3.0, 2.0);
  pc::paper_law<double>::history_type h{};
  double const m = 0.25, dt = 0.01;

  // 1. stick: Δx_t = 0.1·0.01 = 1e-3.
  auto f = law(geom(0.02, 0.5), kin(0.4, 0.1, m), h, dt);
  CHECK(f.fn_elastic == Approx(40.0));
  CHECK(f.fn == Approx(40.0 + 3 * m * 0.4));  // 40.3
  CHECK(f.ft_elastic == Approx(0.4));
  CHECK(f.ft == Approx(0.4 + 2 * m * 0.1));  // 0.45
  CHECK_FALSE(f.sliding);
  CHECK(pc::paper_law<double>::part_history<1>(h).xi_t == Approx(1e-3));

  // 2. slide: trial Δx_t = 0.101, kt·Δx_t = 40.4 > 20 → Δx_t = 0.05; the dashpot still acts.
  f = law(geom(0.02, 0.5), kin(-0.2, 10.0, m), h, dt);
  CHECK(f.fn == Approx(40.0 - 3 * m * 0.2));
  CHECK(f.ft_elastic == Approx(20.0));
  CHECK(f.ft == Approx(20.0 + 2 * m * 10.0));  // 25
  CHECK(f.sliding);
  CHECK(pc::paper_law<double>::part_history<1>(h).xi_t == Approx(0.05));

  // 3. reversal: re-sticks at once, Δx_t = 0.04.
  f = law(geom(0.02, 0.5), kin(0.0, -1.0, m), h, dt);
  CHECK(f.ft_elastic == Approx(16.0));
  CHECK(f.ft == Approx(16.0 - 2 * m * 1.0));
  CHECK_FALSE(f.sliding);

  // 4. less overlap lowers the cap: A = 0.01 → F_n^e = 20, cap 10 < 16 → slides back to the cap.
  f = law(geom(0.01, 0.5), kin(0.0, 0.0, m), h, dt);
  CHECK(f.fn == Approx(20.0));
  CHECK(f.ft_elastic == Approx(10.0));
  CHECK(f.ft == Approx(10.0));
  CHECK(f.sliding);
}

TEST_CASE("contact: the composite is the sum of its parts applied in order", "[contact]") {
  pc::overlap_area_normal<double> const normal(1000.0);
  pc::cundall_strack<double> const tangential(400.0, 0.5);
  pc::viscous_damping<double> const damping(3.0, 2.0);
  auto const law = pc::make_paper_law(1000.0, 400.0, 0.5, 3.0, 2.0);
  pc::paper_law<double>::history_type h{};
  pc::cundall_strack<double>::history_type hp{};
  pc::empty_history none;
  for (int s = 0; s < 50; ++s) {
    auto const g = geom(0.01 + 1e-4 * s, 0.5 - 1e-3 * s);
    auto const k = kin(std::sin(0.3 * s), 3 * std::cos(0.2 * s), 0.25);
    auto const f = law(g, k, h, 0.01);
    pc::contact_force<double> ref;
    normal.contribute(g, k, none, 0.01, ref);
    tangential.contribute(g, k, hp, 0.01, ref);
    damping.contribute(g, k, none, 0.01, ref);
    CAPTURE(s);
    CHECK(f.fn == ref.fn);  // same operations in the same order: bitwise equal
    CHECK(f.ft == ref.ft);
    CHECK(f.fn_elastic == ref.fn_elastic);
    CHECK(f.ft_elastic == ref.ft_elastic);
    CHECK(f.sliding == ref.sliding);
    CHECK(pc::paper_law<double>::part_history<1>(h).xi_t == hp.xi_t);
  }
}

TEST_CASE("contact: composite histories are trivially copyable aggregates, empty when the parts keep none",
          "[contact]") {
  using paper_h = pc::paper_law<double>::history_type;
  using paper_hf = pc::paper_law<float>::history_type;
  using free_h = pc::frictionless_law<double>::history_type;
  static_assert(std::is_trivially_copyable_v<paper_h>);
  static_assert(std::is_aggregate_v<paper_h>);
  static_assert(sizeof(paper_h) == sizeof(double));  // the empty parts cost nothing
  static_assert(sizeof(paper_hf) == sizeof(float));
  static_assert(std::is_empty_v<free_h>);
  static_assert(std::is_trivially_copyable_v<free_h>);
  // Two parts with the same history type keep separate histories.
  using twice =
      pc::composite_law<pc::overlap_area_normal<double>, pc::cundall_strack<double>, pc::cundall_strack<double>>;
  static_assert(sizeof(twice::history_type) == 2 * sizeof(double));
  twice const law(pc::overlap_area_normal<double>(1.0), pc::cundall_strack<double>(1.0, 1.0),
                  pc::cundall_strack<double>(2.0, 1.0));
  twice::history_type h{};
  auto const f = law(geom(0.1, 1.0), kin(0.0, 0.5, 1.0), h, 0.1);
  CHECK(twice::part_history<1>(h).xi_t == Approx(0.05));
  CHECK(twice::part_history<2>(h).xi_t == Approx(0.05));
  CHECK(f.ft_elastic == Approx(0.05 + 0.1));
  // A fresh history is value-initialised: all parts at zero.
  paper_h fresh{};
  CHECK(pc::paper_law<double>::part_history<1>(fresh).xi_t == 0);
}

TEST_CASE("contact: frictionless_law has no tangential force at all", "[contact]") {
  auto const law = pc::make_frictionless_law(1000.0, 3.0);
  pc::frictionless_law<double>::history_type h{};
  auto const f = law(geom(0.02, 0.5), kin(0.4, 7.0, 0.25), h, 0.01);
  CHECK(f.fn == Approx(40.3));
  CHECK(f.fn_elastic == Approx(40.0));
  CHECK(f.ft == 0);
  CHECK(f.ft_elastic == 0);
  CHECK_FALSE(f.sliding);
  CHECK(law.part<1>().gamma_t() == 0);
  CHECK_THROWS_WITH(pc::make_frictionless_law(1000.0, -3.0), Contains("gamma_n") && Contains("-3"));
}

TEST_CASE("contact: make_paper_law from the paper's dimensionless parameters", "[contact]") {
  pc::paper_law_parameters<double> const p;  // the paper's values
  double const ts = std::sqrt(2650 * 1e-6 / 160e6);
  CHECK(p.characteristic_time() == Approx(ts));
  CHECK(ts == Approx(4.07e-6).epsilon(1e-3));  // docs/model.md §4
  auto const law = pc::make_paper_law(p);
  CHECK(law.part<0>().kn() == 160e6);
  CHECK(law.part<0>().min_length() == Approx(1e-12));  // 1e-9 ℓ
  CHECK(law.part<1>().kt() == Approx(52.8e6));         // ζ = 0.33
  CHECK(law.part<1>().mu() == 0.25);
  CHECK(law.part<2>().gamma_n() == Approx(10 / ts));  // α1 = 0.1
  CHECK(law.part<2>().gamma_t() == Approx(2 / ts));   // α2 = 0.5

  auto bad = p;
  bad.alpha1 = 0;
  CHECK_THROWS_WITH(pc::make_paper_law(bad), Contains("alpha1") && Contains("0"));
  bad = p;
  bad.rho = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(pc::make_paper_law(bad), Contains("rho") && Contains("nan"));
  bad = p;
  bad.mu = -0.1;
  CHECK_THROWS_AS(pc::make_paper_law(bad), polygrain::invalid_argument);
  CHECK_THROWS_WITH(pc::make_paper_law(bad), Contains("mu") && Contains("-0.1"));
  bad = p;
  bad.kn = -160e6;
  CHECK_THROWS_WITH(pc::make_paper_law(bad), Contains("kn") && Contains("-160000000"));
  CHECK_THROWS_WITH(pc::make_paper_law(1.0, -2.0, 0.5, 0.0, 0.0), Contains("kt") && Contains("-2"));
}

TEST_CASE("contact: make_no_slip is the Calvetti mode of the same law", "[contact]") {
  auto const law = pc::make_paper_law(1000.0, 400.0, 0.5, 3.0, 2.0);
  auto const calvetti = pc::make_no_slip(law);
  CHECK(calvetti.part<1>().no_slip());
  CHECK(calvetti.part<1>().kt() == 400.0);
  CHECK(calvetti.part<2>().gamma_n() == 3.0);
  pc::paper_law<double>::history_type h{};
  pc::contact_force<double> f;
  for (int s = 0; s < 10; ++s) f = calvetti(geom(0.02, 0.5), kin(0.0, 10.0, 0.25), h, 0.01);
  CHECK(f.ft_elastic == Approx(400.0));  // 20 times the Coulomb cap, never sliding
  CHECK_FALSE(f.sliding);
  CHECK(std::isfinite(f.ft));
  // The history carries over to the sliding law: the next step caps it.
  f = law(geom(0.02, 0.5), kin(0.0, 0.0, 0.25), h, 0.01);
  CHECK(f.ft_elastic == Approx(20.0));
  CHECK(f.sliding);
}

TEST_CASE("contact: with_scalar rebinds a composite law; swap_history is the identity for Δx_t", "[contact]") {
  auto const law = pc::make_paper_law(1000.0, 400.0, 0.5, 3.0, 2.0, 1e-6);
  auto const lawf = law.with_scalar<float>();
  static_assert(std::is_same_v<std::decay_t<decltype(lawf)>, pc::paper_law<float>>);
  CHECK(lawf.part<0>().kn() == 1000.0f);
  CHECK(lawf.part<0>().min_length() == 1e-6f);
  CHECK(lawf.part<1>().mu() == 0.5f);
  CHECK(lawf.part<2>().gamma_t() == 2.0f);
  pc::paper_law<double>::history_type h{};
  pc::paper_law<double>::part_history<1>(h).xi_t = 0.125;
  auto const swapped = law.swap_history(h);
  CHECK(pc::paper_law<double>::part_history<1>(swapped).xi_t == 0.125);
}
