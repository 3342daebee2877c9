// SPDX-License-Identifier: MIT
// The paper's calibration biaxial test (docs/model.md §2, last paragraph; errata 24): a Voronoi sample compressed to
// σ1 = σ3 = p0, then σ3 held while σ1 rises in relaxed steps until a step finds no equilibrium. Reports E_init,
// ν_init, the friction angle and the dilatancy angle against the paper. Writes biaxial.csv and summary.json
// (docs/examples/biaxial_calibration.md).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include "common/comparison.hpp"
#include "common/example_cli.hpp"
#include "common/lab_presets.hpp"
#include "polygrain/analysis/boundary_stress.hpp"
#include "polygrain/analysis/strain_gauge.hpp"
#include "polygrain/analysis/strain_vector.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/io/csv_writer.hpp"
#include "polygrain/io/json_writer.hpp"
#include "polygrain/io/progress_meter.hpp"
#include "polygrain/protocol/follow_path.hpp"
#include "polygrain/protocol/lab_simulation.hpp"
#include "polygrain/protocol/prepare_state.hpp"
#include "polygrain/protocol/relax.hpp"
#include "polygrain/protocol/stress_path.hpp"

namespace pp = polygrain::protocol;
namespace pa = polygrain::analysis;
using mat2 = Eigen::Matrix<double, 2, 2>;

namespace {

double const pi = 3.14159265358979323846;
double degrees(double radians) { return radians * 180 / pi; }

/// One loading step: the state after the ramp to sigma1 and the relaxation that followed.
struct step_record {
  int step = 0;
  double sigma1 = 0, sigma3 = 0;      ///< applied (Pa)
  double s11 = 0, s22 = 0, s12 = 0;   ///< boundary stress measured on the contour's load (Pa)
  mat2 eps = mat2::Zero();            ///< Bagi strain relative to the isotropic state, extension positive
  pa::strain_vector<double> d;        ///< this step's increment (de, dγ), compaction positive
  bool relaxed = false;               ///< reached equilibrium (within the preset's cap or the extension)
  bool late = false;                  ///< ... but only in the extension (the preset's cap was not enough)
  bool fell_apart = false;            ///< the contour could not be followed (numerical_error): no equilibrium
  double relax_time = 0;              ///< t_s, extension included
  double drift = 0;                   ///< relax()'s last strain drift
  double relax_strain = 0;            ///< |dε| accumulated while relaxing (after the ramp), as (de, dγ) magnitude
  int flag() const { return relaxed ? (late ? 2 : 1) : 0; }
  double q_over_p() const { return (sigma1 - sigma3) / (sigma1 + sigma3); }
  double axial() const { return -eps(0, 0); }                   ///< compression positive
  double volumetric() const { return -(eps(0, 0) + eps(1, 1)); }  ///< compaction positive
};

/// Where the motion of a state that finds no equilibrium goes: the bodies' displacements over a time window
/// minus their best affine fit Δx = T + G (x − c) (translation, rotation and uniform strain), i.e. the
/// non-affine part r_i. share3 = the part of Σ|r_i|² carried by the 3 most mobile bodies; participation
/// = (Σ|r|²)²/(N Σ|r|⁴) (1: every body alike, 1/N: one body). `spin` = the rotation of the fit per t_s.
struct failure_motion {
  double share3 = 0, participation = 0, spin = 0;
  int top_on_contour = 0;  ///< how many of the 3 most mobile bodies own contour segments
  std::vector<std::size_t> top;
  std::vector<polygrain::vec2<double>> top_position;  ///< their positions relative to the centroid
};

template <class Sim>
failure_motion measure_failure_motion(Sim& sim, double dt, double window_time, double t_s) {
  using v2 = polygrain::vec2<double>;
  auto const x0 = sim.bodies().x;
  auto const n_steps = static_cast<long>(std::llround(window_time * t_s / dt));
  for (long s = 0; s < n_steps; ++s) sim.step(dt);
  auto const& x = sim.bodies().x;
  std::size_t const n = sim.size();
  v2 c = v2::Zero();
  for (std::size_t i = 0; i < n; ++i) c += x0[i];
  c /= double(n);
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Matrix<double, 3, 2> B = Eigen::Matrix<double, 3, 2>::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector3d const a(1, x0[i].x() - c.x(), x0[i].y() - c.y());
    A += a * a.transpose();
    B += a * v2(x[i] - x0[i]).transpose();
  }
  Eigen::Matrix<double, 3, 2> const fit = A.lu().solve(B);  // rows: T, then G^T
  failure_motion m;
  m.spin = (fit(1, 1) - fit(2, 0)) / 2 / window_time;  // (∂u_y/∂x − ∂u_x/∂y)/2
  std::vector<std::pair<double, std::size_t>> r2(n);
  double sum2 = 0, sum4 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector3d const a(1, x0[i].x() - c.x(), x0[i].y() - c.y());
    double const q = (v2(x[i] - x0[i]) - v2(fit.transpose() * a)).squaredNorm();
    r2[i] = {q, i};
    sum2 += q;
    sum4 += q * q;
  }
  std::sort(r2.rbegin(), r2.rend());
  double top = 0;
  for (std::size_t k = 0; k < std::min<std::size_t>(3, n); ++k) {
    top += r2[k].first;
    m.top.push_back(r2[k].second);
    m.top_position.push_back(v2(x[r2[k].second] - c));
    m.top_on_contour += sim.boundary().on_contour()[r2[k].second] ? 1 : 0;
  }
  m.share3 = sum2 > 0 ? top / sum2 : 0;
  m.participation = sum4 > 0 ? sum2 * sum2 / (double(n) * sum4) : 0;
  return m;
}

