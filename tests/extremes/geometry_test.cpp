// SPDX-License-Identifier: MIT
// The extremes suite, geometry: slivers of aspect 1e-4, polygons of 3 to 24 vertices, overlaps 10⁶ ℓ from the
// origin, in double and float, each against a reference computed here independently of the library (a
// Sutherland–Hodgman clip and a chord sum in long double), with tolerances stated from the scalar type's ε; and
// the energy booked while two crossed slivers slide through each other (docs/geometry.md, "Crossed slivers").
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <utility>
#include <vector>

#include "catch.hpp"
#include "support/reference_contact_line.hpp"
#include "polygrain/contact/paper_law.hpp"
#include "polygrain/engine/energy_ledger.hpp"
#include "polygrain/engine/scene.hpp"
#include "polygrain/engine/simulation.hpp"
#include "polygrain/geometry/convex_overlap.hpp"
#include "polygrain/geometry/polygon.hpp"
#include "polygrain/integrate/gear.hpp"

namespace {

using polygrain::vec2;
using polygrain::geometry::contact_line_kind;
using polygrain::geometry::convex_overlap;
using lp = vec2<long double>;

long double cross2(lp const& u, lp const& v) { return u.x() * v.y() - u.y() * v.x(); }

/// The independent reference of one overlap, in long double.
struct reference {
  long double area = 0;
  lp centroid = lp::Zero();
  std::size_t crossings = 0;
  lp line = lp::Zero();  // Σ chords of ∂a inside b, flipped onto the longest (docs/model.md §1.3)
  long double principal_length = 0;  // L_pa = √(12 λ_max/A), the scale of the floor κ·L_pa (κ = 0.1)
  bool floored() const { return line.norm() < 0.1L * principal_length; }
};

template <class S>
std::vector<lp> to_long(std::vector<vec2<S>> const& v) {
  std::vector<lp> out;
  for (auto const& p : v) out.emplace_back((long double)p.x(), (long double)p.y());
  return out;
}

/// Sutherland–Hodgman: a clipped by every edge of b (both CCW convex), shoelace area and centroid relative to
/// the first vertex of the clip; the contact line from tests/support/reference_contact_line.hpp.
reference reference_overlap(std::vector<lp> const& a, std::vector<lp> const& b) {
  reference r;
  std::vector<lp> poly = a, next;
  for (std::size_t j = 0; j < b.size() && !poly.empty(); ++j) {
    lp const p = b[j], e = b[(j + 1) % b.size()] - p;
    next.clear();
    for (std::size_t k = 0; k < poly.size(); ++k) {
      lp const u = poly[k], v = poly[(k + 1) % poly.size()];
      long double const du = cross2(e, u - p), dv = cross2(e, v - p);
      if (du > 0) next.push_back(u);
      if ((du > 0) != (dv > 0)) next.push_back(u + (v - u) * (du / (du - dv)));
    }
    poly.swap(next);
  }
  if (poly.size() < 3) return r;
  lp const o = poly[0];
  long double a2 = 0;
  lp m = lp::Zero();
  for (std::size_t k = 1; k + 1 < poly.size(); ++k) {
    lp const u = poly[k] - o, v = poly[k + 1] - o;
    long double const c = cross2(u, v);
    a2 += c;
    m += c * (u + v);
  }
  r.area = a2 / 2;
  r.centroid = o + m / (3 * a2);
  // Second moments about the centroid (fan of triangles from the centroid), for L_pa.
  long double ixx = 0, iyy = 0, ixy = 0;
  for (std::size_t k = 0; k < poly.size(); ++k) {
    lp const u = poly[k] - r.centroid, v = poly[(k + 1) % poly.size()] - r.centroid;
    long double const c = cross2(u, v) / 12;
    ixx += c * (u.y() * u.y() + u.y() * v.y() + v.y() * v.y());
    iyy += c * (u.x() * u.x() + u.x() * v.x() + v.x() * v.x());
    ixy += c * (2 * u.x() * u.y() + u.x() * v.y() + v.x() * u.y() + 2 * v.x() * v.y()) / 2;
  }
  long double const half_tr = (ixx + iyy) / 2, half_diff = (ixx - iyy) / 2;
  r.principal_length = std::sqrt(12 * (half_tr + std::sqrt(half_diff * half_diff + ixy * ixy)) / r.area);

  auto const line = polygrain_test::independent_contact_line(a, b);
  r.crossings = line.crossings;
  r.line = line.line;
  return r;
}

/// A rectangle of length len and width w centred at c, its long axis at angle ang, CCW.
template <class S>
std::vector<vec2<S>> strip(long double len, long double w, lp c, long double ang) {
  long double const co = std::cos(ang), si = std::sin(ang);
  long double const xs[4] = {-len / 2, len / 2, len / 2, -len / 2}, ys[4] = {-w / 2, -w / 2, w / 2, w / 2};
  std::vector<vec2<S>> v;
  for (int k = 0; k < 4; ++k) v.emplace_back(S(c.x() + co * xs[k] - si * ys[k]), S(c.y() + si * xs[k] + co * ys[k]));
  return v;
}

/// Line error up to the overall sign (the law orients n̂ itself).
template <class S>
long double line_distance(vec2<S> const& c, lp const& ref) {
  lp const f((long double)c.x(), (long double)c.y());
  return std::min((f - ref).norm(), (f + ref).norm());
}

/// The same against the reference's contact line after its floor: a chord sum shorter than κ·L_pa is raised
/// to that length, direction kept (docs/model.md §1.3 item 4).
template <class S>
long double line_distance(vec2<S> const& c, reference const& ref) {
  lp const line = ref.floored() ? lp(ref.line * (0.1L * ref.principal_length / ref.line.norm())) : ref.line;
  return line_distance(c, line);
}

template <class S>
void check_crossed_slivers() {
  // Two strips of length ℓ = 1 and width w = 1e-4 ℓ crossing at θ: the overlap is a parallelogram of area
  // w²/sin θ centred where the centrelines cross, its four vertices are the crossings, and the contact line is
  // the two sides along a, flipped and summed: |C| = 2w/sin θ along a (A/L_c = w/2).
  // Rounding: the clipper works relative to a[0], ~ℓ/2 from the overlap, so each crossing is ~ε·ℓ/sin θ off;
  // the tolerances are 64 ε ℓ/sin θ for the crossings' positions (centroid, contact line) and 64 ε ℓ·w/sin²θ
  // for the area, i.e. relative 64 ε (ℓ/w)/sin θ of A: 1.4e-10 in double, 7.6e-2 in float (a float sliver of
  // aspect 1e-4 is only ~10³ ulps wide).
  long double const eps = std::numeric_limits<S>::epsilon(), w = 1e-4L;
  for (long double const deg : {90.0L, 60.0L, 20.0L}) {
    long double const th = deg * 3.14159265358979323846L / 180;
    for (long double const shift : {0.0L, 0.3L, -0.41L}) {
      CAPTURE(double(deg), double(shift));
      auto const a = strip<S>(1, w, lp(0.1L, -0.05L), 0);
      lp const cb(0.1L + shift, -0.05L);
      auto const b = strip<S>(1, w, cb, th);
      auto const o = convex_overlap(a, b);
      REQUIRE(o);
      reference const ref = reference_overlap(to_long(a), to_long(b));
      long double const s = std::sin(th);
      long double const pos_tol = 64 * eps / s, area_tol = 64 * eps * w / (s * s);
      // Analytic identities first (they hold for the exact input; the float input is rounded, hence ref).
      if (std::is_same_v<S, double>) {
        CHECK(double(std::abs(ref.area - w * w / s)) <= double(area_tol));
        CHECK(double(std::abs(ref.line.norm() - 2 * w / s)) <= double(pos_tol));
      }
      REQUIRE(o->crossing_count() == 4);
      REQUIRE(ref.crossings == 4);
      CHECK(o->line_kind == contact_line_kind::chords);
      CHECK(double(std::abs((long double)o->area - ref.area)) <= double(area_tol));
      CHECK(double(((lp((long double)o->centroid.x(), (long double)o->centroid.y())) - ref.centroid).norm()) <=
            double(pos_tol));
      CHECK(double(line_distance(o->contact_line, ref)) <= double(2 * pos_tol));
      // The contact line lies along a (the first polygon): A/L_c = w/2 whatever θ.
      CHECK(double(std::abs((long double)o->contact_line.y())) <= double(2 * pos_tol));
    }
  }
}

template <class S>
void check_sliver_tip() {
  // A sliver of aspect 1e-4 poking into a unit square at 30° (2 crossings), at depths from 1e-3 ℓ to 0.5 ℓ.
  long double const eps = std::numeric_limits<S>::epsilon(), w = 1e-4L;
  std::vector<vec2<S>> const square{{S(0), S(0)}, {S(1), S(0)}, {S(1), S(1)}, {S(0), S(1)}};
  long double const th = 3.14159265358979323846L / 6;
  for (long double const depth : {1e-3L, 0.05L, 0.5L}) {
    CAPTURE(double(depth));
    lp const dir(std::cos(th), std::sin(th));
    lp const c = lp(1.0L, 0.4L) - dir * (depth - 0.5L);  // its tip (left end) is `depth` inside along its axis
    auto const b = strip<S>(1, w, c, th);
    auto const o = convex_overlap(square, b);
    REQUIRE(o);
    reference const ref = reference_overlap(to_long(square), to_long(b));
    REQUIRE(o->crossing_count() == ref.crossings);
    CHECK(ref.crossings == 2);
    // Positions: 256 ε ℓ (a crossing of the square's edge with a long side of the sliver is ~ε·ℓ/sin 30° off,
    // the thin fan of the shoelace adds a few more); area: 64 ε ℓ × the length inside (a long side moved by
    // ε·ℓ changes the area by that times its length).
    long double const pos_tol = 256 * eps, area_tol = 64 * eps * (depth + w);
    CHECK(o->line_kind == (ref.floored() ? contact_line_kind::floored : contact_line_kind::chords));
    CHECK(double(std::abs((long double)o->area - ref.area)) <= double(area_tol));
    CHECK(double((lp((long double)o->centroid.x(), (long double)o->centroid.y()) - ref.centroid).norm()) <= double(pos_tol));
    CHECK(double(line_distance(o->contact_line, ref)) <= double(2 * pos_tol));
  }
}

/// A random convex polygon of n vertices: n sorted angles on an ellipse of semi-axes r·(1, q), rotated.
std::vector<lp> random_convex(std::mt19937_64& rng, int n, lp centre, long double r) {
  std::uniform_real_distribution<long double> u(0, 1);
  std::vector<long double> ang(static_cast<std::size_t>(n));
  long double const two_pi = 6.28318530717958647692L;
  for (auto& x : ang) x = two_pi * u(rng);
  std::sort(ang.begin(), ang.end());
  long double const q = 0.3L + 0.7L * u(rng), rot = two_pi * u(rng);
  std::vector<lp> out;
  for (long double const t : ang) {
    lp const p(r * std::cos(t), r * q * std::sin(t));
    out.push_back(centre + lp(std::cos(rot) * p.x() - std::sin(rot) * p.y(), std::sin(rot) * p.x() + std::cos(rot) * p.y()));
  }
  return out;
}

template <class S>
std::vector<vec2<S>> to_scalar(std::vector<lp> const& v) {
  std::vector<vec2<S>> out;
  for (auto const& p : v) out.emplace_back(S(p.x()), S(p.y()));
  return out;
}

template <class S>
void check_many_vertices() {
  // Polygons of 3 to 24 vertices (beyond 16 the clipper leaves its stack buffers), 40 overlapping pairs per
  // vertex count. Tolerances for shapes of size ~1: area 64 ε, centroid and contact line 256 ε (the contact
  // line also checked relative to its length when it is longer than 0.01).
  long double const eps = std::numeric_limits<S>::epsilon();
  std::mt19937_64 rng(20261216);
  std::uniform_real_distribution<long double> u(-0.4L, 0.4L);
  std::size_t compared = 0;
  for (int n = 3; n <= 24; ++n) {
    for (int k = 0; k < 40; ++k) {
      auto const al = random_convex(rng, n, lp(0, 0), 1);
      auto const bl = random_convex(rng, 3 + (n + k) % 22, lp(0.6L + u(rng), u(rng)), 0.8L);
      auto const a = to_scalar<S>(al), b = to_scalar<S>(bl);
      reference const ref = reference_overlap(to_long(a), to_long(b));
      auto const o = convex_overlap(a, b);
      CAPTURE(n, k);
      if (ref.area < 1e-3L) continue;  // a near miss: its presence is round-off, nothing to compare
      REQUIRE(o);
      ++compared;
      CHECK(double(std::abs((long double)o->area - ref.area)) <= double(64 * eps));
      CHECK(double((lp((long double)o->centroid.x(), (long double)o->centroid.y()) - ref.centroid).norm()) <=
            double(256 * eps));
      REQUIRE(o->crossing_count() == ref.crossings);
      if (ref.crossings == 0) {  // containment: κ·L_pa along the major principal axis
        CHECK(o->line_kind == contact_line_kind::principal_axis);
        CHECK(double(std::abs((long double)o->contact_length() - 0.1L * ref.principal_length)) <= double(256 * eps));
      } else {
        CHECK(o->line_kind == (ref.floored() ? contact_line_kind::floored : contact_line_kind::chords));
        CHECK(double(line_distance(o->contact_line, ref)) <= double(256 * eps));
      }
    }
  }
  CHECK(compared >= 600);  // most of the 880 pairs overlap by more than 1e-3
}

template <class S>
void check_far_offset(long double offset) {
  // The same pair at the origin and translated by (X, −0.7 X): translating the input rounds each vertex by up
  // to ½ ulp(X) ≈ ε·X, so the overlap may differ by that much in position and by ε·X·(perimeter of the
  // overlap) in area. Tolerances: 4 ε X for the centroid and each crossing, 8 ε X for the contact line (two
  // chord ends), 4 ε X · perimeter for the area (double, X = 10⁶ ℓ: 8.9e-10 ℓ; float, X = 10³ ℓ: 4.8e-4 ℓ).
  long double const eps = std::numeric_limits<S>::epsilon();
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<long double> u(-0.3L, 0.3L);
  lp const shift(offset, -0.7L * offset);
  for (int k = 0; k < 50; ++k) {
    CAPTURE(k);
    int const n = 3 + k % 10;
    auto const al = random_convex(rng, n, lp(0, 0), 0.6L);
    auto const bl = random_convex(rng, 3 + (k * 7) % 12, lp(0.5L + u(rng), u(rng)), 0.6L);
    std::vector<lp> af = al, bf = bl;
    for (auto& p : af) p += shift;
    for (auto& p : bf) p += shift;
    auto const o0 = convex_overlap(to_scalar<S>(al), to_scalar<S>(bl));
    auto const o1 = convex_overlap(to_scalar<S>(af), to_scalar<S>(bf));
    reference const ref = reference_overlap(al, bl);
    if (ref.area < 1e-2L) continue;
    REQUIRE(o0);
    REQUIRE(o1);
    long double const x = offset;
    long double const perimeter = 8;  // ≥ the perimeter of any overlap of these shapes (radius ≤ 0.6)
    CHECK(double(std::abs((long double)o1->area - (long double)o0->area)) <= double(4 * eps * x * perimeter + 64 * eps));
    lp const c0((long double)o0->centroid.x(), (long double)o0->centroid.y());
    lp const c1((long double)o1->centroid.x() - shift.x(), (long double)o1->centroid.y() - shift.y());
    CHECK(double((c1 - c0).norm()) <= double(4 * eps * x + 256 * eps));
    REQUIRE(o1->crossing_count() == o0->crossing_count());
    if (o0->line_kind == contact_line_kind::chords && o1->line_kind == contact_line_kind::chords) {
      lp const l0((long double)o0->contact_line.x(), (long double)o0->contact_line.y());
      CHECK(double(line_distance(o1->contact_line, l0)) <= double(8 * eps * x + 256 * eps));
    }
  }
}

}  // namespace

