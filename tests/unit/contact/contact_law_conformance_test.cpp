// SPDX-License-Identifier: MIT
// The contact-law conformance kit: the library's laws pass (paper's law, frictionless, Calvetti mode, μ = 0, float
// and double, dimensionless and SI parameters), so do valid laws written differently (a clipped "no attraction"
// dashpot, a history taken by value or const&), and for every check a deliberately broken law is rejected. Each
// broken-law test names the complete set of checks that fail, so a check that starts or stops firing on a law it
// was not written for shows up. The broken laws are built from custom parts, which also shows how a user extends
// a law. (models_concept has no runtime counterpart: its broken laws are the compile-fail tests in
// tests/compile_fail.)
#include "polygrain/testing/contact_law_conformance.hpp"

#include <cmath>
#include <initializer_list>
#include <limits>
#include <set>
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

struct lying_slider : monolithic {  // caps and reports ft_elastic, but applies twice the cap while sliding (coulomb_bound)
  pc::contact_force<double> operator()(pc::contact_geometry<double> const& g, pc::contact_kinematics<double> const& k,
                                       history_type& h, double dt) const {
    auto f = monolithic::operator()(g, k, h, dt);
    if (f.sliding) f.ft += f.ft_elastic;
    return f;
  }
};

struct clipped_dashpot : monolithic {  // valid: the common "no attraction" normal law fn = max(fn_elastic + fn_viscous, 0)
  double damping = gamma_n;
  pc::contact_force<double> operator()(pc::contact_geometry<double> const& g, pc::contact_kinematics<double> const& k,
                                       history_type& h, double dt) const {
    auto f = monolithic::operator()(g, k, h, dt);
    f.fn = std::max(f.fn_elastic + damping * k.m_eff * k.vn, 0.0);
    return f;
  }
};

