// SPDX-License-Identifier: MIT
// fabric: exact coefficients for hand-placed branch vectors, recovery of a known Ω(ϕ) from rejection-sampled
// branch vectors within 3 analytic standard errors, coverage of the reported errors, the residual of the
// 3-term form, the rose histograms, boundary exclusion, the sliding subset and the input checks.
#include "polygrain/analysis/fabric.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "catch.hpp"
#include "polygrain/analysis/contact_statistics.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/core/random.hpp"

using polygrain::analysis::fabric;
using polygrain::analysis::rose_range;
using record = polygrain::engine::contact_record<double>;
using v2 = polygrain::vec2<double>;

namespace {
constexpr double pi = 3.14159265358979323846;

/// Contact of bodies i and j with the branch vector bi at i and bj at j (stored in canonical order).
record make(std::uint32_t i, std::uint32_t j, v2 bi, v2 bj, bool sliding = false) {
  record r;
  r.key = polygrain::contact::make_pair_key(i, j);
  r.geometry.branch_i = i < j ? bi : bj;
  r.geometry.branch_j = i < j ? bj : bi;
  r.force.sliding = sliding;
  return r;
}

/// ϕ from p(ϕ) ∝ 1 + r1 cos2ϕ + r2 cos4ϕ + r3 cos6ϕ on [0, 2π) by rejection, with polygrain::uniform01.
struct omega_sampler {
  double r1, r2, r3;
  double operator()(std::mt19937_64& rng) const {
    double const top = 1 + std::abs(r1) + std::abs(r2) + std::abs(r3);
    for (;;) {
      double const phi = 2 * pi * polygrain::uniform01(rng);
      double const p = 1 + r1 * std::cos(2 * phi) + r2 * std::cos(4 * phi) + r3 * std::cos(6 * phi);
      if (top * polygrain::uniform01(rng) < p) return phi;
    }
  }
};

v2 at(double phi, double length) { return length * v2(std::cos(phi), std::sin(phi)); }

/// n contacts between interior body k % np and the contour body np: one counted branch vector each.
std::vector<record> one_ended(std::mt19937_64& rng, omega_sampler const& s, std::size_t n, std::uint32_t np) {
  std::vector<record> rs;
  rs.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    double const phi = s(rng);
    double const len = 0.5 + polygrain::uniform01(rng);
    // The contour end gets a branch vector along x̂1: it would bias a1 upwards if it were counted.
    rs.push_back(make(std::uint32_t(k % np), np, at(phi, len), v2(1, 0)));
  }
  return rs;
}
}  // namespace

