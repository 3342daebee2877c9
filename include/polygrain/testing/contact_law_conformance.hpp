// SPDX-License-Identifier: MIT
// The contact-law conformance kit: check_contact_law(law, options) drives any ContactLaw through scripted
// contacts (no world needed) and returns a report of named physical checks (docs/concepts/contact_law.md).
// Framework-agnostic: `auto r = check_contact_law(law, opt); INFO(r.summary()); REQUIRE(r);`.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <exception>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "polygrain/contact/contact_force.hpp"
#include "polygrain/contact/contact_geometry.hpp"
#include "polygrain/contact/contact_kinematics.hpp"
#include "polygrain/contact/contact_law.hpp"
#include "polygrain/contact/contact_law_part.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/core/vec2.hpp"
#include "polygrain/detail/format.hpp"
#include "polygrain/geometry/convex_overlap.hpp"
#include "polygrain/geometry/polygon.hpp"
#include "polygrain/testing/report.hpp"

namespace polygrain::testing {

/// What the kit needs to know about the law under test and the scale of the scripted contacts. All fields have
/// defaults (dimensionless units: kn = ℓ = 1, two unit masses), so `contact_law_options opt; opt.mu = 0.25;`
/// is enough for a law built with kn = 1. Set kn, mu and gamma_n to the law's own values: they are what the
/// checks compare against.
struct contact_law_options {
  /// The law's Coulomb coefficient: slide_saturates expects |ft_elastic| → mu·fn_elastic and coulomb_bound
  /// bounds both ft_elastic and the applied ft by it. 0 = a law that cannot stick (ft_elastic must stay 0, the
  /// contact slides at every tangential motion). +∞ = no-slip law (Calvetti): slide_saturates then checks that
  /// the contact never slides, coulomb_bound is skipped.
  double mu = 0.5;
  /// The law's normal stiffness (fn_elastic = kn·A/L_c for a linear law): sets the force scale, the time step
  /// and the analytic restitution.
  double kn = 1.0;
  /// The law's normal damping rate γn (fn includes γn·m·v_n): enters the analytic restitution.
  double gamma_n = 0.0;
  /// Expected restitution of the head-on collision; NaN: that of a linear spring kn and dashpot γn·m
  /// (ζ = γn/(2√(kn/m))), unclipped, e = exp(−ζπ/√(1−ζ²)) (0 for ζ ≥ 1), or clipped at fn = 0 when the law's fn
  /// never goes negative in the collision (computed by the kit). Set it for a nonlinear normal law.
  double restitution = std::numeric_limits<double>::quiet_NaN();
  double length = 1.0;  ///< ℓ: contact-line length of the scripted contacts, size of the scripted bodies
  double mass = 0.5;    ///< effective mass m of the scripted pairs (two unit masses)
  /// Time step of the scripted motions; NaN: 0.01·√(mass/kn). The collision uses its own, finer step.
  double dt = std::numeric_limits<double>::quiet_NaN();
  /// Relative tolerance of the exact identities (raised to 64 ulps of the law's scalar; 1024 ulps where the
  /// check accumulates a history over hundreds of steps). Measured on the library's laws and the
  /// custom_contact_law example in double: at most 4e-16 (2 ulps; frame_independence with SI parameters); the
  /// default leaves room for laws with much more arithmetic (it was 1e-6). In float the ulps floors decide.
  double tolerance = 1e-12;
  /// Absolute tolerance on e. The kit's own integration of the collision is off by at most 4.4e-5 (clipped
  /// dashpot, ζ = 1.5; 1.5e-5 for the paper's law, 7e-6 for the Hertz example against its RK4 reference):
  /// 5e-4 is 11× that (it was 1e-3).
  double restitution_tolerance = 5e-4;
  /// scalar_generic: float and double runs agree to ulps·ε_float of the force scale. Measured at most
  /// 1.34 ε_float (Hertz example; 0.48–1.24 for the library's laws): 16 is 12× that (it was 256); a law that
  /// loses precision in float is off by ~1e5.
  double scalar_tolerance_ulps = 16;
  /// transition_continuity: the largest per-step force jump at a 2 ↔ 4 crossing transition may be at most this
  /// factor times the largest per-step change elsewhere in the same scripted motion (measured ratio: 0.996 for
  /// the paper's law, at most 0.85 for the others; 5.5 for a finite-difference dashpot).
  double continuity_factor = 2.0;
  std::string name = "contact law";  ///< heads the report
};

namespace detail::contact_kit {

using v2 = vec2<double>;

template <class L, class T, class = void>
struct has_with_scalar : std::false_type {};
template <class L, class T>
struct has_with_scalar<L, T, std::void_t<decltype(std::declval<L const&>().template with_scalar<T>())>>
    : std::true_type {};

/// Does the call also accept an rvalue history, i.e. does it take the history by value or by const& (allowed by
/// the contract: such a law cannot write its history, so it behaves as a law without state)?
template <class L, class = void>
struct history_by_value_or_const_ref : std::false_type {};
template <class L>
struct history_by_value_or_const_ref<
    L, std::void_t<decltype(std::declval<L const&>()(
           std::declval<contact::contact_geometry<typename L::scalar_type> const&>(),
           std::declval<contact::contact_kinematics<typename L::scalar_type> const&>(),
           std::declval<typename L::history_type>(), std::declval<typename L::scalar_type>()))>> : std::true_type {};

inline v2 rotate(v2 const& a, double angle) {
  double const c = std::cos(angle), s = std::sin(angle);
  return v2(c * a.x() - s * a.y(), s * a.x() + c * a.y());
}

/// A rigid placement of the scripted contact: rotation, translation, and whether i and j are exchanged.
struct frame {
  double angle = 0;
  v2 offset = v2::Zero();
  bool swapped = false;
};

/// One scripted call: overlap area, contact-line length, v_n, v_t, time step (kinematics are frame scalars).
struct step {
  double area = 0, length = 0, vn = 0, vt = 0, dt = 0;
};

/// What a call returned, in double (exact for float and double), plus the force on (the frame's) body i.
struct record {
  double fn = 0, ft = 0, fn_elastic = 0, ft_elastic = 0;
  bool sliding = false;
  v2 force_i = v2::Zero();
};

/// The base configuration: n̂ tilted by 0.3 rad from x̂2 and branch vectors that are not antiparallel, so that no
/// symmetry of the axes can hide a frame-dependent law.
struct placement {
  v2 normal, tangent, point, branch_i, branch_j;
};

inline placement place(double ell, frame const& fr) {
  double const base = 0.3;
  v2 const n = rotate(v2(0, 1), base + fr.angle);
  v2 const t = perp(n);
  v2 const xc = rotate(v2(0.23 * ell, 0.41 * ell), fr.angle) + fr.offset;
  v2 const bi = 0.5 * ell * n - 0.1 * ell * t;     // x_c − x_i
  v2 const bj = -0.45 * ell * n - 0.05 * ell * t;  // x_c − x_j
  if (!fr.swapped) return {n, t, xc, bi, bj};
  return {-n, -t, xc, bj, bi};
}

template <class S>
contact::contact_geometry<S> to_geometry(placement const& p, double area, double length) {
  contact::contact_geometry<S> g;
  g.normal = p.normal.cast<S>();
  g.tangent = p.tangent.cast<S>();
  g.point = p.point.cast<S>();
  g.branch_i = p.branch_i.cast<S>();
  g.branch_j = p.branch_j.cast<S>();
  g.area = S(area);
  g.length = S(length);
  return g;
}

template <class S>
record to_record(contact::contact_force<S> const& f, v2 const& n, v2 const& t) {
  record r;
  r.fn = double(f.fn);
  r.ft = double(f.ft);
  r.fn_elastic = double(f.fn_elastic);
  r.ft_elastic = double(f.ft_elastic);
  r.sliding = f.sliding;
  r.force_i = -r.fn * n - r.ft * t;
  return r;
}

template <class Law>
record call(Law const& law, placement const& p, step const& s, double mass, typename Law::history_type& h) {
  using S = typename Law::scalar_type;
  contact::contact_kinematics<S> k;
  k.vn = S(s.vn);
  k.vt = S(s.vt);
  k.m_eff = S(mass);
  return to_record(law(to_geometry<S>(p, s.area, s.length), k, h, S(s.dt)), p.normal, p.tangent);
}

template <class Law>
std::vector<record> run(Law const& law, std::vector<step> const& steps, placement const& p, double mass,
                        typename Law::history_type& h, std::size_t from = 0,
                        std::size_t to = std::numeric_limits<std::size_t>::max()) {
  std::vector<record> out;
  to = std::min(to, steps.size());
  for (std::size_t s = from; s < to; ++s) out.push_back(call(law, p, steps[s], mass, h));
  return out;
}

inline bool finite(record const& r) {
  return std::isfinite(r.fn) && std::isfinite(r.ft) && std::isfinite(r.fn_elastic) && std::isfinite(r.ft_elastic);
}

/// The scales every check derives its scripted motion from, measured on the law itself where the options
/// cannot know them (its tangential stiffness).
struct scales {
  double ell, kn, mass, dt, mu;
  bool no_slip;
  bool frictionless;  ///< μ = 0: every tangential motion slides, ft_elastic must stay 0 (kt cannot be measured)
  double area0;       ///< A of the reference contact: depth 0.01 ℓ along L_c = ℓ
  double force0;      ///< kn·0.01ℓ: the force scale
  double fn0;         ///< the law's fn_elastic at the reference contact, at rest
  double kt;          ///< tangential stiffness measured by a 1e-6 ℓ stick displacement (0 when none)
  double xi_cap;      ///< μ·fn0/kt: the tangential displacement at which the contact starts to slide
  double travel;      ///< tangential travel of the sliding scripts: 3·xi_cap (0.05 ℓ when it cannot slide)
  double tol_exact, tol_accum;
};

template <class Law>
scales measure_scales(Law const& law, contact_law_options const& o) {
  using S = typename Law::scalar_type;
  scales sc{};
  sc.ell = o.length;
  sc.kn = o.kn;
  sc.mass = o.mass;
  sc.dt = std::isnan(o.dt) ? 0.01 * std::sqrt(o.mass / o.kn) : o.dt;
  sc.mu = o.mu;
  sc.no_slip = std::isinf(o.mu);
  sc.frictionless = o.mu == 0;
  sc.area0 = 0.01 * o.length * o.length;
  sc.force0 = o.kn * 0.01 * o.length;
  double const eps = double(std::numeric_limits<S>::epsilon());
  sc.tol_exact = std::max(o.tolerance, 64 * eps);
  sc.tol_accum = std::max(o.tolerance, 1024 * eps);
  placement const p = place(o.length, {});
  typename Law::history_type h{};
  sc.fn0 = call(law, p, {sc.area0, o.length, 0, 0, sc.dt}, o.mass, h).fn_elastic;
  typename Law::history_type h2{};
  double const probe = 1e-6 * o.length;
  auto const r = call(law, p, {sc.area0, o.length, 0, probe / sc.dt, sc.dt}, o.mass, h2);
  sc.kt = (std::isfinite(r.ft_elastic) && r.ft_elastic > 0) ? r.ft_elastic / probe : 0;
  bool const can_slide = !sc.no_slip && sc.kt > 0 && sc.fn0 > 0 && std::isfinite(sc.fn0);
  sc.xi_cap = sc.frictionless ? 0.0 : can_slide ? sc.mu * sc.fn0 / sc.kt : std::numeric_limits<double>::infinity();
  sc.travel = (can_slide && sc.xi_cap > 0) ? 3 * sc.xi_cap : 0.05 * o.length;
  return sc;
}

/// The standard script: the overlap breathes by ±40 % while the tangential displacement swings ±travel twice,
/// so a frictional contact sticks, slides, reverses and re-sticks; v_n and v_t are the rates of that motion.
inline std::vector<step> standard_script(scales const& sc, std::size_t n = 240) {
  double const pi = 3.14159265358979323846;
  std::vector<step> steps(n);
  double const period = double(n) * sc.dt;
  for (std::size_t s = 0; s < n; ++s) {
    double const u = (double(s) + 0.5) / double(n);
    steps[s].area = sc.area0 * (1 + 0.4 * std::sin(2 * pi * u));
    steps[s].length = sc.ell;
    steps[s].vn = sc.area0 * 0.4 * 2 * pi * std::cos(2 * pi * u) / period / sc.ell;
    steps[s].vt = sc.travel * 4 * pi * std::cos(4 * pi * u) / period;
    steps[s].dt = sc.dt;
  }
  return steps;
}

inline double max_force(std::vector<record> const& rs) {
  double m = 0;
  for (auto const& r : rs) m = std::max({m, std::abs(r.fn), std::abs(r.ft), r.force_i.norm()});
  return m;
}

using polygrain::detail::concat;

// ---------------------------------------------------------------------------------------------------------
// The checks. Each adds one entry named as in docs/concepts/contact_law.md.

template <class Law>
void no_force_when_separated(Law const& law, scales const& sc, report& rep) {
  // The law is only called while A > 0, so "no force when separated" is the limit A → 0⁺ at rest: along a long
  // edge (A = a·ℓ, L_c = ℓ) and at a corner (A = a², L_c = a), for a from 1e-3 ℓ down to 1e-9 ℓ.
  double worst = 0;
  bool ok = true;
  std::string where;
  for (int shape = 0; shape < 2; ++shape) {
    for (double a = 1e-3 * sc.ell; a >= 0.99e-9 * sc.ell; a *= 0.1) {
      double const area = shape == 0 ? a * sc.ell : a * a, length = shape == 0 ? sc.ell : a;
      typename Law::history_type h{};
      auto const r = call(law, place(sc.ell, {}), {area, length, 0, 0, sc.dt}, sc.mass, h);
      double const mag = std::max(std::abs(r.fn), std::abs(r.ft));
      if (!finite(r)) {
        ok = false;
        where = concat("non-finite force at depth ", a / sc.ell, " ell");
      }
      if (a < 1.01e-9 * sc.ell) {
        if (mag > worst) worst = mag;
        if (!(mag <= 1e-5 * sc.force0)) {
          ok = false;
          where = concat(shape == 0 ? "edge" : "corner", " contact of depth 1e-9 ell: |f| = ", mag);
        }
      }
    }
  }
  rep.add("no_force_when_separated", ok,
          ok ? concat("|f| at depth 1e-9 ell <= ", worst, " (limit 1e-5 of the force at depth 1e-2 ell, ",
                      1e-5 * sc.force0, ")")
             : concat(where, "; expected |fn|, |ft| -> 0 as A -> 0+ (limit ", 1e-5 * sc.force0, ")"));
}

template <class Law>
void repulsive_under_compression(Law const& law, scales const& sc, report& rep, bool cohesive) {
  bool ok = true;
  std::string why;
  double prev = -std::numeric_limits<double>::infinity();
  for (int k = -10; k <= 4; ++k) {
    double const area = sc.area0 * std::ldexp(1.0, k);
    typename Law::history_type h{};
    auto const r = call(law, place(sc.ell, {}), {area, sc.ell, 0, 0, sc.dt}, sc.mass, h);
    if (!cohesive && !(r.fn > 0)) {
      ok = false;
      why = concat("fn = ", r.fn, " at A = ", area, " (v_n = 0): expected > 0 (repulsive)");
      break;
    }
    if (!(r.fn > prev)) {
      ok = false;
      why = concat("fn = ", r.fn, " at A = ", area, " does not exceed fn = ", prev, " at A/2: expected increasing");
      break;
    }
    prev = r.fn;
  }
  rep.add("repulsive_under_compression", ok,
          ok ? concat("fn > 0 and increasing over A = 2^-10..2^4 x ", sc.area0, "; fn(A0) = ", sc.fn0) : why);
}

template <class Law>
void coulomb_bound(Law const& law, scales const& sc, report& rep) {
  // Sustained sliding while the normal force first stays and then falls to a quarter: the cap must follow.
  // Two bounds (docs/model.md §1.4): the elastic part obeys |ft_elastic| ≤ μ·F_n^e with F_n^e = max(fn_elastic, 0)
  // (docs/model.md erratum 13), and the applied force exceeds that cap by no more than the law's viscous part,
  // |ft| ≤ μ·F_n^e + |ft_v|. ft_v is measured, not assumed: it is ft − ft_elastic of a fresh contact (H{}) in the
  // same geometry and kinematics, i.e. the tangential dashpot at this v_t. A law that caps ft_elastic but applies
  // an uncapped ft (its report then lies about the force it exerts) fails the second bound; a law that switches
  // its dashpot off while sliding, or caps the total ft, passes both.
  std::size_t const n = 300;
  std::vector<step> steps(n);
  for (std::size_t s = 0; s < n; ++s) {
    double const u = double(s) / double(n);
    double const area = u < 0.5 ? sc.area0 : sc.area0 * (1 - 1.5 * (u - 0.5));
    double const vn = u < 0.5 ? 0 : -1.5 * sc.area0 / (double(n) * sc.dt) / sc.ell;  // separating
    steps[s] = {area, sc.ell, vn, sc.travel / (0.5 * double(n) * sc.dt), sc.dt};
  }
  placement const p = place(sc.ell, {});
  typename Law::history_type h{};
  auto const rs = run(law, steps, p, sc.mass, h);
  // Excesses over the two bounds, as forces (μ = 0 then needs no division by a zero cap).
  double worst_elastic = -std::numeric_limits<double>::infinity(), worst_applied = worst_elastic;
  double ratio_elastic = 0, viscous_max = 0;
  std::size_t step_elastic = 0, step_applied = 0;
  bool ok_elastic = true, ok_applied = true;
  for (std::size_t s = 0; s < rs.size(); ++s) {
    double const cap = sc.mu * std::max(rs[s].fn_elastic, 0.0);
    typename Law::history_type fresh{};
    auto const f = call(law, p, steps[s], sc.mass, fresh);
    double const viscous = std::abs(f.ft - f.ft_elastic);
    viscous_max = std::max(viscous_max, viscous);
    double const ex_e = std::abs(rs[s].ft_elastic) - cap, ex_a = std::abs(rs[s].ft) - cap - viscous;
    if (!(ex_e <= sc.tol_exact * cap)) ok_elastic = false;  // also fails on NaN
    if (!(ex_a <= sc.tol_exact * (cap + viscous + std::abs(rs[s].ft)))) ok_applied = false;
    if (!(ex_e <= worst_elastic)) worst_elastic = ex_e, step_elastic = s;
    if (!(ex_a <= worst_applied)) worst_applied = ex_a, step_applied = s;
    if (cap > 0) ratio_elastic = std::max(ratio_elastic, std::abs(rs[s].ft_elastic) / cap);
  }
  bool const ok = ok_elastic && ok_applied;
  rep.add("coulomb_bound", ok,
          concat(sc.mu > 0 ? concat("max |ft_elastic| / (mu fn_elastic) = ", ratio_elastic, "; ") : std::string(),
                 "max (|ft_elastic| - mu fn_elastic) = ", worst_elastic, " at step ", step_elastic,
                 ok_elastic ? "" : " (elastic part above the cap)",
                 "; max (|ft| - mu fn_elastic - |ft_v|) = ", worst_applied, " at step ", step_applied,
                 ok_applied ? "" : " (applied force above the cap plus the dashpot: ft - ft_elastic is not viscous)",
                 " over ", n, " sliding steps (mu = ", sc.mu, ", force scale ", sc.force0, ", largest |ft_v| ",
                 viscous_max, ", relative tolerance ", sc.tol_exact, ")"));
}

template <class Law>
void stick_is_reversible(Law const& law, scales const& sc, report& rep) {
  // A tangential load–unload cycle far below the cap (10 % of xi_cap): the elastic tangential force must come
  // back to its start and the loop ∮ ft_elastic dx_t (trapezoidal, so exact for a linear spring) must vanish.
  // Only the elastic parts are used, so the law's dampers need not be switched off. With μ = 0 there is no stick
  // range: the same cycle (±1e-3 ℓ) must then leave ft_elastic at 0 throughout; sliding is what it must do.
  bool const finite_cap = std::isfinite(sc.xi_cap) && !sc.frictionless;
  double const amp = finite_cap ? 0.1 * sc.xi_cap : 1e-3 * sc.ell;
  std::size_t const half = 100;
  double const v = amp / (double(half) * sc.dt);
  placement const p = place(sc.ell, {});
  typename Law::history_type h{};
  auto rest = [&](typename Law::history_type hc) { return call(law, p, {sc.area0, sc.ell, 0, 0, sc.dt}, sc.mass, hc); };
  double const start = rest(h).ft_elastic;
  double prev = start, work = 0, peak = 0;
  bool slid = false, finite_all = true;
  for (std::size_t s = 0; s < 2 * half; ++s) {
    double const vt = s < half ? v : -v;
    auto const r = call(law, p, {sc.area0, sc.ell, 0, vt, sc.dt}, sc.mass, h);
    finite_all = finite_all && finite(r);
    work += 0.5 * (prev + r.ft_elastic) * vt * sc.dt;
    prev = r.ft_elastic;
    peak = std::max(peak, std::abs(r.ft_elastic));
    slid = slid || r.sliding;
  }
  double const end = rest(h).ft_elastic;
  double const energy = 0.5 * peak * amp;  // elastic energy at the turning point
  bool const back = std::abs(end - start) <= sc.tol_accum * std::max(peak, sc.tol_exact * sc.force0);
  bool const lossless = std::abs(work) <= sc.tol_accum * std::max(energy, sc.tol_exact * sc.force0 * amp);
  bool const zero_force = peak <= sc.tol_exact * sc.force0;
  bool const ok = finite_all && back && lossless && (sc.frictionless ? zero_force : !slid);
  rep.add("stick_is_reversible", ok,
          concat("cycle of +-", amp, finite_cap ? " (0.1 xi_cap)" : " (1e-3 ell)", ": ft_elastic ", start, " -> ", end,
                 " (peak ", peak, "), loop work ", work, " vs elastic energy ", energy,
                 sc.frictionless ? (zero_force ? "; mu = 0: no stick range, ft_elastic stays 0"
                                               : "; mu = 0 but ft_elastic != 0 (expected 0: the cap is 0)")
                 : slid          ? "; slid during the cycle"
                                 : "",
                 " (tolerance ", sc.tol_accum, ")"));
}

template <class Law>
void slide_saturates(Law const& law, scales const& sc, report& rep) {
  placement const p = place(sc.ell, {});
  typename Law::history_type h{};
  std::size_t const n = 200;
  double const v = sc.travel / (double(n) * sc.dt);
  if (sc.no_slip) {
    // μ = ∞ (Calvetti): the same push must never slide, and the elastic force must keep growing.
    double prev = 0;
    bool ok = true;
    std::string why;
    for (std::size_t s = 0; s < n && ok; ++s) {
      auto const r = call(law, p, {sc.area0, sc.ell, 0, v, sc.dt}, sc.mass, h);
      if (r.sliding)
        ok = false, why = concat("sliding == true at step ", s, " with mu = inf");
      else if (!(std::abs(r.ft_elastic) > prev))
        ok = false, why = concat("|ft_elastic| stopped growing at step ", s, ": ", r.ft_elastic, " (capped?)");
      prev = std::abs(r.ft_elastic);
    }
    rep.add("slide_saturates", ok,
            ok ? concat("mu = inf: never slides; |ft_elastic| grows to ", prev, " = ", prev / sc.fn0,
                        " fn_elastic over a travel of ", sc.travel)
               : why);
    return;
  }
  if (sc.frictionless) {
    // μ = 0: the cap is 0, so every moving step slides with ft_elastic = 0, at rest too, and after a reversal.
    bool ok = true;
    std::string why;
    double worst = 0;
    for (std::size_t s = 0; s < n + 13; ++s) {
      double const vt = s < n ? v : s < n + 3 ? 0.0 : -0.1 * v;
      auto const r = call(law, p, {sc.area0, sc.ell, 0, vt, sc.dt}, sc.mass, h);
      worst = std::max(worst, std::abs(r.ft_elastic));
      if (ok && !(std::abs(r.ft_elastic) <= sc.tol_exact * sc.force0))
        ok = false, why = concat("mu = 0: ft_elastic = ", r.ft_elastic, " at step ", s, ", expected 0 (the cap is 0)");
      if (ok && vt != 0 && !r.sliding)
        ok = false, why = concat("mu = 0: sliding == false at step ", s, " while v_t = ", vt, " (the cap is 0)");
    }
    rep.add("slide_saturates", ok,
            ok ? concat("mu = 0: slides at every moving step, max |ft_elastic| = ", worst, " over a push of ",
                        sc.travel, ", a hold and a reversal")
               : why);
    return;
  }
  if (!(sc.kt > 0)) {
    rep.add("slide_saturates", false,
            "no tangential stiffness measured (ft_elastic = 0 after a stick displacement), yet has_friction: "
            "specialise contact_law_traits with has_friction = false");
    return;
  }
  bool ok = true;
  std::string why;
  double ratio = 0;
  auto on_cap = [&](record const& r, char const* phase, std::size_t s, bool moving = true) {
    ratio = std::abs(r.ft_elastic) / (sc.mu * r.fn_elastic);
    if (ok && !(std::abs(ratio - 1) <= sc.tol_accum))
      ok = false, why = concat(phase, " step ", s, ": |ft_elastic| / (mu fn_elastic) = ", ratio, ", expected 1");
    if (ok && moving && !r.sliding) ok = false, why = concat(phase, " step ", s, ": on the cap but sliding == false");
  };
  for (std::size_t s = 0; s < n; ++s) {  // push to 3·xi_cap: the last two thirds slide
    auto const r = call(law, p, {sc.area0, sc.ell, 0, v, sc.dt}, sc.mass, h);
    if (double(s + 1) * v * sc.dt > 1.1 * sc.xi_cap) on_cap(r, "push", s);
  }
  double const saturated = ratio;
  for (std::size_t s = 0; s < 3; ++s)  // stop: the history must hold the force on the cap (spring reset);
                                       // whether a contact at rest on the cap counts as sliding is the law's call
    on_cap(call(law, p, {sc.area0, sc.ell, 0, 0, sc.dt}, sc.mass, h), "hold", s, false);
  record back{};
  double const vback = -0.2 * sc.xi_cap / (10 * sc.dt);
  for (std::size_t s = 0; s < 10; ++s) back = call(law, p, {sc.area0, sc.ell, 0, vback, sc.dt}, sc.mass, h);
  double const after = std::abs(back.ft_elastic) / (sc.mu * back.fn_elastic);
  if (ok && !(after <= 0.9))
    ok = false,
    why =
        concat("after reversing by 0.2 xi_cap, |ft_elastic| / (mu fn_elastic) = ", after,
               ": expected 0.8, the contact must re-stick at once (a frozen history cannot, docs/model.md erratum 14)");
  if (ok && back.sliding) ok = false, why = "after reversing by 0.2 xi_cap: sliding == true, expected re-stick";
  rep.add("slide_saturates", ok,
          ok ? concat("|ft_elastic| / (mu fn_elastic) = ", saturated, " while sliding (mu = ", sc.mu,
                      "), held at rest, ", after, " after a 0.2 xi_cap reversal (re-sticks)")
             : why);
}

template <class Law>
void fresh_history_is_neutral(Law const& law, scales const& sc, report& rep) {
  placement const p = place(sc.ell, {});
  bool ok = true;
  std::string why;
  record base{};
  for (double f : {1.0, 10.0, 0.1}) {
    typename Law::history_type h{};
    auto const r = call(law, p, {sc.area0, sc.ell, 0, 0, sc.dt * f}, sc.mass, h);
    if (f == 1.0) base = r;
    double const lim = sc.tol_exact * sc.force0;
    if (ok && !(std::abs(r.ft) <= lim && std::abs(r.ft_elastic) <= lim))
      ok = false, why = concat("History{} at v_t = 0 gives ft = ", r.ft, ", ft_elastic = ", r.ft_elastic, " (dt x ", f,
                               "); expected 0");
    if (ok && !(std::abs(r.fn - base.fn) <= lim && std::abs(r.fn_elastic - base.fn_elastic) <= lim))
      ok = false, why = concat("at rest, fn depends on dt: ", base.fn, " (dt) vs ", r.fn, " (dt x ", f, ")");
  }
  rep.add("fresh_history_is_neutral", ok,
          ok ? concat("ft = ", base.ft, " for History{} at rest; fn independent of dt") : why);
}

template <class Law>
typename Law::history_type swapped(Law const& law, typename Law::history_type const& h) {
  if constexpr (contact::detail::has_swap_history<Law>::value)
    return law.swap_history(h);
  else
    return h;
}

template <class Law>
void pair_swap_antisymmetry(Law const& law, scales const& sc, report& rep) {
  // Exchanging i and j: n̂ → −n̂, t̂ → −t̂, ℓ_i ↔ ℓ_j; v^c → −v^c leaves v_n and v_t unchanged. The force on the new
  // body i (the old j) must be minus the force on the old i, from a fresh contact and after carrying a history
  // across the swap with the law's swap rule (swap_history, or the identity).
  auto const steps = standard_script(sc);
  std::size_t const half = steps.size() / 2;
  frame exchanged;
  exchanged.swapped = true;
  placement const p = place(sc.ell, {}), q = place(sc.ell, exchanged);
  typename Law::history_type ha{}, hb{};
  auto const a = run(law, steps, p, sc.mass, ha);
  auto const b1 = run(law, steps, q, sc.mass, hb, 0, half);
  typename Law::history_type hc{};
  run(law, steps, p, sc.mass, hc, 0, half);
  hc = swapped(law, hc);
  auto const b2 = run(law, steps, q, sc.mass, hc, half);
  double const scale = max_force(a), lim = sc.tol_accum * scale;
  double worst = 0;
  std::size_t worst_step = 0;
  for (std::size_t s = 0; s < steps.size(); ++s) {
    record const& b = s < half ? b1[s] : b2[s - half];
    double const d = (b.force_i + a[s].force_i).norm();
    if (!(d <= worst)) worst = d, worst_step = s;
  }
  bool const ok = worst <= lim;
  rep.add("pair_swap_antisymmetry", ok,
          concat("max |f'_i + f_i| = ", worst, " at step ", worst_step, " (",
                 worst_step < half ? "fresh" : "history carried across the swap", "), force scale ", scale,
                 ", tolerance ", sc.tol_accum,
                 contact::detail::has_swap_history<Law>::value ? "; history mapped by the law's swap_history()"
                                                               : "; no swap_history(): history carried unchanged"));
}

template <class Law>
void frame_independence(Law const& law, scales const& sc, report& rep) {
  auto const steps = standard_script(sc);
  typename Law::history_type h0{};
  auto const ref = run(law, steps, place(sc.ell, {}), sc.mass, h0);
  double const scale = max_force(ref), lim = sc.tol_accum * scale;
  double worst_scalar = 0, worst_vector = 0, worst_angle = 0;
  for (double angle : {0.7, 2.3, -1.9, 3.14159265358979323846}) {
    frame fr;
    fr.angle = angle;
    fr.offset = v2(3.0 * sc.ell, -2.0 * sc.ell);
    typename Law::history_type h{};
    auto const rs = run(law, steps, place(sc.ell, fr), sc.mass, h);
    for (std::size_t s = 0; s < rs.size(); ++s) {
      double const ds =
          std::max({std::abs(rs[s].fn - ref[s].fn), std::abs(rs[s].ft - ref[s].ft),
                    std::abs(rs[s].fn_elastic - ref[s].fn_elastic), std::abs(rs[s].ft_elastic - ref[s].ft_elastic)});
      double const dv = (rs[s].force_i - rotate(ref[s].force_i, angle)).norm();
      if (!(ds <= worst_scalar)) worst_scalar = ds, worst_angle = angle;
      if (!(dv <= worst_vector)) worst_vector = dv, worst_angle = angle;
    }
  }
  bool const ok = worst_scalar <= lim && worst_vector <= lim;
  rep.add(
      "frame_independence", ok,
      concat("rotated (and translated by (3, -2) ell) copies: max scalar change ", worst_scalar, ", max |f' - R f| ",
             worst_vector, " (worst at ", worst_angle, " rad), force scale ", scale, ", tolerance ", sc.tol_accum));
}

template <class Law>
void transition_continuity(Law const& law, scales const& sc, contact_law_options const& o, report& rep) {
  // Fig. 2 of the paper: the apex of a triangle (j) is driven through a flat hexagon (i) and back along a smooth
  // (cosine) stroke with a sideways sway, so the overlap goes 0 → 2 → 4 → 2 → 0 crossings while the tangential
  // spring works. The contact geometry is built from the overlap as the engine does (n̂ ⟂ C from i towards j,
  // t̂ = ẑ × n̂) and the kinematics from the tip's velocity. The force may change no more in a step where a crossing
  // pair is born or dies than elsewhere; the first steps of the contact, where a history-dependent law may still
  // be starting up, are not counted as "elsewhere".
  using S = typename Law::scalar_type;
  using p2 = vec2<S>;
  double const l = sc.ell;
  auto sv = [&](double x, double y) { return p2(S(x * l), S(y * l)); };
  geometry::polygon<S> const plate(
      std::vector<p2>{sv(-1, -0.2), sv(1, -0.2), sv(1.2, 0), sv(1, 0.2), sv(-1, 0.2), sv(-1.2, 0)});
  geometry::polygon<S> const tip(std::vector<p2>{sv(0, 0), sv(0.35, 1), sv(-0.35, 1)});
  double const tilt = 0.08, pi = 3.14159265358979323846;
  std::size_t const n = 600;
  double const y_top = 0.3, y_low = -0.45;  // apex height, in ℓ
  v2 const apex_body = tip.vertex(0).template cast<double>();
  auto tip_centre = [&](double x_apex, double y_apex) {
    return v2(v2(x_apex * l, y_apex * l) - rotate(apex_body, tilt));
  };
  auto const plate_world = plate.world_vertices();
  v2 const xi = plate.centroid().template cast<double>();
  typename Law::history_type h{};
  std::size_t prev_crossings = 0, transitions = 0, max_crossings = 0, age = 0, since_transition = 2;
  v2 prev_force = v2::Zero(), prev_normal = v2::Zero();
  double jump_transition = 0, jump_elsewhere = 0, min_dot = 1;
  bool finite_all = true;
  for (std::size_t k = 0; k <= n; ++k) {
    double const u = double(k) / double(n);
    double const y_apex = y_top + (y_low - y_top) * 0.5 * (1 - std::cos(2 * pi * u));
    double const vy = (y_low - y_top) * 0.5 * 2 * pi * std::sin(2 * pi * u) * l / (double(n) * sc.dt);
    double const x_apex = 0.13 + 0.06 * std::sin(2 * pi * u);
    double const vx = 0.06 * 2 * pi * std::cos(2 * pi * u) * l / (double(n) * sc.dt);
    v2 const xj = tip_centre(x_apex, y_apex);
    auto const tip_world = tip.world_vertices(xj.cast<S>(), S(tilt));
    auto const ov = geometry::convex_overlap(plate_world, tip_world);
    if (!ov) {
      prev_crossings = 0;
      age = 0;
      h = typename Law::history_type{};  // the contact ended: its history is dropped
      continue;
    }
    v2 const c = ov->contact_line.template cast<double>();
    v2 nrm = v2(c.y(), -c.x()).normalized();
    if (nrm.dot(xj - xi) < 0) nrm = -nrm;
    placement pl;
    pl.normal = nrm;
    pl.tangent = perp(nrm);
    pl.point = ov->centroid.template cast<double>();
    pl.branch_i = pl.point - xi;
    pl.branch_j = pl.point - xj;
    v2 const vc = -v2(vx, vy);  // v_i − v_j, no rotation
    auto const r =
        call(law, pl, {double(ov->area), double(ov->contact_length()), vc.dot(pl.normal), vc.dot(pl.tangent), sc.dt},
             sc.mass, h);
    finite_all = finite_all && finite(r);
    std::size_t const cr = ov->crossing_count();
    max_crossings = std::max(max_crossings, cr);
    if (prev_crossings != 0) {
      double const jump = (r.force_i - prev_force).norm();
      min_dot = std::min(min_dot, nrm.dot(prev_normal));
      if (cr != prev_crossings) ++transitions, since_transition = 0;
      // A transition happens inside a step, so its effect on a rate spreads over that step and the next.
      if (since_transition <= 1) {
        jump_transition = std::max(jump_transition, jump);
      } else if (age > 3) {
        jump_elsewhere = std::max(jump_elsewhere, jump);
      }
    }
    prev_crossings = cr;
    ++age;
    ++since_transition;
    prev_force = r.force_i;
    prev_normal = nrm;
  }
  bool const scene_ok = max_crossings >= 4 && transitions >= 2 && min_dot > 0;
  bool const ok = finite_all && scene_ok && jump_transition <= o.continuity_factor * jump_elsewhere;
  rep.add("transition_continuity", ok,
          concat("largest per-step force change at ", transitions, " crossing transitions (2 <-> 4): ", jump_transition,
                 "; elsewhere: ", jump_elsewhere, " (allowed factor ", o.continuity_factor, ")",
                 scene_ok ? "" : "; the scripted scene failed (no 4-crossing phase or the normal flipped)",
                 finite_all ? "" : "; non-finite force"));
}

/// The head-on collision of two squares: A = δ·ℓ and L_c = ℓ, so a linear law is a spring kn and a dashpot γn·m.
/// The 1D relative motion is integrated here (symplectic Euler, fine step) by calling the law.
template <class Law>
double measure_restitution(Law const& law, scales const& sc, double gamma_n, std::vector<record>* trace = nullptr) {
  double const w0 = std::sqrt(sc.kn / sc.mass);
  double const zeta = gamma_n / (2 * w0);
  // Under-damped: 4000 steps per 1/ω0 (e to ~1e-5). Over-damped: the slow mode decays at ≈ ω0/(2ζ) and the fast
  // one at 2ζω0, which bounds the step; 10 slow time constants show whether the bodies ever separate.
  double const dt = zeta < 1 ? 1 / (4000 * w0) : 1 / (400 * zeta * w0);
  double const t_max = zeta < 1 ? 3 * 3.14159265358979323846 / (w0 * std::sqrt(1 - zeta * zeta)) : 20 * zeta / w0;
  std::size_t const max_steps = std::min<std::size_t>(std::size_t(t_max / dt) + 1, 1000000);
  double const v0 = 0.01 * sc.ell * w0;  // peak depth ≈ 0.01 ℓ
  placement const p = place(sc.ell, {});
  typename Law::history_type h{};
  double delta = v0 * dt, v = v0;  // v = dδ/dt = v_n (> 0 approaching)
  for (std::size_t s = 0; s < max_steps; ++s) {
    auto const r = call(law, p, {delta * sc.ell, sc.ell, v, 0, dt}, sc.mass, h);
    if (trace) trace->push_back(r);
    if (!finite(r)) return std::numeric_limits<double>::quiet_NaN();
    v -= r.fn / sc.mass * dt;  // fn pushes i back along −n̂: it decelerates the approach
    delta += v * dt;
    if (delta <= 0) return -v / v0;
  }
  return 0;  // never separated (over-damped)
}

/// Restitution of the head-on collision of a linear spring kn and a dashpot γn·m whose total is clipped at zero,
/// fn = max(kn·δ + γn·m·δ', 0) (the common "no attraction" dashpot). In units ω0 = √(kn/m) = 1, v0 = 1 the motion
/// is δ'' = −(δ + 2ζδ') until g = δ + 2ζδ' reaches 0 during the rebound; from there the force stays 0 (δ' is
/// constant and negative, so g only decreases), the bodies fly apart and e = −δ'(t*). RK4 with 1e-4/max(1, ζ) per
/// unit time and the root of g bisected within its step: e to ~1e-13 (the closed form for ζ < 1/√2, with
/// tan(ωd t*) = −2ζ√(1 − ζ²)/(1 − 2ζ²), agrees to 1e-13: tests/unit/contact/contact_law_conformance_test.cpp).
/// Unlike the unclipped law, an over-damped clipped contact still separates (e > 0 for every finite ζ).
inline double clipped_dashpot_restitution(double zeta) {
  if (!(zeta > 0)) return 1;
  auto rk4 = [zeta](double& x, double& v, double h) {
    auto acc = [zeta](double xx, double vv) { return -(xx + 2 * zeta * vv); };
    double const k1x = v, k1v = acc(x, v);
    double const k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    double const k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    double const k4x = v + h * k3v, k4v = acc(x + h * k3x, v + h * k3v);
    x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
  };
  double const h = 1e-4 / std::max(1.0, zeta);
  double x = 0, v = 1;
  for (long s = 0; s < 100000000; ++s) {
    double xn = x, vn = v;
    rk4(xn, vn, h);
    if (xn + 2 * zeta * vn < 0) {
      double lo = 0, hi = h;
      for (int it = 0; it < 60; ++it) {
        double const mid = 0.5 * (lo + hi);
        double xm = x, vm = v;
        rk4(xm, vm, mid);
        (xm + 2 * zeta * vm < 0 ? hi : lo) = mid;
      }
      rk4(x, v, hi);
      return -v;
    }
    x = xn;
    v = vn;
  }
  return 0;
}

template <class Law>
void restitution_matches(Law const& law, scales const& sc, contact_law_options const& o, report& rep) {
  // Without options.restitution the expected e is that of a linear spring kn and dashpot γn·m (docs/model.md
  // §1.4), in one of its two readings, chosen by what the law does in this very collision: if fn ever goes
  // negative the dashpot is unclipped (the library's viscous_damping) and e = exp(−ζπ/√(1−ζ²)) (0 for ζ ≥ 1);
  // if fn never does (while a linear dashpot would have pulled), the law clips fn = max(fn_e + fn_v, 0) and e is
  // the clipped law's (clipped_dashpot_restitution). A law matching neither fails, whichever is picked.
  double const w0 = std::sqrt(sc.kn / sc.mass);
  double const zeta = o.gamma_n / (2 * w0);
  std::vector<record> trace;
  double const e = measure_restitution(law, sc, o.gamma_n, &trace);
  double min_fn = std::numeric_limits<double>::infinity();
  for (auto const& r : trace) min_fn = std::min(min_fn, r.fn);
  bool const clipped = std::isnan(o.restitution) && zeta > 0 && min_fn >= 0;
  double const expected = !std::isnan(o.restitution) ? o.restitution
                          : clipped                  ? clipped_dashpot_restitution(zeta)
                          : zeta < 1 ? std::exp(-zeta * 3.14159265358979323846 / std::sqrt(1 - zeta * zeta))
                                     : 0.0;
  bool const ok = std::abs(e - expected) <= o.restitution_tolerance;
  rep.add("restitution_matches", ok,
          concat("head-on collision of two squares: e = ", e, ", expected ", expected,
                 !std::isnan(o.restitution) ? std::string(" (given)")
                 : clipped ? concat(" (linear spring, dashpot clipped at fn = 0 since min fn = ", min_fn,
                                    " >= 0; damping ratio ", zeta, ")")
                           : concat(" (linear spring-dashpot, unclipped since min fn = ", min_fn, "; damping ratio ",
                                    zeta, ")"),
                 ", |difference| ", std::abs(e - expected), ", tolerance ", o.restitution_tolerance));
}

inline bool bitwise_equal(std::vector<record> const& a, std::vector<record> const& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t s = 0; s < a.size(); ++s) {
    double const x[4] = {a[s].fn, a[s].ft, a[s].fn_elastic, a[s].ft_elastic};
    double const y[4] = {b[s].fn, b[s].ft, b[s].fn_elastic, b[s].ft_elastic};
    if (std::memcmp(x, y, sizeof x) != 0 || a[s].sliding != b[s].sliding) return false;
  }
  return true;
}

template <class Law>
void deterministic(Law const& law, scales const& sc, contact_law_options const& o, report& rep) {
  auto const steps = standard_script(sc);
  std::vector<record> runs[2], hits[2];
  for (int k = 0; k < 2; ++k) {
    typename Law::history_type h{};
    runs[k] = run(law, steps, place(sc.ell, {}), sc.mass, h);
    measure_restitution(law, sc, o.gamma_n, &hits[k]);
  }
  bool const ok = bitwise_equal(runs[0], runs[1]) && bitwise_equal(hits[0], hits[1]);
  rep.add("deterministic", ok,
          ok ? concat("two runs of ", steps.size(), " scripted steps and of the ", hits[0].size(),
                      "-step collision are bitwise equal")
             : "two identical runs differ: the law depends on hidden state (a static, a global, a random number)");
}

template <class Law>
void scalar_generic(Law const& law, scales const& sc, contact_law_options const& o, report& rep) {
  using S = typename Law::scalar_type;
  using T = std::conditional_t<std::is_same_v<S, float>, double, float>;
  if constexpr (!has_with_scalar<Law, T>::value) {
    rep.add_skipped("scalar_generic", "the law has no with_scalar<T>() to build its float/double twin");
  } else {
    using Other = std::decay_t<decltype(law.template with_scalar<T>())>;
    if constexpr (!contact::is_contact_law_v<Other>) {
      rep.add("scalar_generic", false, "with_scalar<T>() does not return a ContactLaw");
    } else {
      auto const other = law.template with_scalar<T>();
      auto const steps = standard_script(sc);
      typename Law::history_type h{};
      typename Other::history_type ho{};
      auto const a = run(law, steps, place(sc.ell, {}), sc.mass, h);
      auto const b = run(other, steps, place(sc.ell, {}), sc.mass, ho);
      double const scale = max_force(a);
      double const lim = o.scalar_tolerance_ulps * double(std::numeric_limits<float>::epsilon()) * scale;
      double worst = 0;
      for (std::size_t s = 0; s < a.size(); ++s) {
        double const d =
            std::max({std::abs(a[s].fn - b[s].fn), std::abs(a[s].ft - b[s].ft),
                      std::abs(a[s].fn_elastic - b[s].fn_elastic), std::abs(a[s].ft_elastic - b[s].ft_elastic)});
        if (!(d <= worst)) worst = d;
      }
      bool const ok = worst <= lim;
      rep.add("scalar_generic", ok,
              concat(std::is_same_v<S, float> ? "float vs double" : "this scalar vs float", ": max difference ", worst,
                     " = ", worst / (double(std::numeric_limits<float>::epsilon()) * scale),
                     " eps_float x force scale ", scale, " (allowed ", o.scalar_tolerance_ulps, ")"));
    }
  }
}

/// Runs `check` and records an exception thrown by the law as that check's failure.
template <class F>
void guarded(report& rep, char const* name, F&& check) {
  try {
    check();
  } catch (std::exception const& e) {
    rep.add(name, false, concat("the law threw: ", e.what()));
  }
}

inline void validate(contact_law_options const& o) {
  auto positive = [](char const* name, double v) {
    if (!(v > 0) || !std::isfinite(v))
      throw invalid_argument(concat("contact_law_options: ", name, " must be finite and > 0, got ", v));
  };
  positive("kn", o.kn);
  positive("length", o.length);
  positive("mass", o.mass);
  if (!std::isnan(o.dt)) positive("dt", o.dt);
  if (!(o.mu >= 0)) throw invalid_argument(concat("contact_law_options: mu must be >= 0 (or +inf), got ", o.mu));
  if (!(o.gamma_n >= 0) || !std::isfinite(o.gamma_n))
    throw invalid_argument(concat("contact_law_options: gamma_n must be finite and >= 0, got ", o.gamma_n));
  positive("tolerance", o.tolerance);
  positive("restitution_tolerance", o.restitution_tolerance);
  positive("scalar_tolerance_ulps", o.scalar_tolerance_ulps);
  positive("continuity_factor", o.continuity_factor);
}

}  // namespace detail::contact_kit

