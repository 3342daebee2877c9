// SPDX-License-Identifier: MIT
// Fig. 9 of the paper: the elastic anisotropy α against the internal variable a = 1 − a0, over every probed state
// of every pressure of the shared grid, with the linear Taylor fit α = α(0) + α'(0)·a (docs/model.md §2 Figs. 7–9,
// §1.14). Writes stiffness_vs_a.csv, taylor_fits.json, summary.json; examples/figures/fig09_anisotropy.gp draws it.
#include <cmath>
#include <cstdio>

#include "common/comparison.hpp"
#include "common/elastic_states.hpp"
#include "common/example_cli.hpp"

static int run_example(int argc, char** argv) {
  auto const opt = examples::parse_options(argc, argv, "out/fig09_anisotropy", examples::lattice_option::accepted);
  auto const st = examples::run_stiffness_study(opt);
  auto const& t = st.taylor;
  auto const& f = t.fits;
  using examples::comparison;
  examples::write_stiffness_summary(
      opt, st, "fig09_anisotropy: elastic anisotropy alpha against a = 1 - a0, linear fit",
      {comparison::holds("stiffness.alpha_increases", "alpha'(0)", f.alpha1, t.alpha_ok && f.alpha1 > 0,
                         "alpha increases with a", "> 0"),
       comparison::between("stiffness.alpha0", "alpha(0) of the fit (isotropic below the isotropy limit)", f.alpha0,
                           -0.02, 0.02, "alpha = 0"),
       comparison::holds("stiffness.alpha_linear_r2", "alpha(a) linear fit: R^2", f.r_squared_alpha,
                         t.alpha_ok && f.r_squared_alpha >= 0.9, "linear", "R^2 >= 0.9")
           .as(examples::row_class::project_rule, "the paper fits a line and states no goodness; R^2 >= 0.9 is ours")});
  std::fprintf(stderr, "fig09: %zu states in the fit (%zu dropped); alpha(0) = %.4f +- %.2g, alpha'(0) = %.4g +- %.2g, "
               "R^2 = %.3f (paper: linear, alpha'(0) > 0, alpha(0) = 0)\n",
               t.used, t.dropped, f.alpha0, f.se_alpha0, f.alpha1, f.se_alpha1, f.r_squared_alpha);
  for (auto const& n : t.notes) std::fprintf(stderr, "fig09: note: %s\n", n.c_str());
  bool const finite = examples::relaxed_states_finite(st.states) &&
                      (!t.alpha_ok || (std::isfinite(f.alpha0) && std::isfinite(f.alpha1)));
  return finite ? 0 : 1;
}

// An error (a bad option value aside, which exits with 2) ends the program with "fig09_anisotropy: <what>" and exit code 1.
int main(int argc, char** argv) { return examples::main_reporting_errors("fig09_anisotropy", argc, argv, run_example); }
