// SPDX-License-Identifier: MIT
// plastic_response: φ, ψ, h from plastic envelopes synthesised by the truncated-cosine model of §1.12 — the fit
// is exact, the argmaxes are within their grid errors, κ1/κ2 collapse, error bars cover the truth, ψ's range.
#include "polygrain/analysis/plastic_response.hpp"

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

using polygrain::analysis::plastic_from_envelope;
using probe = polygrain::analysis::probe_response<double>;
using sv = polygrain::analysis::strain_vector<double>;

double const pi = 3.14159265358979323846, rad = pi / 180;

double gaussian(std::mt19937_64& rng) {  // Box–Muller on the library's portable uniform01
  double const u1 = 1 - polygrain::uniform01(rng), u2 = polygrain::uniform01(rng);
  return std::sqrt(-2 * std::log(u1)) * std::cos(2 * pi * u2);
}

double wrap180(double d) {
  d = std::fmod(d, 360.0);
  if (d > 180) d -= 360;
  if (d <= -180) d += 360;
  return d;
}

// dε^p = (|dσ|/h)⟨cos(θ − φ)⟩ψ̂ (+ Gaussian noise of SD `noise` per component), with an elastic part on top.
probe make_probe(double theta, double mag, double phi, double psi, double h, std::mt19937_64& rng, double noise = 0) {
  auto const inc = polygrain::protocol::stress_increment<double>::from_direction(theta, mag);
  double const c = std::max(std::cos((theta - phi) * rad), 0.0) * mag / h;
  sv const plastic{c * std::cos(psi * rad) + noise * gaussian(rng), c * std::sin(psi * rad) + noise * gaussian(rng), 0};
  sv const total{plastic.de + 8e-6 * std::cos(theta * rad), plastic.dgamma + 5e-6 * std::sin(theta * rad), 0};
  return probe::from_strains(theta, inc.dp, inc.dq, total, plastic);
}

std::vector<probe> grid(std::size_t n, double start, double phi, double psi, double h, std::mt19937_64& rng,
                        double noise = 0) {
  std::vector<probe> v;
  for (std::size_t k = 0; k < n; ++k)
    v.push_back(make_probe(start + 360.0 * double(k) / double(n), 1e3, phi, psi, h, rng, noise));
  return v;
}

double const phi0 = 87.2, psi0 = 76.7, h0 = 4.0e10;

}  // namespace

TEST_CASE("analysis: truncated-cosine fit recovers phi = 87.2, psi = 76.7 and h, argmaxes within grid error",
          "[analysis][plastic]") {
  std::mt19937_64 rng(61);
  for (std::size_t n : {16u, 36u}) {
    for (double start : {0.0, 4.1, -100.0}) {
      auto probes = grid(n, start, phi0, psi0, h0, rng);
      std::reverse(probes.begin(), probes.end());
      CAPTURE(n, start);
      auto const r = plastic_from_envelope(probes);
      double const step = 360.0 / double(n);
      CHECK(r.directions == n);
      // The fit: exact data, exact answer.
      CHECK(std::abs(r.fit.phi - phi0) < 1e-8);
      CHECK(std::abs(r.fit.psi - psi0) < 1e-8);
      CHECK(std::abs(r.fit.h / h0 - 1) < 1e-8);
      CHECK(r.fit_residual < 1e-12);
      CHECK(r.fit.phi_error < 1e-8);
      CHECK(r.fit_iterations < 30);
      // Raw argmax: the nearest grid direction; ψ is exact there, h = h0/cos(φ_raw − φ).
      CHECK(std::abs(r.raw.phi - phi0) <= step / 2);
      CHECK(std::abs(r.raw.psi - psi0) < 1e-12);
      CHECK(std::abs(r.raw.h / (h0 / std::cos((r.raw.phi - phi0) * rad)) - 1) < 1e-12);
      CHECK(std::isnan(r.raw.phi_error));
      // Parabolic argmax: closer than the raw one, and a better h.
      CHECK(std::abs(r.interpolated.phi - phi0) < std::abs(r.raw.phi - phi0));
      CHECK(std::abs(r.interpolated.h - h0) < std::abs(r.raw.h - h0));
      CHECK(std::abs(r.interpolated.psi - psi0) < 1e-12);
      // κ1 = ⟨cos(θ − φ)⟩ and κ2 = 0 on the model; the collapse variable θ − φ in (−180, 180].
      REQUIRE(r.kappa1.size() == n);
      for (std::size_t k = 0; k < n; ++k) {
        double const t = wrap180(probes[k].theta_degrees - phi0);
        CHECK(std::abs(r.theta_minus_phi[k] - t) < 1e-8);
        CHECK(r.theta_minus_phi[k] > -180);
        CHECK(r.theta_minus_phi[k] <= 180);
        CHECK(std::abs(r.kappa1[k] - std::max(std::cos(t * rad), 0.0)) < 1e-10);
        CHECK(std::abs(r.kappa2[k]) < 1e-10);
      }
      CHECK(r.kappa1_rms_misfit < 1e-10);
      CHECK(r.kappa2_rms < 1e-10);
    }
  }
}

TEST_CASE("analysis: plastic extraction mixes probes of different |dsigma| and irregular grids",
          "[analysis][plastic]") {
  std::mt19937_64 rng(62);
  std::vector<probe> probes;
  for (double t : {5.0, 33.0, 70.0, 81.0, 99.0, 140.0, 200.0, 260.0, 300.0, 340.0})
    probes.push_back(make_probe(t, 500 + 10 * t, phi0, psi0, h0, rng));
  auto const r = plastic_from_envelope(probes);
  CHECK(std::abs(r.fit.phi - phi0) < 1e-8);
  CHECK(std::abs(r.fit.psi - psi0) < 1e-8);
  CHECK(std::abs(r.fit.h / h0 - 1) < 1e-8);
  CHECK(r.raw.phi == 81.0);
  CHECK(std::abs(r.interpolated.phi - phi0) < std::abs(r.raw.phi - phi0));
  CHECK(r.kappa2_rms < 1e-10);
}

