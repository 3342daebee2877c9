// SPDX-License-Identifier: MIT
// The contact-law conformance kit: the library's laws pass (paper's law, frictionless, Calvetti mode, float and
// double, dimensionless and SI parameters), and for every check a deliberately broken law is rejected by that
// check, by name. The broken laws are built from custom parts, which also shows how a user extends a law.
// (models_concept has no runtime counterpart: its broken laws are the compile-fail tests in tests/compile_fail.)
#include "polygrain/testing/contact_law_conformance.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "catch.hpp"
#include "polygrain/contact/composite_law.hpp"
#include "polygrain/contact/frictionless_law.hpp"
#include "polygrain/contact/paper_law.hpp"
#include "polygrain/core/error.hpp"

namespace pc = polygrain::contact;
namespace pt = polygrain::testing;
using Catch::Matchers::Contains;

namespace {

// The law every broken variant departs from: kn = 1, kt = 0.4, μ = 0.5, γn = 0.3, γt = 0.2 (damping ratio 0.11
// for the kit's two unit masses, e ≈ 0.715).
constexpr double kn = 1, kt = 0.4, mu = 0.5, gamma_n = 0.3, gamma_t = 0.2;

pt::contact_law_options options() {
  pt::contact_law_options o;
  o.kn = kn;
  o.mu = mu;
  o.gamma_n = gamma_n;
  return o;
}

// Return mapping shared by the custom tangential parts below (the same as cundall_strack's).
template <class S>
bool cap(S& xi, S fn_elastic) {
  S const c = S(mu) * fn_elastic;
  if (S(kt) * std::abs(xi) > c) {
    xi = std::copysign(c / S(kt), xi);
    return true;
  }
  return false;
}

// --- broken normal parts ---------------------------------------------------------------------------------

template <class S>
struct preloaded_normal {  // a minimum force that survives A → 0 (no_force_when_separated)
  using scalar_type = S;
  using history_type = pc::empty_history;
  void contribute(pc::contact_geometry<S> const& g, pc::contact_kinematics<S> const&, history_type&, S,
                  pc::contact_force<S>& f) const {
    S const fe = S(kn) * g.area / g.length + S(1e-3 * kn);
    f.fn_elastic += fe;
    f.fn += fe;
  }
};

template <class S>
struct attractive_normal {  // sign error (repulsive_under_compression)
  using scalar_type = S;
  using history_type = pc::empty_history;
  void contribute(pc::contact_geometry<S> const& g, pc::contact_kinematics<S> const&, history_type&, S,
                  pc::contact_force<S>& f) const {
    S const fe = -S(kn) * g.area / g.length;
    f.fn_elastic += fe;
    f.fn += fe;
  }
};

template <class S>
struct anisotropic_normal {  // stiffness tied to the world x axis (frame_independence)
  using scalar_type = S;
  using history_type = pc::empty_history;
  void contribute(pc::contact_geometry<S> const& g, pc::contact_kinematics<S> const&, history_type&, S,
                  pc::contact_force<S>& f) const {
    S const nx = g.normal.x();
    S const fe = S(kn) * g.area / g.length * (1 + S(0.5) * nx * nx);
    f.fn_elastic += fe;
    f.fn += fe;
  }
};

template <class S>
struct finite_difference_normal {  // a dashpot on the finite-difference rate of the depth A/L_c instead of v_n:
  using scalar_type = S;           // A/L_c has a kink where crossings are born, so this jumps (transition_continuity)
  struct history_type {
    S last_depth{};
  };
  void contribute(pc::contact_geometry<S> const& g, pc::contact_kinematics<S> const&, history_type& h, S,
                  pc::contact_force<S>& f) const {
    S const depth = g.area / g.length;
    f.fn_elastic += S(kn) * depth;
    f.fn += S(kn) * depth;
    if (h.last_depth > 0) f.fn += S(10 * kn) * (depth - h.last_depth);
    h.last_depth = depth;
  }
};

template <class S>
struct absolute_offset_normal {  // measures the overlap against a large offset: fine in double, not in float
  using scalar_type = S;
  using history_type = pc::empty_history;
  void contribute(pc::contact_geometry<S> const& g, pc::contact_kinematics<S> const&, history_type&, S,
                  pc::contact_force<S>& f) const {
    S const big = S(1e4);
    S const area = (g.area + big) - big;
    S const fe = S(kn) * area / g.length;
    f.fn_elastic += fe;
    f.fn += fe;
  }
  template <class T>
  absolute_offset_normal<T> with_scalar() const {
    return {};
  }
};

// --- broken tangential parts -----------------------------------------------------------------------------

template <class S>
struct creeping_spring {  // the spring relaxes a little every step: hysteresis while sticking (stick_is_reversible)
  using scalar_type = S;
  static constexpr bool has_friction = true;
  struct history_type {
    S xi{};
  };
  void contribute(pc::contact_geometry<S> const&, pc::contact_kinematics<S> const& k, history_type& h, S dt,
                  pc::contact_force<S>& f) const {
    h.xi = h.xi * S(0.99) + k.vt * dt;
    bool const slid = cap(h.xi, f.fn_elastic);
    f.ft_elastic += S(kt) * h.xi;
    f.ft += S(kt) * h.xi;
    f.sliding = f.sliding || slid;
  }
};

template <class S>
struct theta_gate_spring {  // the paper's literal Θ-gate: frozen once at the cap (slide_saturates; docs/model.md
                            // erratum 14)
  using scalar_type = S;
  static constexpr bool has_friction = true;
  struct history_type {
    S xi{};
  };
  void contribute(pc::contact_geometry<S> const&, pc::contact_kinematics<S> const& k, history_type& h, S dt,
                  pc::contact_force<S>& f) const {
    S const c = S(mu) * f.fn_elastic;
    if (S(kt) * std::abs(h.xi) < c) h.xi += k.vt * dt;
    S const fe = std::copysign(std::min(S(kt) * std::abs(h.xi), c), h.xi);
    f.ft_elastic += fe;
    f.ft += fe;
    f.sliding = f.sliding || S(kt) * std::abs(h.xi) >= c;
  }
};

template <class S>
struct silent_slider {  // caps correctly but never reports sliding (slide_saturates)
  using scalar_type = S;
  static constexpr bool has_friction = true;
  using history_type = typename pc::cundall_strack<S>::history_type;
  void contribute(pc::contact_geometry<S> const& g, pc::contact_kinematics<S> const& k, history_type& h, S dt,
                  pc::contact_force<S>& f) const {
    pc::cundall_strack<S>(S(kt), S(mu)).contribute(g, k, h, dt, f);
    f.sliding = false;
  }
};

template <class S>
struct prestressed_spring {  // a fresh contact starts with Δx_t ≠ 0 (fresh_history_is_neutral)
  using scalar_type = S;
  static constexpr bool has_friction = true;
  struct history_type {
    S xi = S(1e-3);
  };
  void contribute(pc::contact_geometry<S> const&, pc::contact_kinematics<S> const& k, history_type& h, S dt,
                  pc::contact_force<S>& f) const {
    h.xi += k.vt * dt;
    bool const slid = cap(h.xi, f.fn_elastic);
    f.ft_elastic += S(kt) * h.xi;
    f.ft += S(kt) * h.xi;
    f.sliding = f.sliding || slid;
  }
};

template <class S>
struct world_vector_spring {  // world-frame Δx_t vector without a swap rule (pair_swap_antisymmetry)
  using scalar_type = S;
  static constexpr bool has_friction = true;
  struct history_type {
    S x{}, y{};
  };
  void contribute(pc::contact_geometry<S> const& g, pc::contact_kinematics<S> const& k, history_type& h, S dt,
                  pc::contact_force<S>& f) const {
    S s = (h.x + k.vt * dt * g.tangent.x()) * g.tangent.x() + (h.y + k.vt * dt * g.tangent.y()) * g.tangent.y();
    bool const slid = cap(s, f.fn_elastic);
    h.x = s * g.tangent.x();  // re-projected on the current tangent, as LIGGGHTS does
    h.y = s * g.tangent.y();
    f.ft_elastic += S(kt) * s;
    f.ft += S(kt) * s;
    f.sliding = f.sliding || slid;
  }
};

// --- broken damping parts --------------------------------------------------------------------------------

template <class S>
struct massless_damping {  // γ·v instead of γ·m·v (restitution_matches)
  using scalar_type = S;
  using history_type = pc::empty_history;
  void contribute(pc::contact_geometry<S> const&, pc::contact_kinematics<S> const& k, history_type&, S,
                  pc::contact_force<S>& f) const {
    f.fn += S(gamma_n) * k.vn;
    f.ft += S(gamma_t) * k.vt;
  }
};

template <class S>
struct hidden_state_damping {  // counts its calls in a static (deterministic)
  using scalar_type = S;
  using history_type = pc::empty_history;
  void contribute(pc::contact_geometry<S> const&, pc::contact_kinematics<S> const& k, history_type&, S,
                  pc::contact_force<S>& f) const {
    static unsigned long calls = 0;
    ++calls;
    f.fn += S(gamma_n) * k.m_eff * k.vn + S(1e-15) * S(calls);
    f.ft += S(gamma_t) * k.m_eff * k.vt;
  }
};

// --- whole laws written from scratch ---------------------------------------------------------------------

struct monolithic {  // the good law in one function
  using scalar_type = double;
  struct history_type {
    double xi = 0;
  };
  pc::contact_force<double> operator()(pc::contact_geometry<double> const& g, pc::contact_kinematics<double> const& k,
                                       history_type& h, double dt) const {
    pc::contact_force<double> f;
    f.fn_elastic = kn * g.area / g.length;
    h.xi += k.vt * dt;
    f.sliding = cap(h.xi, f.fn_elastic);
    f.ft_elastic = kt * h.xi;
    f.fn = f.fn_elastic + gamma_n * k.m_eff * k.vn;
    f.ft = f.ft_elastic + gamma_t * k.m_eff * k.vt;
    return f;
  }
};

struct throwing {  // refuses short contact lines
  using scalar_type = double;
  using history_type = pc::empty_history;
  pc::contact_force<double> operator()(pc::contact_geometry<double> const& g, pc::contact_kinematics<double> const&,
                                       history_type&, double) const {
    if (g.length < 1e-6) throw polygrain::numerical_error("contact line too short");
    pc::contact_force<double> f;
    f.fn = f.fn_elastic = kn * g.area / g.length;
    return f;
  }
};

template <class S>
pc::overlap_area_normal<S> normal() {
  return pc::overlap_area_normal<S>(S(kn));
}
template <class S>
pc::cundall_strack<S> tangential(double m = mu) {
  return pc::cundall_strack<S>(S(kt), S(m));
}
template <class S>
pc::viscous_damping<S> damping() {
  return pc::viscous_damping<S>(S(gamma_n), S(gamma_t));
}

template <class Law>
void expect_rejected(Law const& law, pt::contact_law_options const& o, std::string const& check) {
  auto const r = pt::check_contact_law(law, o);
  INFO(r.summary());
  CHECK_FALSE(r);
  auto const* e = r.find(check);
  REQUIRE(e != nullptr);
  CHECK_FALSE(e->passed);
  CHECK_THAT(r.summary(), Contains("FAIL " + check));
}

}  // namespace

