// SPDX-License-Identifier: MIT
// vtk_writer and the files of io/vtk_files.hpp: tiny scenes written as legacy VTK POLYDATA and read back (header,
// field data, counts, connectivity, cell and point data) for the bodies, the contacts, the walls of a biaxial box and
// the loaded external contour; the numbered snapshots and the .vtk.series files, with a boundary series exactly when
// the driver has one; and the errors for a folder that cannot exist, a folder that is gone and a full disk.
#include <filesystem>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "catch.hpp"
#include "polygrain/boundary/biaxial_walls.hpp"
#include "polygrain/boundary/none.hpp"
#include "polygrain/boundary/stress_contour.hpp"
#include "polygrain/contact/frictionless_law.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/engine/scene.hpp"
#include "polygrain/engine/simulation.hpp"
#include "polygrain/integrate/velocity_verlet.hpp"
#include "polygrain/io/vtk_writer.hpp"

using polygrain::vec2;
namespace boundary = polygrain::boundary;
namespace contact = polygrain::contact;
namespace engine = polygrain::engine;
namespace geometry = polygrain::geometry;
using Catch::Matchers::Contains;

namespace {

using sim_t = polygrain::simulation<contact::frictionless_law<double>, polygrain::integrate::velocity_verlet<double>>;
using walled_sim_t = polygrain::simulation<contact::frictionless_law<double>,
                                          polygrain::integrate::velocity_verlet<double>, boundary::biaxial_walls<double>>;
using contour_sim_t = polygrain::simulation<contact::frictionless_law<double>,
                                           polygrain::integrate::velocity_verlet<double>, boundary::stress_contour<double>>;
using boundary::wall_side;

// The boundary file is detected at compile time from the driver's type.
static_assert(polygrain::io::writes_vtk_boundary_v<boundary::biaxial_walls<double>>);
static_assert(polygrain::io::writes_vtk_boundary_v<boundary::biaxial_walls<float>>);
static_assert(polygrain::io::writes_vtk_boundary_v<boundary::stress_contour<double>>);
static_assert(!polygrain::io::writes_vtk_boundary_v<boundary::none>);

// Two overlapping unit squares (one contact) and a triangle apart from them; body 1 moving and spinning, body 2
// fixed.
sim_t tiny_scene() {
  std::vector<geometry::polygon<double>> p;
  p.emplace_back(std::vector<vec2<double>>{{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  p.emplace_back(std::vector<vec2<double>>{{0.95, 0.2}, {1.95, 0.2}, {1.95, 1.2}, {0.95, 1.2}});
  p.emplace_back(std::vector<vec2<double>>{{4, 0}, {5, 0}, {4.5, 1}});
  auto sc = engine::make_scene(std::move(p), 1.0);
  sc.bodies.v[1] = vec2<double>(-0.25, 0.5);
  sc.bodies.omega[1] = 0.125;
  sc.bodies.mass[2] = sc.bodies.inertia[2] = sc.bodies.inv_mass[2] = sc.bodies.inv_inertia[2] = 0;
  sim_t sim(std::move(sc), contact::make_frictionless_law(100.0, 1.0));
  sim.step(1e-3);
  return sim;
}

// The box [0, 3] × [0, 2] holding two unit squares: one reaching 0.05 beyond the left wall, one 0.1 beyond the right
// wall and 0.05 beyond the top wall. The right wall is a servo, the top wall moves down at a prescribed speed, the
// others are fixed; two steps, so that the walls have moved once.
walled_sim_t walled_scene() {
  std::vector<geometry::polygon<double>> p;
  p.emplace_back(std::vector<vec2<double>>{{-0.05, 0.5}, {0.95, 0.5}, {0.95, 1.5}, {-0.05, 1.5}});
  p.emplace_back(std::vector<vec2<double>>{{2.1, 1.05}, {3.1, 1.05}, {3.1, 2.05}, {2.1, 2.05}});
  boundary::biaxial_walls<double> walls({0, 0}, {3, 2}, 100.0, 1.0);
  walls.set_control(wall_side::right, boundary::wall_control<double>::servo(0.5, 0.01));
  walls.set_control(wall_side::top, boundary::wall_control<double>::prescribed_velocity(-0.25));
  walled_sim_t sim(engine::make_scene(std::move(p), 1.0), contact::make_frictionless_law(100.0, 1.0), {}, walls);
  sim.run(1e-3, 2);
  return sim;
}

// A 2 × 1 rectangle under σ1 = 0.3, σ3 = 0.1 (stress_contour): its external contour is its four edges.
contour_sim_t contour_scene(bool step = true) {
  std::vector<geometry::polygon<double>> p;
  p.emplace_back(std::vector<vec2<double>>{{1, 1}, {3, 1}, {3, 2}, {1, 2}});
  boundary::stress_contour_options<double> o;
  o.gamma_b = 0.5;
  contour_sim_t sim(engine::make_scene(std::move(p), 1.0), contact::make_frictionless_law(100.0, 1.0), {},
                    boundary::stress_contour<double>(o));
  sim.boundary().set_stress(0.3, 0.1);
  if (step) sim.step(1e-3);
  return sim;
}

/// What a minimal legacy-VTK POLYDATA reader sees: the header lines, the points, the cells of one kind and the
/// named data arrays (flattened).
struct vtk_file {
  std::string version, title, format, dataset;
  double time = -1;
  std::map<std::string, double> fields;  // the FIELD block: TIME and the file kind's extra numbers
  std::vector<double> points;  // x, y, z
  std::string cell_kind;
  std::vector<std::vector<long>> cells;
  std::string data_kind;  // CELL_DATA or POINT_DATA
  std::size_t data_count = 0;
  std::map<std::string, std::vector<double>> arrays;  // name → values (3 per tuple for VECTORS)
};

vtk_file read_vtk(std::istream& is) {
  vtk_file f;
  std::getline(is, f.version);
  std::getline(is, f.title);
  std::getline(is, f.format);
  std::getline(is, f.dataset);
  std::string word;
  while (is >> word) {
    if (word == "FIELD") {
      std::string name;
      int arrays = 0;
      is >> name >> arrays;
      for (int a = 0; a < arrays; ++a) {
        std::string array, type;
        int components = 0, tuples = 0;
        double value = 0;
        is >> array >> components >> tuples >> type >> value;
        REQUIRE(components == 1);
        REQUIRE(tuples == 1);
        f.fields[array] = value;
      }
      REQUIRE(f.fields.count("TIME") == 1);
      f.time = f.fields.at("TIME");
    } else if (word == "POINTS") {
      std::size_t n = 0;
      std::string type;
      is >> n >> type;
      f.points.resize(3 * n);
      for (auto& v : f.points) is >> v;
    } else if (word == "POLYGONS" || word == "VERTICES" || word == "LINES") {
      f.cell_kind = word;
      std::size_t n = 0, size = 0, read = 0;
      is >> n >> size;
      for (std::size_t c = 0; c < n; ++c) {
        long k = 0;
        is >> k;
        std::vector<long> cell(std::size_t(k), 0);
        for (auto& v : cell) is >> v;
        read += 1 + cell.size();
        f.cells.push_back(cell);
      }
      REQUIRE(read == size);  // the size field counts the per-cell counts and the indices
    } else if (word == "CELL_DATA" || word == "POINT_DATA") {
      f.data_kind = word;
      is >> f.data_count;
    } else if (word == "SCALARS" || word == "VECTORS") {
      std::string name, type;
      is >> name >> type;
      std::size_t components = 3;
      if (word == "SCALARS") {
        std::string lookup, table;
        is >> components >> lookup >> table;
        REQUIRE(lookup == "LOOKUP_TABLE");
      }
      auto& a = f.arrays[name];
      a.resize(components * f.data_count);
      for (auto& v : a) is >> v;
    } else {
      FAIL("unexpected keyword in the VTK file: " << word);
    }
    REQUIRE(!is.fail());
  }
  return f;
}

std::string slurp(std::filesystem::path const& p) {
  std::ifstream is(p);
  std::stringstream s;
  s << is.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("io: vtk bodies file has the header, the polygons and their cell data", "[io][vtk]") {
  auto const sim = tiny_scene();
  std::stringstream s;
  polygrain::io::write_vtk_bodies(s, sim, "tiny scene");
  auto const f = read_vtk(s);
  CHECK(f.version == "# vtk DataFile Version 3.0");
  CHECK(f.title == "tiny scene");
  CHECK(f.format == "ASCII");
  CHECK(f.dataset == "DATASET POLYDATA");
  CHECK(f.time == Approx(sim.time()));
  REQUIRE(f.points.size() == 3 * 11);  // 4 + 4 + 3 vertices
  CHECK(f.cell_kind == "POLYGONS");
  REQUIRE(f.cells.size() == 3);
  CHECK(f.data_kind == "CELL_DATA");
  CHECK(f.data_count == 3);
  std::size_t next = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    auto const w = sim.world_vertices(i);
    REQUIRE(f.cells[i].size() == w.size());
    for (std::size_t k = 0; k < w.size(); ++k) {
      CHECK(f.cells[i][k] == long(next));
      CHECK(f.points[3 * next] == w[k].x());  // round-trip precision
      CHECK(f.points[3 * next + 1] == w[k].y());
      CHECK(f.points[3 * next + 2] == 0);
      ++next;
    }
  }
  REQUIRE(f.arrays.count("id") == 1);
  CHECK(f.arrays.at("id") == std::vector<double>{0, 1, 2});
  auto const& v = f.arrays.at("velocity");
  REQUIRE(v.size() == 9);
  CHECK(v[3] == sim.bodies().v[1].x());
  CHECK(v[4] == sim.bodies().v[1].y());
  CHECK(v[3] != 0);  // the moving body really is written as moving
  CHECK(f.arrays.at("angular_velocity")[1] == sim.bodies().omega[1]);
  CHECK(f.arrays.at("fixed") == std::vector<double>{0, 0, 1});
}

TEST_CASE("io: vtk contacts file has one point per contact with the force on body j", "[io][vtk]") {
  auto const sim = tiny_scene();
  REQUIRE(sim.contacts().size() == 1);
  std::stringstream s;
  polygrain::io::write_vtk_contacts(s, sim);
  auto const f = read_vtk(s);
  CHECK(f.dataset == "DATASET POLYDATA");
  REQUIRE(f.points.size() == 3);
  CHECK(f.cell_kind == "VERTICES");
  REQUIRE(f.cells.size() == 1);
  CHECK(f.cells[0] == std::vector<long>{0});
  CHECK(f.data_kind == "POINT_DATA");
  auto const& c = sim.contacts()[0];
  CHECK(f.points[0] == c.geometry.point.x());
  CHECK(f.points[1] == c.geometry.point.y());
  auto const& force = f.arrays.at("force");
  // Body 1 sits to the right of body 0: the force on j = 1 pushes it along +x.
  CHECK(force[0] > 0);
  CHECK(force[0] == Approx(c.force.fn * c.geometry.normal.x() + c.force.ft * c.geometry.tangent.x()));
  CHECK(f.arrays.at("fn")[0] == c.force.fn);
  CHECK(f.arrays.at("body_i")[0] == 0);
  CHECK(f.arrays.at("body_j")[0] == 1);
  CHECK(f.arrays.at("area")[0] == Approx(0.05 * 0.8).epsilon(0.02));  // the bodies moved one step
}

TEST_CASE("io: vtk_writer numbers the snapshots and lists them in the series file", "[io][vtk]") {
  auto sim = tiny_scene();
  auto const dir = std::filesystem::temp_directory_path() / "polygrain_vtk_writer_test";
  std::filesystem::remove_all(dir);
  polygrain::io::vtk_writer out(dir / "nested");
  out.write(sim);
  sim.step(1e-3);
  out.write(sim);
  CHECK(out.count() == 2);
  CHECK(out.bodies_file(1).filename() == "snapshot_0001.vtk");
  CHECK(out.contacts_file(0).filename() == "snapshot_contacts_0000.vtk");
  for (std::size_t k = 0; k < 2; ++k) {
    std::ifstream is(out.bodies_file(k));
    auto const f = read_vtk(is);
    CHECK(f.cells.size() == 3);
    CHECK(f.time == Approx(0.001 * double(k + 1)));
    REQUIRE(std::filesystem::exists(out.contacts_file(k)));
  }
  auto const series = slurp(out.series_file());
  CHECK_THAT(series, Contains("\"file-series-version\" : \"1.0\""));
  CHECK_THAT(series, Contains("{ \"name\" : \"snapshot_0000.vtk\", \"time\" : 0.001 }"));
  CHECK_THAT(series, Contains("\"snapshot_0001.vtk\""));
  CHECK_THAT(slurp(dir / "nested" / "snapshot_contacts.vtk.series"), Contains("\"snapshot_contacts_0001.vtk\""));
  std::filesystem::remove_all(dir);
}

TEST_CASE("io: vtk_writer names a folder it cannot create", "[io][vtk]") {
  auto const file = std::filesystem::temp_directory_path() / "polygrain_vtk_writer_not_a_folder";
  std::ofstream(file) << "x";
  REQUIRE_THROWS_AS(polygrain::io::vtk_writer(file / "sub"), polygrain::io_error);
  REQUIRE_THROWS_WITH(polygrain::io::vtk_writer(file / "sub"), Contains("polygrain_vtk_writer_not_a_folder"));
  std::filesystem::remove(file);
}

TEST_CASE("io: vtk walls file has the four walls spanning the box with their state and load", "[io][vtk]") {
  auto const sim = walled_scene();
  auto const& w = sim.boundary();
  REQUIRE(w.contact_count(wall_side::left) == 1);
  REQUIRE(w.contact_count(wall_side::right) == 1);
  REQUIRE(w.contact_count(wall_side::top) == 1);
  REQUIRE(w.position(wall_side::top) < 2);  // the top wall has moved
  std::stringstream s;
  polygrain::io::write_vtk_walls(s, w, sim.time(), "walls");
  auto const f = read_vtk(s);
  CHECK(f.title == "walls");
  CHECK(f.dataset == "DATASET POLYDATA");
  CHECK(f.time == sim.time());
  CHECK(f.fields.at("width") == w.width());
  CHECK(f.fields.at("height") == w.height());
  REQUIRE(f.points.size() == 3 * 8);
  CHECK(f.cell_kind == "LINES");
  REQUIRE(f.cells.size() == 4);
  CHECK(f.data_kind == "CELL_DATA");
  CHECK(f.data_count == 4);
  double const x0 = w.position(wall_side::left), x1 = w.position(wall_side::right);
  double const y0 = w.position(wall_side::bottom), y1 = w.position(wall_side::top);
  // Each wall's two ends: the corners of the box it closes.
  std::vector<std::vector<double>> const ends{{x0, y0, x0, y1}, {x1, y0, x1, y1}, {x0, y0, x1, y0}, {x0, y1, x1, y1}};
  for (std::size_t c = 0; c < 4; ++c) {
    INFO("wall " << c);
    REQUIRE(f.cells[c].size() == 2);
    auto const a = std::size_t(f.cells[c][0]), b = std::size_t(f.cells[c][1]);
    CHECK(f.points[3 * a] == ends[c][0]);
    CHECK(f.points[3 * a + 1] == ends[c][1]);
    CHECK(f.points[3 * b] == ends[c][2]);
    CHECK(f.points[3 * b + 1] == ends[c][3]);
    CHECK(f.points[3 * a + 2] == 0);
  }
  CHECK(f.arrays.at("side") == std::vector<double>{0, 1, 2, 3});
  CHECK(f.arrays.at("control") == std::vector<double>{0, 2, 0, 1});  // fixed, servo, fixed, prescribed
  CHECK(f.arrays.at("contacts") == std::vector<double>{1, 1, 0, 1});
  CHECK(f.arrays.at("target_stress") == std::vector<double>{0, 0.5, 0, 0});
  for (std::size_t c = 0; c < 4; ++c) {
    wall_side const side = boundary::wall_sides[c];
    std::size_t const axis = boundary::wall_axis(side);
    double const sign = boundary::wall_outward_sign(side);
    INFO("wall " << boundary::to_string(side));
    CHECK(f.arrays.at("position")[c] == w.position(side));
    CHECK(f.arrays.at("fn")[c] == w.force(side));
    CHECK(f.arrays.at("stress")[c] == w.stress(side));
    CHECK(f.arrays.at("elastic_stress")[c] == w.elastic_stress(side));
    CHECK(f.arrays.at("length")[c] == w.length(side));
    // Vectors along the wall's axis: the coordinate rate, the outward normal, the grains' push fn·n̂.
    CHECK(f.arrays.at("velocity")[3 * c + axis] == w.velocity(side));
    CHECK(f.arrays.at("velocity")[3 * c + 1 - axis] == 0);
    CHECK(f.arrays.at("normal")[3 * c + axis] == sign);
    CHECK(f.arrays.at("force")[3 * c + axis] == sign * w.force(side));
    CHECK(f.arrays.at("force")[3 * c + 1 - axis] == 0);
  }
  CHECK(f.arrays.at("velocity")[3 * 3 + 1] == -0.25);     // the top wall's prescribed speed
  CHECK(f.arrays.at("fn")[0] == Approx(100.0 * 0.05).epsilon(0.02));  // kn·A/L of the left square, L = 1
  CHECK(f.arrays.at("force")[0] < 0);                         // pushes the left wall along −x̂
}

TEST_CASE("io: vtk walls file of float walls holds the same structure in double", "[io][vtk]") {
  boundary::biaxial_walls<float> walls({0.f, 0.f}, {2.5f, 1.5f}, 1.f, 0.f);
  walls.set_control(wall_side::left, boundary::wall_control<float>::prescribed_velocity(0.125f));
  std::stringstream s;
  polygrain::io::write_vtk_walls(s, walls, 0.5);
  auto const f = read_vtk(s);
  REQUIRE(f.cells.size() == 4);
  CHECK(f.fields.at("width") == 2.5);
  CHECK(f.arrays.at("position") == std::vector<double>{0, 2.5, 0, 1.5});
  CHECK(f.arrays.at("velocity")[0] == 0.125);
  CHECK(f.arrays.at("control")[0] == 1);
}

TEST_CASE("io: vtk contour file is the loaded contour as one closed polyline with the force per segment",
          "[io][vtk]") {
  auto const sim = contour_scene();
  auto const& d = sim.boundary();
  auto const& load = d.load();
  REQUIRE(load.segment_vectors.size() == 4);
  std::stringstream s;
  polygrain::io::write_vtk_contour(s, d, sim.time());
  auto const f = read_vtk(s);
  CHECK(f.title == "polygrain contour");
  CHECK(f.time == sim.time());
  CHECK(f.fields.at("sigma1") == 0.3);
  CHECK(f.fields.at("sigma3") == 0.1);
  CHECK(f.fields.at("area") == load.area);
  CHECK(f.fields.at("area") == Approx(2.0));
  REQUIRE(f.points.size() == 3 * 4);
  CHECK(f.cell_kind == "LINES");
  REQUIRE(f.cells.size() == 4);
  CHECK(f.data_kind == "CELL_DATA");
  double fx = 0, fy = 0, perimeter = 0;
  for (std::size_t k = 0; k < 4; ++k) {
    INFO("segment " << k);
    CHECK(f.cells[k] == std::vector<long>{long(k), long((k + 1) % 4)});  // a closed chain of segments
    vec2<double> const start = load.points[k] - load.segment_vectors[k] / 2.0;
    CHECK(f.points[3 * k] == start.x());
    CHECK(f.points[3 * k + 1] == start.y());
    // The next segment starts where this one ends (a single polygon: exactly, up to round-off).
    vec2<double> const end = load.points[k] + load.segment_vectors[k] / 2.0;
    std::size_t const next = (k + 1) % 4;
    CHECK(std::abs(f.points[3 * next] - end.x()) < 1e-12);
    CHECK(std::abs(f.points[3 * next + 1] - end.y()) < 1e-12);
    auto const& force = f.arrays.at("force");
    CHECK(force[3 * k] == load.forces[k].x());
    CHECK(force[3 * k + 1] == load.forces[k].y());
    double const length = f.arrays.at("length")[k];
    CHECK(length == Approx(load.segment_vectors[k].norm()));
    // Eq. fbound: the force is −σ n L (pressure pushes inwards), the traction −σ n.
    double const nx = f.arrays.at("normal")[3 * k], ny = f.arrays.at("normal")[3 * k + 1];
    CHECK(std::hypot(nx, ny) == Approx(1.0));
    CHECK(force[3 * k] == Approx(-0.3 * nx * length).margin(1e-12));
    CHECK(force[3 * k + 1] == Approx(-0.1 * ny * length).margin(1e-12));
    CHECK(f.arrays.at("traction")[3 * k] == Approx(-0.3 * nx).margin(1e-12));
    CHECK(f.arrays.at("owner")[k] == 0);
    CHECK(f.arrays.at("edge")[k] == double(d.contour().segments[k].edge));
    // Outward: the normal points away from the rectangle's centre (2, 1.5).
    vec2<double> const mid = load.points[k];
    CHECK((mid.x() - 2) * nx + (mid.y() - 1.5) * ny > 0);
    fx += force[3 * k];
    fy += force[3 * k + 1];
    perimeter += length;
  }
  CHECK(perimeter == Approx(6.0));
  CHECK(std::abs(fx) < 1e-12);  // a uniform stress on a closed contour: no net force
  CHECK(std::abs(fy) < 1e-12);
}

TEST_CASE("io: vtk contour file before the first step has no points and no cells", "[io][vtk]") {
  auto const sim = contour_scene(false);
  std::stringstream s;
  polygrain::io::write_vtk_contour(s, sim.boundary(), sim.time());
  auto const f = read_vtk(s);
  CHECK(f.points.empty());
  CHECK(f.cells.empty());
  CHECK(f.fields.at("sigma1") == 0.3);
  CHECK(s.str().find("LINES") == std::string::npos);
}

TEST_CASE("io: vtk files leave the caller's stream formatting as it was", "[io][vtk]") {
  auto const sim = walled_scene();
  std::stringstream s;
  s << std::fixed << std::setprecision(2);
  polygrain::io::write_vtk_walls(s, sim.boundary(), sim.time());
  polygrain::io::write_vtk_bodies(s, sim);
  CHECK(s.precision() == 2);
  CHECK((s.flags() & std::ios_base::fixed) != 0);
  s.str("");
  s << 1.0 / 3;
  CHECK(s.str() == "0.33");
}

TEST_CASE("io: vtk_writer writes a boundary file and series for walls and for a stress contour, none without",
          "[io][vtk]") {
  auto const dir = std::filesystem::temp_directory_path() / "polygrain_vtk_writer_boundary_test";
  std::filesystem::remove_all(dir);
  {
    auto sim = walled_scene();
    polygrain::io::vtk_writer out(dir / "walls", "box");
    out.write(sim);
    sim.step(1e-3);
    out.write(sim);
    CHECK(out.boundary_count() == 2);
    CHECK(out.boundary_file(1).filename() == "box_boundary_0001.vtk");
    CHECK(out.boundary_series_file().filename() == "box_boundary.vtk.series");
    CHECK(out.contacts_series_file().filename() == "box_contacts.vtk.series");
    std::ifstream is(out.boundary_file(1));
    auto const f = read_vtk(is);
    CHECK(f.title == "box boundary, snapshot 1");
    CHECK(f.cells.size() == 4);
    CHECK(f.time == sim.time());  // the same TIME as the bodies file of the snapshot
    CHECK(f.arrays.at("position")[3] == sim.boundary().position(wall_side::top));
    auto const series = slurp(out.boundary_series_file());
    CHECK_THAT(series, Contains("\"file-series-version\" : \"1.0\""));
    CHECK_THAT(series, Contains("{ \"name\" : \"box_boundary_0000.vtk\", \"time\" : 0.002 }"));
    CHECK_THAT(series, Contains("{ \"name\" : \"box_boundary_0001.vtk\", \"time\" : 0.003"));  // 3 steps of 1e-3
  }
  {
    auto sim = contour_scene();
    polygrain::io::vtk_writer out(dir / "contour");
    out.write(sim);
    REQUIRE(out.boundary_count() == 1);
    std::ifstream is(out.boundary_file(0));
    auto const f = read_vtk(is);
    CHECK(f.cells.size() == 4);
    CHECK(f.fields.at("sigma1") == 0.3);
    CHECK_THAT(slurp(out.boundary_series_file()), Contains("\"snapshot_boundary_0000.vtk\""));
  }
  {
    auto sim = tiny_scene();
    polygrain::io::vtk_writer out(dir / "none");
    out.write(sim);
    CHECK(out.count() == 1);
    CHECK(out.boundary_count() == 0);
    CHECK_FALSE(std::filesystem::exists(out.boundary_file(0)));
    CHECK_FALSE(std::filesystem::exists(out.boundary_series_file()));
    CHECK(std::filesystem::exists(out.contacts_series_file()));
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("io: vtk_writer names the file it cannot write when its folder is gone", "[io][vtk]") {
  // Replacing the folder by a plain file makes every open fail, even as root (which permissions would not stop).
  auto const dir = std::filesystem::temp_directory_path() / "polygrain_vtk_writer_gone";
  std::filesystem::remove_all(dir);
  polygrain::io::vtk_writer out(dir, "box");
  std::filesystem::remove_all(dir);
  std::ofstream(dir) << "not a folder";
  auto const sim = walled_scene();
  REQUIRE_THROWS_AS(out.write(sim), polygrain::io_error);
  REQUIRE_THROWS_WITH(out.write(sim), Contains("polygrain_vtk_writer_gone") && Contains("box_0000.vtk"));
  CHECK(out.count() == 0);  // a failed snapshot is not counted
  std::filesystem::remove(dir);
}

TEST_CASE("io: vtk files report a full disk and a stream in error", "[io][vtk]") {
  auto const walls = walled_scene();
  auto const contour = contour_scene();
  if (std::filesystem::exists("/dev/full")) {
    std::ofstream full("/dev/full");
    REQUIRE(full);
    CHECK_THROWS_WITH(polygrain::io::write_vtk_walls(full, walls.boundary(), walls.time()),
                      Contains("write_vtk_walls") && Contains("write failed"));
  }
  std::stringstream bad;
  bad.setstate(std::ios_base::badbit);
  CHECK_THROWS_AS(polygrain::io::write_vtk_contour(bad, contour.boundary(), contour.time()), polygrain::io_error);
  CHECK_THROWS_WITH(polygrain::io::write_vtk_bodies(bad, walls), Contains("write_vtk_bodies"));
  CHECK_THROWS_WITH(polygrain::io::write_vtk_contacts(bad, walls), Contains("write_vtk_contacts"));
}