TEST_CASE("analysis: psi = atan2(dgamma, de) from -180 exclusive to 180 inclusive, phi from 0 to 360, across the wrap",
          "[analysis][plastic]") {
  std::mt19937_64 rng(63);
  for (double psi : {180.0, 179.6, -179.6, -90.0, 0.0, -3.0, 120.0}) {
    for (double phi : {0.4, 359.3, 185.0, 87.2}) {
      CAPTURE(psi, phi);
      auto const r = plastic_from_envelope(grid(36, 1.0, phi, psi, h0, rng));
      for (auto const* e : {&r.raw, &r.interpolated, &r.fit}) {
        CHECK(e->psi > -180);
        CHECK(e->psi <= 180);
        CHECK(e->phi >= 0);
        CHECK(e->phi < 360);
      }
      CHECK(std::abs(wrap180(r.fit.psi - psi)) < 1e-8);
      CHECK(std::abs(wrap180(r.fit.phi - phi)) < 1e-8);
      CHECK(std::abs(wrap180(r.raw.psi - psi)) < 1e-10);
      CHECK(std::abs(wrap180(r.raw.phi - phi)) <= 5);
      CHECK(std::abs(wrap180(r.interpolated.phi - phi)) < std::abs(wrap180(r.raw.phi - phi)));
    }
  }
  // Flow exactly along −de with dγ^p = −0: ψ = +180, not −180.
  std::vector<probe> probes = grid(8, 0, 0, 180, h0, rng);
  for (auto& p : probes) p.plastic.dgamma = -0.0;
  auto const r = plastic_from_envelope(probes);
  CHECK(r.raw.psi == 180);
  CHECK(r.fit.psi == Approx(180));
  CHECK(std::abs(wrap180(r.fit.phi)) < 1e-8);
}

TEST_CASE("analysis: truncated-cosine fit error bars cover the truth on noisy envelopes", "[analysis][plastic]") {
  std::mt19937_64 rng(64);
  double const noise = 0.03 * 1e3 / h0;  // 3 % of the largest |dε^p|, per component
  int const reps = 2000;
  int in1[3] = {0, 0, 0}, in2[3] = {0, 0, 0};
  double raw2 = 0, int2 = 0, fit2 = 0;
  for (int rep = 0; rep < reps; ++rep) {
    auto const r = plastic_from_envelope(grid(36, 10 * polygrain::uniform01(rng), phi0, psi0, h0, rng, noise));
    double const z[3] = {wrap180(r.fit.phi - phi0) / r.fit.phi_error, wrap180(r.fit.psi - psi0) / r.fit.psi_error,
                         (r.fit.h - h0) / r.fit.h_error};
    for (int i = 0; i < 3; ++i) {
      in1[i] += std::abs(z[i]) <= 1;
      in2[i] += std::abs(z[i]) <= 2;
    }
    raw2 += wrap180(r.raw.phi - phi0) * wrap180(r.raw.phi - phi0);
    int2 += wrap180(r.interpolated.phi - phi0) * wrap180(r.interpolated.phi - phi0);
    fit2 += wrap180(r.fit.phi - phi0) * wrap180(r.fit.phi - phi0);
  }
  // 69 degrees of freedom: nominal 0.683 / 0.954; binomial SD ≈ 0.010 / 0.005.
  for (int i = 0; i < 3; ++i) {
    double const c1 = double(in1[i]) / reps, c2 = double(in2[i]) / reps;
    CAPTURE(i, c1, c2);
    CHECK(c1 > 0.64);
    CHECK(c1 < 0.73);
    CHECK(c2 > 0.93);
    CHECK(c2 < 0.975);
  }
  // RMS error of φ: the fit beats the interpolated argmax, which beats the raw one.
  double const e_raw = std::sqrt(raw2 / reps), e_int = std::sqrt(int2 / reps), e_fit = std::sqrt(fit2 / reps);
  CAPTURE(e_raw, e_int, e_fit);
  CHECK(e_fit < e_int);
  CHECK(e_int < e_raw);
}

TEST_CASE("analysis: plastic extraction rejects too few, duplicate, non-finite or zero probes", "[analysis][plastic]") {
  std::mt19937_64 rng(65);
  auto probes = grid(8, 0, phi0, psi0, h0, rng);
  REQUIRE_THROWS_AS(plastic_from_envelope(std::vector<probe>(probes.begin(), probes.begin() + 2)),
                    polygrain::invalid_argument);
  auto dup = probes;
  dup[3].theta_degrees = dup[2].theta_degrees + 360;  // the same direction
  REQUIRE_THROWS_AS(plastic_from_envelope(dup), polygrain::invalid_argument);
  REQUIRE_THROWS_WITH(plastic_from_envelope(dup), Catch::Contains("same direction"));
  auto nan = probes;
  nan[1].plastic.dgamma = std::nan("");
  REQUIRE_THROWS_AS(plastic_from_envelope(nan), polygrain::invalid_argument);
  auto zero_mag = probes;
  zero_mag[4].magnitude = 0;
  REQUIRE_THROWS_AS(plastic_from_envelope(zero_mag), polygrain::invalid_argument);
  auto none = probes;
  for (auto& p : none) p.plastic = sv{};
  REQUIRE_THROWS_AS(plastic_from_envelope(none), polygrain::numerical_error);
}