TEMPLATE_TEST_CASE("contact: the conformance kit passes the paper's law", "[contact][conformance]", float, double) {
  using S = TestType;
  auto const law = pc::make_paper_law(S(kn), S(kt), S(mu), S(gamma_n), S(gamma_t));
  auto const r = pt::check_contact_law(law, options());
  INFO(r.summary());
  CHECK(r);
  CHECK(r.failures() == 0);
  CHECK(r.size() == 13);
  for (char const* name :
       {"models_concept", "no_force_when_separated", "repulsive_under_compression", "coulomb_bound",
        "stick_is_reversible", "slide_saturates", "fresh_history_is_neutral", "pair_swap_antisymmetry",
        "frame_independence", "transition_continuity", "restitution_matches", "deterministic", "scalar_generic"}) {
    CAPTURE(name);
    auto const* e = r.find(name);
    REQUIRE(e != nullptr);
    CHECK(e->passed);
    CHECK(e->message.find("skipped") == std::string::npos);  // every check applies to the paper's law
  }
}

TEMPLATE_TEST_CASE("contact: the conformance kit passes the frictionless law and the Calvetti mode",
                   "[contact][conformance]", float, double) {
  using S = TestType;
  auto const free = pc::make_frictionless_law(S(kn), S(gamma_n));
  auto const rf = pt::check_contact_law(free, options());
  INFO(rf.summary());
  CHECK(rf);
  CHECK_THAT(rf.find("coulomb_bound")->message, Contains("skipped"));
  CHECK_THAT(rf.find("slide_saturates")->message, Contains("skipped"));

  auto const calvetti = pc::make_no_slip(pc::make_paper_law(S(kn), S(kt), S(mu), S(gamma_n), S(gamma_t)));
  auto o = options();
  o.mu = std::numeric_limits<double>::infinity();
  auto const rc = pt::check_contact_law(calvetti, o);
  INFO(rc.summary());
  CHECK(rc);
  CHECK_THAT(rc.find("slide_saturates")->message, Contains("never slides"));
}

