// SPDX-License-Identifier: MIT
// The elastic constants of the probed states of the shared grid (Figs. 6–9): E, ν, α, K, G from the Fourier sums of
// docs/model.md §1.11 (with least-squares errors beside), the internal variable a = 1 − a0 of the fabric with N0 = N at
// q = 0 of the same pressure (§1.13), the Taylor fits in a of §1.14, and the files Figs. 7–9 share.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <string>
#include <vector>

#include "common/comparison.hpp"
#include "common/state_grid.hpp"
#include "polygrain/analysis/elastic_response.hpp"
#include "polygrain/analysis/fabric.hpp"
#include "polygrain/analysis/state_elasticity.hpp"
#include "polygrain/analysis/taylor_fits.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/io/csv_writer.hpp"
#include "polygrain/io/json_writer.hpp"
#include "polygrain/protocol/probe_result.hpp"

namespace examples {

inline constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();

/// One probed state of the grid as Figs. 6–9 see it: the library's per-state extraction (analysis::elasticity_of:
/// E, ν, α by the Fourier sums and by least squares, the probe counts, the note), plus the state's flags and fabric.
struct elastic_state : polygrain::analysis::state_elasticity<double> {
  grid_point point;
  bool relaxed = false;              ///< the reference is an equilibrium (grid_state::relaxed): else no probes
  bool all_relaxed = false;          ///< ... and every intermediate relaxation of its preparation converged
  double N = nan_value;     ///< coordination of the interior polygons
  double N0 = nan_value;    ///< N of the q = 0 state at the same p
  double a = nan_value;     ///< 1 − a0 = (N0 − N)/N0
  /// Standard error of a0 from analysis::fabric (N0 taken as exact): a sample-to-sample spread, common to every
  /// state of one sample, not an error of the differences in a between them (so the plots draw no x error bars).
  double a_se = nan_value;
  double a1 = nan_value, a2 = nan_value;  ///< the anisotropic fabric coefficients (for context)
  bool in_fits = false;     ///< used in the Taylor fits: relaxed, elastic constants and a finite
};

namespace detail {
inline void add_note(std::string& note, std::string const& what) { note += (note.empty() ? "" : "; ") + what; }
}  // namespace detail

/// E, ν, α of one probed state (analysis::elasticity_of); coordination N from analysis::fabric. N0, a are filled by
/// elastic_states (they need the q = 0 state of the same pressure). A state that did not relax has no probes
/// (state_grid does not probe it).
inline elastic_state elastic_of(grid_state const& s) {
  namespace analysis = polygrain::analysis;
  elastic_state e;
  static_cast<analysis::state_elasticity<double>&>(e) = analysis::elasticity_of(s.probes);
  e.point = s.point;
  e.relaxed = s.relaxed;
  e.all_relaxed = s.all_relaxed;
  // The state's own notes come first, then the extraction's.
  std::string note;
  if (!s.relaxed) detail::add_note(note, "reference state not relaxed (not probed; dropped from the fits)");
  if (s.relaxed && !s.all_relaxed) detail::add_note(note, "an intermediate relaxation of the preparation hit its cap");
  if (!e.note.empty()) detail::add_note(note, e.note);
  if (s.probes.empty() && s.relaxed) detail::add_note(note, "no probes");
  e.note = note;
  try {
    e.N = analysis::fabric<double>::from_records(s.contacts, s.on_contour, 1.0).coordination();
  } catch (std::exception const& ex) {
    detail::add_note(e.note, std::string("fabric not computable: ") + ex.what());
  }
  return e;
}

/// The probed states of `grid` whose pressure is `only_p` (every probed state when only_p is NaN), in grid order,
/// with a = 1 − a0 from analysis::fabric normalised by N0 = N of the q/p = 0 state of the same pressure (probed
/// or not). A state without such a reference gets a = NaN and a note.
inline std::vector<elastic_state> elastic_states(std::vector<grid_state> const& grid, double only_p = nan_value) {
  namespace analysis = polygrain::analysis;
  auto const same = [](double x, double y) { return std::abs(x - y) <= 1e-9 * std::max(std::abs(x), std::abs(y)); };
  std::vector<elastic_state> out;
  for (auto const& s : grid) {
    if (!s.point.probed || (std::isfinite(only_p) && !same(s.point.p, only_p))) continue;
    elastic_state e = elastic_of(s);
    grid_state const* ref = nullptr;
    for (auto const& r : grid)
      if (same(r.point.p, s.point.p) && std::abs(r.point.q_over_p) < 1e-12) ref = &r;
    if (ref == nullptr) {
      detail::add_note(e.note, "no q = 0 state at this pressure: N0 and a unknown");
    } else {
      try {
        e.N0 = analysis::fabric<double>::from_records(ref->contacts, ref->on_contour, 1.0).coordination();
        if (!ref->relaxed) detail::add_note(e.note, "the q = 0 state giving N0 is not relaxed");
        auto const f = analysis::fabric<double>::from_records(s.contacts, s.on_contour, e.N0);
        e.a = f.anisotropy_variable();
        e.a_se = f.se_a0;
        e.a1 = f.a1;
        e.a2 = f.a2;
      } catch (std::exception const& ex) {
        detail::add_note(e.note, std::string("a not computable: ") + ex.what());
      }
    }
    e.in_fits = e.relaxed && e.has_elastic && std::isfinite(e.a);
    out.push_back(std::move(e));
  }
  return out;
}

/// The Taylor fits of E, ν, α in a over the states with in_fits (analysis::elastic_taylor_fits). A fit that cannot
/// be made (too few states, all a equal, ...) is NaN with a note; the others are still made.
struct taylor_result {
  polygrain::analysis::elastic_taylor_fits<double> fits;
  bool E_ok = false, nu_ok = false, alpha_ok = false;
  std::size_t used = 0, dropped = 0;
  double a_min = nan_value, a_max = nan_value;  ///< range of a over the states used
  std::vector<std::string> notes;

