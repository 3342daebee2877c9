// SPDX-License-Identifier: MIT
// Analytic tests of the contact-law parts: overlap-area normal spring (with its L_c guard), Cundall–Strack
// tangential spring (stick, return mapping, re-stick, no-slip mode, sliding flag rule) and viscous damping.
#include <cmath>
#include <limits>
#include <string>

#include "catch.hpp"
#include "polygrain/contact/contact_law_part.hpp"
#include "polygrain/contact/cundall_strack.hpp"
#include "polygrain/contact/overlap_area_normal.hpp"
#include "polygrain/contact/paper_law.hpp"
#include "polygrain/contact/viscous_damping.hpp"
#include "polygrain/core/error.hpp"

namespace pc = polygrain::contact;
using Catch::Matchers::Contains;

namespace {

template <class S>
pc::contact_geometry<S> geom(S area, S length) {
  pc::contact_geometry<S> g;
  g.normal = polygrain::vec2<S>(0, 1);
  g.tangent = polygrain::vec2<S>(-1, 0);
  g.area = area;
  g.length = length;
  return g;
}

template <class S>
pc::contact_kinematics<S> kin(S vn, S vt, S m) {
  pc::contact_kinematics<S> k;
  k.vn = vn;
  k.vt = vt;
  k.m_eff = m;
  return k;
}

// Runs a tangential part after a given elastic normal force, as composite_law would.
template <class S>
pc::contact_force<S> tangential_step(pc::cundall_strack<S> const& cs, typename pc::cundall_strack<S>::history_type& h,
                                     S fn_elastic, S vt, S dt) {
  pc::contact_force<S> f;
  f.fn_elastic = f.fn = fn_elastic;
  cs.contribute(geom<S>(1, 1), kin<S>(0, vt, 1), h, dt, f);
  return f;
}

}  // namespace

static_assert(pc::is_contact_law_part_v<pc::overlap_area_normal<double>>);
static_assert(pc::is_contact_law_part_v<pc::cundall_strack<float>>);
static_assert(pc::is_contact_law_part_v<pc::viscous_damping<long double>>);
static_assert(!pc::is_contact_law_part_v<int>);

TEST_CASE("contact: overlap_area_normal is kn·A/L_c", "[contact]") {
  pc::overlap_area_normal<double> const normal(160e6);
  pc::contact_force<double> f;
  pc::empty_history none;
  normal.contribute(geom(2e-8, 4e-4), kin(5.0, -3.0, 1e-3), none, 1e-8, f);
  CHECK(f.fn_elastic == Approx(8000.0).epsilon(1e-15));  // 160e6 Pa · 2e-8 m² / 4e-4 m = 8000 N/m
  CHECK(f.fn == f.fn_elastic);                           // no velocity dependence
  CHECK(f.ft == 0);
  CHECK(f.ft_elastic == 0);
  CHECK_FALSE(f.sliding);
  // Contributions add up (a composite may stack parts).
  normal.contribute(geom(1e-8, 4e-4), kin(0.0, 0.0, 1e-3), none, 1e-8, f);
  CHECK(f.fn == Approx(12000.0).epsilon(1e-14));
  // Two squares pressed by δ along an edge of length L: A = δL, L_c = L, a linear spring of stiffness kn.
  for (double delta : {1e-6, 1e-5, 1e-4}) CHECK(normal.elastic_force(delta * 1e-3, 1e-3) == Approx(160e6 * delta));
}

TEST_CASE("contact: overlap_area_normal guards L_c from below", "[contact]") {
  double const ell = 1e-3;
  pc::overlap_area_normal<double> const normal(1e6, 1e-9 * ell);
  CHECK(normal.min_length() == 1e-9 * ell);
  // Above the guard: unchanged. At and below it: L_c is replaced by the guard, so the force stays finite.
  CHECK(normal.elastic_force(1e-12, 1e-6) == Approx(1e6 * 1e-12 / 1e-6));
  CHECK(normal.elastic_force(1e-20, 1e-13) == Approx(1e6 * 1e-20 / 1e-12));
  double const f0 = normal.elastic_force(1e-20, 0.0);
  CHECK(std::isfinite(f0));
  CHECK(f0 == Approx(1e6 * 1e-20 / 1e-12));
  // Default guard: 1e-9 in the caller's length unit.
  CHECK(pc::overlap_area_normal<float>(1.0f).min_length() == 1e-9f);
}