TEST_CASE("contact: the conformance kit passes the paper's law with the paper's SI parameters",
          "[contact][conformance]") {
  pc::paper_law_parameters<double> const p;  // kn = 160 MPa, ℓ = 1 mm, ρ = 2650 kg/m³, α1 = 0.1, α2 = 0.5
  auto const law = pc::make_paper_law(p);
  pt::contact_law_options o;
  o.kn = p.kn;
  o.mu = p.mu;
  o.gamma_n = p.gamma_n();
  o.length = p.ell;
  o.mass = 0.5 * p.rho * p.ell * p.ell;  // two mean polygons
  o.name = "paper_law (paper parameters)";
  auto const r = pt::check_contact_law(law, o);
  INFO(r.summary());
  CHECK(r);
  // α1 = 0.1 over-damps a contact between two mean polygons (damping ratio 10/(2√2) ≈ 3.5): no rebound.
  CHECK_THAT(r.find("restitution_matches")->message, Contains("expected 0"));
  CHECK_THAT(r.summary(), Contains("paper_law (paper parameters) (double): 13/13 checks passed"));
}

TEST_CASE("contact: the conformance kit accepts a law written from scratch", "[contact][conformance]") {
  // A monolithic law (style.md §B.5 shape, the library's sign convention), without with_scalar: scalar_generic
  // is skipped, everything else applies.
  auto const r = pt::check_contact_law(monolithic{}, options());
  INFO(r.summary());
  CHECK(r);
  CHECK_THAT(r.find("scalar_generic")->message, Contains("skipped"));
}

