// SPDX-License-Identifier: MIT
// Two aligned squares collide head-on under the paper's contact law at several normal damping ratios ζ; the
// measured coefficient of restitution is compared with the linear spring–dashpot value e = exp(−ζπ/√(1−ζ²)).
// Writes two_polygons_collide.csv and summary.json (MATCH/MISS per ζ); exit code 1 on any MISS.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "common/example_cli.hpp"
#include "polygrain/contact/paper_law.hpp"
#include "polygrain/contact/paper_law_parameters.hpp"
#include "polygrain/engine/scene.hpp"
#include "polygrain/engine/simulation.hpp"
#include "polygrain/integrate/gear.hpp"
#include "polygrain/io/csv_writer.hpp"
#include "polygrain/io/json_writer.hpp"

using polygrain::vec2;
using v2 = vec2<double>;
namespace contact = polygrain::contact;
namespace engine = polygrain::engine;
namespace geo = polygrain::geometry;
namespace integrate = polygrain::integrate;

namespace {

constexpr double pi = 3.14159265358979323846;

using sim_type = polygrain::simulation<contact::paper_law<double>, integrate::gear5<double>>;

struct collision {
  double e = 0;            ///< separation speed / approach speed (0 when the bodies never separated)
  bool separated = false;  ///< the contact ended within the window
  std::size_t contact_steps = 0;
  double residual_speed = 0;  ///< relative separation speed / v0 at the end of the window (over-damped runs)
  double max_abs_omega = 0, max_abs_vy = 0;  ///< spurious rotation / transverse motion (must stay 0)
};

// Aligned squares of side ℓ (top and bottom edges collinear): A = δ·ℓ and L_c = ℓ, so the paper's normal force
// is a linear spring kn·δ plus the dashpot γn·m·v_n, and the force acts on the line of centres (no torque).
collision collide(contact::paper_law_parameters<double> const& p, double gamma_n, double dt, double v0, double gap,
                  double t_max) {
  double const l = p.ell;
  std::vector<geo::polygon<double>> squares;
  squares.emplace_back(std::vector<v2>{{0, 0}, {l, 0}, {l, l}, {0, l}});
  double const x0 = l + gap;
  squares.emplace_back(std::vector<v2>{{x0, 0}, {x0 + l, 0}, {x0 + l, l}, {x0, l}});
  auto law = contact::make_paper_law(p.kn, p.kt(), p.mu, gamma_n, p.gamma_t(), p.min_length());
  sim_type sim(engine::make_scene(std::move(squares), p.rho), law);
  sim.bodies().v[0] = v2(v0 / 2, 0);
  sim.bodies().v[1] = v2(-v0 / 2, 0);
  collision c;
  bool touched = false;
  std::size_t const max_steps = std::size_t(t_max / dt) + 1;
  for (std::size_t k = 0; k < max_steps; ++k) {
    sim.step(dt);
    bool const in_contact = !sim.contacts().empty();
    c.contact_steps += in_contact ? 1 : 0;
    for (std::size_t i = 0; i < 2; ++i) {
      c.max_abs_omega = std::max(c.max_abs_omega, std::abs(sim.bodies().omega[i]));
      c.max_abs_vy = std::max(c.max_abs_vy, std::abs(sim.bodies().v[i].y()));
    }
    if (touched && !in_contact) {
      c.separated = true;
      break;
    }
    touched = touched || in_contact;
  }
  double const v_rel = sim.bodies().v[1].x() - sim.bodies().v[0].x();  // > 0: separating
  c.residual_speed = v_rel / v0;
  c.e = c.separated ? v_rel / v0 : 0.0;
  return c;
}

double analytic_restitution(double zeta) {
  return zeta < 1 ? std::exp(-zeta * pi / std::sqrt(1 - zeta * zeta)) : 0.0;
}

}  // namespace

