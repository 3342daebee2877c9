// SPDX-License-Identifier: MIT
// elastic_response: E, ν, α from elastic envelopes synthesised by Eq. hooke2 — Fourier sums and least squares
// recover them to round-off, the least-squares error bars cover the truth at the stated rate, bad grids fail.
#include "polygrain/analysis/elastic_response.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

#include "catch.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/core/random.hpp"
#include "polygrain/protocol/stress_increment.hpp"

namespace {

using polygrain::analysis::elastic_from_fourier;
using polygrain::analysis::elastic_from_least_squares;
using probe = polygrain::analysis::probe_response<double>;
using sv = polygrain::analysis::strain_vector<double>;
using er = polygrain::analysis::elastic_response<double>;
using m2 = Eigen::Matrix2d;

double gaussian(std::mt19937_64& rng) {  // Box–Muller on the library's portable uniform01
  double const u1 = 1 - polygrain::uniform01(rng), u2 = polygrain::uniform01(rng);
  return std::sqrt(-2 * std::log(u1)) * std::cos(2 * 3.14159265358979323846 * u2);
}

// One probe at θ with the elastic strain C·dσ (+ noise) and an arbitrary plastic part on top of it, so that
// the analysis must use elastic = total − plastic.
probe make_probe(double theta, double mag, m2 const& C, std::mt19937_64& rng, double noise = 0) {
  auto const inc = polygrain::protocol::stress_increment<double>::from_direction(theta, mag);
  Eigen::Vector2d const e = C * Eigen::Vector2d(inc.dp, inc.dq);
  sv const plastic{3e-7 * std::cos(0.3 * theta), -2e-7 * std::sin(0.1 * theta), 1e-9};
  sv const total{e(0) + noise * gaussian(rng) + plastic.de, e(1) + noise * gaussian(rng) + plastic.dgamma, 4e-9};
  return probe::from_strains(theta, inc.dp, inc.dq, total, plastic);
}

std::vector<probe> grid(std::size_t n, double start, double mag, m2 const& C, std::mt19937_64& rng, double noise = 0) {
  std::vector<probe> v;
  for (std::size_t k = 0; k < n; ++k)
    v.push_back(make_probe(start + 360.0 * double(k) / double(n), mag, C, rng, noise));
  return v;
}

double const E0 = 1.2e8, nu0 = 0.21, alpha0 = 0.13, mag = 1e3;

}  // namespace

TEST_CASE("analysis: elastic Fourier sums and least squares recover E, nu, alpha of Eq. hooke2",
          "[analysis][elastic]") {
  std::mt19937_64 rng(51);
  m2 const C = er::hooke_compliance(E0, nu0, alpha0);
  for (std::size_t n : {5u, 8u, 16u, 36u}) {
    for (double start : {0.0, 3.7, -41.1, 200.0}) {
      auto probes = grid(n, start, mag, C, rng);
      std::reverse(probes.begin(), probes.end());
      std::rotate(probes.begin(), probes.begin() + 2, probes.end());  // any order
      CAPTURE(n, start);
      auto const f = elastic_from_fourier(probes);
      CHECK(f.source == er::method::fourier);
      CHECK(f.directions == n);
      CHECK(std::abs(f.E / E0 - 1) < 1e-12);
      CHECK(std::abs(f.nu - nu0) < 1e-12);
      CHECK(std::abs(f.alpha - alpha0) < 1e-12);
      CHECK(std::abs(f.K / (E0 / (2 * (1 - nu0))) - 1) < 1e-12);
      CHECK(std::abs(f.G / (E0 / (2 * (1 + nu0))) - 1) < 1e-12);
      CHECK(f.strain_residual < 1e-12);
      CHECK(f.R_residual < 1e-12);
      CHECK(std::isnan(f.E_error));
      auto const l = elastic_from_least_squares(probes);
      CHECK(l.source == er::method::least_squares);
      CHECK(std::abs(l.E / E0 - 1) < 1e-12);
      CHECK(std::abs(l.nu - nu0) < 1e-12);
      CHECK(std::abs(l.alpha - alpha0) < 1e-12);
      CHECK(std::abs(l.asymmetry) < 1e-12);
      CHECK((l.compliance - C).norm() < 1e-12 * C.norm());
      CHECK(l.E_error < 1e-10 * E0);
      CHECK(l.nu_error < 1e-10);
      CHECK(l.strain_residual < 1e-12);
      // K = 1/C00 and G = 1/C11: the bulk and shear compliances of Eq. hooke2.
      CHECK(std::abs(l.K * C(0, 0) - 1) < 1e-12);
      CHECK(std::abs(l.G * C(1, 1) - 1) < 1e-12);
    }
  }
  // The isotropic case: α = 0, K and G from E and ν only.
  auto const iso = elastic_from_fourier(grid(12, 5, mag, er::hooke_compliance(E0, 0.07, 0), rng));
  CHECK(std::abs(iso.alpha) < 1e-13);
  CHECK(std::abs(iso.nu - 0.07) < 1e-13);
}

