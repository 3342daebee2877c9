// SPDX-License-Identifier: MIT
// vtk_writer: a tiny scene written as legacy VTK POLYDATA and read back (header, counts, connectivity, cell and
// point data), the numbered snapshots and the .vtk.series file, and the error for a folder that cannot exist.
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "catch.hpp"
#include "polygrain/contact/frictionless_law.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/engine/scene.hpp"
#include "polygrain/engine/simulation.hpp"
#include "polygrain/integrate/velocity_verlet.hpp"
#include "polygrain/io/vtk_writer.hpp"

using polygrain::vec2;
namespace contact = polygrain::contact;
namespace engine = polygrain::engine;
namespace geometry = polygrain::geometry;
using Catch::Matchers::Contains;

namespace {

using sim_t = polygrain::simulation<contact::frictionless_law<double>, polygrain::integrate::velocity_verlet<double>>;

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

/// What a minimal legacy-VTK POLYDATA reader sees: the header lines, the points, the cells of one kind and the
/// named data arrays (flattened).
struct vtk_file {
  std::string version, title, format, dataset;
  double time = -1;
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
      std::string name, array, type;
      int arrays = 0, components = 0, tuples = 0;
      is >> name >> arrays >> array >> components >> tuples >> type >> f.time;
      REQUIRE(array == "TIME");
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
