// SPDX-License-Identifier: MIT
// Homogeneity in |dσ| of the Bardet probe (docs/model.md §5.3): on a prepared 8×8 sample (seed 1, α4 = 20) at the
// Fig. 3 state (p, q) = (160, 40) kPa, probes at θ = 0°, 90°, 270° with |dσ| = 0.25, 0.5, 1, 2, 4 kPa.
//   * dε(θ)/|dσ| is independent of |dσ| (degree-1 homogeneity of the total strain);
//   * dε^p(θ)/|dσ|, i.e. 1/h(|dσ|), is NOT exactly independent of |dσ| on the axial-loading side: it grows slowly
//     and monotonically with |dσ|, so h decreases by a few per cent over the 16-fold range. The test asserts that
//     measured trend (within bounds), and the log-log slope of |dε^p| against |dσ| near 1, which a quadratic
//     plastic strain (slope 2) or one independent of |dσ| (slope 0) would fail.
// The bounds come from the measurement noted beside each check, with the margin stated there. One test case: the
// preparation is shared. Cost: ~11 s of one core in Release (15 probes of ~20k steps, preparation ~4·10⁴ steps).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "catch.hpp"
#include "polygrain/geometry/sample.hpp"
#include "polygrain/geometry/voronoi_tessellation.hpp"
#include "polygrain/protocol/lab_simulation.hpp"
#include "polygrain/protocol/prepare_state.hpp"
#include "polygrain/protocol/probe.hpp"

namespace protocol = polygrain::protocol;

TEST_CASE("homogeneity: total and plastic strain of Bardet probes against |dsigma| at (160, 40) kPa, 8x8",
          "[protocol][homogeneity]") {
  protocol::protocol_parameters<double> prm;
  prm.alpha4 = 20;
  prm.relaxation.window = 10;
  prm.relaxation.max_time = 500;
  auto const smp = polygrain::geometry::build_sample(polygrain::geometry::voronoi_tessellation<double>(8, 8, 1e-3, 1));
  auto sim = protocol::make_lab_simulation(smp, prm);
  auto const report = protocol::prepare_state(sim, 160e3, 40e3, prm);
  REQUIRE(report.relaxation.converged);
  protocol::reference_stress<double> const ref{200e3, 120e3};

  std::vector<double> const magnitudes{250, 500, 1e3, 2e3, 4e3};
  std::size_t const mid = 2;  // 1 kPa: the reference of the ratios
  for (double theta : {0.0, 90.0, 270.0}) {
    CAPTURE(theta);
    std::vector<protocol::probe_result<double>> pr;
    for (double m : magnitudes) {
      pr.push_back(protocol::bardet_probe(sim, ref, theta, m, prm));
      REQUIRE(pr.back().converged());
    }
    // Per unit |dσ|, as (de, dγ) vectors.
    auto per = [&](std::size_t k, bool plastic) -> polygrain::vec2<double> {
      auto const& v = plastic ? pr[k].plastic : pr[k].total;
      return polygrain::vec2<double>(v.de, v.dgamma) / magnitudes[k];
    };
    double total_dev = 0, plastic_dev = 0;  // max over |dσ| of |y(|dσ|) − y(1 kPa)| / |y(1 kPa)|
    for (std::size_t k = 0; k < magnitudes.size(); ++k) {
      total_dev = std::max(total_dev, (per(k, false) - per(mid, false)).norm() / per(mid, false).norm());
      plastic_dev = std::max(plastic_dev, (per(k, true) - per(mid, true)).norm() / per(mid, true).norm());
      std::printf("homogeneity: theta %3.0f |dsigma| %4.0f Pa: |de|/|ds| %.6e, |de_p|/|ds| %.6e, h %.5g Pa\n", theta,
                  magnitudes[k], per(k, false).norm(), per(k, true).norm(), 1 / per(k, true).norm());
    }
    double const plastic_share = per(mid, true).norm() / per(mid, false).norm();
    double const slope = std::log(per(4, true).norm() * magnitudes[4] / (per(0, true).norm() * magnitudes[0])) /
                         std::log(magnitudes[4] / magnitudes[0]);
    std::printf(
        "homogeneity: theta %3.0f: total deviation %.4f, plastic deviation %.4f, plastic share %.4f, "
        "log-log slope of |de_p| %.4f\n",
        theta, total_dev, plastic_dev, plastic_share, slope);

    // Total strain: measured max deviation from the 1 kPa value 0.0020 (θ = 0°), 0.0081 (90°), 0.0005 (270°);
    // required < 0.02 (a margin of 2.5 over the worst). |dε|/|dσ| rises by 1.5 % from 0.25 to 4 kPa at 90°.
    CHECK(total_dev < 0.02);

    if (theta == 90.0) {
      // Axial loading, the yield side (plastic share of dε measured 0.236). Measured |dε^p|/|dσ| = 3.353, 3.392,
      // 3.465, 3.531, 3.564 ·10⁻⁹/Pa: monotonically increasing, +6.3 % from 0.25 to 4 kPa (h from 298 to 281 MPa),
      // log-log slope 1.022. Required: monotonic (h decreasing), a total increase in (0 %, 15 %], slope in
      // [1.0, 1.06], and every point within 8 % of the 1 kPa value (measured max 0.0327, as vectors).
      CHECK(plastic_share > 0.1);
      for (std::size_t k = 1; k < magnitudes.size(); ++k) CHECK(per(k, true).norm() > per(k - 1, true).norm());
      double const rise = per(4, true).norm() / per(0, true).norm() - 1;
      CHECK(rise > 0);
      CHECK(rise <= 0.15);
      CHECK(slope >= 1.0);
      CHECK(slope <= 1.06);
      CHECK(plastic_dev < 0.08);
    } else {
      // θ = 0° (isotropic compression) and 270° (lateral loading) are nearly elastic here: measured plastic
      // shares 0.013 and 0.0014, i.e. |dε^p| of 2·10⁻⁸ … 3·10⁻⁷, a few times the relaxation's drift tolerance (10⁻⁹)
      // at 0.25 kPa. Their |dε^p|/|dσ| scatters by up to 15 % (0°: 9.26 … 10.65 ·10⁻¹¹/Pa, not monotonic) and
      // 5 % (270°); as vectors, the max deviation from the 1 kPa value is 0.155 (0°) and 0.065 (270°), log-log
      // slopes 1.042 and 0.980. Required: plastic share < 0.03, log-log slope in [0.9, 1.15] (still excludes 0
      // and 2), and every point within 30 % of the 1 kPa value (a margin of 2 over 0.155).
      CHECK(plastic_share < 0.03);
      CHECK(slope >= 0.9);
      CHECK(slope <= 1.15);
      CHECK(plastic_dev < 0.3);
    }
  }
}
