// SPDX-License-Identifier: MIT
// The fidelity presets of the virtual-laboratory examples (docs/design.md "Fidelity presets"): the same code path
// at every fidelity; only the sample size, the loading time α4, the number of probe directions, the q/p grid and
// the relaxation limits differ. Every example writes the preset it ran into its summary.json (lab_preset::write).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "common/example_cli.hpp"
#include "polygrain/geometry/sample.hpp"
#include "polygrain/geometry/voronoi_tessellation.hpp"
#include "polygrain/io/json_writer.hpp"
#include "polygrain/protocol/protocol_parameters.hpp"

namespace examples {

/// The loading time of the full preset: the α4 ladder of rate_check at 20×20 (docs/reproduction.md "Presets").
inline constexpr double full_alpha4 = 200;

/// The probe directions of the studies that measure a few states in many settings (rate_check at full, size_study,
/// tradeoffs at full): a third of the full preset's 36. What 12 changes against 36 is measured at 10×10 and at 20×20
/// (docs/tradeoffs.md): φ, ψ by ≤ 0.7°, h by ≤ 1.7 %.
inline constexpr std::size_t study_directions = 12;

struct lab_preset {
  std::string fidelity;
  int lattice = 10;                   ///< the sample is lattice × lattice Voronoi polygons
  std::size_t directions = 16;        ///< probe directions θ_k = k·360°/N
  double magnitude = 1e3;             ///< |dσ|, Pa (docs/model.md §4: 1 kPa)
  double pressure = 160e3;            ///< p of the main states, Pa
  std::vector<double> q_over_p;       ///< the state grid of Figs. 5–11, 13, 14
  polygrain::protocol::protocol_parameters<double> protocol;
  unsigned long long seed = 1;

  /// The sample of this preset (ℓ = protocol.material.ell).
  polygrain::geometry::sample<double> sample() const {
    return polygrain::geometry::build_sample(
        polygrain::geometry::voronoi_tessellation<double>(lattice, lattice, protocol.material.ell, seed));
  }

  /// The preset's numbers as members of an open JSON object.
  void write(polygrain::io::json_writer& j) const {
    j.member("fidelity", fidelity)
        .member("lattice", lattice)
        .member("polygons", lattice * lattice)
        .member("seed", seed)
        .member("directions", static_cast<unsigned long long>(directions))
        .member("dsigma_Pa", magnitude)
        .member("p_Pa", pressure)
        .member("alpha4", protocol.alpha4)
        .member("dt_ts", protocol.dt)
        .member("gamma_b_ts", protocol.gamma_b)
        .member("stage_fraction", protocol.stage_fraction)
        .member("relax_window_ts", protocol.relaxation.window)
        .member("relax_max_ts", protocol.relaxation.max_time)
        .member("relax_strain_drift", protocol.relaxation.strain_drift)
        .member("relax_unbalanced_force", protocol.relaxation.unbalanced_force)
        .member("relax_kinetic_energy", protocol.relaxation.kinetic_energy)
        .member("integrator", "velocity_verlet")
        .member("t_s_s", protocol.t_s());
  }
};

/// smoke: 5×5, α4 = 20, 6 directions (the Fourier sums need ≥ 5), 2 states (seconds: ctest). quick: 10×10, α4 = 100, 12 directions, q/p = 0 …
/// 0.7 (minutes: the README's main job; α4 from rate_check, docs/protocol.md). full: the paper's sample, directions
/// and grid (20×20, 36 directions) with quick's relaxation limits and the α4 that rate_check supports at 20×20
/// (hours on 2 cores; docs/reproduction.md "Presets"). paper: full with the paper's α4 = 10⁴ and relaxation limits
/// scaled with it (days: clusters).
inline lab_preset make_lab_preset(example_options const& opt) {
  lab_preset p;
  p.fidelity = opt.fidelity;
  p.seed = opt.seed;
  if (opt.smoke()) {
    p.lattice = 5;
    p.directions = 6;
    p.q_over_p = {0.0, 0.4};
    p.protocol.alpha4 = 20;
    p.protocol.stage_fraction = 0.25;
    p.protocol.relaxation.window = 10;
    p.protocol.relaxation.max_time = 200;
  } else if (opt.paper_scale()) {
    p.lattice = 20;
    p.directions = 36;
    p.q_over_p = {0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7};
    if (opt.paper()) {
      p.protocol.alpha4 = 1e4;
      p.protocol.relaxation.window = 100;
      p.protocol.relaxation.max_time = 1e5;
    } else {
      p.protocol.alpha4 = full_alpha4;
      p.protocol.relaxation.window = 20;
      p.protocol.relaxation.max_time = 2000;
    }
  } else {
    p.lattice = 10;
    p.directions = 12;
    p.q_over_p = {0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7};
    p.protocol.alpha4 = 100;
    p.protocol.relaxation.window = 20;
    p.protocol.relaxation.max_time = 2000;
  }
  if (opt.lattice > 0) p.lattice = opt.lattice;
  return p;
}

}  // namespace examples
