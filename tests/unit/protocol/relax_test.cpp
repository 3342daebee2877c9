// SPDX-License-Identifier: MIT
// relax(): the round-off floors of the criteria and the refusal of an unresolved state; prepare_state's stage count
// forgiving the round-off of change/stage in any scalar type.
#include <cmath>
#include <limits>

#include "catch.hpp"
#include "polygrain/boundary/stress_resolution.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/protocol/prepare_state.hpp"
#include "polygrain/protocol/relax.hpp"

namespace protocol = polygrain::protocol;

TEST_CASE("relax: the criteria's round-off floors scale with epsilon, the coordinates and the overlap depth",
          "[protocol]") {
  protocol::overlap_resolution_result<double> d;
  d.coordinate_magnitude = 10;
  d.length_scale = 1;
  d.depth = 5e-4;
  d.ratio = std::numeric_limits<double>::epsilon() * 10 / (2 * d.depth);
  auto const fd = protocol::relaxation_floors<double>::of(d);
  // Double: far below the defaults (1e-9, 1e-6, 1e-12).
  CHECK(fd.strain_drift == Approx(8 * 2.220446049250313e-15));
  CHECK(fd.unbalanced_force < 1e-9);
  CHECK(fd.kinetic_energy < 1e-20);
  protocol::overlap_resolution_result<float> f;
  f.coordinate_magnitude = 10;
  f.length_scale = 1;
  f.depth = 5e-4f;
  f.ratio = std::numeric_limits<float>::epsilon() * 10 / (2 * f.depth);
  auto const ff = protocol::relaxation_floors<float>::of(f);
  // Float: above them; a criterion there could never be met.
  CHECK(ff.strain_drift > 1e-9f);
  CHECK(ff.unbalanced_force > 1e-6f);
  CHECK(ff.kinetic_energy > 1e-12f);
  CHECK(ff.unbalanced_force == Approx(64 * f.ratio));
}

TEST_CASE("relax: stress_error_bound and require_resolved_stress name the reason", "[protocol]") {
  using Catch::Matchers::Contains;
  CHECK(polygrain::boundary::stress_error_bound(1e-3f, 1.0f, 10.0f) == Approx(8 * 1.1920929e-7 * 10 / 1e-3));
  CHECK(std::isinf(polygrain::boundary::stress_error_bound(0.0, 1.0, 10.0)));
  // X below ℓ counts as ℓ: a polygon of size ℓ spans ℓ wherever the origin is.
  CHECK(polygrain::boundary::stress_error_bound(1e-3, 1.0, 0.0) == polygrain::boundary::stress_error_bound(1e-3, 1.0, 1.0));
  REQUIRE_NOTHROW(polygrain::boundary::require_resolved_stress("t", 1e-3f, 1.0f, 1.0f, 6.6f));
  REQUIRE_THROWS_WITH(polygrain::boundary::require_resolved_stress("t", 1e-4f, 1.0f, 1.0f, 6.6f),
                      Contains("t: stress/kn") && Contains("below what float resolves"));
  REQUIRE_THROWS_AS(polygrain::boundary::require_resolved_stress("t", 1e-4, 0.0, 1.0, 6.6), polygrain::invalid_argument);
}

TEST_CASE("prepare_state: stage counts forgive the round-off of change/stage", "[protocol]") {
  CHECK(protocol::stage_count(10.0) == 10);
  CHECK(protocol::stage_count(10.0 * (1 + 4 * std::numeric_limits<double>::epsilon())) == 10);
  CHECK(protocol::stage_count(10.0f * (1 + 4 * std::numeric_limits<float>::epsilon())) == 10);
  CHECK(protocol::stage_count(10.001f) == 11);
  CHECK(protocol::stage_count(0.0) == 0);
  protocol::protocol_parameters<double> prm;
  prm.stage_fraction = 0.1;
  CHECK(protocol::preparation_stages(160e3, 0.0, prm) == 10);
  CHECK(protocol::preparation_stages(160e3, 80e3, prm) == 5 + 10);
}
