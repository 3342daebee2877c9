// SPDX-License-Identifier: MIT
// fabric_figure: what the fabric figures (Figs. 5 and 13) share: the preset's state grid (the shared cache), its
// states in (p, q/p) order with N0 = N of the q/p = 0 state at each pressure (docs/model.md §1.13), one row per state
// with the fabric filled in by the figure, the slope of a coefficient against q/p, and the frame of summary.json.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "common/comparison.hpp"
#include "common/coordination_references.hpp"
#include "common/example_cli.hpp"
#include "common/lab_presets.hpp"
#include "common/state_grid.hpp"
#include "polygrain/analysis/least_squares.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/io/json_writer.hpp"

namespace examples {

/// What every row of a fabric figure starts with; a figure's row adds its coefficients.
struct fabric_row_base {
  grid_state const* state = nullptr;
  bool main = false;  ///< p = preset.pressure
  double N0 = std::numeric_limits<double>::quiet_NaN();
  double qp() const { return state->point.q_over_p; }
};

/// Slope of y against x by least squares, with its standard error: the chord (SE NaN) for 2 points, NaN for fewer.
/// A fit that fails leaves both NaN and says why in `failure`.
struct slope_estimate {
  double slope = std::numeric_limits<double>::quiet_NaN();
  double se = std::numeric_limits<double>::quiet_NaN();
  std::string failure;  ///< the fit's error message, "" when it did not fail
};

inline slope_estimate slope_of(std::vector<double> const& x, std::vector<double> const& y) {
  slope_estimate e;
  if (x.size() < 2) return e;
  if (x.size() == 2) {
    e.slope = (y[1] - y[0]) / (x[1] - x[0]);
    return e;
  }
  try {
    auto const fit = polygrain::analysis::fit_linear(x, y);
    e.slope = fit.beta(1);
    e.se = fit.standard_error(1);
  } catch (polygrain::error const& ex) {
    e.failure = ex.what();
  }
  return e;
}

/// The run of a fabric figure: its options, preset and grid, the notes its summary lists (in the order they arise)
/// and the states' order and N0. `references` points into `grid`, so a fabric_figure is neither copied nor moved.
class fabric_figure {
 public:
  fabric_figure(int argc, char** argv, std::string const& default_out)
      : opt(parse_options(argc, argv, default_out, lattice_option::accepted)),
        preset(make_lab_preset(opt)),
        grid(load_or_run_grid(preset, grid_points(preset), opt)),
        references(coordination_references(grid, notes)) {}
  fabric_figure(fabric_figure const&) = delete;
  fabric_figure& operator=(fabric_figure const&) = delete;

  example_options const opt;
  lab_preset const preset;
  std::vector<grid_state> const grid;
  std::vector<std::string> notes;
  coordination_reference_set const references;

  double N0_of(double p) const { return references.N0_of(p); }

  /// One Row (derived from fabric_row_base) per state in (p, q/p) order, with state, main and N0 set; an unrelaxed
  /// state is noted (it stays in the CSV, flagged, and in no comparison). fill(row, state) computes the figure's
  /// fabric; where N0 is missing or fill throws a polygrain::error, the row keeps NaN and the note says why.
  template <class Row, class Fill>
  std::vector<Row> rows(Fill&& fill) {
    std::vector<Row> out;
    for (auto const* s : references.order) {
      Row r;
      r.state = s;
      r.main = coordination_reference_set::same_pressure(s->point.p, preset.pressure);
      r.N0 = N0_of(s->point.p);
      if (!s->failure.empty()) {  // no state at all: the row keeps NaN
        notes.push_back(s->point.name() + " not reached, its preparation failed: " + s->failure);
        out.push_back(r);
        continue;
      }
      if (!s->relaxed)
        notes.push_back(s->point.name() + " did not relax: flagged (relaxed = 0 in the CSV), used in no comparison");
      try {
        if (!(r.N0 > 0)) throw polygrain::invalid_argument("no N0 at this pressure");
        fill(r, *s);
      } catch (polygrain::error const& e) {
        notes.push_back(s->point.name() + ": no fabric (" + e.what() + ")");
      }
      out.push_back(r);
    }
    return out;
  }

  /// Opens summary.json's object: the example, the preset, how the fabric counts, N0's definition and its value at
  /// the preset's pressure. The figure's own members follow.
  void begin_summary(polygrain::io::json_writer& j, std::string const& example,
                     std::string const& N0_definition) const {
    j.begin_object().member("example", example);
    preset.write(j);
    j.member("counting", "interior polygons (not owning contour segments), both branch vectors of each contact")
        .member("N0_definition", N0_definition)
        .member("N0", N0_of(preset.pressure));
  }

  /// Opens a state's object in summary.json's "states" with the members every fabric figure lists first.
  static void begin_state(polygrain::io::json_writer& j, fabric_row_base const& r, bool used_in_comparisons) {
    j.begin_object()
        .member("name", r.state->point.name())
        .member("p_Pa", r.state->point.p)
        .member("q_over_p", r.qp())
        .member("relaxed", r.state->relaxed)
        .member("all_relaxed", r.state->all_relaxed)
        .member("used_in_comparisons", used_in_comparisons);
  }

  /// Closes summary.json's object: the notes, then the comparisons (which also write comparisons.tsv).
  void end_summary(polygrain::io::json_writer& j, std::vector<comparison> const& comparisons) const {
    j.key("notes").begin_array();
    for (auto const& n : notes) j.value(n);
    j.end_array();
    write_comparisons(j, comparisons, opt.out);
    j.end_object();
  }
};

}  // namespace examples
