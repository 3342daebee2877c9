// SPDX-License-Identifier: MIT
// A Voronoi sample (10×10 quick, 20×20 paper) slowly compressed by a simple driver that pushes the contour
// polygons towards the centre with a slowly ramped force, writing VTK snapshots (polygons with velocities,
// contacts with force vectors) and ParaView .vtk.series files into --out. Writes compression.csv, summary.json.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "common/example_cli.hpp"
#include "polygrain/contact/paper_law.hpp"
#include "polygrain/engine/scene.hpp"
#include "polygrain/engine/simulation.hpp"
#include "polygrain/geometry/sample.hpp"
#include "polygrain/geometry/voronoi_tessellation.hpp"
#include "polygrain/integrate/gear.hpp"
#include "polygrain/io/csv_writer.hpp"
#include "polygrain/io/json_writer.hpp"
#include "polygrain/io/vtk_writer.hpp"

using polygrain::vec2;
using v2 = vec2<double>;

namespace {

/// The driver: a Boundary with only the add_forces hook. Each contour polygon is pushed towards the centre of
/// the sample with a force that ramps linearly from 0 to `force` over `ramp` (time) and then stays: slow
/// enough that the sample follows quasi-statically. The engine calls add_forces(sim) after the contact forces
/// of every step, so the driver just adds to bodies().f. The unit vectors towards the centre do not sum to zero
/// on a jagged contour; their mean is subtracted, so that the driver exerts no net force (else the whole sample
/// would accelerate) and, being central, no net torque about the centre to first order.
struct contour_press {
  std::vector<std::size_t> contour;
  v2 centre = v2::Zero();
  double force = 0, ramp = 1;

  double current_force(double t) const { return force * std::min(t / ramp, 1.0); }

  template <class Sim>
  void add_forces(Sim& sim) {
    double const f = current_force(sim.time());
    auto& b = sim.bodies();
    m_push.resize(contour.size());
    v2 mean = v2::Zero();
    for (std::size_t k = 0; k < contour.size(); ++k) {
      v2 const d = centre - b.x[contour[k]];
      double const r = d.norm();
      m_push[k] = r > 0 ? v2(d / r) : v2(v2::Zero());
      mean += m_push[k];
    }
    mean /= double(contour.size());
    for (std::size_t k = 0; k < contour.size(); ++k) b.f[contour[k]] += f * (m_push[k] - mean);
  }

 private:
  std::vector<v2> m_push;  // scratch: kept to avoid an allocation per step
};

}  // namespace

