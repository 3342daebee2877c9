// SPDX-License-Identifier: MIT
// The two readings of the paper's Eq. (friction) (contact/friction_reading.hpp, docs/model.md erratum 14): the
// return mapping (default) and the literal Θ-gate are the same arithmetic while a contact sticks, and differ once
// it has reached the cap: on reversal the return mapping unloads at once, the Θ-gate stays on the cap (exact
// values, float and double). paper_law_parameters::friction reaches the spring; with_mu, with_scalar and
// make_no_slip keep the reading. The conformance kit passes the default and rejects the Θ-gate by slide_saturates.
#include "polygrain/contact/friction_reading.hpp"

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "catch.hpp"
#include "polygrain/contact/cundall_strack.hpp"
#include "polygrain/contact/paper_law.hpp"
#include "polygrain/contact/paper_law_parameters.hpp"
#include "polygrain/testing/contact_law_conformance.hpp"

namespace pc = polygrain::contact;
namespace pt = polygrain::testing;
using pc::friction_reading;

namespace {

template <class S>
pc::contact_force<S> step(pc::cundall_strack<S> const& cs, typename pc::cundall_strack<S>::history_type& h,
                          S fn_elastic, S dx) {
  pc::contact_force<S> f;
  f.fn_elastic = f.fn = fn_elastic;
  pc::contact_geometry<S> g;
  g.normal = polygrain::vec2<S>(0, 1);
  g.tangent = polygrain::vec2<S>(-1, 0);
  g.area = S(1);
  g.length = S(1);
  pc::contact_kinematics<S> k;
  k.vt = dx * S(4);  // dt = 0.25: v_t·dt = dx exactly
  k.m_eff = S(1);
  cs.contribute(g, k, h, S(0.25), f);
  return f;
}

// One scripted step for both readings: the elastic normal force and the tangential displacement increment, with
// the expected Δx_t, ft_elastic and sliding flag of each. kt = 4, μ = 0.5: cap = 2·F_n^e, Δx_cap = F_n^e/4. All
// values are dyadic, so float and double are exact.
struct scripted {
  double fn, dx;
  double xi_rm, ft_rm;
  bool slide_rm;
  double xi_gate, ft_gate;
  bool slide_gate;
};

std::vector<scripted> const reversal_script{
    // F_n^e = 8: cap 4, Δx_cap = 1.
    {8, 0.75, 0.75, 3, false, 0.75, 3, false},  // stick, both
    {8, 0.5, 1, 4, true, 1, 4, true},           // the step crosses the cap: both stop on it
    {8, 0.5, 1, 4, true, 1, 4, true},           // sustained sliding: RM clamps back, the gate holds
    {8, -0.25, 0.75, 3, false, 1, 4, true},     // reversal: RM unloads at once and re-sticks; the gate stays at the cap
    {8, -0.5, 0.25, 1, false, 1, 4, true},      //   ... and still pushes the old way
    {8, -2, -1, -4, true, 1, 4, true},          // RM slides the other way; the gate never unloads at constant F_n^e
    {4, 0, -0.5, -2, true, 0.5, 2, true},       // F_n^e halves: both clamp to the new cap (2, Δx_cap = 0.5)
    {8, -0.25, -0.75, -3, false, 0.25, 1, false},  // F_n^e back to 8 reopens the gate: it integrates again
};

template <class S>
void run_reversal_script() {
  pc::cundall_strack<S> const rm(S(4), S(0.5));
  pc::cundall_strack<S> const gate(S(4), S(0.5), friction_reading::theta_gate);
  CHECK(rm.reading() == friction_reading::return_mapping);
  CHECK(gate.reading() == friction_reading::theta_gate);
  typename pc::cundall_strack<S>::history_type hr{}, hg{};
  for (std::size_t s = 0; s < reversal_script.size(); ++s) {
    auto const& e = reversal_script[s];
    CAPTURE(s);
    auto const fr = step(rm, hr, S(e.fn), S(e.dx));
    auto const fg = step(gate, hg, S(e.fn), S(e.dx));
    CHECK(hr.xi_t == S(e.xi_rm));
    CHECK(fr.ft_elastic == S(e.ft_rm));
    CHECK(fr.ft == S(e.ft_rm));
    CHECK(fr.sliding == e.slide_rm);
    CHECK(hg.xi_t == S(e.xi_gate));
    CHECK(fg.ft_elastic == S(e.ft_gate));
    CHECK(fg.ft == S(e.ft_gate));
    CHECK(fg.sliding == e.slide_gate);
  }
}

// A long smooth script below the cap: both readings give the same bits at every step.
template <class S>
void run_stick_script() {
  pc::cundall_strack<S> const rm(S(400), S(0.5));
  auto const gate = rm.with_reading(friction_reading::theta_gate);
  typename pc::cundall_strack<S>::history_type hr{}, hg{};
  S peak = 0;
  for (int s = 0; s < 400; ++s) {
    S const fn = S(40) + S(10) * std::sin(S(0.05) * S(s));  // cap μ·F_n^e ∈ [15, 25]: Δx_cap ≥ 0.0375
    S const dx = S(2e-3) * std::cos(S(0.07) * S(s));        // |Δx_t| ≤ 2e-3/0.07 ≈ 0.029 < 0.0375
    auto const fr = step(rm, hr, fn, dx);
    auto const fg = step(gate, hg, fn, dx);
    REQUIRE_FALSE(fr.sliding);
    CHECK(hr.xi_t == hg.xi_t);
    CHECK(fr.ft_elastic == fg.ft_elastic);
    CHECK(fr.sliding == fg.sliding);
    peak = std::max(peak, std::abs(fr.ft_elastic));
  }
  CHECK(peak > S(5));  // the script loads the spring substantially (≥ a fifth of the cap)
}

}  // namespace

