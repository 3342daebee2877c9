// SPDX-License-Identifier: MIT
// Fig. 7 of the paper: Young's modulus E against the internal variable a = 1 − a0, over every probed state of
// every pressure of the shared grid, with the linear Taylor fit E = E(0) + E'(0)·a (docs/model.md §2 Figs. 7–9, §1.14).
// Writes stiffness_vs_a.csv, taylor_fits.json, summary.json; examples/figures/fig07_young_modulus.gp draws it.
#include <cmath>
#include <cstdio>

#include "common/comparison.hpp"
#include "common/elastic_states.hpp"
#include "common/example_cli.hpp"

static int run_example(int argc, char** argv) {
  auto const opt = examples::parse_options(argc, argv, "out/fig07_young_modulus", examples::lattice_option::accepted);
  auto const st = examples::run_stiffness_study(opt);
  auto const& t = st.taylor;
  auto const& f = t.fits;
  using examples::comparison;
  examples::write_stiffness_summary(
      opt, st, "fig07_young_modulus: Young's modulus E against a = 1 - a0, linear fit",
      {comparison::holds("stiffness.E_decreases", "E'(0) (MPa)", f.E1 / 1e6, t.E_ok && f.E1 < 0, "E decreases with a",
                         "< 0"),
       comparison::holds("stiffness.E_linear_r2", "E(a) linear fit: R^2", f.r_squared_E,
                         t.E_ok && f.r_squared_E >= 0.9, "linear", "R^2 >= 0.9")
           .as(examples::row_class::project_rule, "the paper fits a line and states no goodness; R^2 >= 0.9 is ours")});
  std::fprintf(stderr, "fig07: %zu states in the fit (%zu dropped); E(0) = %.4g +- %.2g MPa, E'(0) = %.4g +- %.2g MPa, "
               "R^2 = %.3f (paper: linear, E'(0) < 0)\n",
               t.used, t.dropped, f.E0 / 1e6, f.se_E0 / 1e6, f.E1 / 1e6, f.se_E1 / 1e6, f.r_squared_E);
  for (auto const& n : t.notes) std::fprintf(stderr, "fig07: note: %s\n", n.c_str());
  bool const finite = examples::relaxed_states_finite(st.states) &&
                      (!t.E_ok || (std::isfinite(f.E0) && std::isfinite(f.E1)));
  return finite ? 0 : 1;
}

// An error (a bad option value aside, which exits with 2) ends the program with "fig07_young_modulus: <what>" and exit code 1.
int main(int argc, char** argv) { return examples::main_reporting_errors("fig07_young_modulus", argc, argv, run_example); }