char const* verdict(bool ok) { return ok ? "MATCH" : "MISS"; }
bool within(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

}  // namespace

static int run_example(int argc, char** argv) {
  auto const opt = examples::parse_options(argc, argv, "out/biaxial_calibration", examples::lattice_option::accepted);
  auto const preset = examples::make_lab_preset(opt);
  auto const& prm = preset.protocol;
  // A step that misses the preset's cap is relaxed for up to `extension` more caps before it counts as failed:
  // near the peak the relaxation time grows without bound (the tangent stiffness goes to zero), and a step can
  // miss the cap while still creeping towards an equilibrium (measured: docs/examples/biaxial_calibration.md).
  int const extension = 4;
  auto const wall_start = std::chrono::steady_clock::now();
  std::clock_t const cpu_start = std::clock();

  double const p0 = preset.pressure;
  // Step of σ1: 0.05 p0 (full and paper) resolves q/p near the peak to ~0.013 (φ_f to ~1°); quick takes 0.1 p0 (half the
  // steps: the quick main job must stay within minutes), smoke 0.2 p0.
  double const dsigma1 = (opt.smoke() ? 0.2 : opt.paper_scale() ? 0.05 : 0.1) * p0;
  double const sigma1_cap = 10 * p0;  // safety cap σ1 = 10 σ3 (q/p = 0.82, beyond any stable state of μ = 0.25)
  int const max_steps = int(std::lround((sigma1_cap - p0) / dsigma1));
  double const dt = prm.time_step(), t0 = prm.loading_time(), t_s = prm.t_s();

  auto sim = pp::make_lab_simulation(preset.sample(), prm);
  auto const prep_stages = pp::preparation_stages(p0, 0.0, prm);
  polygrain::io::progress_meter meter("biaxial_calibration (ramps; failure usually ends it early)",
                                      double(prep_stages) + max_steps);
  auto const prep = pp::prepare_state(sim, p0, 0.0, prm, &meter);

  auto measure_stress = [&](step_record& r) {
    auto const& load = sim.boundary().load();
    mat2 const s = pa::boundary_stress(load.points, load.forces, load.area);
    r.s11 = s(0, 0);
    r.s22 = s(1, 1);
    r.s12 = (s(0, 1) + s(1, 0)) / 2;
  };
  auto const gauge0 = pa::strain_gauge<double>::of(sim);
  step_record iso;
  iso.sigma1 = iso.sigma3 = p0;
  iso.relaxed = prep.relaxation.converged;
  iso.relax_time = prep.relaxation.time;
  iso.drift = prep.relaxation.strain_drift;
  measure_stress(iso);

  std::vector<step_record> steps{iso};
  bool failed = false;
  for (int k = 1; k <= max_steps && !failed; ++k) {
    step_record r;
    r.step = k;
    r.sigma3 = p0;
    r.sigma1 = p0 + k * dsigma1;
    auto const gauge = pa::strain_gauge<double>::of(sim);
    try {
      auto const ramp = pp::stress_path<double>::from_principal({sim.boundary().sigma1(), p0}, {r.sigma1, p0}, t0,
                                                                prm.shape);
      pp::follow_path(sim, ramp, dt);
      auto const ramp_end = pa::strain_gauge<double>::of(sim);
      auto rr = pp::relax(sim, dt, t_s, prm.relaxation);
      r.relax_time = rr.time;
      // The extension in chunks of one cap, so that the meter reports during it. Equivalent to one relax() over
      // extension·cap: relax() restarts its drift gauge at every check, the cap is a multiple of the window and
      // min_time = 0 in every preset.
      for (int c = 0; c < extension && !rr.converged; ++c) {
        rr = pp::relax(sim, dt, t_s, prm.relaxation);
        r.late = rr.converged;
        r.relax_time += rr.time;
        meter.add(0);
      }
      r.relaxed = rr.converged;
      r.drift = rr.strain_drift;
      r.relax_strain = pa::strain_vector<double>::from_tensor(ramp_end.strain(sim)).magnitude();
      r.eps = gauge0.strain(sim);
      r.d = pa::strain_vector<double>::from_tensor(gauge.strain(sim));
      measure_stress(r);
    } catch (polygrain::numerical_error const& e) {
      // The contour cracked open or lost its way while σ1 was raised: no equilibrium at this stress.
      std::fprintf(stderr, "biaxial_calibration: step %d (sigma1 = %.4g kPa): %s\n", k, r.sigma1 / 1e3, e.what());
      r.fell_apart = true;
      r.eps = mat2::Constant(std::numeric_limits<double>::quiet_NaN());
      r.d = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(), 0};
      r.s11 = r.s22 = r.s12 = std::numeric_limits<double>::quiet_NaN();
    }
    failed = !r.relaxed;
    steps.push_back(r);
    meter.add(1);
  }
  meter.finish();

  // How the failed state moves: 10 more relaxation windows at the failure stress, then the non-affine part of
  // the displacements. A few contour polygons squeezed out of a corner is a small-sample artefact; motion
  // spread over the sample is the failure of the material.
  failure_motion motion;
  bool const motion_measured = failed && !steps.back().fell_apart;
  if (motion_measured) {
    try {
      motion = measure_failure_motion(sim, dt, 10 * prm.relaxation.window, t_s);
    } catch (polygrain::numerical_error const& e) {
      std::fprintf(stderr, "biaxial_calibration: after failure: %s\n", e.what());
    }
  }
  std::string const mode =
      !failed            ? "no failure"
      : !motion_measured ? "the contour came apart"
      : motion.share3 > 0.5
          ? (motion.top_on_contour >= 2 ? "local: a few contour polygons move (extrusion at the boundary)"
                                        : "local: a few interior polygons move")
          : "distributed over the sample";

  {
    polygrain::io::csv_writer csv((opt.out / "biaxial.csv").string(),
                                  {"step", "sigma1", "sigma3", "q_over_p", "eps1", "eps3", "de", "dgamma", "relaxed",
                                   "relax_time_ts", "eps12", "eps_axial", "eps_vol", "sigma11_measured",
                                   "sigma22_measured", "strain_drift", "relax_strain"});
    for (auto const& r : steps)
      csv.row(r.step, r.sigma1, r.sigma3, r.q_over_p(), r.eps(0, 0), r.eps(1, 1), r.d.de, r.d.dgamma,
              r.flag(), r.relax_time, (r.eps(0, 1) + r.eps(1, 0)) / 2, r.axial(), r.volumetric(), r.s11,
              r.s22, r.drift, r.relax_strain);
  }

  // Stable steps: relaxed loading steps (index ≥ 1 in `steps`).
  std::vector<step_record const*> stable;
  for (std::size_t i = 1; i < steps.size(); ++i)
    if (steps[i].relaxed) stable.push_back(&steps[i]);
  double const nan = std::numeric_limits<double>::quiet_NaN();
  // Initial moduli from the first step (secant from the isotropic state): compression-positive axial strain
  // Δε_a = −Δε11 and volumetric strain Δε_v = −(Δε11 + Δε22). 2D convention of the (docs/model.md §1.11, errata 7):
  // Δε_a = Δσ1/E, Δε_v = (1 − ν)Δσ1/E, i.e. ν = 1 − Δε_v/Δε_a = −Δε22/Δε11.
  double E = nan, nu = nan, nu2 = nan;
  if (!stable.empty() && stable.front()->step == 1) {
    auto const& s = *stable.front();
    E = dsigma1 / s.axial();
    nu = 1 - s.volumetric() / s.axial();
  }
  // The second step's tangent ν from its own increment: Δε_a = (de + dγ)/2, Δε_v = de.
  if (stable.size() >= 2 && stable[1]->step == 2) {
    double const da = (stable[1]->d.de + stable[1]->d.dgamma) / 2;
    nu2 = 1 - stable[1]->d.de / da;
  }
  // Less sensitive to a single rearrangement (seed 1 at quick has one in step 2): the medians of the steps'
  // tangent values, E_k = Δσ1/Δε_a and ν_k = 1 − de/Δε_a with Δε_a = (de + dγ)/2, over the stable steps with
  // q/p ≤ 0.1 before the first unstable one (4 steps at quick, 1 at smoke).
  std::vector<double> E_k, nu_k;
  for (std::size_t i = 1; i < steps.size() && steps[i].relaxed && steps[i].q_over_p() <= 0.1 + 1e-12; ++i) {
    double const da = (steps[i].d.de + steps[i].d.dgamma) / 2;
    E_k.push_back(dsigma1 / da);
    nu_k.push_back(1 - steps[i].d.de / da);
  }
  auto median = [&](std::vector<double> v) {
    if (v.empty()) return nan;
    std::sort(v.begin(), v.end());
    std::size_t const m = v.size() / 2;
    return v.size() % 2 ? v[m] : (v[m - 1] + v[m]) / 2;
  };
  std::size_t const n_fit = E_k.size();
  double const E_fit = median(E_k), nu_fit = median(nu_k);
  // If the paper's slope meant the 3D triaxial relation ε_v = (1 − 2ν)ε_a instead, the same slope would give:
  double const nu_triaxial = (1 - (1 - nu)) / 2;
  // The same numbers as 3D plane-strain constants: ε33 = 0 gives ν_2D = ν'/(1 − ν'), E_2D = E'/(1 − ν'²).
  double const nu_ps = nu / (1 + nu);
  double const E_ps = E * (1 - nu_ps * nu_ps);

  // Friction angle: sin φ_f = max q/p over the stable steps (q/p = sin φ on the Mohr circle of a cohesionless
  // material). Dilatancy: sin ψ_d = −Σde/Σdγ over the last (up to) 3 stable steps, compaction positive.
  double qp_max = 0, phi = nan, psi = nan, ratio = nan;
  for (auto const* s : stable) qp_max = std::max(qp_max, s->q_over_p());
  if (!stable.empty()) phi = degrees(std::asin(qp_max));
  // The strict reading: the last state before the first step that missed the preset's cap.
  double qp_strict = 0;
  std::size_t late_steps = 0;
  bool strict_open = true;
  for (auto const* s : stable) {
    late_steps += s->late;
    strict_open = strict_open && !s->late;
    if (strict_open) qp_strict = std::max(qp_strict, s->q_over_p());
  }
  double const phi_strict = stable.empty() ? nan : degrees(std::asin(qp_strict));
  std::size_t const n_psi = std::min<std::size_t>(3, stable.size());
  if (n_psi > 0) {
    double de = 0, dg = 0;
    for (std::size_t i = stable.size() - n_psi; i < stable.size(); ++i) {
      de += stable[i]->d.de;
      dg += stable[i]->d.dgamma;
    }
    ratio = -de / dg;
    if (std::abs(ratio) <= 1) psi = degrees(std::asin(ratio));
  }
  // The same over the last (up to) 5 stable steps: a 10×10 sample's increments near the peak are noisy.
  double psi5 = nan;
  if (stable.size() >= 5) {
    double de = 0, dg = 0;
    for (std::size_t i = stable.size() - 5; i < stable.size(); ++i) {
      de += stable[i]->d.de;
      dg += stable[i]->d.dgamma;
    }
    if (std::abs(de / dg) <= 1) psi5 = degrees(std::asin(-de / dg));
  }
  // Contractancy → dilatancy: the stable state of largest volumetric compaction (single dilating increments
  // occur earlier, at rearrangements, and are followed by compaction again).
  double qp_dilation = nan, ev_max = -std::numeric_limits<double>::infinity();
  for (auto const* s : stable)
    if (s->volumetric() > ev_max) {
      ev_max = s->volumetric();
      qp_dilation = s->q_over_p();
    }
  bool const reached_cap = !failed;
  step_record const& last = steps.back();

  // Plumbing checks (not the paper): finite numbers, relaxed isotropic state, the measured boundary stress equal
  // to the applied one on every relaxed state, a positive stiffness, and the run ended by failure or by the cap.
  bool finite = true, stress_ok = true;
  double worst_stress = 0;
  for (auto const& r : steps) {
    if (!r.relaxed) continue;
    finite = finite && r.eps.allFinite() && std::isfinite(r.d.de) && std::isfinite(r.d.dgamma) &&
             std::isfinite(r.s11) && std::isfinite(r.s22);
    double const err = std::max({std::abs(r.s11 - r.sigma1) / r.sigma1, std::abs(r.s22 - r.sigma3) / r.sigma3,
                                 std::abs(r.s12) / r.sigma3});
    worst_stress = std::max(worst_stress, err);
  }
  stress_ok = worst_stress < 1e-4;
  bool const iso_ok = prep.relaxation.converged;
  bool const stiffness_ok = std::isfinite(E) && E > 0 && std::isfinite(nu);
  bool const worked = finite && stress_ok && iso_ok && stiffness_ok && !stable.empty();
  double const seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  double const cpu_seconds = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;

  std::ofstream js(opt.out / "summary.json");
  polygrain::io::json_writer j(js);
  j.begin_object()
      .member("example",
              "biaxial_calibration: stress-controlled biaxial test at constant sigma3 (docs/model.md §2, errata 24)");
  preset.write(j);
  j.member("p0_Pa", p0)
      .member("dsigma1_Pa", dsigma1)
      .member("sigma1_cap_Pa", sigma1_cap)
      .member("t0_ts", prm.alpha4)
      .member("preparation_stages", static_cast<unsigned long long>(prep.stages))
      .member("preparation_relaxed", prep.all_relaxed)
      .member("loading_steps", static_cast<unsigned long long>(steps.size() - 1))
      .member("stable_steps", static_cast<unsigned long long>(stable.size()))
      .member("ended_by", failed ? (last.fell_apart ? "failure: the contour came apart" : "failure: relax hit its cap")
                                 : "safety cap sigma1 = 10 sigma3")
      .member("failure_sigma1_Pa", failed ? last.sigma1 : nan)
      .member("failure_q_over_p", failed ? last.q_over_p() : nan)
      .member("failure_relax_time_ts", failed ? last.relax_time : nan)
      .member("failure_strain_drift", failed ? last.drift : nan)
      .member("failure_relax_strain", failed ? last.relax_strain : nan)
      .member("failure_mode", mode)
      .member("failure_nonaffine_share_top3", motion_measured ? motion.share3 : nan)
      .member("failure_participation_ratio", motion_measured ? motion.participation : nan)
      .member("failure_top3_on_contour", motion_measured ? motion.top_on_contour : -1)
      .member("failure_spin_rad_per_ts", motion_measured ? motion.spin : nan);
  j.key("failure_top3_bodies").begin_array();
  for (std::size_t k = 0; k < motion.top.size(); ++k)
    j.begin_object()
        .member("body", static_cast<unsigned long long>(motion.top[k]))
        .member("x_from_centroid_ell", motion.top_position[k].x() / prm.material.ell)
        .member("y_from_centroid_ell", motion.top_position[k].y() / prm.material.ell)
        .end_object();
  j.end_array();
  j.member("E_init_Pa", E)
      .member("E_init_over_kn", E / prm.material.kn)
      .member("nu_init", nu)
      .member(
          "nu_definition",
          "2D (docs/model.md §1.11): slope of volumetric vs axial strain = 1 - nu, i.e. nu = -deps22/deps11 over the "
          "first step of dsigma1 from the isotropic state")
      .member("nu_second_step_tangent", nu2)
      .member("tangent_steps_q_over_p_le_0_1", static_cast<unsigned long long>(n_fit))
      .member("E_tangent_median_Pa", E_fit)
      .member("nu_tangent_median", nu_fit)
      .member("volumetric_over_axial_slope_init", 1 - nu)
      .member("nu_if_slope_means_1_minus_2nu", nu_triaxial)
      .member("E_plane_strain_3D_Pa", E_ps)
      .member("nu_plane_strain_3D", nu_ps)
      .member("plane_strain_note", "3D constants with eps33 = 0: nu_2D = nu'/(1 - nu'), E_2D = E'/(1 - nu'^2)")
      .member("max_stable_q_over_p", qp_max)
      .member("friction_angle_deg", phi)
      .member("dilatancy_steps", static_cast<unsigned long long>(n_psi))
      .member("minus_de_over_dgamma_near_peak", ratio)
      .member("dilatancy_angle_deg", psi)
      .member("dilatancy_angle_5_steps_deg", psi5)
      .member("q_over_p_at_max_compaction", qp_dilation)
      .member("max_volumetric_compaction", ev_max)
      .member("relax_extension_caps", extension)
      .member("late_steps", static_cast<unsigned long long>(late_steps))
      .member("max_q_over_p_within_preset_cap", qp_strict)
      .member("friction_angle_within_preset_cap_deg", phi_strict)
      .member("boundary_stress_max_rel_error", worst_stress)
      .member("run_seconds", seconds)
      .member("cpu_seconds", cpu_seconds);
  j.key("paper").begin_object()
      .member("nu_init", 0.07)
      .member("nu_init_tolerance", "0.04-0.10")
      .member("nu_init_status", verdict(within(nu, 0.04, 0.10)))
      .member("friction_angle_deg", "30-40")
      .member("friction_angle_tolerance_deg", "27-43")
      .member("friction_angle_status", verdict(within(phi, 27, 43)))
      .member("dilatancy_angle_deg", "20-30")
      .member("dilatancy_angle_tolerance_deg", "15-35")
      .member("dilatancy_angle_status", verdict(within(psi, 15, 35)))
      .member("hostun_sand_experiment", "friction 40-45 deg, dilatancy 7-14 deg")
      .member("errata_24", "30-40 deg means peak q/p = 0.50-0.64, yet the paper probes q/p = 0.7 (272/48 kPa)")
      .end_object();
  {
    using examples::comparison;
    examples::write_comparisons(
        j,
        {comparison::between("biaxial.nu_init", "initial Poisson ratio nu (2D: slope of eps_v vs eps_a = 1 - nu)", nu,
                             0.04, 0.10, "0.07"),
         comparison::between("biaxial.friction_angle", "friction angle phi_f = asin(max stable q/p) (deg)", phi, 27, 43,
                             "30-40"),
         comparison::between("biaxial.dilatancy_angle", "dilatancy angle psi_d = asin(-de/dgamma) near the peak (deg)",
                             psi, 15, 35, "20-30")},
        opt.out);
  }
  j.key("checks").begin_object()
      .member("isotropic_state_relaxed", verdict(iso_ok))
      .member("finite_numbers", verdict(finite))
      .member("boundary_stress_equals_applied", verdict(stress_ok))
      .member("positive_initial_stiffness", verdict(stiffness_ok))
      .member("reached_safety_cap_without_failure", reached_cap)
      .end_object();
  j.end_object();
  js << '\n';

  std::fprintf(stderr,
               "biaxial_calibration (%s, %dx%d, alpha4 %g): %zu stable steps, %s at sigma1 = %.4g kPa (q/p %.4f)\n"
               "  E_init = %.4g MPa (E/kn = %.4f), nu_init = %.4f [paper 0.07: %s] (plane strain 3D: E' = %.4g MPa, "
               "nu' = %.4f)\n"
               "  max stable q/p = %.4f -> phi_f = %.2f deg [30-40: %s]; -de/dgamma = %.4f -> psi_d = %.2f deg "
               "[20-30: %s]\n"
               "  median tangent over q/p <= 0.1 (%zu steps): E = %.4g MPa, nu = %.4f\n"
               "  (5 steps: psi_d = %.2f deg); max compaction at q/p = %.4f; nu with slope 1 - 2nu: %.4f\n"
               "  %zu steps relaxed only in the extension; within the preset's cap: q/p %.4f, phi_f %.2f deg\n"
               "  failed step: relaxed %.0f t_s, strain while relaxing %.3g, drift %.3g; motion: %s (top-3 share %.2f, "
               "participation %.3f)\n"
               "  boundary stress error %.2g; %.1f s (%.1f s CPU)\n",
               opt.fidelity.c_str(), preset.lattice, preset.lattice, prm.alpha4, stable.size(),
               failed ? "failure" : "cap", last.sigma1 / 1e3, last.q_over_p(), E / 1e6, E / prm.material.kn, nu,
               verdict(within(nu, 0.04, 0.10)), E_ps / 1e6, nu_ps, qp_max, phi, verdict(within(phi, 27, 43)), ratio,
               psi, verdict(within(psi, 15, 35)), n_fit, E_fit / 1e6, nu_fit, psi5, qp_dilation, nu_triaxial,
               late_steps, qp_strict, phi_strict, last.relax_time, last.relax_strain, last.drift, mode.c_str(),
               motion.share3, motion.participation, worst_stress,
               seconds, cpu_seconds);
  return worked ? 0 : 1;
}

// An error (a bad option value aside, which exits with 2) ends the program with "biaxial_calibration: <what>" and exit code 1.
int main(int argc, char** argv) { return examples::main_reporting_errors("biaxial_calibration", argc, argv, run_example); }
