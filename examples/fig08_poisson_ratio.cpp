// SPDX-License-Identifier: MIT
// Fig. 8 of the paper: the Poisson ratio ν against the internal variable a = 1 − a0, over every probed state of
// every pressure of the shared grid, with the quadratic Taylor fit ν = ν(0) + ν'(0)·a + ν''(0)·a² (docs/model.md §2
// Figs. 7–9, §1.14). Writes stiffness_vs_a.csv, taylor_fits.json, summary.json; examples/figures/fig08_poisson_ratio.gp
// draws it.
#include <cmath>
#include <cstdio>

#include "common/comparison.hpp"
#include "common/elastic_states.hpp"
#include "common/example_cli.hpp"

static int run_example(int argc, char** argv) {
  auto const opt = examples::parse_options(argc, argv, "out/fig08_poisson_ratio", examples::lattice_option::accepted);
  auto const st = examples::run_stiffness_study(opt);
  auto const& t = st.taylor;
  auto const& f = t.fits;
  double const slope = t.nu_min_slope();
  using examples::comparison;
  examples::write_stiffness_summary(
      opt, st, "fig08_poisson_ratio: Poisson ratio nu against a = 1 - a0, quadratic fit",
      {comparison::holds("stiffness.nu_increases", "nu increasing: min of dnu/da over the measured a", slope,
                         t.nu_ok && slope > 0, "nu increases with a", "> 0"),
       comparison::holds("stiffness.nu_quadratic_r2", "nu(a) quadratic fit: R^2", f.r_squared_nu,
                         t.nu_ok && f.r_squared_nu >= 0.9, "quadratic", "R^2 >= 0.9")
           .as(examples::row_class::project_rule,
               "the paper fits a parabola and states no goodness; R^2 >= 0.9 is ours")});
  std::fprintf(stderr, "fig08: %zu states in the fit (%zu dropped); nu(0) = %.4f +- %.2g, nu'(0) = %.4g +- %.2g, "
               "nu''(0) = %.4g +- %.2g, R^2 = %.3f, min dnu/da = %.3g (paper: quadratic, increasing)\n",
               t.used, t.dropped, f.nu0, f.se_nu0, f.nu1, f.se_nu1, f.nu2, f.se_nu2, f.r_squared_nu, slope);
  for (auto const& n : t.notes) std::fprintf(stderr, "fig08: note: %s\n", n.c_str());
  bool const finite = examples::relaxed_states_finite(st.states) &&
                      (!t.nu_ok || (std::isfinite(f.nu0) && std::isfinite(f.nu1) && std::isfinite(f.nu2)));
  return finite ? 0 : 1;
}

// An error (a bad option value aside, which exits with 2) ends the program with "fig08_poisson_ratio: <what>" and exit code 1.
int main(int argc, char** argv) { return examples::main_reporting_errors("fig08_poisson_ratio", argc, argv, run_example); }