/// Runs every check that applies to Law (per contact_law_traits<Law> and options.mu) and reports each by name:
/// models_concept, no_force_when_separated, repulsive_under_compression, coulomb_bound, stick_is_reversible,
/// slide_saturates, fresh_history_is_neutral, pair_swap_antisymmetry, frame_independence,
/// transition_continuity, restitution_matches, deterministic, scalar_generic. A law that throws fails the check
/// that called it. Throws invalid_argument for inconsistent options. Does not compile unless Law models
/// ContactLaw (the static_asserts of contact::check_contact_law<Law>() say what is missing).
template <class Law>
report check_contact_law(Law const& law, contact_law_options const& options = {}) {
  static_assert(contact::check_contact_law<Law>());
  namespace kit = detail::contact_kit;
  using traits = contact::contact_law_traits<Law>;
  using S = typename Law::scalar_type;
  kit::validate(options);
  report rep(options.name + " (" +
             (std::is_same_v<S, float>    ? "float"
              : std::is_same_v<S, double> ? "double"
                                          : "long double") +
             ")");
  kit::scales sc{};
  try {
    sc = kit::measure_scales(law, options);
  } catch (std::exception const& e) {
    rep.add("models_concept", false, polygrain::detail::concat("the law threw on the reference contact: ", e.what()));
    return rep;
  }
  // The static_assert above already stops a law that does not model ContactLaw; the entry records the same test
  // as a value (is_contact_law_v) rather than a constant, and how the law takes its history.
  constexpr bool models = contact::is_contact_law_v<Law>;
  constexpr bool read_only = kit::history_by_value_or_const_ref<Law>::value;
  rep.add("models_concept", models,
          polygrain::detail::concat(
              "is_contact_law_v<L> = ", models, "; cohesive = ", traits::cohesive,
              ", has_friction = ", traits::has_friction, ", history ",
              std::is_empty_v<typename Law::history_type> ? 0 : sizeof(typename Law::history_type), " bytes",
              read_only ? " taken by value or const& (allowed; the law cannot update it)" : " taken by reference",
              "; measured fn_elastic = ", sc.fn0, ", kt = ", sc.kt, " at depth 0.01 ell"));
  if (traits::cohesive)
    rep.add_skipped("no_force_when_separated", "cohesive law (contact_law_traits)");
  else
    kit::guarded(rep, "no_force_when_separated", [&] { kit::no_force_when_separated(law, sc, rep); });
  kit::guarded(rep, "repulsive_under_compression",
               [&] { kit::repulsive_under_compression(law, sc, rep, traits::cohesive); });
  if (!traits::has_friction)
    rep.add_skipped("coulomb_bound", "has_friction = false");
  else if (sc.no_slip)
    rep.add_skipped("coulomb_bound", "mu = inf (no-slip): no bound");
  else
    kit::guarded(rep, "coulomb_bound", [&] { kit::coulomb_bound(law, sc, rep); });
  kit::guarded(rep, "stick_is_reversible", [&] { kit::stick_is_reversible(law, sc, rep); });
  if (!traits::has_friction)
    rep.add_skipped("slide_saturates", "has_friction = false");
  else
    kit::guarded(rep, "slide_saturates", [&] { kit::slide_saturates(law, sc, rep); });
  kit::guarded(rep, "fresh_history_is_neutral", [&] { kit::fresh_history_is_neutral(law, sc, rep); });
  kit::guarded(rep, "pair_swap_antisymmetry", [&] { kit::pair_swap_antisymmetry(law, sc, rep); });
  kit::guarded(rep, "frame_independence", [&] { kit::frame_independence(law, sc, rep); });
  kit::guarded(rep, "transition_continuity", [&] { kit::transition_continuity(law, sc, options, rep); });
  kit::guarded(rep, "restitution_matches", [&] { kit::restitution_matches(law, sc, options, rep); });
  kit::guarded(rep, "deterministic", [&] { kit::deterministic(law, sc, options, rep); });
  kit::guarded(rep, "scalar_generic", [&] { kit::scalar_generic(law, sc, options, rep); });
  return rep;
}

}  // namespace polygrain::testing