TEST_CASE("contact: overlap_area_normal rejects bad parameters, naming them", "[contact]") {
  using normal = pc::overlap_area_normal<double>;
  double const nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(normal(-1.0), polygrain::invalid_argument);
  CHECK_THROWS_WITH(normal(-1.0), Contains("kn") && Contains("-1"));
  CHECK_THROWS_WITH(normal(nan), Contains("kn") && Contains("nan"));
  CHECK_THROWS_WITH(normal(0.0), Contains("kn") && Contains("> 0"));
  CHECK_THROWS_WITH(normal(1.0, 0.0), Contains("min_length"));
  CHECK_THROWS_WITH(normal(1.0, std::numeric_limits<double>::infinity()), Contains("min_length") && Contains("inf"));
}

TEST_CASE("contact: cundall_strack sticks below the Coulomb cap", "[contact]") {
  pc::cundall_strack<double> const cs(400.0, 0.5);
  pc::cundall_strack<double>::history_type h{};
  CHECK(h.xi_t == 0);
  // fn_e = 40: cap μ·fn_e = 20, i.e. Δx_t up to 0.05.
  auto f = tangential_step(cs, h, 40.0, 0.1, 0.01);
  CHECK(h.xi_t == Approx(1e-3));
  CHECK(f.ft_elastic == Approx(0.4));
  CHECK(f.ft == Approx(0.4));
  CHECK_FALSE(f.sliding);
  for (int s = 0; s < 9; ++s) f = tangential_step(cs, h, 40.0, 0.1, 0.01);
  CHECK(h.xi_t == Approx(1e-2));
  CHECK(f.ft_elastic == Approx(4.0));
  // Unloading along the same line: back to zero, no hysteresis while sticking.
  for (int s = 0; s < 10; ++s) f = tangential_step(cs, h, 40.0, -0.1, 0.01);
  CHECK(std::abs(h.xi_t) < 1e-15);
  CHECK(std::abs(f.ft_elastic) < 1e-12);
}

TEST_CASE("contact: cundall_strack return mapping caps at μ·F_n^e and re-sticks on reversal", "[contact]") {
  pc::cundall_strack<double> const cs(400.0, 0.5);
  pc::cundall_strack<double>::history_type h{};
  auto f = tangential_step(cs, h, 40.0, 10.0, 0.01);  // trial kt·Δx_t = 40 > 20
  CHECK(h.xi_t == Approx(0.05));
  CHECK(f.ft_elastic == Approx(20.0));
  CHECK(f.sliding);
  f = tangential_step(cs, h, 40.0, 10.0, 0.01);  // sustained sliding: stays on the cap
  CHECK(f.ft_elastic == Approx(20.0));
  CHECK(f.sliding);
  // Reversal: the spring unloads at once (the literal Θ-gate would stay frozen at the cap, docs/model.md erratum 14).
  f = tangential_step(cs, h, 40.0, -1.0, 0.01);
  CHECK(h.xi_t == Approx(0.04));
  CHECK(f.ft_elastic == Approx(16.0));
  CHECK_FALSE(f.sliding);
  // Sliding the other way saturates at −μ·F_n^e; a smaller normal force lowers the cap at once.
  for (int s = 0; s < 20; ++s) f = tangential_step(cs, h, 40.0, -1.0, 0.01);
  CHECK(f.ft_elastic == Approx(-20.0));
  CHECK(f.sliding);
  f = tangential_step(cs, h, 10.0, 0.0, 0.01);
  CHECK(f.ft_elastic == Approx(-5.0));
  CHECK(f.sliding);
}

