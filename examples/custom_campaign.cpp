// SPDX-License-Identifier: MIT
// custom_campaign: a campaign of a user's own, not a paper figure (docs/campaigns.md): a rougher, softer material
// (μ = 0.5, kn = 100 MPa) at p = 100 kPa, q/p = 0 and 0.3, probed in 8 directions, run on threads into a store
// (resumable: run it again and it only reads), then E, ν, α of each state from the Fourier sums.
//   custom_campaign [--fidelity smoke|quick] [--seed N] [--threads N] [--out DIR]
#include <cstdio>
#include <memory>
#include <vector>

#include "common/example_cli.hpp"
#include "polygrain/analysis/state_elasticity.hpp"
#include "polygrain/campaign/campaign.hpp"
#include "polygrain/campaign/campaign_results.hpp"
#include "polygrain/campaign/run_campaign.hpp"
#include "polygrain/geometry/sample.hpp"
#include "polygrain/geometry/voronoi_tessellation.hpp"
#include "polygrain/io/csv_writer.hpp"
#include "polygrain/protocol/lab_simulation.hpp"
#include "polygrain/protocol/probe_set.hpp"

namespace pc = polygrain::campaign;
namespace protocol = polygrain::protocol;

int run(int argc, char** argv) {
  auto const opt = examples::parse_options(argc, argv, "out/custom_campaign");
  int const side = opt.smoke() ? 5 : 10;

  // The material and the protocol: everything a task's result depends on, besides the states.
  protocol::protocol_parameters<double> prm;
  prm.material.mu = 0.5;
  prm.material.kn = 100e6;
  prm.alpha4 = opt.smoke() ? 20 : 100;
  prm.relaxation.window = 10;
  prm.relaxation.max_time = 2000;

  // The states, each with its probes.
  auto const directions = protocol::probe_directions<double>(opt.smoke() ? 6 : 8);
  std::vector<pc::campaign_state<double>> states{pc::state_at<double>("iso", 100e3, 0.0, directions, 500.0),
                                                 pc::state_at<double>("shear", 100e3, 0.3, directions, 500.0)};

  // The laboratory: any simulation with a stress contour; here the paper's, on a Voronoi sample.
  auto const sample = std::make_shared<polygrain::geometry::sample<double> const>(polygrain::geometry::build_sample(
      polygrain::geometry::voronoi_tessellation<double>(side, side, prm.material.ell, opt.seed)));
  pc::campaign<protocol::lab_simulation<double>> c(
      "custom_campaign " + std::to_string(side) + "x" + std::to_string(side) + " seed " + std::to_string(opt.seed),
      states, prm, [sample, prm] { return protocol::make_lab_simulation(*sample, prm); });

  // Run what the store lacks (all of it the first time), then read everything back.
  pc::campaign_store store(opt.out / "store");
  pc::campaign_options run_options;
  run_options.threads = opt.threads;
  pc::run_campaign(c, store, run_options);
  auto const results = pc::read_results(c, store);

  polygrain::io::csv_writer csv((opt.out / "elastic.csv").string(), {"state", "relaxed", "E_Pa", "nu", "alpha"});
  for (std::size_t k = 0; k < states.size(); ++k) {
    auto const& st = results.states[k];
    if (!st.relaxed()) {
      std::printf("%s: did not relax, not probed\n", states[k].label.c_str());
      continue;
    }
    auto const e = polygrain::analysis::elasticity_of(st.probes);  // Fourier sums, least squares if a probe failed
    std::printf("%s: E = %.4g MPa, nu = %.3f, alpha = %.3f%s%s\n", states[k].label.c_str(), e.E() / 1e6, e.nu(),
                e.alpha(), e.note.empty() ? "" : "; ", e.note.c_str());
    csv.row(states[k].label, 1, e.E(), e.nu(), e.alpha());
  }
  return 0;
}

int main(int argc, char** argv) { return examples::main_reporting_errors("custom_campaign", argc, argv, run); }
