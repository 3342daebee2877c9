// SPDX-License-Identifier: MIT
// The writing half of the VTK reader test (tests/vtk/CMakeLists.txt): runs two short simulations, one in a biaxial
// box with servo walls and one under the stress-controlled external contour, writes their snapshots with
// io::vtk_writer into <out>/walls and <out>/contour, and beside them reference.json: for every snapshot the files
// the writer says it wrote, the counts a reader must find and the values of the fields, taken from the simulation
// (not from the files). read_vtk_files.py then reads the files with VTK itself and compares.
//
//   polygrain_vtk_reference <out>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "polygrain/boundary/biaxial_walls.hpp"
#include "polygrain/boundary/stress_contour.hpp"
#include "polygrain/contact/paper_law.hpp"
#include "polygrain/engine/scene.hpp"
#include "polygrain/engine/simulation.hpp"
#include "polygrain/geometry/sample.hpp"
#include "polygrain/geometry/voronoi_tessellation.hpp"
#include "polygrain/integrate/velocity_verlet.hpp"
#include "polygrain/io/json_writer.hpp"
#include "polygrain/io/vtk_writer.hpp"

namespace {

namespace boundary = polygrain::boundary;
using law_t = polygrain::contact::paper_law<double>;
using verlet = polygrain::integrate::velocity_verlet<double>;
using walls_sim = polygrain::simulation<law_t, verlet, boundary::biaxial_walls<double>>;
using contour_sim = polygrain::simulation<law_t, verlet, boundary::stress_contour<double>>;

// The paper's law in its reduced units (ℓ = 1, kn = 1, ρ = 1, so t_s = 1): ζ = 0.33, μ = 0.25, α1 = 0.1, α2 = 0.5.
law_t unit_law() { return polygrain::contact::make_paper_law<double>(1.0, 0.33, 0.25, 10.0, 2.0, 1e-9); }

using polygrain::io::json_writer;

template <class F>
void array(json_writer& j, char const* name, std::size_t n, F&& get) {
  j.key(name).begin_array();
  for (std::size_t k = 0; k < n; ++k) j.value(double(get(k)));
  j.end_array();
}

// One snapshot's entry: its files and what each must contain.
template <class Sim, class Boundary>
void describe(json_writer& j, polygrain::io::vtk_writer const& out, std::size_t k, Sim const& sim, Boundary&& boundary) {
  j.begin_object().member("time", double(sim.time()));
  j.key("bodies").begin_object().member("file", out.bodies_file(k).filename().string());
  std::size_t points = 0;
  for (std::size_t i = 0; i < sim.size(); ++i) points += sim.world_vertices(i).size();
  j.member("points", static_cast<unsigned long long>(points)).member("cells", static_cast<unsigned long long>(sim.size()));
  auto const& b = sim.bodies();
  array(j, "velocity_x", sim.size(), [&](std::size_t i) { return b.v[i].x(); });
  array(j, "velocity_y", sim.size(), [&](std::size_t i) { return b.v[i].y(); });
  array(j, "angular_velocity", sim.size(), [&](std::size_t i) { return b.omega[i]; });
  array(j, "first_vertex_x", sim.size(), [&](std::size_t i) { return sim.world_vertices(i)[0].x(); });
  j.end_object();
  auto const& cs = sim.contacts();
  j.key("contacts").begin_object().member("file", out.contacts_file(k).filename().string());
  j.member("points", static_cast<unsigned long long>(cs.size()));
  array(j, "fn", cs.size(), [&](std::size_t c) { return cs[c].force.fn; });
  array(j, "x", cs.size(), [&](std::size_t c) { return cs[c].geometry.point.x(); });
  array(j, "body_j", cs.size(), [&](std::size_t c) { return polygrain::contact::second_of(cs[c].key); });
  j.end_object();
  j.key("boundary").begin_object().member("file", out.boundary_file(k).filename().string());
  boundary(j);
  j.end_object();
  j.end_object();
}

void series(json_writer& j, polygrain::io::vtk_writer const& out) {
  j.key("series").begin_object();
  j.member("bodies", out.series_file().filename().string());
  j.member("contacts", out.contacts_series_file().filename().string());
  j.member("boundary", out.boundary_series_file().filename().string());
  j.end_object();
}

// A 5 × 5 Voronoi sample cut to [0, 5]², in the box of the same size; the right and top walls servo to
// σ = 1e-3 kn (the paper's p/kn), the left and bottom walls fixed. Snapshots before the first step (no contacts,
// no wall forces yet) and after 100 and 300 steps.
void walls_scene(std::filesystem::path const& dir) {
  auto const t = polygrain::geometry::voronoi_tessellation<double>(5, 5, 1.0, 7u);
  polygrain::geometry::sample_options options;
  options.clip_to_rectangle = true;
  auto const smp = polygrain::geometry::build_sample(t, options);
  boundary::biaxial_walls<double> walls({0, 0}, {smp.width, smp.height}, 1.0, 10.0, 1e-9);
  walls.set_control(boundary::wall_side::right, boundary::wall_control<double>::servo(1e-3, 1.0));
  walls.set_control(boundary::wall_side::top, boundary::wall_control<double>::servo(1e-3, 1.0));
  walls_sim sim(polygrain::engine::make_scene(smp.polygons, 1.0), unit_law(), {}, walls);
  polygrain::io::vtk_writer out(dir, "box");
  std::ofstream js(dir / "reference.json");
  json_writer j(js);
  j.begin_object().member("scene", "walls").member("prefix", "box");
  series(j, out);
  j.key("snapshots").begin_array();
  for (std::size_t steps : {0u, 100u, 200u}) {
    sim.run(0.02, steps);
    std::size_t const k = out.count();
    out.write(sim);
    describe(j, out, k, sim, [&](json_writer& b) {
      auto const& w = sim.boundary();
      b.member("kind", "walls").member("points", 8).member("cells", 4);
      b.member("width", double(w.width())).member("height", double(w.height()));
      auto per_wall = [&](char const* name, auto&& get) {
        array(b, name, 4, [&](std::size_t c) { return get(boundary::wall_sides[c]); });
      };
      per_wall("position", [&](boundary::wall_side s) { return w.position(s); });
      per_wall("velocity", [&](boundary::wall_side s) { return w.velocity(s); });
      per_wall("fn", [&](boundary::wall_side s) { return w.force(s); });
      per_wall("stress", [&](boundary::wall_side s) { return w.stress(s); });
      per_wall("contacts", [&](boundary::wall_side s) { return double(w.contact_count(s)); });
    });
  }
  j.end_array().end_object();
  js << '\n';
  if (!js) throw polygrain::io_error("cannot write " + (dir / "reference.json").string());
}

// A 5 × 5 jagged Voronoi sample under σ1 = 1.5e-3, σ3 = 1e-3 kn, ramped over the first 100 steps. Snapshots before
// the first step (no contour yet: an empty boundary file) and after 100 and 300 steps.
void contour_scene(std::filesystem::path const& dir) {
  auto const smp =
      polygrain::geometry::build_sample(polygrain::geometry::voronoi_tessellation<double>(5, 5, 1.0, 3u));
  boundary::stress_contour_options<double> o;
  o.gamma_b = 1;
  contour_sim sim(polygrain::engine::make_scene(smp.polygons, 1.0), unit_law(), {}, boundary::stress_contour<double>(o));
  polygrain::io::vtk_writer out(dir);
  std::ofstream js(dir / "reference.json");
  json_writer j(js);
  j.begin_object().member("scene", "contour").member("prefix", "snapshot");
  series(j, out);
  j.key("snapshots").begin_array();
  std::size_t step = 0;
  for (std::size_t until : {0u, 100u, 300u}) {
    for (; step < until; ++step) {
      double const ramp = std::min(1.0, double(step + 1) / 100.0);
      sim.boundary().set_stress(1.5e-3 * ramp, 1e-3 * ramp);
      sim.step(0.02);
    }
    std::size_t const k = out.count();
    out.write(sim);
    describe(j, out, k, sim, [&](json_writer& b) {
      auto const& d = sim.boundary();
      auto const& l = d.load();
      std::size_t const n = l.segment_vectors.size();
      b.member("kind", "contour").member("points", static_cast<unsigned long long>(n));
      b.member("cells", static_cast<unsigned long long>(n));
      b.member("sigma1", double(d.sigma1())).member("sigma3", double(d.sigma3())).member("area", double(l.area));
      array(b, "force_x", n, [&](std::size_t s) { return l.forces[s].x(); });
      array(b, "force_y", n, [&](std::size_t s) { return l.forces[s].y(); });
      array(b, "owner", n, [&](std::size_t s) { return double(l.owners[s]); });
      array(b, "start_x", n, [&](std::size_t s) { return l.points[s].x() - l.segment_vectors[s].x() / 2; });
      array(b, "start_y", n, [&](std::size_t s) { return l.points[s].y() - l.segment_vectors[s].y() / 2; });
    });
  }
  j.end_array().end_object();
  js << '\n';
  if (!js) throw polygrain::io_error("cannot write " + (dir / "reference.json").string());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s <output folder>\n", argv[0]);
    return 2;
  }
  try {
    std::filesystem::path const out = argv[1];
    std::filesystem::remove_all(out);
    walls_scene(out / "walls");
    contour_scene(out / "contour");
    std::printf("wrote %s/walls and %s/contour\n", argv[1], argv[1]);
  } catch (std::exception const& e) {
    std::fprintf(stderr, "%s: %s\n", argv[0], e.what());
    return 1;
  }
  return 0;
}
