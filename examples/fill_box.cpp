// SPDX-License-Identifier: MIT
// Filling a box: a Voronoi sample (5×5 smoke, 10×10 quick, 20×20 paper) is spread out, poured under gravity into a
// biaxial_walls box, and pressed from above by the top wall (it approaches at a prescribed speed, then servo-controls
// σ = 1e-3 kn, the paper's p/kn). VTK snapshots of the polygons, the contacts and the four walls, with their ParaView
// .vtk.series files, go into --out; docs/output.md walks through them. Also writes fill_box.csv and summary.json.
//
// Reduced units of the paper (docs/model.md §1.1): lengths in ℓ (the Voronoi lattice spacing), stresses in kn,
// densities in ρ, so times are in t_s = √(ρℓ²/kn), forces (per unit thickness) in kn·ℓ, velocities in ℓ/t_s.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "common/example_cli.hpp"
#include "polygrain/boundary/biaxial_walls.hpp"
#include "polygrain/contact/paper_law.hpp"
#include "polygrain/engine/scene.hpp"
#include "polygrain/engine/simulation.hpp"
#include "polygrain/geometry/sample.hpp"
#include "polygrain/geometry/voronoi_tessellation.hpp"
#include "polygrain/integrate/velocity_verlet.hpp"
#include "polygrain/io/csv_writer.hpp"
#include "polygrain/io/json_writer.hpp"
#include "polygrain/io/vtk_writer.hpp"

using v2 = polygrain::vec2<double>;
namespace boundary = polygrain::boundary;
using boundary::wall_side;
using walls_t = boundary::biaxial_walls<double>;
using sim_t = polygrain::simulation<polygrain::contact::paper_law<double>, polygrain::integrate::velocity_verlet<double>,
                                    walls_t>;

namespace {

double kinetic_energy(sim_t const& sim) {
  auto const& b = sim.bodies();
  double e = 0;
  for (std::size_t i = 0; i < sim.size(); ++i)
    e += 0.5 * (b.mass[i] * b.v[i].squaredNorm() + b.inertia[i] * b.omega[i] * b.omega[i]);
  return e;
}

}  // namespace