TEMPLATE_TEST_CASE("friction reading: the Theta-gate equals the return mapping while the contact sticks",
                   "[contact][friction_reading]", float, double) {
  run_stick_script<TestType>();
}

TEMPLATE_TEST_CASE("friction reading: after sliding, reversal unloads the return mapping and not the Theta-gate",
                   "[contact][friction_reading]", float, double) {
  run_reversal_script<TestType>();
}

TEMPLATE_TEST_CASE("friction reading: both readings agree up to the step after the cap is first reached",
                   "[contact][friction_reading]", float, double) {
  using S = TestType;
  pc::cundall_strack<S> const rm(S(0.4), S(0.5));
  auto const gate = rm.with_reading(friction_reading::theta_gate);
  typename pc::cundall_strack<S>::history_type hr{}, hg{};
  bool was_on_cap = false, diverged = false;
  for (int s = 0; s < 600 && !diverged; ++s) {
    S const fn = S(1) + S(0.3) * std::sin(S(0.011) * S(s));
    // Σ dx swings by ±0.08/(2 sin 0.0155) ≈ ±2.6 against Δx_cap = μF_n^e/kt ∈ [0.875, 1.625]: slides, reverses.
    S const dx = S(0.08) * std::cos(S(0.031) * S(s));
    auto const fr = step(rm, hr, fn, dx);
    auto const fg = step(gate, hg, fn, dx);
    if (hr.xi_t != hg.xi_t) {
      diverged = true;
      CHECK(was_on_cap);  // the first difference follows a step that ended on the cap
    } else {
      CHECK(fr.ft_elastic == fg.ft_elastic);
      CHECK(fr.sliding == fg.sliding);
      was_on_cap = fr.sliding;
    }
  }
  CHECK(diverged);
}

TEMPLATE_TEST_CASE("friction reading: edge cases mu = 0, kt = 0, F_n^e <= 0 and the no-slip mode are the same",
                   "[contact][friction_reading]", float, double) {
  using S = TestType;
  S const inf = std::numeric_limits<S>::infinity();
  struct law_pair {
    S kt, mu;
  };
  for (auto const lp : {law_pair{S(400), S(0)}, law_pair{S(0), S(0.5)}, law_pair{S(0), S(0)}, law_pair{S(400), inf}}) {
    CAPTURE(double(lp.kt), double(lp.mu));
    pc::cundall_strack<S> const rm(lp.kt, lp.mu);
    pc::cundall_strack<S> const gate(lp.kt, lp.mu, friction_reading::theta_gate);
    typename pc::cundall_strack<S>::history_type hr{}, hg{};
    for (S fn : {S(40), S(0), S(-3), S(40)}) {
      for (int s = 0; s < 5; ++s) {
        S const dx = s < 3 ? S(0.25) : S(-0.5);
        auto const fr = step(rm, hr, fn, dx);
        auto const fg = step(gate, hg, fn, dx);
        CHECK(std::isfinite(hg.xi_t));
        // μ = ∞: no cap, both integrate. μ = 0 (kt > 0): both keep Δx_t = 0 (±0). kt = 0: no force at all; where
        // the cap is 0 the closed gate holds a Δx_t that the return mapping keeps integrating, so only kt > 0
        // compares the histories.
        if (lp.kt > 0) CHECK(hr.xi_t == hg.xi_t);
        CHECK(fr.ft_elastic == fg.ft_elastic);
        CHECK(fr.sliding == fg.sliding);
      }
    }
  }
}

