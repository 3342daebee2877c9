// SPDX-License-Identifier: MIT
// state_elasticity<S> and elasticity_of(): the elastic constants of one probed state from its Bardet probes in every
// direction: E, ν, α (and K, G) by the Fourier sums of docs/model.md §1.11, with the least-squares fit of the full
// compliance beside (its standard errors and asymmetry). A probe whose sample broke (non-finite strains) is left out,
// and then the Fourier sums, which need every direction, give way to least squares over the others. What a campaign's
// analysis does per state (docs/campaigns.md); the figures of Figs. 6–9 add the fabric and the relaxation flags.
#pragma once

#include <cmath>
#include <exception>
#include <limits>
#include <string>
#include <vector>

#include "polygrain/analysis/elastic_response.hpp"
#include "polygrain/analysis/probe_response.hpp"

namespace polygrain::analysis {

template <class S = double>
struct state_elasticity {
  std::size_t probes = 0;              ///< directions probed
  std::size_t probes_unconverged = 0;  ///< probes with a relaxation that hit its cap (kept, flagged)
  std::size_t probes_failed = 0;       ///< probes with non-finite strains (the sample broke): left out
  bool has_elastic = false;  ///< E, ν, α were extracted (else they are NaN and `note` says why)
  bool fourier_ok = false;   ///< by the Fourier sums (needs every direction); else by least squares alone
  elastic_response<S> fourier;        ///< §1.11 sums: the numbers of the figures
  elastic_response<S> least_squares;  ///< full compliance fit: errors, asymmetry
  std::string note;                   ///< why a number is missing, what was left out ("" when all is well)

  /// The extraction the numbers come from: the Fourier sums, or least squares when a direction is missing.
  elastic_response<S> const& primary() const { return fourier_ok ? fourier : least_squares; }
  S E() const { return has_elastic ? primary().E : nan(); }
  S nu() const { return has_elastic ? primary().nu : nan(); }
  S alpha() const { return has_elastic ? primary().alpha : nan(); }
  S K() const { return has_elastic ? primary().K : nan(); }
  S G() const { return has_elastic ? primary().G : nan(); }
  S E_se() const { return has_elastic ? least_squares.E_error : nan(); }
  S nu_se() const { return has_elastic ? least_squares.nu_error : nan(); }
  S alpha_se() const { return has_elastic ? least_squares.alpha_error : nan(); }

 private:
  static S nan() { return std::numeric_limits<S>::quiet_NaN(); }
};

namespace detail {
inline void add_note(std::string& note, std::string const& what) { note += (note.empty() ? "" : "; ") + what; }
}  // namespace detail

/// Probe: a Bardet probe result with `converged()` and a `response_of(probe)` found by argument-dependent lookup
/// (protocol::probe_result). Never throws for a state whose extraction fails: it gets has_elastic = false and a note.
template <class Probe>
auto elasticity_of(std::vector<Probe> const& probes) {
  using S = decltype(response_of(probes.front()).magnitude);
  state_elasticity<S> e;
  e.probes = probes.size();
  std::vector<probe_response<S>> responses;
  for (auto const& pr : probes) {
    if (!pr.converged()) ++e.probes_unconverged;
    auto const r = response_of(pr);
    if (std::isfinite(r.elastic.de) && std::isfinite(r.elastic.dgamma))
      responses.push_back(r);
    else
      ++e.probes_failed;
  }
  if (e.probes_unconverged > 0)
    detail::add_note(e.note, std::to_string(e.probes_unconverged) + " probe relaxation(s) hit the cap (kept)");
  if (e.probes_failed > 0)
    detail::add_note(e.note, std::to_string(e.probes_failed) + " probe(s) failed (sample broke): left out; E, nu, "
                             "alpha by least squares over the other directions");
  if (probes.empty()) return e;
  try {
    e.least_squares = elastic_from_least_squares(responses);
    if (e.probes_failed == 0) {
      e.fourier = elastic_from_fourier(responses);
      e.fourier_ok = true;
    }
    auto const& r = e.primary();
    e.has_elastic = std::isfinite(r.E) && std::isfinite(r.nu) && std::isfinite(r.alpha);
    if (!e.has_elastic) detail::add_note(e.note, "non-finite elastic constants");
  } catch (std::exception const& ex) {
    e.fourier_ok = false;
    detail::add_note(e.note, std::string("elastic constants not computable: ") + ex.what());
  }
  return e;
}

}  // namespace polygrain::analysis