TEST_CASE("geometry extremes: crossed slivers of aspect 1e-4 match the parallelogram and the reference",
          "[extremes][geometry]") {
  SECTION("double") { check_crossed_slivers<double>(); }
  SECTION("float") { check_crossed_slivers<float>(); }
}

TEST_CASE("geometry extremes: the tip of a 1e-4 sliver inside a square matches the reference", "[extremes][geometry]") {
  SECTION("double") { check_sliver_tip<double>(); }
  SECTION("float") { check_sliver_tip<float>(); }
}

TEST_CASE("geometry extremes: polygons of 3 to 24 vertices match the reference clip", "[extremes][geometry]") {
  SECTION("double") { check_many_vertices<double>(); }
  SECTION("float") { check_many_vertices<float>(); }
}

TEST_CASE("geometry extremes: an overlap far from the origin equals the one at the origin within eps of the offset",
          "[extremes][geometry]") {
  SECTION("double, 1e6") { check_far_offset<double>(1e6L); }
  SECTION("float, 1e3") { check_far_offset<float>(1e3L); }
}

namespace {

struct sliver_run {
  double e0 = 0, e_end = 0, e_max = 0;  // mechanical energy: first observation, last, largest
  double viscous = 0, normal_law = 0;   // D_visc and ΔE_n − W_n of the ledger
  double bound = 0;                     // ∫ F_n^e |v_n| dt over the run: the most the elastic force can create
  double en_spread = 0;                 // max − min of E_n while the four crossings persist
  unsigned min_crossings = 99, max_crossings = 0;
};

/// Two strips of length 1 and width w, mass 1 each, crossed at 60° (a horizontal at the origin, b centred
/// 0.1 above it on its own axis), b sliding along a at 0.01: the paper's law with kn = 1, gear5 at `fraction`
/// of the advisor's time step, for time T, damping on (γn = 10, γt = 2) or off.
sliver_run run_crossed_slivers(double w, double fraction, bool damped, double T) {
  namespace pg = polygrain;
  std::vector<pg::geometry::polygon<double>> p;
  p.emplace_back(strip<double>(1, w, lp(0, 0), 0));
  long double const th = 3.14159265358979323846L / 3;
  p.emplace_back(strip<double>(1, w, lp(0, 0.1L), th));
  auto sc = pg::engine::make_scene(std::move(p), 1 / w);
  sc.bodies.v[1] = vec2<double>(0.01, 0);
  auto const law = pg::contact::make_paper_law<double>(1, 0.33, 0.25, damped ? 10 : 0, damped ? 2 : 0, 1e-9);
  pg::engine::simulation<pg::contact::paper_law<double>, pg::integrate::gear5<double>> sim(std::move(sc), law);
  auto const rates = pg::engine::rates_of(sim.law());
  double const dt = fraction * sim.advise_time_step(rates).dt_critical;
  pg::engine::energy_ledger<double> ledger(rates);
  sim.step(dt);  // the first observation must see the contact, or its E_n would count as created
  ledger.observe(sim, dt);
  sliver_run r;
  r.e0 = r.e_max = ledger.mechanical();
  double en_lo = INFINITY, en_hi = -INFINITY;
  auto const steps = std::size_t(T / dt);
  for (std::size_t k = 0; k < steps; ++k) {
    sim.step(dt);
    ledger.observe(sim, dt);
    r.e_max = std::max(r.e_max, ledger.mechanical());
    auto const& b = sim.bodies();
    for (auto const& c : sim.contacts()) {
      auto const& g = c.geometry;
      vec2<double> const vc = b.v[0] - b.v[1] + b.omega[0] * pg::perp(g.branch_i) - b.omega[1] * pg::perp(g.branch_j);
      r.bound += c.force.fn_elastic * std::abs(vc.dot(g.normal)) * dt;
      r.min_crossings = std::min(r.min_crossings, c.crossings);
      r.max_crossings = std::max(r.max_crossings, c.crossings);
      if (c.crossings == 4) en_lo = std::min(en_lo, ledger.elastic_normal()), en_hi = std::max(en_hi, ledger.elastic_normal());
    }
  }
  r.e_end = ledger.mechanical();
  r.viscous = ledger.viscous_dissipation();
  r.normal_law = ledger.normal_law_residual();
  r.en_spread = en_hi - en_lo;
  return r;
}

}  // namespace

