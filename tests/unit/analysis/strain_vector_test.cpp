// SPDX-License-Identifier: MIT
// strain_vector: (de, dγ) = (−(dε11+dε22), −(dε11−dε22)) from a lab-frame tensor, de > 0 for compaction.
#include <cmath>

#include "catch.hpp"
#include "polygrain/analysis/strain_vector.hpp"

using sv = polygrain::analysis::strain_vector<double>;

TEST_CASE("analysis: strain vector signs and components", "[analysis]") {
  Eigen::Matrix2d e;
  // Isotropic compaction: both axes shorten, de > 0, dγ = 0.
  e << -1e-3, 0, 0, -1e-3;
  auto const iso = sv::from_tensor(e);
  CHECK(iso.de == Approx(2e-3));
  CHECK(iso.dgamma == 0);
  // Axial shortening with lateral bulging at constant area: de = 0, dγ > 0.
  e << -1e-3, 0, 0, 1e-3;
  auto const shear = sv::from_tensor(e);
  CHECK(shear.de == 0);
  CHECK(shear.dgamma == Approx(2e-3));
  // A general tensor: the lab components, not the sorted eigenvalues, and the coaxiality check d12.
  e << 2e-3, 4e-4, 6e-4, -5e-3;
  auto const g = sv::from_tensor(e);
  CHECK(g.de == Approx(-(2e-3 - 5e-3)));
  CHECK(g.dgamma == Approx(-(2e-3 + 5e-3)));
  CHECK(g.d12 == Approx(5e-4));
  CHECK(g.magnitude() == Approx(std::hypot(3e-3, 7e-3)));
  auto const p = sv::from_principal(2e-3, -5e-3);
  CHECK(p.de == g.de);
  CHECK(p.dgamma == g.dgamma);
  CHECK(p.d12 == 0);
}