TEST_CASE("fabric: hand-placed branch vectors give the coefficients exactly", "[analysis][fabric]") {
  // Bodies 0..3 interior, 4 and 5 on the contour. One counted branch vector per interior body, at
  // 0°, 270°, 45°, 210°: Σcos2ϕ = 1 − 1 + 0 + 1/2, Σcos4ϕ = 1 + 1 − 1 − 1/2, Σsin2ϕ = 0 + 0 + 1 + √3/2,
  // Σsin4ϕ = √3/2. 270° and 210° slide.
  double const r3 = std::sqrt(3.0);
  std::vector<record> const rs = {
      make(0, 4, v2(2, 0), v2(5, 5)),                  // 0°; the contour end (4) must be ignored
      make(1, 4, v2(0, -0.5), v2(-1, 3), true),        // 270°
      make(2, 5, v2(1, 1), v2(0, 0)),                  // 45°; a zero branch vector on a contour end is fine
      make(3, 5, v2(-r3, -1), v2(1, 7), true),         // 210°
      make(4, 5, v2(1, 0), v2(std::nan(""), 0), true)  // both on the contour: ignored entirely
  };
  std::vector<bool> const on_contour = {false, false, false, false, true, true};
  double const N0 = 2;
  auto const f = fabric<>::from_records(rs, on_contour, N0);
  CHECK(f.counted_bodies == 4);
  CHECK(f.counted_contacts == 4);
  CHECK(f.branch_vectors == 4);
  CHECK(f.sliding_branch_vectors == 2);
  double const norm = 2 / (N0 * 4);  // 2/(N0 Np)
  double const eps = 1e-15;
  CHECK(f.a0 == Approx(4 / (N0 * 4)).margin(eps));
  CHECK(f.a1 == Approx(norm * 0.5).margin(eps));
  CHECK(f.a2 == Approx(norm * 0.5).margin(eps));
  CHECK(f.b1 == Approx(norm * (1 + r3 / 2)).margin(eps));
  CHECK(f.b2 == Approx(norm * (r3 / 2)).margin(eps));
  // Sliding: 270° and 210°.
  CHECK(f.c0 == Approx(2 / (N0 * 4)).margin(eps));
  CHECK(f.c1 == Approx(norm * (-1 + 0.5)).margin(eps));
  CHECK(f.c2 == Approx(norm * (1 - 0.5)).margin(eps));
  CHECK(f.d1 == Approx(norm * (r3 / 2)).margin(eps));
  CHECK(f.d2 == Approx(norm * (r3 / 2)).margin(eps));
  CHECK(f.coordination() == 1.0);
  CHECK(f.sliding_fraction() == 0.5);
  CHECK(f.sliding_fraction() == Approx(f.c0 / f.a0).epsilon(1e-15));
  CHECK(f.anisotropy_variable() == Approx(0.5));
  // Folded angles 0, 90, 45, 30 (210° is the axis of 30°); sliding ones 90 and 30.
  CHECK(f.mean_folded_deg == Approx((0 + 90 + 45 + 30) / 4.0).epsilon(1e-14));
  CHECK(f.sliding_mean_folded_deg == Approx(60).epsilon(1e-14));
  CHECK(fabric<>::folded_angle_deg(v2(-1, 1)) == Approx(45));
  CHECK(fabric<>::folded_angle_deg(v2(-std::cos(0.3), -std::sin(0.3))) == Approx(0.3 * 180 / pi));
  // Same counting as contact_statistics.
  auto const cs = polygrain::analysis::contact_statistics::from_records(rs, on_contour);
  CHECK(f.coordination() == cs.coordination());
  CHECK(f.sliding_fraction() == cs.sliding_fraction());
  // Ω(ϕ) evaluates the series.
  CHECK(f.omega(0) == Approx(N0 / (2 * pi) * (f.a0 + f.a1 + f.a2)));
  CHECK(f.omega(90) == Approx(N0 / (2 * pi) * (f.a0 - f.a1 + f.a2)));
  CHECK(f.omega_sliding(45) == Approx(N0 / (2 * pi) * (f.c0 - f.c2)));

  SECTION("rose histograms of the same vectors") {
    // Full turn, 4 bins of 90°: 0° and 45° in bin 0, 210° in bin 2, 270° in bin 3; per radian: count/(Np·Δ).
    auto const full = fabric<>::histogram(rs, on_contour, 4, rose_range::full_turn);
    double const d4 = 1 / (4 * (pi / 2));
    CHECK(full == std::vector<double>{2 * d4, 0, d4, d4});
    // Half turn, 3 bins of 60°: 0°, 45°, 30° (210 − 180) in bin 0, 90° (270 − 180) in bin 1.
    auto const half = fabric<>::histogram(rs, on_contour, 3, rose_range::half_turn);
    double const d3 = 1 / (2 * 4 * (pi / 3));
    CHECK(half[0] == Approx(3 * d3));
    CHECK(half[1] == Approx(d3));
    CHECK(half[2] == 0);
    double total = 0;
    for (double v : half) total += v * pi / 3;
    CHECK(total == Approx(f.coordination() / 2));
    auto const sliding = fabric<>::histogram(rs, on_contour, 3, rose_range::half_turn, true);
    CHECK(sliding[0] == Approx(d3));  // 210°
    CHECK(sliding[1] == Approx(d3));  // 270°
    CHECK(sliding[2] == 0);
  }
}