static int run_example(int argc, char** argv) {
  auto const opt = examples::parse_options(argc, argv, "out/two_polygons_collide");
  contact::paper_law_parameters<double> const p;  // the paper's kn, ρ, ℓ (t_s = √(ρℓ²/kn))
  double const m = p.rho * p.ell * p.ell;         // each square: ρℓ² (= the mean polygon's mass)
  double const m_eff = m / 2;
  double const w0 = std::sqrt(p.kn / m_eff);  // = √2 / t_s
  // Step: 2.5e-4/ω0 (quick) or 6.25e-5/ω0 (paper), far below Gear's damping limit (γn·dt < 0.163 for pure drag,
  // here at most 7e-3). A coarser run at 4·dt measures the discretisation error.
  double const dt = (opt.paper_scale() ? 6.25e-5 : 2.5e-4) / w0;
  double const v0 = 0.01 * p.ell * w0;  // peak overlap depth ≈ 0.01 ℓ, as in the packings
  double const gap = 1e-3 * p.ell;
  // Tolerance. The dashpot force jumps from 0 to γn·m·v0 when the contact opens, and is γn·m·v_sep ≠ 0 when it
  // closes; a step-resolved contact misses a fraction of a step of that force at both ends, a relative error
  // of at most ~ γn·dt = 2ζ·ω0·dt in e. At the quick step and ζ ≤ 0.9 that bound is 4.5e-4, so 1e-3 relative
  // leaves a factor 2 (measured: ≤ 1e-4 at dt, ≤ 4.5e-4 at 4·dt, where the bound is 1.8e-3). Over-damped runs
  // (analytic e = 0) never separate: MATCH when the residual separation speed after 30 ζ/ω0 is below 1e-3 v0.
  double const tol_rel = 1e-3, tol_abs_overdamped = 1e-3;

  double const zeta_paper = 1 / (2 * std::sqrt(2.0) * p.alpha1);  // γn = 1/(α1 t_s), ω0 = √2/t_s → 3.54
  std::vector<double> zetas = {0.0, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 0.9, 1.5, zeta_paper};

  polygrain::io::csv_writer csv((opt.out / "two_polygons_collide.csv").string(),
                                {"zeta", "alpha1", "gamma_n_ts", "e_analytic", "e_measured", "e_measured_4dt",
                                 "rel_error", "rel_error_4dt", "separated", "contact_steps", "residual_speed",
                                 "status"});
  std::ofstream js(opt.out / "summary.json");
  polygrain::io::json_writer j(js);
  j.begin_object()
      .member("example", "two_polygons_collide: restitution of the paper's law vs exp(-zeta pi/sqrt(1-zeta^2))")
      .member("fidelity", opt.fidelity)
      .member("integrator", "gear5 (positions_and_velocities corrector)")
      .member("kn_Pa", p.kn)
      .member("rho_kg_m3", p.rho)
      .member("ell_m", p.ell)
      .member("t_s", p.characteristic_time())
      .member("omega0_ts", w0 * p.characteristic_time())
      .member("dt_over_inv_omega0", dt * w0)
      .member("v0_m_s", v0)
      .member("tolerance_relative", tol_rel)
      .member("tolerance_overdamped_absolute", tol_abs_overdamped)
      .key("runs")
      .begin_array();
  bool all = true;
  double worst_spurious = 0;
  for (double zeta : zetas) {
    double const gamma_n = 2 * zeta * w0;
    double const t_max = zeta < 1 ? 3 * pi / (w0 * std::sqrt(1 - zeta * zeta)) : 30 * zeta / w0;
    double const e_a = analytic_restitution(zeta);
    auto const fine = collide(p, gamma_n, dt, v0, gap, t_max);
    auto const coarse = collide(p, gamma_n, 4 * dt, v0, gap, t_max);
    worst_spurious = std::max({worst_spurious, fine.max_abs_omega, fine.max_abs_vy});
    double rel = 0, rel4 = 0;
    bool ok = false;
    if (zeta < 1) {
      rel = (fine.e - e_a) / e_a;
      rel4 = (coarse.e - e_a) / e_a;
      ok = fine.separated && std::abs(rel) <= tol_rel;
    } else {
      rel = fine.residual_speed;  // absolute, e_a = 0
      rel4 = coarse.residual_speed;
      ok = !fine.separated && std::abs(fine.residual_speed) <= tol_abs_overdamped;
    }
    all = all && ok;
    double const alpha1 = zeta > 0 ? 1 / (gamma_n * p.characteristic_time()) : INFINITY;
    csv.row(zeta, alpha1, gamma_n * p.characteristic_time(), e_a, fine.e, coarse.e, rel, rel4, int(fine.separated),
            fine.contact_steps, fine.residual_speed, ok ? "MATCH" : "MISS");
    j.begin_object()
        .member("zeta", zeta)
        .member("alpha1", alpha1)
        .member("paper_alpha1", zeta == zeta_paper)
        .member("e_analytic", e_a)
        .member("e_measured", fine.e)
        .member("e_measured_4dt", coarse.e)
        .member(zeta < 1 ? "relative_error" : "residual_separation_speed_over_v0", rel)
        .member(zeta < 1 ? "relative_error_4dt" : "residual_separation_speed_over_v0_4dt", rel4)
        .member("separated", fine.separated)
        .member("contact_steps", static_cast<unsigned long long>(fine.contact_steps))
        .member("status", ok ? "MATCH" : "MISS")
        .end_object();
    std::fprintf(stderr, "zeta %-7.4g e_analytic %-12.6g e_measured %-12.6g (4dt: %-12.6g) %s %.3g  %s\n", zeta,
                 e_a, fine.e, coarse.e, zeta < 1 ? "rel.err" : "resid.", rel, ok ? "MATCH" : "MISS");
  }
  bool const no_spin = worst_spurious < 1e-12;  // aligned squares: no torque, no transverse force
  all = all && no_spin;
  j.end_array()
      .member("max_spurious_omega_or_vy", worst_spurious)
      .member("no_spurious_rotation", no_spin ? "MATCH" : "MISS")
      .member("status", all ? "MATCH" : "MISS")
      .end_object();
  js << '\n';
  return all ? 0 : 1;
}

// An error (a bad option value aside, which exits with 2) ends the program with "two_polygons_collide: <what>" and exit code 1.
int main(int argc, char** argv) { return examples::main_reporting_errors("two_polygons_collide", argc, argv, run_example); }