TEST_CASE("geometry extremes: crossed slivers sliding through each other create energy only as the model bounds it",
          "[extremes][geometry][energy]") {
  // docs/geometry.md, "Crossed slivers". While two strips cross completely (four crossings, the overlap a
  // parallelogram), A is invariant under every relative translation, yet the paper's law pushes with the
  // constant F_n^e = kn·A/L_c = kn·w/2 (L_c = the two chords along the first strip, docs/model.md §1.3): its work
  // is stored in no state function, so E_n stays constant and the ledger books it as a normal-law residual
  // (docs/energy.md). It is bounded by ∫ F_n^e |v_n| dt, and with the paper's damping the dashpots dissipate
  // more than it creates.
  double const w = 1e-2;
  for (double const fraction : {0.1, 0.9}) {
    CAPTURE(fraction);
    {
      sliver_run const r = run_crossed_slivers(w, fraction, false, 10);
      WARN("undamped crossed slivers, dt = " << fraction << " x advisor: E_end/E0 = " << r.e_end / r.e0
                                             << ", normal-law residual " << r.normal_law << ", bound " << r.bound
                                             << ", E_n spread while crossed " << r.en_spread);
      CHECK(r.min_crossings == 4);  // crossed for the whole run: no change of the crossing set is involved
      CHECK(r.max_crossings == 4);
      CHECK(r.en_spread <= 1e-3 * (0.5 * (w / 2) * (w / 2)));  // E_n = ½ kn (w/2)² throughout
      CHECK(std::abs(r.normal_law) <= r.bound * (1 + 1e-9) + 1e-12);
      CHECK(r.e_end - r.e0 <= r.bound);
    }
    {
      sliver_run const r = run_crossed_slivers(w, fraction, true, 5);
      WARN("damped crossed slivers, dt = " << fraction << " x advisor: E_end/E0 = " << r.e_end / r.e0
                                           << ", E_max/E0 = " << r.e_max / r.e0 << ", D_visc " << r.viscous
                                           << ", normal-law residual " << r.normal_law);
      CHECK(r.e_end < r.e0);                  // net dissipation: the ledger shows no net energy creation
      CHECK(r.e_max - r.e0 <= r.bound);       // the transient gain stays within the law's bound
      CHECK(r.viscous > r.normal_law);        // the dampers take more than the law creates
    }
  }
}