TEST_CASE("fabric: coefficients of a known Omega are recovered within 3 analytic standard errors",
          "[analysis][fabric]") {
  double const a1 = 0.3, a2 = -0.1;  // a0 = 1 by the choice of N0 below
  std::mt19937_64 rng(20240605);
  std::uint32_t const np = 1000;
  std::size_t const n = 20000;
  auto const rs = one_ended(rng, {a1, a2, 0}, n, np);
  std::vector<bool> on_contour(np + 1, false);
  on_contour[np] = true;
  double const N0 = double(n) / np;
  auto const f = fabric<>::from_records(rs, on_contour, N0);
  REQUIRE(f.branch_vectors == n);
  CHECK(f.a0 == Approx(1).epsilon(1e-14));
  // Var of one term under p(ϕ) = (1/2π)(1 + a1 cos2ϕ + a2 cos4ϕ):
  // cos2ϕ: 1/2 + a2/4 − a1²/4; cos4ϕ: 1/2 − a2²/4; sin2ϕ: 1/2 − a2/4; sin4ϕ: 1/2.
  double const k = 2 / (N0 * np) * std::sqrt(double(n));
  double const se1 = k * std::sqrt(0.5 + a2 / 4 - a1 * a1 / 4), se2 = k * std::sqrt(0.5 - a2 * a2 / 4);
  double const se3 = k * std::sqrt(0.5 - a2 / 4), se4 = k * std::sqrt(0.5);
  CAPTURE(f.a1, f.a2, f.b1, f.b2, se1, se2);
  CHECK(std::abs(f.a1 - a1) < 3 * se1);
  CHECK(std::abs(f.a2 - a2) < 3 * se2);
  CHECK(std::abs(f.b1) < 3 * se3);
  CHECK(std::abs(f.b2) < 3 * se4);
  // The reported errors estimate the analytic ones (relative SE of an SD estimate ≈ 1/√(2n) = 0.5 %).
  CHECK(f.se_a1 == Approx(se1).epsilon(0.02));
  CHECK(f.se_a2 == Approx(se2).epsilon(0.02));
  CHECK(f.se_b1 == Approx(se3).epsilon(0.02));
  CHECK(f.se_b2 == Approx(se4).epsilon(0.02));
  CHECK(f.se_a0 == Approx(0).margin(1e-12));  // one end per contact: a0 has no scatter at fixed M
  // The 3-term form fits to within counting noise; the histogram agrees with Ω in the mean.
  CAPTURE(f.fit_rms, f.noise_rms);
  // Over 200 seeds the ratio is 0.95 ± 0.12 (36 bins, 3 fitted terms); this seed gives 0.76.
  CHECK(f.fit_rms / f.noise_rms > 0.6);
  CHECK(f.fit_rms / f.noise_rms < 1.4);
  auto const full = fabric<>::histogram(rs, on_contour, 24, rose_range::full_turn);
  double chi2 = 0;
  for (std::size_t b = 0; b < full.size(); ++b) {
    double const lo = double(b) * 2 * pi / 24, hi = lo + 2 * pi / 24;
    double const model = N0 / (2 * pi) *
                         (1 + a1 * (std::sin(2 * hi) - std::sin(2 * lo)) / (2 * (hi - lo)) +
                          a2 * (std::sin(4 * hi) - std::sin(4 * lo)) / (4 * (hi - lo)));
    double const var = model / (np * (2 * pi / 24));  // Poisson: count/(Np Δ)²
    chi2 += (full[b] - model) * (full[b] - model) / var;
  }
  CAPTURE(chi2);
  CHECK(chi2 < 24 + 5 * std::sqrt(48.0));  // χ²_24: mean 24, SD √48
}

TEST_CASE("fabric: a cos6 term the 3-term form lacks shows in the residual", "[analysis][fabric]") {
  std::mt19937_64 rng(77);
  std::uint32_t const np = 1000;
  std::size_t const n = 20000;
  auto const rs = one_ended(rng, {0.3, 0, 0.3}, n, np);
  std::vector<bool> on_contour(np + 1, false);
  on_contour[np] = true;
  auto const f = fabric<>::from_records(rs, on_contour, double(n) / np);
  CAPTURE(f.fit_rms, f.noise_rms, f.a1, f.se_a1);
  CHECK(f.fit_rms / f.noise_rms > 3);
  CHECK(std::abs(f.a1 - 0.3) < 3 * f.se_a1);  // cos6 is orthogonal to the estimators
  CHECK(std::abs(f.a2) < 3 * f.se_a2);
}

TEST_CASE("fabric: standard errors cover the truth at the stated rate, both ends of a contact counted",
          "[analysis][fabric]") {
  // Every contact has two interior ends with exactly opposite branch vectors (ϕ and ϕ + 180°): the two
  // contributions are identical, so an error treating ends as independent would be √2 too small and cover
  // only P(|z| < 1/√2) = 52 %. Counting contacts as the units must give the normal 68.3 % and 95.4 %.
  double const a1 = 0.3, a2 = -0.1;
  omega_sampler const s{a1, a2, 0};
  std::mt19937_64 rng(31337);
  std::uint32_t const np = 100;
  std::size_t const m = 300, reps = 2000;
  std::vector<bool> const on_contour(np, false);
  double const N0 = 2.0 * double(m) / np;  // a0 = 1
  int in1[2] = {0, 0}, in2[2] = {0, 0};
  std::vector<record> rs(m);
  for (std::size_t rep = 0; rep < reps; ++rep) {
    for (std::size_t c = 0; c < m; ++c) {
      double const phi = s(rng);
      std::uint32_t const i = std::uint32_t(c % np), j = std::uint32_t((c + 1 + c / np) % np);
      rs[c] = make(i, j == i ? (i + 1) % np : j, at(phi, 0.5 + polygrain::uniform01(rng)),
                   at(phi + pi, 0.5 + polygrain::uniform01(rng)));
    }
    auto const f = fabric<>::from_records(rs, on_contour, N0);
    double const z[2] = {(f.a1 - a1) / f.se_a1, (f.a2 - a2) / f.se_a2};
    for (int q = 0; q < 2; ++q) {
      in1[q] += std::abs(z[q]) < 1;
      in2[q] += std::abs(z[q]) < 2;
    }
  }
  for (int q = 0; q < 2; ++q) {
    double const c1 = in1[q] / double(reps), c2 = in2[q] / double(reps);
    CAPTURE(q, c1, c2);
    CHECK(std::abs(c1 - 0.683) < 0.03);
    CHECK(std::abs(c2 - 0.954) < 0.02);
  }
}

