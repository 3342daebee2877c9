// SPDX-License-Identifier: MIT
// analysis::elasticity_of and flow_rule_of, the per-state analysis of a campaign: on synthetic probes made from a known
// Hooke compliance C(E, ν, α) and a known truncated-cosine flow rule (φ, ψ, h), both are recovered; a failed probe
// (NaN strains) is left out with a note and the Fourier sums give way to least squares; an unconverged probe is
// counted and kept; no probes gives no numbers and no exception.
#include <cmath>
#include <limits>
#include <vector>

#include "catch.hpp"
#include "polygrain/analysis/state_elasticity.hpp"
#include "polygrain/analysis/state_flow_rule.hpp"
#include "polygrain/protocol/probe_result.hpp"
#include "polygrain/protocol/probe_set.hpp"

namespace {

using polygrain::analysis::elastic_response;
using polygrain::protocol::probe_result;

double const E0 = 250e6, nu0 = 0.12, alpha0 = -0.05, phi0 = 87.0, psi0 = 70.0, h0 = 4e9, magnitude = 1e3;

std::vector<probe_result<double>> synthetic_probes(std::size_t n) {
  std::vector<probe_result<double>> out;
  auto const C = elastic_response<double>::hooke_compliance(E0, nu0, alpha0);
  double const rad = std::acos(-1.0) / 180;
  for (double theta : polygrain::protocol::probe_directions<double>(n)) {
    probe_result<double> r;
    r.theta = theta;
    r.dsigma = polygrain::protocol::stress_increment<double>::from_direction(theta, magnitude);
    Eigen::Vector2d const e = C * Eigen::Vector2d(r.dsigma.dp, r.dsigma.dq);
    double const k = magnitude / h0 * std::max(0.0, std::cos((theta - phi0) * rad));
    r.elastic = {e(0), e(1), 0};
    r.plastic = {k * std::cos(psi0 * rad), k * std::sin(psi0 * rad), 0};
    r.total = {r.elastic.de + r.plastic.de, r.elastic.dgamma + r.plastic.dgamma, 0};
    r.loaded_relaxation.converged = r.unloaded_relaxation.converged = true;
    out.push_back(r);
  }
  return out;
}

}  // namespace

TEST_CASE("analysis: elasticity_of and flow_rule_of recover E, nu, alpha and phi, psi, h of synthetic probes",
          "[analysis][campaign]") {
  auto const probes = synthetic_probes(12);
  auto const e = polygrain::analysis::elasticity_of(probes);
  REQUIRE(e.has_elastic);
  CHECK(e.fourier_ok);
  CHECK(e.note.empty());
  CHECK(e.E() == Approx(E0).epsilon(1e-12));
  CHECK(e.nu() == Approx(nu0).epsilon(1e-12));
  CHECK(e.alpha() == Approx(alpha0).epsilon(1e-12));
  CHECK(e.least_squares.E == Approx(E0).epsilon(1e-9));
  auto const f = polygrain::analysis::flow_rule_of(probes);
  REQUIRE(f.analysed);
  CHECK(f.loading_ok);
  CHECK(f.plastic.fit.phi == Approx(phi0).margin(1e-6));
  CHECK(f.plastic.fit.psi == Approx(psi0).margin(1e-6));
  CHECK(f.plastic.fit.h == Approx(h0).epsilon(1e-6));
  CHECK(f.theta.size() == 12);
  CHECK(f.lobe_ratio < 0.1);  // one lobe: the dq < 0 half sees only the lobe's edge
}

TEST_CASE("analysis: a failed probe is left out with a note; an unconverged one is counted and kept",
          "[analysis][campaign]") {
  auto probes = synthetic_probes(12);
  probes[3].loaded.setConstant(std::numeric_limits<double>::quiet_NaN());
  probes[3].total = probes[3].plastic = probes[3].elastic =
      polygrain::analysis::strain_vector<double>::from_tensor(probes[3].loaded);
  probes[3].loaded_relaxation.converged = probes[3].unloaded_relaxation.converged = false;  // as a real failed probe
  probes[5].unloaded_relaxation.converged = false;
  auto const e = polygrain::analysis::elasticity_of(probes);
  CHECK(e.probes == 12);
  CHECK(e.probes_failed == 1);
  CHECK(e.probes_unconverged == 2);  // the failed one never converged either
  CHECK_FALSE(e.fourier_ok);
  REQUIRE(e.has_elastic);
  CHECK(e.E() == Approx(E0).epsilon(1e-9));  // least squares over the other 11
  CHECK_THAT(e.note, Catch::Contains("1 probe(s) failed") && Catch::Contains("2 probe relaxation(s) hit the cap"));
  auto const f = polygrain::analysis::flow_rule_of(probes);
  CHECK(f.probes_failed == 1);
  CHECK(f.probes_unconverged == 1);
  CHECK(f.theta.size() == 11);
  CHECK(f.analysed);
  CHECK_THAT(f.note, Catch::Contains("1 of 12 probes failed"));
}

TEST_CASE("analysis: no probes gives no numbers and no exception", "[analysis][campaign]") {
  std::vector<probe_result<double>> none;
  auto const e = polygrain::analysis::elasticity_of(none);
  CHECK_FALSE(e.has_elastic);
  CHECK(std::isnan(e.E()));
  auto const f = polygrain::analysis::flow_rule_of(none);
  CHECK_FALSE(f.analysed);
  CHECK(f.note == "not probed");
}