TEST_CASE("friction reading: paper_law_parameters::friction reaches the spring; copies keep it",
          "[contact][friction_reading]") {
  pc::paper_law_parameters<double> p;
  CHECK(p.friction == friction_reading::return_mapping);
  CHECK(pc::make_paper_law(p).template part<1>().reading() == friction_reading::return_mapping);
  p.friction = friction_reading::theta_gate;
  auto const law = pc::make_paper_law(p);
  auto const& spring = law.template part<1>();
  CHECK(spring.reading() == friction_reading::theta_gate);
  CHECK(spring.kt() == p.kt());
  CHECK(spring.mu() == p.mu);
  CHECK(spring.with_mu(0.1).reading() == friction_reading::theta_gate);
  CHECK(spring.with_scalar<float>().reading() == friction_reading::theta_gate);
  CHECK(law.template with_scalar<float>().template part<1>().reading() == friction_reading::theta_gate);
  CHECK(pc::make_no_slip(law).template part<1>().reading() == friction_reading::theta_gate);
  CHECK(pc::make_no_slip(law).template part<1>().no_slip());
  CHECK(spring.with_reading(friction_reading::return_mapping).reading() == friction_reading::return_mapping);
  auto const direct = pc::make_paper_law(1.0, 0.4, 0.5, 0.3, 0.2, 1e-9, friction_reading::theta_gate);
  CHECK(direct.template part<1>().reading() == friction_reading::theta_gate);
  CHECK(pc::make_paper_law(1.0, 0.4, 0.5, 0.3, 0.2).template part<1>().reading() == friction_reading::return_mapping);
}

// The kit's own options for a law with kn = 1, kt = 0.4, μ = 0.5, γn = 0.3, γt = 0.2 (as contact_law_conformance_test).
TEMPLATE_TEST_CASE(
    "friction reading: the conformance kit passes the return mapping and rejects the Theta-gate only "
    "by slide_saturates",
    "[contact][friction_reading][conformance]", float, double) {
  using S = TestType;
  pt::contact_law_options o;
  o.kn = 1;
  o.mu = 0.5;
  o.gamma_n = 0.3;
  auto const rm = pc::make_paper_law(S(1), S(0.4), S(0.5), S(0.3), S(0.2));
  auto const rr = pt::check_contact_law(rm, o);
  INFO(rr.summary());
  CHECK(rr);
  CHECK(rr.failures() == 0);

  auto const gate = pc::make_paper_law(S(1), S(0.4), S(0.5), S(0.3), S(0.2), S(1e-9), friction_reading::theta_gate);
  auto const rg = pt::check_contact_law(gate, o);
  INFO(rg.summary());
  CHECK_FALSE(rg);
  CHECK(rg.failures() == 1);
  auto const* slide = rg.find("slide_saturates");
  REQUIRE(slide != nullptr);
  CHECK_FALSE(slide->passed);
  CHECK(slide->message.find("re-stick") != std::string::npos);
  for (char const* name : {"coulomb_bound", "stick_is_reversible", "pair_swap_antisymmetry", "frame_independence",
                           "transition_continuity", "restitution_matches", "deterministic", "scalar_generic"}) {
    CAPTURE(name);
    auto const* e = rg.find(name);
    REQUIRE(e != nullptr);
    CHECK(e->passed);
  }

  // Calvetti's mode of the Θ-gate law is the no-slip law of the return mapping: the kit passes it.
  o.mu = std::numeric_limits<double>::infinity();
  auto const rc = pt::check_contact_law(pc::make_no_slip(gate), o);
  INFO(rc.summary());
  CHECK(rc);
}
