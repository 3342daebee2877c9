// SPDX-License-Identifier: MIT
// run_probes(): the probes of one reference state in many directions, on clones in parallel, results in the order
// of the directions and independent of the number of threads (bitwise).
#pragma once

#include <cstddef>
#include <vector>

#include "polygrain/io/progress_meter.hpp"
#include "polygrain/protocol/parallel_for.hpp"
#include "polygrain/protocol/probe.hpp"

namespace polygrain::protocol {

/// Every θ in `thetas` (degrees) of `kind` at |dσ| = magnitude on its own clone of `reference`. Each probe is
/// independent and deterministic, and writes only its own slot: any `threads` gives the same bits.
template <class Sim, class S, class NoSlip = paper_no_slip>
std::vector<probe_result<S>> run_probes(Sim const& reference, reference_stress<S> const& ref,
                                        std::vector<S> const& thetas, S magnitude, protocol_parameters<S> const& prm,
                                        probe_kind kind, unsigned threads, io::progress_meter* progress = nullptr,
                                        NoSlip no_slip = {}) {
  std::vector<probe_result<S>> out(thetas.size());
  parallel_for(thetas.size(), threads, [&](std::size_t k) {
    out[k] = kind == probe_kind::bardet ? bardet_probe(reference, ref, thetas[k], magnitude, prm)
                                        : calvetti_probe(reference, ref, thetas[k], magnitude, prm, no_slip);
    if (progress) progress->add(1);
  });
  return out;
}

/// N equally spaced directions θ_k = start + k·360°/N (degrees).
template <class S = double>
std::vector<S> probe_directions(std::size_t n, S start = 0) {
  std::vector<S> t(n);
  for (std::size_t k = 0; k < n; ++k) t[k] = start + S(360) * S(k) / S(n);
  return t;
}

}  // namespace polygrain::protocol