TEST_CASE("contact: the conformance kit validates its options", "[contact][conformance]") {
  auto const law = pc::make_paper_law(kn, kt, mu, gamma_n, gamma_t);
  auto o = options();
  o.kn = -1;
  CHECK_THROWS_AS(pt::check_contact_law(law, o), polygrain::invalid_argument);
  CHECK_THROWS_WITH(pt::check_contact_law(law, o), Contains("kn") && Contains("-1"));
  o = options();
  o.mu = std::nan("");
  CHECK_THROWS_WITH(pt::check_contact_law(law, o), Contains("mu") && Contains("nan"));
  o = options();
  o.dt = 0;
  CHECK_THROWS_WITH(pt::check_contact_law(law, o), Contains("dt"));
}

// One broken law per check. Each is the good law with one part replaced.

TEST_CASE("contact: kit rejects a force that survives A -> 0", "[contact][conformance]") {
  pc::composite_law<preloaded_normal<double>, pc::cundall_strack<double>, pc::viscous_damping<double>> const law(
      {}, tangential<double>(), damping<double>());
  expect_rejected(law, options(), "no_force_when_separated");
}

TEST_CASE("contact: kit rejects an attractive normal force", "[contact][conformance]") {
  pc::composite_law<attractive_normal<double>, pc::cundall_strack<double>, pc::viscous_damping<double>> const law(
      {}, tangential<double>(), damping<double>());
  expect_rejected(law, options(), "repulsive_under_compression");
}

TEST_CASE("contact: kit rejects a tangential spring without the Coulomb cap", "[contact][conformance]") {
  auto const law = pc::make_no_slip(pc::make_paper_law(kn, kt, mu, gamma_n, gamma_t));  // declared μ = 0.5
  expect_rejected(law, options(), "coulomb_bound");
}

TEST_CASE("contact: kit rejects a creeping (hysteretic) stick", "[contact][conformance]") {
  pc::composite_law<pc::overlap_area_normal<double>, creeping_spring<double>, pc::viscous_damping<double>> const law(
      normal<double>(), {}, damping<double>());
  expect_rejected(law, options(), "stick_is_reversible");
}

TEST_CASE("contact: kit rejects the literal Theta-gate that never re-sticks", "[contact][conformance]") {
  pc::composite_law<pc::overlap_area_normal<double>, theta_gate_spring<double>, pc::viscous_damping<double>> const law(
      normal<double>(), {}, damping<double>());
  expect_rejected(law, options(), "slide_saturates");
  auto const r = pt::check_contact_law(law, options());
  CHECK_THAT(r.find("slide_saturates")->message, Contains("re-stick"));
  CHECK(r.find("coulomb_bound")->passed);  // its output is capped: only the reversal exposes it
}