TEST_CASE("fabric: the sliding coefficients are the estimators over the sliding subset", "[analysis][fabric]") {
  std::mt19937_64 rng(5);
  std::uint32_t const np = 200;
  std::vector<bool> on_contour(np + 10, false);
  for (std::uint32_t k = np; k < np + 10; ++k) on_contour[k] = true;
  std::vector<record> all, sliding_only;
  omega_sampler const s{0.2, 0.05, 0};
  for (std::size_t c = 0; c < 3000; ++c) {
    double const phi = s(rng);
    bool const sliding = polygrain::uniform01(rng) < 0.5 * (1 - std::cos(2 * phi));  // sliding ⟂ x̂1
    std::uint32_t const i = std::uint32_t(c % np);
    // A third of the contacts touch a contour body (one counted end), the rest have two counted ends.
    std::uint32_t const j = c % 3 == 0 ? np + std::uint32_t(c % 10) : std::uint32_t((c * 7 + 1) % np);
    if (j == i) continue;
    record const r = make(i, j, at(phi, 1), at(phi + pi + 0.1, 1.2), sliding);
    all.push_back(r);
    if (sliding) sliding_only.push_back(r);
  }
  double const N0 = 6;
  auto const f = fabric<>::from_records(all, on_contour, N0);
  auto const fs = fabric<>::from_records(sliding_only, on_contour, N0);
  CHECK(f.c0 == fs.a0);
  CHECK(f.c1 == fs.a1);
  CHECK(f.c2 == fs.a2);
  CHECK(f.d1 == fs.b1);
  CHECK(f.d2 == fs.b2);
  CHECK(f.sliding_branch_vectors == fs.branch_vectors);
  CHECK(f.sliding_mean_folded_deg == fs.mean_folded_deg);
  CHECK(f.sliding_fraction() == Approx(f.c0 / f.a0).epsilon(1e-14));
  CHECK(f.c1 < 0);  // sliding branch vectors ⟂ the load
  CHECK(f.sliding_mean_folded_deg > f.mean_folded_deg);
  auto const cs = polygrain::analysis::contact_statistics::from_records(all, on_contour);
  CHECK(f.coordination() == Approx(cs.coordination()));
  CHECK(f.sliding_fraction() == cs.sliding_fraction());
  CHECK(f.coordination() == Approx(N0 * f.a0));
  auto const hs = fabric<>::histogram(all, on_contour, 12, rose_range::half_turn, true);
  auto const hs2 = fabric<>::histogram(sliding_only, on_contour, 12, rose_range::half_turn);
  CHECK(hs == hs2);
}

TEST_CASE("fabric: bad inputs are rejected with a clear error", "[analysis][fabric]") {
  std::vector<record> const rs = {make(0, 1, v2(1, 0), v2(-1, 0))};
  std::vector<bool> const two(2, false);
  using Catch::Matchers::Contains;
  REQUIRE_THROWS_WITH(fabric<>::from_records(rs, two, 0.0), Contains("N0 must be finite and > 0"));
  REQUIRE_THROWS_WITH(fabric<>::from_records(rs, two, std::nan("")), Contains("N0"));
  REQUIRE_THROWS_WITH(fabric<>::from_records(rs, two, 6.0, 0), Contains("at least 1 bin"));
  REQUIRE_THROWS_WITH(fabric<>::from_records(rs, std::vector<bool>(2, true), 6.0), Contains("no body is counted"));
  REQUIRE_THROWS_WITH(fabric<>::from_records(rs, std::vector<bool>(1, false), 6.0), Contains("names body 1"));
  std::vector<record> const zero = {make(0, 1, v2(1, 0), v2(0, 0))};
  REQUIRE_THROWS_WITH(fabric<>::from_records(zero, two, 6.0), Contains("orientation is undefined"));
  REQUIRE_THROWS_AS(fabric<>::from_records(zero, two, 6.0), polygrain::invalid_argument);
  REQUIRE_THROWS_WITH(fabric<>::histogram(zero, two, 8, rose_range::full_turn, true), Contains("undefined"));
  REQUIRE_THROWS_WITH(fabric<>::histogram(rs, two, 0, rose_range::full_turn), Contains("at least 1 bin"));
  // No contacts: zero coefficients, undefined errors and mean angles.
  auto const empty = fabric<>::from_records(std::vector<record>{}, two, 6.0);
  CHECK(empty.a0 == 0);
  CHECK(empty.coordination() == 0);
  CHECK(empty.sliding_fraction() == 0);
  CHECK(std::isnan(empty.se_a1));
  CHECK(std::isnan(empty.mean_folded_deg));
}