TEST_CASE("contact: cundall_strack sliding flag follows |kt·Δx_t| ≥ (1 − 1e-9)·μ·F_n^e", "[contact]") {
  pc::cundall_strack<double> const cs(1.0, 1.0);
  pc::cundall_strack<double>::history_type h{};
  // Exactly at the cap after the update, without clamping: sliding.
  h.xi_t = 1.0;
  CHECK(tangential_step(cs, h, 1.0, 0.0, 1.0).sliding);
  // Within the 1e-9 band below the cap: sliding; below the band: sticking.
  h.xi_t = 1.0 - 0.5e-9;
  CHECK(tangential_step(cs, h, 1.0, 0.0, 1.0).sliding);
  h.xi_t = 1.0 - 2e-9;
  CHECK_FALSE(tangential_step(cs, h, 1.0, 0.0, 1.0).sliding);
  // float: 1 − 1e-9 rounds to 1, so the band is widened to a few ulps and a clamped contact still slides.
  pc::cundall_strack<float> const csf(3.0f, 0.3f);
  pc::cundall_strack<float>::history_type hf{};
  for (int s = 0; s < 5; ++s) {
    pc::contact_force<float> ff;
    ff.fn_elastic = 7.0f;
    csf.contribute(geom<float>(1, 1), kin<float>(0, 1, 1), hf, 0.5f, ff);
    if (s > 0) CHECK(ff.sliding);
  }
  pc::contact_force<float> ff;
  ff.fn_elastic = 7.0f;
  csf.contribute(geom<float>(1, 1), kin<float>(0, 0, 1), hf, 0.5f, ff);  // at rest on the cap
  CHECK(ff.sliding);
}

TEST_CASE("contact: cundall_strack no-slip mode μ = ∞ never caps and never makes NaN", "[contact]") {
  double const inf = std::numeric_limits<double>::infinity();
  pc::cundall_strack<double> const cs(400.0, inf);
  CHECK(cs.no_slip());
  pc::cundall_strack<double>::history_type h{};
  pc::contact_force<double> f;
  for (int s = 0; s < 100; ++s) f = tangential_step(cs, h, 40.0, 10.0, 0.01);
  CHECK(h.xi_t == Approx(10.0));
  CHECK(f.ft_elastic == Approx(4000.0));  // 200 times the finite-μ cap
  CHECK_FALSE(f.sliding);
  // F_n^e = 0 (∞·0 would be NaN): still a plain spring.
  f = tangential_step(cs, h, 0.0, 0.0, 0.01);
  CHECK(f.ft_elastic == Approx(4000.0));
  CHECK_FALSE(f.sliding);
  // Switching a contact between modes keeps its history (a Calvetti clone of a state).
  auto const finite = cs.with_mu(0.5);
  CHECK_FALSE(finite.no_slip());
  f = tangential_step(finite, h, 40.0, 0.0, 0.01);
  CHECK(f.ft_elastic == Approx(20.0));
  CHECK(f.sliding);
}

TEST_CASE("contact: cundall_strack edge cases μ = 0, kt = 0, F_n^e < 0", "[contact]") {
  pc::cundall_strack<double>::history_type h{};
  auto f = tangential_step(pc::cundall_strack<double>(400.0, 0.0), h, 40.0, 1.0, 0.01);
  CHECK(f.ft_elastic == 0);
  CHECK(h.xi_t == 0);
  CHECK(f.sliding);
  h = {};
  f = tangential_step(pc::cundall_strack<double>(0.0, 0.5), h, 40.0, 1.0, 0.01);  // no spring: never slides
  CHECK(f.ft_elastic == 0);
  CHECK_FALSE(f.sliding);
  CHECK(std::isfinite(h.xi_t));
  h = {};
  f = tangential_step(pc::cundall_strack<double>(400.0, 0.5), h, -3.0, 1.0, 0.01);  // cohesive normal: cap 0
  CHECK(f.ft_elastic == 0);
  CHECK(f.sliding);
}

TEST_CASE("contact: cundall_strack rejects bad parameters, naming them", "[contact]") {
  using cs = pc::cundall_strack<double>;
  double const nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(cs(-1.0, 0.5), polygrain::invalid_argument);
  CHECK_THROWS_WITH(cs(-1.0, 0.5), Contains("kt") && Contains("-1"));
  CHECK_THROWS_WITH(cs(nan, 0.5), Contains("kt") && Contains("nan"));
  CHECK_THROWS_WITH(cs(1.0, -0.25), Contains("mu") && Contains("-0.25"));
  CHECK_THROWS_WITH(cs(1.0, nan), Contains("mu") && Contains("nan"));
  CHECK_THROWS_WITH(cs(1.0, 0.5).with_mu(-1.0), Contains("mu"));
  CHECK_NOTHROW(cs(0.0, std::numeric_limits<double>::infinity()));
}