static int run_example(int argc, char** argv) {
  auto const opt = examples::parse_options(argc, argv, "out/fill_box");
  int const n = opt.paper_scale() ? 20 : opt.smoke() ? 5 : 10;
  // The paper's law in reduced units: kn = 1, ζ = 0.33, μ = 0.25, α1 = 0.1 (γn = 10/t_s), α2 = 0.5 (γt = 2/t_s).
  double const ell = 1, rho = 1, kn = 1;
  auto const law = polygrain::contact::make_paper_law<double>(kn, 0.33, 0.25, 10.0, 2.0, 1e-9 * ell);
  auto const smp = polygrain::geometry::build_sample(polygrain::geometry::voronoi_tessellation<double>(n, n, ell, opt.seed));
  auto scene = polygrain::engine::make_scene(smp.polygons, rho);

  // Spread the zero-void sample by 1.2 about its bottom centre: scaling the centroids of convex polygons that
  // touch (or are apart) moves each pair apart along the line that separates them, so no two overlap and every
  // pair has a gap of about 0.2 ℓ to close as the grains fall.
  double const spread = 1.2;
  v2 const anchor(0.5 * smp.width, 0);
  v2 lo = v2::Constant(std::numeric_limits<double>::max()), hi = -lo;
  double grain_area = 0;
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    v2 const c = scene.bodies.x[i];
    scene.bodies.x[i] = anchor + spread * (c - anchor);
    for (auto const& p : smp.polygons[i].world_vertices()) {
      v2 const q = p - c + scene.bodies.x[i];
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
    grain_area += smp.polygons[i].area();
  }

  // The box: 0.05 ℓ of clearance at the sides and the floor, the top wall 1 ℓ above the highest vertex. Wall
  // stiffness and damping are the contacts' (kn, γn).
  double const clearance = 0.05 * ell;
  walls_t walls(v2(lo.x() - clearance, lo.y() - clearance), v2(hi.x() + clearance, hi.y() + ell), kn, 10.0, 1e-9 * ell);

  // Gravity such that the weight of the settled column, ρ g H over H ≈ n ℓ, is the piston's stress σ: the floor then
  // carries twice what the piston applies. σ = 1e-3 kn is the paper's p/kn (160 kPa on 160 MPa).
  double const sigma = 1e-3 * kn;
  double const g = sigma / (rho * n * ell);
  double const dt = 0.02;  // velocity Verlet: stable to ~0.06 t_s on Voronoi packings (docs/integrators.md)
  // Phases, in t_s: the pour (the top row falls ~0.2 n ℓ + clearance: √(2h/g) ≈ 100–300 t_s, then settles), the
  // approach of the top wall at 0.05 ℓ/t_s until it touches a grain, and the press under the servo.
  double const fill_time = opt.smoke() ? 200 : opt.paper_scale() ? 1200 : 600;
  double const press_time = opt.smoke() ? 100 : opt.paper_scale() ? 800 : 400;
  double const approach_speed = 0.05 * ell;
  double const servo_gain = 20 * ell;  // gain·kn·dt/ℓ = 0.4, inside the stable range (~1; docs/concepts/boundary_driver.md)
  std::size_t const snapshot_every = std::size_t(20 / dt + 0.5);  // a snapshot every 20 t_s

  sim_t sim(std::move(scene), law, {}, walls);
  sim.set_gravity(v2(0, -g));
  double total_mass = 0;
  for (std::size_t i = 0; i < sim.size(); ++i) total_mass += sim.bodies().mass[i];

  polygrain::io::vtk_writer vtk(opt.out, "fill_box");
  polygrain::io::csv_writer csv((opt.out / "fill_box.csv").string(),
                                {"snapshot", "time", "phase", "top_wall_y", "box_height", "packing_fraction",
                                 "stress_top", "stress_bottom", "stress_left", "stress_right", "kinetic_energy",
                                 "contacts"});
  char const* phase = "fill";
  auto record = [&] {
    auto const& w = sim.boundary();
    csv.row(vtk.count(), sim.time(), phase, w.position(wall_side::top), w.height(), grain_area / (w.width() * w.height()),
            w.stress(wall_side::top), w.stress(wall_side::bottom), w.stress(wall_side::left), w.stress(wall_side::right),
            kinetic_energy(sim), sim.contacts().size());
    vtk.write(sim);
  };
  std::size_t steps = 0;
  auto advance = [&](std::size_t count) {
    for (std::size_t k = 0; k < count; ++k) {
      sim.step(dt);
      if (++steps % snapshot_every == 0) record();
    }
  };

  sim.step(dt);  // one step so that the walls, world vertices and contacts describe a computed state
  ++steps;
  record();
  advance(std::size_t(fill_time / dt + 0.5));
  double const fill_kinetic = kinetic_energy(sim);

  phase = "approach";
  sim.boundary().set_control(wall_side::top, boundary::wall_control<double>::prescribed_velocity(-approach_speed));
  // The gap between the top wall and the highest grain after the pour, plus 0.5 ℓ: the approach's longest travel.
  double top_grain = -std::numeric_limits<double>::max();
  for (std::size_t i = 0; i < sim.size(); ++i)
    for (auto const& p : sim.world_vertices(i)) top_grain = std::max(top_grain, double(p.y()));
  double const gap = sim.boundary().position(wall_side::top) - top_grain;
  // The packing of the poured grains: their area over the box up to the highest grain.
  double const fill_packing =
      grain_area / (sim.boundary().width() * (top_grain - sim.boundary().position(wall_side::bottom)));
  std::size_t const max_approach = std::size_t((gap + 0.5 * ell) / approach_speed / dt + 0.5);
  std::size_t approach = 0;
  for (; approach < max_approach && sim.boundary().contact_count(wall_side::top) == 0; ++approach) advance(1);
  bool const touched = sim.boundary().contact_count(wall_side::top) > 0;

  phase = "press";
  sim.boundary().set_control(wall_side::top, boundary::wall_control<double>::servo(sigma, servo_gain));
  advance(std::size_t(press_time / dt + 0.5));
  if (steps % snapshot_every != 0) record();  // the final state

  auto const& w = sim.boundary();
  double const weight = total_mass * g;
  double const piston_error = std::abs(w.stress(wall_side::top) - sigma) / sigma;
  // Frictionless walls: the side walls take no vertical load, so at rest the floor carries the weight and the piston.
  double const floor_balance = (w.force(wall_side::bottom) - w.force(wall_side::top)) / weight;
  double const packing = grain_area / (w.width() * w.height());
  bool files_ok = vtk.count() > 1 && vtk.boundary_count() == vtk.count() &&
                  std::filesystem::exists(vtk.series_file()) && std::filesystem::exists(vtk.boundary_series_file());
  for (std::size_t k = 0; files_ok && k < vtk.count(); ++k)
    files_ok = std::filesystem::file_size(vtk.bodies_file(k)) > 0 && std::filesystem::file_size(vtk.boundary_file(k)) > 0 &&
               std::filesystem::exists(vtk.contacts_file(k));
  // At smoke fidelity the pour and the press are too short to settle: only the files are checked there.
  bool const at_target = piston_error < 0.05;
  bool const balanced = std::abs(floor_balance - 1) < 0.05;
  bool const ok = files_ok && touched && (opt.smoke() || (at_target && balanced));

  std::ofstream js(opt.out / "summary.json");
  polygrain::io::json_writer j(js);
  j.begin_object()
      .member("example", "fill_box: a Voronoi sample poured into a biaxial_walls box and pressed, VTK snapshots")
      .member("fidelity", opt.fidelity)
      .member("seed", static_cast<unsigned long long>(opt.seed))
      .member("polygons", static_cast<unsigned long long>(sim.size()))
      .member("units", "reduced: lengths in l, stresses in kn, times in t_s = sqrt(rho l^2/kn)")
      .member("dt_ts", dt)
      .member("gravity_kn_per_rho_l", g)
      .member("target_stress_kn", sigma)
      .member("steps", static_cast<unsigned long long>(steps))
      .member("approach_steps", static_cast<unsigned long long>(approach))
      .member("snapshots", static_cast<unsigned long long>(vtk.count()))
      .member("series_file", vtk.series_file().filename().string())
      .member("boundary_series_file", vtk.boundary_series_file().filename().string())
      .member("kinetic_energy_after_fill", fill_kinetic)
      .member("packing_fraction_after_fill", fill_packing)
      .member("packing_fraction", packing)
      .member("box_width", double(w.width()))
      .member("box_height", double(w.height()))
      .member("stress_top", double(w.stress(wall_side::top)))
      .member("stress_bottom", double(w.stress(wall_side::bottom)))
      .member("stress_left", double(w.stress(wall_side::left)))
      .member("stress_right", double(w.stress(wall_side::right)))
      .member("piston_relative_error", piston_error)
      .member("floor_force_minus_piston_over_weight", floor_balance)
      .member("final_contacts", static_cast<unsigned long long>(sim.contacts().size()))
      .member("files_written", files_ok ? "MATCH" : "MISS")
      .member("piston_touched", touched ? "MATCH" : "MISS")
      .member("piston_at_target", at_target ? "MATCH" : "MISS")
      .member("floor_carries_weight_and_piston", balanced ? "MATCH" : "MISS")
      .end_object();
  js << '\n';
  std::fprintf(stderr,
               "fill_box: %zu snapshots in %s (open %s in ParaView); packing %.3f -> %.3f, piston %.4g (target %.4g), "
               "floor - piston = %.4f x weight\n",
               vtk.count(), opt.out.string().c_str(), vtk.series_file().filename().string().c_str(), fill_packing,
               packing, double(w.stress(wall_side::top)), sigma, floor_balance);
  return ok ? 0 : 1;
}

// An error (a bad option value aside, which exits with 2) ends the program with "fill_box: <what>" and exit code 1.
int main(int argc, char** argv) { return examples::main_reporting_errors("fill_box", argc, argv, run_example); }
