// SPDX-License-Identifier: MIT
// One stress state prepared and probed, with what it cost: the unit of the studies that measure a few states in
// many settings (tradeoffs, size_study). prepare_and_probe() runs protocol::prepare_state to (p, q) on a given
// simulation, counts its fabric (coordination and sliding fraction of the interior polygons), then runs the Bardet
// probes of protocol::run_probes from it (docs/protocol.md). CPU seconds are those of the whole process (every thread).
#pragma once

#include <cstdio>
#include <ctime>
#include <limits>
#include <string>
#include <vector>

#include "polygrain/analysis/fabric.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/io/progress_meter.hpp"
#include "polygrain/protocol/prepare_state.hpp"
#include "polygrain/protocol/probe_set.hpp"

namespace examples {

inline double process_cpu_seconds() { return double(std::clock()) / CLOCKS_PER_SEC; }

template <class S>
struct probed_state {
  std::vector<polygrain::protocol::probe_result<S>> probes;  ///< one per direction, in the order of the directions
  std::vector<double> probe_steps;                           ///< time steps of each probe
  double N = std::numeric_limits<double>::quiet_NaN();      ///< coordination of the interior polygons
  double n_s = std::numeric_limits<double>::quiet_NaN();    ///< sliding fraction N_s/N of the same contacts
  double prep_cpu = 0, probe_cpu = 0, prep_steps = 0;
  bool prep_relaxed = true;  ///< every relaxation of the preparation converged (none hit its cap)

  /// Relaxations that hit their cap: the preparation's (0 or 1) and one per probe that did not converge. 0 means the
  /// state is at equilibrium.
  std::size_t relaxations_at_cap() const {
    std::size_t n = prep_relaxed ? 0 : 1;
    for (auto const& pr : probes) n += pr.converged() ? 0 : 1;
    return n;
  }
};

/// Prepares `sim` (a stress_contour simulation, e.g. protocol::lab_simulation) to (p, q) and probes it in
/// `directions` equally spaced directions of amplitude `magnitude`. A numerical_error of the model is rethrown with
/// the state and the step where it happened. With a `label`, the ramps and the probes are counted on stderr
/// ("<label>, q/p = X: ramps ..." and "...: probes ..."); without, it is silent.
template <class S, class Sim>
probed_state<S> prepare_and_probe(Sim& sim, S p, S q, polygrain::protocol::protocol_parameters<S> const& prm,
                                  std::size_t directions, S magnitude, unsigned threads, std::string const& label = "") {
  namespace protocol = polygrain::protocol;
  probed_state<S> r;
  std::string const what = label + ", q/p = " + std::to_string(double(q / p)).substr(0, 4);
  std::FILE* const out = label.empty() ? nullptr : stderr;
  polygrain::io::progress_meter ramps(what + ": ramps", double(protocol::preparation_stages(p, q, prm)), out);
  polygrain::io::progress_meter probes(what + ": probes", double(directions), out);
  double c0 = process_cpu_seconds();
  protocol::preparation_report<S> rep;
  try {
    rep = protocol::prepare_state(sim, p, q, prm, &ramps);
  } catch (polygrain::numerical_error const& e) {  // where it stopped is part of the finding
    throw polygrain::numerical_error(std::string(e.what()) + " (preparing q/p = " + std::to_string(double(q / p)) +
                                     ", at step " + std::to_string(sim.step_count()) + ")");
  }
  r.prep_cpu = process_cpu_seconds() - c0;
  r.prep_steps = double(rep.steps);
  r.prep_relaxed = rep.all_relaxed && rep.relaxation.converged;
  auto const f = polygrain::analysis::fabric<S>::from_records(sim.contacts(), sim.boundary().on_contour(), S(1));
  r.N = double(f.coordination());
  r.n_s = double(f.sliding_fraction());
  c0 = process_cpu_seconds();
  r.probes = protocol::run_probes(sim, protocol::reference_stress<S>{p + q, p - q},
                                  protocol::probe_directions<S>(directions), magnitude, prm,
                                  protocol::probe_kind::bardet, threads, &probes);
  r.probe_cpu = process_cpu_seconds() - c0;
  for (auto const& pr : r.probes) r.probe_steps.push_back(double(pr.steps));
  return r;
}

}  // namespace examples