TEST_CASE("contact: viscous_damping is γn·m·v_n and γt·m·v_t, outside the elastic parts", "[contact]") {
  pc::viscous_damping<double> const d(3.0, 2.0);
  pc::contact_force<double> f;
  f.fn = f.fn_elastic = 40.0;
  f.ft = f.ft_elastic = 20.0;
  f.sliding = true;
  pc::empty_history none;
  d.contribute(geom(1.0, 1.0), kin(0.4, -10.0, 0.25), none, 0.01, f);
  CHECK(f.fn == Approx(40.0 + 3.0 * 0.25 * 0.4));
  CHECK(f.ft == Approx(20.0 - 2.0 * 0.25 * 10.0));  // acts while sliding
  CHECK(f.fn_elastic == 40.0);
  CHECK(f.ft_elastic == 20.0);
  CHECK(f.sliding);
  CHECK_THROWS_WITH(pc::viscous_damping<double>(-1.0, 0.0), Contains("gamma_n") && Contains("-1"));
  CHECK_THROWS_WITH(pc::viscous_damping<double>(0.0, std::nan("")), Contains("gamma_t") && Contains("nan"));
}

TEST_CASE("contact: viscous_damping's bound on the total forces clips |ft| to mu max(fn, 0) and flags sliding",
          "[contact]") {
  pc::empty_history none;
  auto run = [&](pc::viscous_damping<double> const& d, double vn, double vt) {
    pc::contact_force<double> f;
    f.fn = f.fn_elastic = 40.0;
    f.ft = f.ft_elastic = 9.0;
    d.contribute(geom(1.0, 1.0), kin(vn, vt, 0.25), none, 0.01, f);
    return f;
  };
  pc::viscous_damping<double> const off(3.0, 2.0), on(3.0, 2.0, 0.25);
  CHECK(off.total_mu() == std::numeric_limits<double>::infinity());
  // Within the bound: the same bits as without it.
  auto const a = run(on, 0.4, 1.0), b = run(off, 0.4, 1.0);
  CHECK(a.ft == b.ft);
  CHECK(a.fn == b.fn);
  CHECK_FALSE(a.sliding);
  // Beyond it: ft = 9 + 2·0.25·10 = 14 > 0.25·(40 + 3·0.25·0.4) = 10.075 → clipped, sliding; elastic parts untouched.
  auto const c = run(on, 0.4, 10.0);
  CHECK(c.ft == Approx(0.25 * (40.0 + 3.0 * 0.25 * 0.4)).epsilon(1e-15));
  CHECK(c.sliding);
  CHECK(c.ft_elastic == 9.0);
  CHECK(c.fn_elastic == 40.0);
  CHECK(run(on, 0.4, -60.0).ft == Approx(-0.25 * (40.0 + 3.0 * 0.25 * 0.4)).epsilon(1e-15));
  // A separating contact whose total fn is negative holds no tangential force.
  CHECK(run(on, -100.0, 1.0).ft == 0.0);
  CHECK_FALSE(run(off, 0.4, 10.0).sliding);
  CHECK_THROWS_WITH(pc::viscous_damping<double>(1.0, 1.0, -0.1), Contains("total_mu") && Contains("-0.1"));
  CHECK_THROWS_WITH(pc::viscous_damping<double>(1.0, 1.0, std::nan("")), Contains("total_mu") && Contains("nan"));
  CHECK(on.with_scalar<float>().total_mu() == 0.25f);
  // paper_law_parameters::bound_total_force reaches the dampers with the law's μ, and a no-slip clone drops it.
  pc::paper_law_parameters<double> p;
  CHECK(pc::make_paper_law(p).template part<2>().total_mu() == std::numeric_limits<double>::infinity());
  p.bound_total_force = true;
  auto const law = pc::make_paper_law(p);
  CHECK(law.template part<2>().total_mu() == p.mu);
  CHECK(pc::make_no_slip(law).template part<2>().total_mu() == std::numeric_limits<double>::infinity());
}