static int run_example(int argc, char** argv) {
  auto const opt = examples::parse_options(argc, argv, "out/compression_vtk");
  int const n = opt.paper_scale() ? 20 : 10;
  // Units: ℓ = 1, kn = 1, ρ = 1 (t_s = 1); the paper's dimensionless law (α1 = 0.1, α2 = 0.5, ζ = 0.33, μ = 0.25).
  double const ell = 1, rho = 1;
  auto const law = polygrain::contact::make_paper_law<double>(1.0, 0.33, 0.25, 10.0, 2.0, 1e-9 * ell);
  auto const t = polygrain::geometry::voronoi_tessellation<double>(n, n, ell, opt.seed);
  auto const smp = polygrain::geometry::build_sample(t);

  contour_press press;
  press.centre = v2(0.5 * smp.width, 0.5 * smp.height);
  for (std::size_t k = 0; k < smp.size(); ++k)
    if (smp.on_contour[k]) press.contour.push_back(k);
  press.force = 2e-3 * 1.0 * ell;  // 2e-3 kn·ℓ per contour polygon: overlap depths of order 1e-3 ℓ
  double const dt = 0.0015;  // gear5 with the paper's damping: Voronoi packings go unstable at 0.003 t_s (docs/engine.md)
  double const t_end = opt.paper_scale() ? 200 : 40;
  press.ramp = 0.5 * t_end;
  std::size_t const steps = std::size_t(t_end / dt + 0.5);
  std::size_t const snapshots = opt.paper_scale() ? 100 : 20;
  std::size_t const every = steps / snapshots;

  using sim_t = polygrain::simulation<polygrain::contact::paper_law<double>, polygrain::integrate::gear5<double>,
                                      contour_press>;
  sim_t sim(polygrain::engine::make_scene(smp.polygons, rho), law, {}, press);

  // Size of the sample: the mean distance of the contour polygons from the centre.
  auto contour_radius = [&] {
    double r = 0;
    for (auto const i : press.contour) r += (sim.bodies().x[i] - press.centre).norm();
    return r / double(press.contour.size());
  };
  double const r0 = contour_radius();

  polygrain::io::vtk_writer vtk(opt.out);
  polygrain::io::csv_writer csv((opt.out / "compression.csv").string(),
                                {"snapshot", "time", "press_force", "contour_radius_over_initial", "contacts",
                                 "contacts_per_polygon", "mean_fn", "max_fn", "kinetic_energy"});
  auto record = [&] {
    double sum_fn = 0, max_fn = 0, kinetic = 0;
    for (auto const& c : sim.contacts()) {
      sum_fn += c.force.fn;
      max_fn = std::max(max_fn, c.force.fn);
    }
    auto const& b = sim.bodies();
    for (std::size_t i = 0; i < sim.size(); ++i)
      kinetic += 0.5 * (b.mass[i] * b.v[i].squaredNorm() + b.inertia[i] * b.omega[i] * b.omega[i]);
    std::size_t const nc = sim.contacts().size();
    csv.row(vtk.count(), sim.time(), press.current_force(sim.time()), contour_radius() / r0, nc,
            2.0 * double(nc) / double(sim.size()), nc ? sum_fn / double(nc) : 0.0, max_fn, kinetic);
    vtk.write(sim);
  };
  sim.step(dt);  // one step so that world vertices and contacts describe a computed state
  record();
  for (std::size_t s = 1; s < steps; ++s) {
    sim.step(dt);
    if ((s + 1) % every == 0) record();
  }

  double const shrink = contour_radius() / r0;
  std::size_t const contacts = sim.contacts().size();
  double const coordination = 2.0 * double(contacts) / double(sim.size());
  // The run worked: every snapshot is on disk, the sample got smaller and denser, and at the end the contour
  // force is carried by the contacts (the sample is neither exploding nor flowing apart).
  bool files_ok = true;
  for (std::size_t k = 0; k < vtk.count(); ++k)
    files_ok = files_ok && std::filesystem::file_size(vtk.bodies_file(k)) > 0 &&
               std::filesystem::exists(vtk.contacts_file(k));
  files_ok = files_ok && std::filesystem::exists(vtk.series_file());
  bool const compressed = shrink < 1 && shrink > 0.95;
  bool const dense = coordination > 3;
  std::ofstream js(opt.out / "summary.json");
  polygrain::io::json_writer j(js);
  j.begin_object()
      .member("example", "compression_vtk: slow compression of a Voronoi sample, VTK snapshots for ParaView")
      .member("fidelity", opt.fidelity)
      .member("polygons", static_cast<unsigned long long>(sim.size()))
      .member("contour_polygons", static_cast<unsigned long long>(press.contour.size()))
      .member("steps", static_cast<unsigned long long>(steps))
      .member("dt_ts", dt)
      .member("press_force_kn_ell", press.force)
      .member("snapshots", static_cast<unsigned long long>(vtk.count()))
      .member("series_file", vtk.series_file().filename().string())
      .member("contour_radius_over_initial", shrink)
      .member("final_contacts", static_cast<unsigned long long>(contacts))
      .member("final_coordination", coordination)
      .member("files_written", files_ok ? "MATCH" : "MISS")
      .member("compressed", compressed ? "MATCH" : "MISS")
      .member("dense", dense ? "MATCH" : "MISS")
      .end_object();
  js << '\n';
  std::fprintf(stderr, "compression_vtk: %zu snapshots in %s; contour radius x %.5f, %zu contacts (z = %.2f)\n",
               vtk.count(), opt.out.string().c_str(), shrink, contacts, coordination);
  return files_ok && compressed && dense ? 0 : 1;
}

// An error (a bad option value aside, which exits with 2) ends the program with "compression_vtk: <what>" and exit code 1.
int main(int argc, char** argv) { return examples::main_reporting_errors("compression_vtk", argc, argv, run_example); }