TEST_CASE("analysis: an asymmetric compliance is fitted in full, R only sees its symmetric part",
          "[analysis][elastic]") {
  std::mt19937_64 rng(52);
  m2 C = er::hooke_compliance(E0, nu0, alpha0);
  double const skew = 0.04 * C(0, 0);
  C(0, 1) += skew;
  C(1, 0) -= skew;
  auto const probes = grid(16, 11.25, mag, C, rng);
  auto const l = elastic_from_least_squares(probes);
  CHECK((l.compliance - C).norm() < 1e-12 * C.norm());
  CHECK(std::abs(l.asymmetry - 2 * skew / (C(0, 0) + C(1, 1))) < 1e-12);
  CHECK(std::abs(l.E / E0 - 1) < 1e-12);
  CHECK(std::abs(l.nu - nu0) < 1e-12);
  CHECK(std::abs(l.alpha - alpha0) < 1e-12);
  CHECK(l.strain_residual < 1e-12);
  auto const f = elastic_from_fourier(probes);
  CHECK(std::abs(f.E / E0 - 1) < 1e-12);
  CHECK(std::abs(f.nu - nu0) < 1e-12);
  CHECK(std::abs(f.alpha - alpha0) < 1e-12);
  CHECK(f.R_residual < 1e-12);
  // The symmetric model misses the antisymmetric part: |skew|·|dσ| out of |C dσ|.
  CHECK(f.strain_residual > 0.01);
}

TEST_CASE("analysis: least-squares error bars of E, nu, alpha cover the truth at the stated rate",
          "[analysis][elastic]") {
  std::mt19937_64 rng(53);
  m2 const C = er::hooke_compliance(E0, nu0, alpha0);
  double const noise = 0.03 * mag * C(0, 0);  // 3 % of the volumetric strain, on both components
  int const reps = 4000;
  int in1[4] = {0, 0, 0, 0}, in2[4] = {0, 0, 0, 0};
  double fourier_scatter = 0, ls_scatter = 0, e_same = 0;
  for (int rep = 0; rep < reps; ++rep) {
    auto const probes = grid(36, 10 * polygrain::uniform01(rng), mag, C, rng, noise);
    auto const l = elastic_from_least_squares(probes);
    double const z[4] = {(l.E - E0) / l.E_error, (l.nu - nu0) / l.nu_error, (l.alpha - alpha0) / l.alpha_error,
                         l.asymmetry / l.asymmetry_error};
    for (int i = 0; i < 4; ++i) {
      in1[i] += std::abs(z[i]) <= 1;
      in2[i] += std::abs(z[i]) <= 2;
    }
    auto const f = elastic_from_fourier(probes);
    // On an equally spaced grid XᵀX = (N|dσ|²/2)·I, so tr C = (2/N) Σ R_k: both forms give the same E.
    e_same = std::max(e_same, std::abs(f.E / l.E - 1));
    fourier_scatter += (f.alpha - alpha0) * (f.alpha - alpha0);
    ls_scatter += (l.alpha - alpha0) * (l.alpha - alpha0);
  }
  // 34 degrees of freedom per row: Student-t coverage 0.676 (1σ) and 0.946 (2σ); binomial SD ≈ 0.007 and 0.004.
  for (int i = 0; i < 4; ++i) {
    double const c1 = double(in1[i]) / reps, c2 = double(in2[i]) / reps;
    CAPTURE(i, c1, c2);
    CHECK(c1 > 0.65);
    CHECK(c1 < 0.71);
    CHECK(c2 > 0.93);
    CHECK(c2 < 0.96);
  }
  CHECK(e_same < 1e-12);
  // α: the Fourier form uses only the projection R of dε^e on dσ, least squares both components, so it
  // scatters less (the Fourier form has no error bar of its own).
  double const rf = std::sqrt(fourier_scatter / reps), rl = std::sqrt(ls_scatter / reps);
  CAPTURE(rf, rl);
  CHECK(rl < rf);
  CHECK(rf < 2 * rl);
}