// Valid, stateless laws that take their (empty) history by const& and by value: the contract allows both
// (docs/concepts/contact_law.md, "Valid expressions"); a law that takes it so simply cannot update it.
struct const_ref_history {
  using scalar_type = double;
  using history_type = pc::empty_history;
  pc::contact_force<double> operator()(pc::contact_geometry<double> const& g, pc::contact_kinematics<double> const& k,
                                       history_type const&, double) const {
    pc::contact_force<double> f;
    f.fn_elastic = kn * g.area / g.length;
    f.fn = f.fn_elastic + gamma_n * k.m_eff * k.vn;
    return f;
  }
};
struct by_value_history {
  using scalar_type = double;
  using history_type = pc::empty_history;
  pc::contact_force<double> operator()(pc::contact_geometry<double> const& g, pc::contact_kinematics<double> const& k,
                                       history_type, double) const {
    return const_ref_history{}(g, k, history_type{}, 0);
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

std::set<std::string> failing(pt::report const& r) {
  std::set<std::string> names;
  for (auto const& e : r.entries())
    if (!e.passed) names.insert(e.name);
  return names;
}

/// The law is rejected, and exactly the checks in `expected` fail (all 13 are run; the others pass or are skipped).
template <class Law>
void expect_failing(Law const& law, pt::contact_law_options const& o, std::initializer_list<char const*> expected) {
  auto const r = pt::check_contact_law(law, o);
  INFO(r.summary());
  CHECK_FALSE(r);
  CHECK(r.size() == 13);
  std::set<std::string> const want(expected.begin(), expected.end());
  CHECK(failing(r) == want);
  for (auto const& name : want) CHECK_THAT(r.summary(), Contains("FAIL " + name));
}

}  // namespace

// The stateless laws above have no tangential spring.
template <>
struct pc::contact_law_traits<const_ref_history> {
  static constexpr bool cohesive = false;
  static constexpr bool has_friction = false;
};
template <>
struct pc::contact_law_traits<by_value_history> : pc::contact_law_traits<const_ref_history> {};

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

TEMPLATE_TEST_CASE("contact: the conformance kit passes a valid law with mu = 0", "[contact][conformance]", float,
                   double) {
  // μ = 0 is a frictionless contact with a (useless) tangential spring: there is no stick range, every tangential
  // motion slides and ft_elastic stays 0; the tangential dashpot still acts.
  using S = TestType;
  auto const law = pc::make_paper_law(S(kn), S(kt), S(0), S(gamma_n), S(gamma_t));
  auto o = options();
  o.mu = 0;
  auto const r = pt::check_contact_law(law, o);
  INFO(r.summary());
  CHECK(r);
  CHECK(r.failures() == 0);
  CHECK_THAT(r.find("stick_is_reversible")->message, Contains("mu = 0: no stick range"));
  CHECK_THAT(r.find("slide_saturates")->message, Contains("mu = 0: slides at every moving step"));
  CHECK_THAT(r.find("coulomb_bound")->message, Contains("mu = 0"));
}

TEST_CASE("contact: the conformance kit passes a clipped ('no attraction') dashpot", "[contact][conformance]") {
  // fn = max(fn_elastic + γn m v_n, 0) rebounds harder than the unclipped dashpot: ζ = 0.106 gives e = 0.731662
  // (clipped, closed form) instead of 0.715262; the kit's collision measured 0.731679 and 0.715277 (1.7e-5 and
  // 1.5e-5 above, against restitution_tolerance).
  auto const r = pt::check_contact_law(clipped_dashpot{}, options());
  INFO(r.summary());
  CHECK(r);
  CHECK(failing(r).empty());
  CHECK_THAT(r.find("restitution_matches")->message, Contains("clipped at fn = 0"));
  // The unclipped reference law is recognised as such.
  auto const rp = pt::check_contact_law(pc::make_paper_law(kn, kt, mu, gamma_n, gamma_t), options());
  CHECK_THAT(rp.find("restitution_matches")->message, Contains("unclipped"));
  // Over-damped (ζ = 1.5): the unclipped law never separates (e = 0), the clipped one does.
  auto o = options();
  o.gamma_n = 3 * std::sqrt(kn / o.mass);
  clipped_dashpot strong;
  strong.damping = o.gamma_n;
  auto const rs = pt::check_contact_law(strong, o);
  INFO(rs.summary());
  CHECK(rs);
  CHECK_THAT(rs.find("restitution_matches")->message, Contains("clipped at fn = 0"));
  auto const ru = pt::check_contact_law(pc::make_paper_law(kn, kt, mu, o.gamma_n, gamma_t), o);
  INFO(ru.summary());
  CHECK(ru);
  CHECK_THAT(ru.find("restitution_matches")->message, Contains("e = 0, expected 0"));
}

TEST_CASE("contact: the clipped-dashpot restitution agrees with its closed form", "[contact][conformance]") {
  // For ζ < 1/√2 the clipping starts at ωd t* = atan2(2ζ√(1−ζ²), −(1 − 2ζ²)) and e = −δ'(t*)/v0. Measured
  // difference of the kit's RK4 value: ≤ 8.7e-15 over these ζ; required: 1e-13 (10× margin).
  for (double z : {0.05, 0.106066017177982, 0.2, 0.4, 0.6}) {
    CAPTURE(z);
    double const wd = std::sqrt(1 - z * z);
    double const t = std::atan2(2 * z * wd, -(1 - 2 * z * z)) / wd;
    double const e = -std::exp(-z * t) * (std::cos(wd * t) - z / wd * std::sin(wd * t));
    CHECK(std::abs(pt::detail::contact_kit::clipped_dashpot_restitution(z) - e) <= 1e-13);
  }
  CHECK(pt::detail::contact_kit::clipped_dashpot_restitution(0) == 1);
}

TEST_CASE("contact: the conformance kit accepts a history taken by const& or by value", "[contact][conformance]") {
  static_assert(pc::is_contact_law_v<const_ref_history> && pc::is_contact_law_v<by_value_history>);
  for (auto const& r :
       {pt::check_contact_law(const_ref_history{}, options()), pt::check_contact_law(by_value_history{}, options())}) {
    INFO(r.summary());
    CHECK(r);
    CHECK_THAT(r.find("models_concept")->message, Contains("taken by value or const&"));
  }
  CHECK_THAT(pt::check_contact_law(monolithic{}, options()).find("models_concept")->message,
             Contains("taken by reference"));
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
  // The pre-load also pushes during the whole collision, so the rebound is off too.
  expect_failing(law, options(), {"no_force_when_separated", "restitution_matches"});
}

TEST_CASE("contact: kit rejects an attractive normal force", "[contact][conformance]") {
  pc::composite_law<attractive_normal<double>, pc::cundall_strack<double>, pc::viscous_damping<double>> const law(
      {}, tangential<double>(), damping<double>());
  // An attracting "spring" also leaves a zero Coulomb cap (no stick, no saturation) and no rebound.
  expect_failing(law, options(),
                 {"repulsive_under_compression", "stick_is_reversible", "slide_saturates", "restitution_matches"});
}

TEST_CASE("contact: kit rejects a tangential spring without the Coulomb cap", "[contact][conformance]") {
  auto const law = pc::make_no_slip(pc::make_paper_law(kn, kt, mu, gamma_n, gamma_t));  // declared μ = 0.5
  // Without the cap it never slides either.
  expect_failing(law, options(), {"coulomb_bound", "slide_saturates"});
}

TEST_CASE("contact: kit rejects a law that under-reports its tangential force", "[contact][conformance]") {
  // ft_elastic is capped and reported, but ft = 2 ft_elastic + dashpot while sliding: the applied force exceeds
  // μ fn_elastic + |dashpot| by μ fn_elastic (0.005 here, against a tolerance of 1e-6 relative).
  expect_failing(lying_slider{}, options(), {"coulomb_bound"});
  CHECK_THAT(pt::check_contact_law(lying_slider{}, options()).find("coulomb_bound")->message,
             Contains("ft - ft_elastic is not viscous"));
}

TEST_CASE("contact: kit rejects a creeping (hysteretic) stick", "[contact][conformance]") {
  pc::composite_law<pc::overlap_area_normal<double>, creeping_spring<double>, pc::viscous_damping<double>> const law(
      normal<double>(), {}, damping<double>());
  // The creep also lets the force leave the cap while the contact is held at rest.
  expect_failing(law, options(), {"stick_is_reversible", "slide_saturates"});
}

TEST_CASE("contact: kit rejects the literal Theta-gate that never re-sticks", "[contact][conformance]") {
  pc::composite_law<pc::overlap_area_normal<double>, theta_gate_spring<double>, pc::viscous_damping<double>> const law(
      normal<double>(), {}, damping<double>());
  expect_failing(law, options(), {"slide_saturates"});
  auto const r = pt::check_contact_law(law, options());
  CHECK_THAT(r.find("slide_saturates")->message, Contains("re-stick"));
  CHECK(r.find("coulomb_bound")->passed);  // its output is capped: only the reversal exposes it
}

TEST_CASE("contact: kit rejects a law that never reports sliding", "[contact][conformance]") {
  pc::composite_law<pc::overlap_area_normal<double>, silent_slider<double>, pc::viscous_damping<double>> const law(
      normal<double>(), {}, damping<double>());
  expect_failing(law, options(), {"slide_saturates"});
  CHECK_THAT(pt::check_contact_law(law, options()).find("slide_saturates")->message, Contains("sliding == false"));
}

TEST_CASE("contact: kit rejects a law whose declared friction coefficient is wrong", "[contact][conformance]") {
  auto const law = pc::make_paper_law(kn, kt, 0.3, gamma_n, gamma_t);  // options say μ = 0.5
  expect_failing(law, options(), {"slide_saturates"});
}

TEST_CASE("contact: kit rejects a no-slip law that still slides", "[contact][conformance]") {
  auto const law = pc::make_paper_law(kn, kt, 1.0, gamma_n, gamma_t);  // claims μ = ∞, caps at μ = 1
  auto o = options();
  o.mu = std::numeric_limits<double>::infinity();
  expect_failing(law, o, {"slide_saturates"});
}

TEST_CASE("contact: kit rejects a pre-stressed fresh history", "[contact][conformance]") {
  pc::composite_law<pc::overlap_area_normal<double>, prestressed_spring<double>, pc::viscous_damping<double>> const law(
      normal<double>(), {}, damping<double>());
  // The kit measures kt on a fresh contact: the pre-stress makes it 1000x too stiff, so the sliding script
  // (built from that kt) does not reach the cap where the kit expects it.
  expect_failing(law, options(), {"fresh_history_is_neutral", "slide_saturates"});
}

TEST_CASE("contact: kit rejects a frame-dependent history without a swap rule", "[contact][conformance]") {
  pc::composite_law<pc::overlap_area_normal<double>, world_vector_spring<double>, pc::viscous_damping<double>> const
      law(normal<double>(), {}, damping<double>());
  expect_failing(law, options(), {"pair_swap_antisymmetry"});
  auto const r = pt::check_contact_law(law, options());
  CHECK(r.find("frame_independence")->passed);  // a rigid rotation alone does not expose it
  CHECK_THAT(r.find("pair_swap_antisymmetry")->message, Contains("history carried across the swap"));
}

TEST_CASE("contact: kit rejects a stiffness tied to the world axes", "[contact][conformance]") {
  pc::composite_law<anisotropic_normal<double>, pc::cundall_strack<double>, pc::viscous_damping<double>> const law(
      {}, tangential<double>(), damping<double>());
  // The head-on collision has n̂ along the tilted base axis: there the stiffness is not kn, so e is off too.
  expect_failing(law, options(), {"frame_independence", "restitution_matches"});
}

TEST_CASE("contact: kit rejects a force that jumps at a 2 -> 4 crossing transition", "[contact][conformance]") {
  pc::composite_law<finite_difference_normal<double>, pc::cundall_strack<double>, pc::viscous_damping<double>> const
      law({}, tangential<double>(), damping<double>());
  // Its finite-difference dashpot (10 kn per unit of depth change) also damps the collision.
  expect_failing(law, options(), {"transition_continuity", "restitution_matches"});
}

TEST_CASE("contact: kit rejects damping that forgets the effective mass", "[contact][conformance]") {
  pc::composite_law<pc::overlap_area_normal<double>, pc::cundall_strack<double>, massless_damping<double>> const law(
      normal<double>(), tangential<double>(), {});
  expect_failing(law, options(), {"restitution_matches"});
  // and a correct law checked against the wrong declared damping
  auto o = options();
  o.gamma_n = 2 * gamma_n;
  expect_failing(pc::make_paper_law(kn, kt, mu, gamma_n, gamma_t), o, {"restitution_matches"});
}

TEST_CASE("contact: kit rejects a law with hidden state", "[contact][conformance]") {
  pc::composite_law<pc::overlap_area_normal<double>, pc::cundall_strack<double>, hidden_state_damping<double>> const
      law(normal<double>(), tangential<double>(), {});
  // Its counter grows between the reference run and the rotated or swapped copies (1e-15 per call, up to 1e-11
  // in all): beyond the 1e-12 relative tolerance, so those comparisons see the hidden state too.
  expect_failing(law, options(), {"deterministic", "frame_independence", "pair_swap_antisymmetry"});
}

TEST_CASE("contact: kit rejects a law that loses precision in float", "[contact][conformance]") {
  pc::composite_law<absolute_offset_normal<double>, pc::cundall_strack<double>, pc::viscous_damping<double>> const law(
      {}, tangential<double>(), damping<double>());
  expect_failing(law, options(), {"scalar_generic"});
}

TEST_CASE("contact: kit reports a throwing law as a failed check", "[contact][conformance]") {
  pt::contact_law_options o = options();
  o.gamma_n = 0;
  auto const r = pt::check_contact_law(throwing{}, o);
  INFO(r.summary());
  CHECK_FALSE(r);
  CHECK_THAT(r.find("no_force_when_separated")->message, Contains("threw") && Contains("contact line too short"));
}