TEST_CASE("contact: kit rejects a law that never reports sliding", "[contact][conformance]") {
  pc::composite_law<pc::overlap_area_normal<double>, silent_slider<double>, pc::viscous_damping<double>> const law(
      normal<double>(), {}, damping<double>());
  expect_rejected(law, options(), "slide_saturates");
  CHECK_THAT(pt::check_contact_law(law, options()).find("slide_saturates")->message, Contains("sliding == false"));
}

TEST_CASE("contact: kit rejects a law whose declared friction coefficient is wrong", "[contact][conformance]") {
  auto const law = pc::make_paper_law(kn, kt, 0.3, gamma_n, gamma_t);  // options say μ = 0.5
  expect_rejected(law, options(), "slide_saturates");
}

TEST_CASE("contact: kit rejects a no-slip law that still slides", "[contact][conformance]") {
  auto const law = pc::make_paper_law(kn, kt, 1.0, gamma_n, gamma_t);  // claims μ = ∞, caps at μ = 1
  auto o = options();
  o.mu = std::numeric_limits<double>::infinity();
  expect_rejected(law, o, "slide_saturates");
}

TEST_CASE("contact: kit rejects a pre-stressed fresh history", "[contact][conformance]") {
  pc::composite_law<pc::overlap_area_normal<double>, prestressed_spring<double>, pc::viscous_damping<double>> const law(
      normal<double>(), {}, damping<double>());
  expect_rejected(law, options(), "fresh_history_is_neutral");
}

TEST_CASE("contact: kit rejects a frame-dependent history without a swap rule", "[contact][conformance]") {
  pc::composite_law<pc::overlap_area_normal<double>, world_vector_spring<double>, pc::viscous_damping<double>> const
      law(normal<double>(), {}, damping<double>());
  expect_rejected(law, options(), "pair_swap_antisymmetry");
  auto const r = pt::check_contact_law(law, options());
  CHECK(r.find("frame_independence")->passed);  // a rigid rotation alone does not expose it
  CHECK_THAT(r.find("pair_swap_antisymmetry")->message, Contains("history carried across the swap"));
}

TEST_CASE("contact: kit rejects a stiffness tied to the world axes", "[contact][conformance]") {
  pc::composite_law<anisotropic_normal<double>, pc::cundall_strack<double>, pc::viscous_damping<double>> const law(
      {}, tangential<double>(), damping<double>());
  expect_rejected(law, options(), "frame_independence");
}

TEST_CASE("contact: kit rejects a force that jumps at a 2 -> 4 crossing transition", "[contact][conformance]") {
  pc::composite_law<finite_difference_normal<double>, pc::cundall_strack<double>, pc::viscous_damping<double>> const
      law({}, tangential<double>(), damping<double>());
  expect_rejected(law, options(), "transition_continuity");
}

TEST_CASE("contact: kit rejects damping that forgets the effective mass", "[contact][conformance]") {
  pc::composite_law<pc::overlap_area_normal<double>, pc::cundall_strack<double>, massless_damping<double>> const law(
      normal<double>(), tangential<double>(), {});
  expect_rejected(law, options(), "restitution_matches");
  // and a correct law checked against the wrong declared damping
  auto o = options();
  o.gamma_n = 2 * gamma_n;
  expect_rejected(pc::make_paper_law(kn, kt, mu, gamma_n, gamma_t), o, "restitution_matches");
}

TEST_CASE("contact: kit rejects a law with hidden state", "[contact][conformance]") {
  pc::composite_law<pc::overlap_area_normal<double>, pc::cundall_strack<double>, hidden_state_damping<double>> const
      law(normal<double>(), tangential<double>(), {});
  expect_rejected(law, options(), "deterministic");
}

TEST_CASE("contact: kit rejects a law that loses precision in float", "[contact][conformance]") {
  pc::composite_law<absolute_offset_normal<double>, pc::cundall_strack<double>, pc::viscous_damping<double>> const law(
      {}, tangential<double>(), damping<double>());
  expect_rejected(law, options(), "scalar_generic");
}

TEST_CASE("contact: kit reports a throwing law as a failed check", "[contact][conformance]") {
  pt::contact_law_options o = options();
  o.gamma_n = 0;
  auto const r = pt::check_contact_law(throwing{}, o);
  INFO(r.summary());
  CHECK_FALSE(r);
  CHECK_THAT(r.find("no_force_when_separated")->message, Contains("threw") && Contains("contact line too short"));
}
