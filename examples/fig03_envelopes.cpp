// SPDX-License-Identifier: MIT
// Fig. 3 of the paper: load–unload probes from the state σ1 = 200 kPa, σ3 = 120 kPa (p = 160, q = 40 kPa) in N
// directions: the stress paths, the strain paths, the total envelope dε(θ) and the plastic envelope dε^p(θ), with
// the yield direction φ, the flow direction ψ and the plastic modulus h (docs/model.md §2 Fig. 3, §1.10, §1.12).
// Bardet probes give dε and dε^p; Calvetti (μ = ∞) probes give dε^ns, the check of reversal plasticity.
// Writes envelopes_p160_q40.csv, paths_p160_q40.csv, summary.json; examples/figures/fig03_envelopes.gp draws it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <vector>

#include "common/comparison.hpp"
#include "common/example_cli.hpp"
#include "common/lab_presets.hpp"
#include "polygrain/analysis/boundary_stress.hpp"
#include "polygrain/analysis/elastic_response.hpp"
#include "polygrain/analysis/plastic_response.hpp"
#include "polygrain/io/csv_writer.hpp"
#include "polygrain/io/json_writer.hpp"
#include "polygrain/io/progress_meter.hpp"
#include "polygrain/protocol/lab_simulation.hpp"
#include "polygrain/protocol/parallel_for.hpp"
#include "polygrain/protocol/prepare_state.hpp"
#include "polygrain/protocol/probe.hpp"
#include "polygrain/protocol/probe_set.hpp"

namespace protocol = polygrain::protocol;
namespace analysis = polygrain::analysis;