TEST_CASE("analysis: the Fourier form rejects irregular grids that least squares handles", "[analysis][elastic]") {
  std::mt19937_64 rng(54);
  m2 const C = er::hooke_compliance(E0, nu0, alpha0);
  // Irregular directions: Fourier refuses, least squares is exact.
  std::vector<probe> irregular;
  for (double t : {3.0, 17.0, 61.0, 100.0, 155.0, 230.0, 290.0}) irregular.push_back(make_probe(t, mag, C, rng));
  REQUIRE_THROWS_AS(elastic_from_fourier(irregular), polygrain::invalid_argument);
  auto const l = elastic_from_least_squares(irregular);
  CHECK(std::abs(l.E / E0 - 1) < 1e-12);
  CHECK(std::abs(l.nu - nu0) < 1e-12);
  CHECK(std::abs(l.alpha - alpha0) < 1e-12);
  // Half a circle is enough for the compliance (dσ and −dσ carry the same information).
  std::vector<probe> half;
  for (double t : {0.0, 30.0, 60.0, 90.0}) half.push_back(make_probe(t, mag, C, rng));
  CHECK(std::abs(elastic_from_least_squares(half).alpha - alpha0) < 1e-12);
  // N = 4 aliases cos4θ onto the mean (and sin2θ_k = 0 at 0°, 90°, ...): rejected.
  REQUIRE_THROWS_AS(elastic_from_fourier(grid(4, 0, mag, C, rng)), polygrain::invalid_argument);
  // A grid with one direction missing, or a duplicate, is not equally spaced.
  auto gap = grid(8, 0, mag, C, rng);
  gap.erase(gap.begin() + 3);
  REQUIRE_THROWS_AS(elastic_from_fourier(gap), polygrain::invalid_argument);
  auto dup = grid(8, 0, mag, C, rng);
  dup[5] = dup[4];
  REQUIRE_THROWS_AS(elastic_from_fourier(dup), polygrain::invalid_argument);
  // θ inconsistent with (dp, dq), or |dσ| with hypot(dp, dq).
  auto off = grid(8, 0, mag, C, rng);
  off[1].dp *= 1.01;  // the 45° probe
  REQUIRE_THROWS_AS(elastic_from_fourier(off), polygrain::invalid_argument);
  CHECK_NOTHROW(elastic_from_least_squares(off));
  auto bad_mag = grid(8, 0, mag, C, rng);
  bad_mag[1].magnitude = 0;
  REQUIRE_THROWS_AS(elastic_from_fourier(bad_mag), polygrain::invalid_argument);
  REQUIRE_THROWS_AS(elastic_from_least_squares(bad_mag), polygrain::invalid_argument);
  auto nan = grid(8, 0, mag, C, rng);
  nan[0].elastic.de = std::nan("");
  REQUIRE_THROWS_AS(elastic_from_least_squares(nan), polygrain::invalid_argument);
  // Least squares: too few probes, collinear increments, a non-positive compliance.
  REQUIRE_THROWS_AS(elastic_from_least_squares(std::vector<probe>(irregular.begin(), irregular.begin() + 2)),
                    polygrain::invalid_argument);
  std::vector<probe> line = {make_probe(20, mag, C, rng), make_probe(200, mag, C, rng), make_probe(20, 2e3, C, rng)};
  REQUIRE_THROWS_AS(elastic_from_least_squares(line), polygrain::numerical_error);
  REQUIRE_THROWS_AS(elastic_from_fourier(grid(8, 0, mag, -C, rng)), polygrain::numerical_error);
  REQUIRE_THROWS_AS(elastic_from_least_squares(grid(8, 0, mag, -C, rng)), polygrain::numerical_error);
  REQUIRE_THROWS_WITH(elastic_from_fourier(gap), Catch::Contains("equally spaced"));
}