  /// min over a in [a_min, a_max] of dν/da = ν'(0) + 2ν''(0)a (> 0: the fitted ν increases over the data).
  double nu_min_slope() const {
    if (!nu_ok) return nan_value;
    double const lo = fits.nu1 + 2 * fits.nu2 * a_min, hi = fits.nu1 + 2 * fits.nu2 * a_max;
    return std::min(lo, hi);
  }
};

namespace detail {
/// One of the fits of taylor_fits_of made on its own (when the joint fit failed): the result of `fit` into `out`, its
/// coefficients and standard errors into `beta` and `se` (lowest order first), R² into `r_squared`. A fit that throws
/// leaves them as they were (NaN), notes "<what>: <why>" and returns false.
template <class Fit>
bool fit_alone(std::vector<std::string>& notes, std::string const& what, Fit&& fit,
               polygrain::analysis::least_squares_fit<double>& out, std::initializer_list<double*> beta,
               std::initializer_list<double*> se, double& r_squared) {
  try {
    out = fit();
    Eigen::Index k = 0;
    for (double* b : beta) *b = out.beta(k++);
    k = 0;
    for (double* e : se) *e = out.standard_error(k++);
    r_squared = out.r_squared;
    return true;
  } catch (std::exception const& ex) {
    notes.push_back(what + ": " + ex.what());
    return false;
  }
}
}  // namespace detail

inline taylor_result taylor_fits_of(std::vector<elastic_state> const& states) {
  namespace analysis = polygrain::analysis;
  taylor_result t;
  std::vector<double> a, E, nu, alpha;
  for (auto const& s : states) {
    if (!s.in_fits) {
      ++t.dropped;
      t.notes.push_back("dropped " + s.point.name() + ": " + (s.note.empty() ? "not usable" : s.note));
      continue;
    }
    a.push_back(s.a);
    E.push_back(s.E());
    nu.push_back(s.nu());
    alpha.push_back(s.alpha());
  }
  t.used = a.size();
  if (!a.empty()) {
    t.a_min = *std::min_element(a.begin(), a.end());
    t.a_max = *std::max_element(a.begin(), a.end());
  }
  auto& f = t.fits;
  f.E0 = f.E1 = f.nu0 = f.nu1 = f.nu2 = f.alpha0 = f.alpha1 = nan_value;
  f.se_E0 = f.se_E1 = f.se_nu0 = f.se_nu1 = f.se_nu2 = f.se_alpha0 = f.se_alpha1 = nan_value;
  f.r_squared_E = f.r_squared_nu = f.r_squared_alpha = nan_value;
  f.n = a.size();
  try {
    f = analysis::elastic_taylor_fits<double>::from(a, E, nu, alpha);
    t.E_ok = t.nu_ok = t.alpha_ok = true;
    return t;
  } catch (std::exception const& ex) {
    t.notes.push_back(std::string("joint Taylor fit failed (fitting E, nu, alpha one by one): ") + ex.what());
  }
  t.E_ok = detail::fit_alone(
      t.notes, "E(a) linear fit", [&] { return analysis::fit_linear(a, E); }, f.E_fit, {&f.E0, &f.E1},
      {&f.se_E0, &f.se_E1}, f.r_squared_E);
  t.nu_ok = detail::fit_alone(
      t.notes, "nu(a) quadratic fit", [&] { return analysis::fit_quadratic(a, nu); }, f.nu_fit,
      {&f.nu0, &f.nu1, &f.nu2}, {&f.se_nu0, &f.se_nu1, &f.se_nu2}, f.r_squared_nu);
  t.alpha_ok = detail::fit_alone(
      t.notes, "alpha(a) linear fit", [&] { return analysis::fit_linear(a, alpha); }, f.alpha_fit,
      {&f.alpha0, &f.alpha1}, {&f.se_alpha0, &f.se_alpha1}, f.r_squared_alpha);
  return t;
}

/// stiffness_vs_a.csv: p, q/p, a, E, ν, α, K, G (Fourier sums, Pa) and then N, N0, the errors (a: the fabric's
/// sample-to-sample error of a0, common to every state of one sample, so not an error bar of differences in a;
/// E, ν, α from the least-squares fit), the least-squares values, the flags.
inline void write_stiffness_csv(std::filesystem::path const& file, std::vector<elastic_state> const& states) {
  polygrain::io::csv_writer c(file.string(), {"p",
                                              "q_over_p",
                                              "a",
                                              "E",
                                              "nu",
                                              "alpha",
                                              "K",
                                              "G",
                                              "N",
                                              "N0",
                                              "a_se_sampling",
                                              "E_se",
                                              "nu_se",
                                              "alpha_se",
                                              "E_ls",
                                              "nu_ls",
                                              "alpha_ls",
                                              "asymmetry_ls",
                                              "R_residual",
                                              "relaxed",
                                              "probes_converged",
                                              "in_fit"});
  for (auto const& s : states) {
    bool const ls = s.has_elastic;
    c.row(s.point.p, s.point.q_over_p, s.a, s.E(), s.nu(), s.alpha(), s.K(), s.G(), s.N, s.N0, s.a_se, s.E_se(),
          s.nu_se(), s.alpha_se(), ls ? s.least_squares.E : nan_value, ls ? s.least_squares.nu : nan_value,
          ls ? s.least_squares.alpha : nan_value, ls ? s.least_squares.asymmetry : nan_value,
          ls ? s.primary().R_residual : nan_value, int(s.relaxed), int(s.probes_unconverged == 0), int(s.in_fits));
  }
}

/// The Taylor coefficients as members of an open JSON object (E in Pa).
inline void write_taylor_members(polygrain::io::json_writer& j, taylor_result const& t) {
  auto const& f = t.fits;
  j.member("E0", f.E0).member("E0_se", f.se_E0).member("E1", f.E1).member("E1_se", f.se_E1)
      .member("R2_E", f.r_squared_E)
      .member("nu0", f.nu0).member("nu0_se", f.se_nu0).member("nu1", f.nu1).member("nu1_se", f.se_nu1)
      .member("nu2", f.nu2).member("nu2_se", f.se_nu2).member("R2_nu", f.r_squared_nu)
      .member("alpha0", f.alpha0).member("alpha0_se", f.se_alpha0).member("alpha1", f.alpha1)
      .member("alpha1_se", f.se_alpha1).member("R2_alpha", f.r_squared_alpha)
      .member("nu_min_slope", t.nu_min_slope())
      .member("states_used", static_cast<unsigned long long>(t.used))
      .member("states_dropped", static_cast<unsigned long long>(t.dropped))
      .member("a_min", t.a_min)
      .member("a_max", t.a_max);
  j.key("fit_notes").begin_array();
  for (auto const& n : t.notes) j.value(n);
  j.end_array();
}

/// taylor_fits.json: E = E0 + E1·a, ν = nu0 + nu1·a + nu2·a², α = alpha0 + alpha1·a (E0, E1 in Pa; E1 = E'(0),
/// nu1 = ν'(0), nu2 = ν''(0) as a plain quadratic coefficient, alpha1 = α'(0)), standard errors, R².
inline void write_taylor_json(std::filesystem::path const& file, taylor_result const& t) {
  std::ofstream os(file);
  if (!os) throw polygrain::io_error("write_taylor_json: cannot write '" + file.string() + "'");
  polygrain::io::json_writer j(os);
  j.begin_object()
      .member("model", "E = E0 + E1 a; nu = nu0 + nu1 a + nu2 a^2; alpha = alpha0 + alpha1 a (docs/model.md §1.14)")
      .member("a", "1 - a0 = (N0 - N)/N0, N0 = N of the q = 0 state at the same pressure, interior polygons")
      .member("E_unit", "Pa")
      .member("method", "unweighted least squares over every relaxed probed state of every pressure; E, nu, alpha "
                        "from the Fourier sums of docs/model.md §1.11");
  write_taylor_members(j, t);
  j.end_object();
  os << '\n';
}

/// The per-state table as a JSON array member "states" of an open object.
inline void write_states_members(polygrain::io::json_writer& j, std::vector<elastic_state> const& states) {
  j.key("states").begin_array();
  for (auto const& s : states) {
    j.begin_object()
        .member("name", s.point.name())
        .member("p_Pa", s.point.p)
        .member("q_over_p", s.point.q_over_p)
        .member("relaxed", s.relaxed)
        .member("all_relaxed", s.all_relaxed)
        .member("probes", static_cast<unsigned long long>(s.probes))
        .member("probes_unconverged", static_cast<unsigned long long>(s.probes_unconverged))
        .member("probes_failed", static_cast<unsigned long long>(s.probes_failed))
        .member("elastic_method", !s.has_elastic ? "none" : s.fourier_ok ? "fourier" : "least_squares")
        .member("in_fit", s.in_fits)
        .member("N", s.N)
        .member("N0", s.N0)
        .member("a", s.a)
        .member("a_se", s.a_se)
        .member("E_Pa", s.E())
        .member("E_se_Pa", s.E_se())
        .member("nu", s.nu())
        .member("nu_se", s.nu_se())
        .member("alpha", s.alpha())
        .member("alpha_se", s.alpha_se())
        .member("K_Pa", s.K())
        .member("G_Pa", s.G())
        .member("note", s.note)
        .end_object();
  }
  j.end_array();
}

/// N0 of each pressure (one entry per pressure that has a q = 0 state among `states`), and whether N0 ≈ 6
/// (docs/model.md §3: 5.9–6.1).
inline void write_N0_members(polygrain::io::json_writer& j, std::vector<elastic_state> const& states) {
  j.key("N0_by_pressure").begin_array();
  for (auto const& s : states)
    if (std::abs(s.point.q_over_p) < 1e-12)
      j.begin_object()
          .member("p_Pa", s.point.p)
          .member("N0", s.N0)
          .member("N0_near_6", std::isfinite(s.N0) && s.N0 >= 5.9 && s.N0 <= 6.1)
          .end_object();
  j.end_array();
}

/// Every number a state must have to be reported (E, ν, α, a) is finite for the relaxed states.
inline bool relaxed_states_finite(std::vector<elastic_state> const& states) {
  for (auto const& s : states)
    if (s.relaxed && !(std::isfinite(s.E()) && std::isfinite(s.nu()) && std::isfinite(s.alpha()) && std::isfinite(s.a)))
      return false;
  return true;
}

/// The common work of Figs. 7–9: the grid (shared cache), the states of every pressure, the Taylor fits, and
/// stiffness_vs_a.csv + taylor_fits.json in opt.out.
struct stiffness_study {
  lab_preset preset;
  std::vector<elastic_state> states;
  taylor_result taylor;
};

inline stiffness_study run_stiffness_study(example_options const& opt) {
  stiffness_study st{make_lab_preset(opt), {}, {}};
  auto const grid = load_or_run_grid(st.preset, grid_points(st.preset), opt);
  st.states = elastic_states(grid);
  st.taylor = taylor_fits_of(st.states);
  write_stiffness_csv(opt.out / "stiffness_vs_a.csv", st.states);
  write_taylor_json(opt.out / "taylor_fits.json", st.taylor);
  return st;
}

/// summary.json of one of Figs. 7–9: the example's name, the preset, the fits, the states, the comparisons.
inline void write_stiffness_summary(example_options const& opt, stiffness_study const& st, std::string const& title,
                                    std::vector<comparison> const& comparisons) {
  std::ofstream os(opt.out / "summary.json");
  if (!os)
    throw polygrain::io_error("write_stiffness_summary: cannot write '" + (opt.out / "summary.json").string() + "'");
  polygrain::io::json_writer j(os);
  j.begin_object().member("example", title);
  st.preset.write(j);
  j.member("elastic_method",
           "Fourier sums of R(theta) (docs/model.md §1.11); errors from the least-squares compliance fit");
  write_taylor_members(j, st.taylor);
  write_N0_members(j, st.states);
  write_states_members(j, st.states);
  write_comparisons(j, comparisons, opt.out);
  j.end_object();
  os << '\n';
}

}  // namespace examples