static int run_example(int argc, char** argv) {
  auto const opt = examples::parse_options(argc, argv, "out/fig03_envelopes", examples::lattice_option::accepted);
  auto const preset = examples::make_lab_preset(opt);
  auto const& prm = preset.protocol;
  double const sigma1 = 200e3, sigma3 = 120e3, p = (sigma1 + sigma3) / 2, q = (sigma1 - sigma3) / 2;

  // 1. The reference state.
  auto sim = protocol::make_lab_simulation(preset.sample(), prm);
  polygrain::io::progress_meter prep("fig03: preparing (200, 120) kPa, ramps",
                                     double(protocol::preparation_stages(p, q, prm)));
  auto const report = protocol::prepare_state(sim, p, q, prm, &prep);
  prep.finish();
  auto const& load = sim.boundary().load();
  auto const sigma = analysis::boundary_stress(load.points, load.forces, load.area);
  protocol::reference_stress<double> const ref{sigma1, sigma3};

  // 2. Bardet probes (with their strain paths) and Calvetti probes, on clones in parallel.
  auto const thetas = protocol::probe_directions<double>(preset.directions);
  std::size_t const n = thetas.size();
  std::vector<protocol::probe_result<double>> bardet(n), calvetti(n);
  std::vector<protocol::probe_trace<double>> traces(n);
  polygrain::io::progress_meter probes("fig03: probes", double(2 * n));
  protocol::parallel_for(2 * n, opt.threads, [&](std::size_t k) {
    if (k < n) {
      traces[k].interval = prm.alpha4 / 10;
      bardet[k] = protocol::bardet_probe(sim, ref, thetas[k], preset.magnitude, prm, &traces[k]);
    } else {
      calvetti[k - n] = protocol::calvetti_probe(sim, ref, thetas[k - n], preset.magnitude, prm);
    }
    probes.add(1);
  });
  probes.finish();

  // 3. Analysis: the envelopes, φ, ψ, h (the truncated-cosine fit is the main number), E, ν, α.
  std::vector<analysis::probe_response<double>> responses, calvetti_responses;
  bool all_converged = report.all_relaxed;
  for (std::size_t k = 0; k < n; ++k) {
    responses.push_back(protocol::response_of(bardet[k]));
    calvetti_responses.push_back(protocol::response_of(bardet[k], calvetti[k]));
    all_converged = all_converged && bardet[k].converged() && calvetti[k].converged();
  }
  auto const plastic = analysis::plastic_from_envelope(responses);
  auto const plastic_calvetti = analysis::plastic_from_envelope(calvetti_responses);
  auto const elastic = analysis::elastic_from_fourier(responses);
  double worst_reversal = 0;  // max over θ of |dε^e(Bardet) − dε^ns| / |dε^ns|
  for (std::size_t k = 0; k < n; ++k) {
    double const d = std::hypot(bardet[k].elastic.de - calvetti[k].elastic.de,
                                bardet[k].elastic.dgamma - calvetti[k].elastic.dgamma);
    worst_reversal = std::max(worst_reversal, d / calvetti[k].elastic.magnitude());
  }

  {
    polygrain::io::csv_writer csv((opt.out / "envelopes_p160_q40.csv").string(),
                                  {"theta", "dp", "dq", "de", "dgamma", "de_p", "dgamma_p", "de_e", "dgamma_e",
                                   "de_ns", "dgamma_ns", "deps12", "converged"});
    for (std::size_t k = 0; k < n; ++k) {
      auto const& b = bardet[k];
      csv.row(b.theta, b.dsigma.dp, b.dsigma.dq, b.total.de, b.total.dgamma, b.plastic.de, b.plastic.dgamma,
              b.elastic.de, b.elastic.dgamma, calvetti[k].elastic.de, calvetti[k].elastic.dgamma, b.total.d12,
              int(b.converged() && calvetti[k].converged()));
    }
    polygrain::io::csv_writer paths((opt.out / "paths_p160_q40.csv").string(),
                                    {"theta", "phase", "time_ts", "dp", "dq", "de", "dgamma"});
    for (std::size_t k = 0; k < n; ++k) {
      for (auto const& pt : traces[k].points)
        paths.row(thetas[k], pt.phase, pt.time, pt.stress.p() - p, pt.stress.q() - q, pt.strain.de,
                  pt.strain.dgamma);
      paths.blank_line();
    }
  }

  // 4. The summary, with the paper's numbers (docs/model.md §3: φ 87.2° ± 8°, ψ 76.7° ± 10°; errata 23: the paper's
  // own fit at q/p = 0.25 gives φ = 93.7°, ψ = 68.1°).
  bool const finite = std::isfinite(plastic.fit.phi) && std::isfinite(plastic.fit.psi) &&
                      std::isfinite(plastic.fit.h) && std::isfinite(elastic.E);
  std::ofstream js(opt.out / "summary.json");
  polygrain::io::json_writer j(js);
  j.begin_object().member("example", "fig03_envelopes: load-unload envelopes at sigma1 = 200 kPa, sigma3 = 120 kPa");
  preset.write(j);
  j.member("reference_sigma11_Pa", sigma(0, 0))
      .member("reference_sigma22_Pa", sigma(1, 1))
      .member("reference_sigma12_Pa", sigma(0, 1))
      .member("preparation_time_ts", report.time)
      .member("preparation_relaxed", report.all_relaxed)
      .member("contour_topology_changes", static_cast<unsigned long long>(report.topology_changes))
      .member("all_probes_converged", all_converged)
      .member("phi_method",
              "truncated-cosine least-squares fit (docs/model.md §1.12); raw and interpolated argmax beside")
      .member("phi_deg", plastic.fit.phi)
      .member("phi_se_deg", plastic.fit.phi_error)
      .member("psi_deg", plastic.fit.psi)
      .member("psi_se_deg", plastic.fit.psi_error)
      .member("h_Pa", plastic.fit.h)
      .member("h_se_Pa", plastic.fit.h_error)
      .member("phi_raw_argmax_deg", plastic.raw.phi)
      .member("psi_raw_argmax_deg", plastic.raw.psi)
      .member("phi_interpolated_deg", plastic.interpolated.phi)
      .member("psi_interpolated_deg", plastic.interpolated.psi)
      .member("plastic_fit_residual", plastic.fit_residual)
      .member("phi_calvetti_deg", plastic_calvetti.fit.phi)
      .member("psi_calvetti_deg", plastic_calvetti.fit.psi)
      .member("h_calvetti_Pa", plastic_calvetti.fit.h)
      .member("E_Pa", elastic.E)
      .member("nu", elastic.nu)
      .member("alpha", elastic.alpha)
      .member("reversal_plasticity_max_rel", worst_reversal);
  // The paper's numbers of Fig. 3 belong to an equilibrium: if the reference did not relax, there is no number.
  using examples::comparison;
  using examples::row_class;
  bool const relaxed = report.relaxation.converged;
  std::string const why = "the (200, 120) kPa reference did not relax";
  examples::write_comparisons(
      j,
      {comparison::within("fig03.phi", "yield direction phi (deg), truncated-cosine fit, full circle", plastic.fit.phi,
                          87.2, 8)
           .needs_state(relaxed, why),
       comparison::within("fig03.psi", "flow direction psi (deg), truncated-cosine fit, full circle", plastic.fit.psi,
                          76.7, 10)
           .needs_state(relaxed, why),
       comparison::holds("fig03.reversal_plasticity",
                         "reversal plasticity: max |de_e(Bardet) - de_ns(Calvetti)| / |de_ns|", worst_reversal,
                         worst_reversal < 0.01, "< 1 %", "< 0.01")
           .needs_state(relaxed, why),
       comparison::holds("fig03.non_associated", "non-associated flow: phi - psi (deg)",
                         plastic.fit.phi - plastic.fit.psi, plastic.fit.phi - plastic.fit.psi > 5, "phi != psi", "> 5")
           .as(row_class::derived, "fig03.phi - fig03.psi")
           .needs_state(relaxed, why)},
      opt.out);
  j.end_object();
  js << '\n';
  std::fprintf(stderr,
               "fig03: phi = %.1f deg (paper 87.2), psi = %.1f deg (paper 76.7), h = %.3g Pa; E = %.3g Pa, nu = %.3f, "
               "alpha = %.3f; Bardet vs Calvetti elastic: max %.2f %%\n",
               plastic.fit.phi, plastic.fit.psi, plastic.fit.h, elastic.E, elastic.nu, elastic.alpha,
               100 * worst_reversal);
  return finite ? 0 : 1;
}

// An error (a bad option value aside, which exits with 2) ends the program with "fig03_envelopes: <what>" and exit code 1.
int main(int argc, char** argv) { return examples::main_reporting_errors("fig03_envelopes", argc, argv, run_example); }
