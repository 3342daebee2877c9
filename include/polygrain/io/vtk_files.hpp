// SPDX-License-Identifier: MIT
// The VTK files of a snapshot, one function per kind, each writing one legacy ASCII VTK POLYDATA file that ParaView
// (and VisIt, and VTK's own vtkPolyDataReader) opens: the polygons (write_vtk_bodies), the contacts
// (write_vtk_contacts), the four walls of a biaxial box (write_vtk_walls) and the loaded external contour of the
// stress-controlled boundary (write_vtk_contour). write_vtk_boundary picks the right one for a boundary driver;
// io::vtk_writer (io/vtk_writer.hpp) writes them all as numbered time series. Every field is listed in docs/output.md.
#pragma once

#include <cmath>
#include <cstddef>
#include <ios>
#include <limits>
#include <ostream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "polygrain/boundary/biaxial_walls.hpp"
#include "polygrain/boundary/stress_contour.hpp"
#include "polygrain/boundary/wall_side.hpp"
#include "polygrain/contact/contact_table.hpp"
#include "polygrain/core/error.hpp"

namespace polygrain::io {

namespace detail {

// Sets round-trip precision on the caller's stream for the duration of one file and restores it afterwards, so
// that every coordinate reads back to the bit and the caller's formatting is left as it was.
class vtk_precision {
 public:
  explicit vtk_precision(std::ostream& os) : m_os(os), m_precision(os.precision()), m_flags(os.flags()) {
    m_os.flags(std::ios_base::fmtflags{});
    m_os.precision(std::numeric_limits<double>::max_digits10);
  }
  ~vtk_precision() {
    m_os.precision(m_precision);
    m_os.flags(m_flags);
  }
  vtk_precision(vtk_precision const&) = delete;
  vtk_precision& operator=(vtk_precision const&) = delete;

 private:
  std::ostream& m_os;
  std::streamsize m_precision;
  std::ios_base::fmtflags m_flags;
};

// One number of the FIELD block besides TIME (ParaView lists them under "Field Data" in its spreadsheet view).
struct vtk_field_value {
  char const* name;
  double value;
};

inline void vtk_header(std::ostream& os, std::string const& title, double time,
                       std::vector<vtk_field_value> const& fields = {}) {
  os << "# vtk DataFile Version 3.0\n";
  // The title is one line of at most 256 characters.
  std::string t = title.substr(0, 255);
  for (auto& c : t)
    if (c == '\n' || c == '\r') c = ' ';
  os << t << "\nASCII\nDATASET POLYDATA\n";
  // Field data TIME: ParaView shows it as the time of the file when it is opened on its own.
  os << "FIELD FieldData " << 1 + fields.size() << "\nTIME 1 1 double\n" << time << '\n';
  for (auto const& f : fields) os << f.name << " 1 1 double\n" << f.value << '\n';
}

template <class V>
void vtk_point(std::ostream& os, V const& p) {
  os << double(p.x()) << ' ' << double(p.y()) << " 0\n";
}

// Flushes and checks the stream: a full disk shows up here, not at some later close.
inline void vtk_finish(std::ostream& os, char const* function) {
  os.flush();
  if (!os) throw io_error(std::string(function) + ": write failed (stream in error state: disk full or closed?)");
}

}  // namespace detail

/// The polygons of `sim` at the state of its last force evaluation (Sim::world_vertices): POINTS = all world
/// vertices (z = 0), one POLYGONS cell per body in body order, CELL_DATA `id` (int, the body index), `velocity`
/// (vector, z = 0), `angular_velocity` (scalar), `fixed` (int, 1 for a body of prescribed motion).
template <class Sim>
void write_vtk_bodies(std::ostream& os, Sim const& sim, std::string const& title = "polygrain bodies") {
  detail::vtk_precision const precision(os);
  detail::vtk_header(os, title, double(sim.time()));
  std::size_t const n = sim.size();
  std::size_t points = 0;
  for (std::size_t i = 0; i < n; ++i) points += sim.world_vertices(i).size();
  os << "POINTS " << points << " double\n";
  for (std::size_t i = 0; i < n; ++i)
    for (auto const& p : sim.world_vertices(i)) detail::vtk_point(os, p);
  os << "POLYGONS " << n << ' ' << (n + points) << '\n';
  std::size_t next = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t const k = sim.world_vertices(i).size();
    os << k;
    for (std::size_t m = 0; m < k; ++m) os << ' ' << next++;
    os << '\n';
  }
  auto const& b = sim.bodies();
  os << "CELL_DATA " << n << "\nSCALARS id int 1\nLOOKUP_TABLE default\n";
  for (std::size_t i = 0; i < n; ++i) os << i << '\n';
  os << "VECTORS velocity double\n";
  for (std::size_t i = 0; i < n; ++i) detail::vtk_point(os, b.v[i]);
  os << "SCALARS angular_velocity double 1\nLOOKUP_TABLE default\n";
  for (std::size_t i = 0; i < n; ++i) os << double(b.omega[i]) << '\n';
  os << "SCALARS fixed int 1\nLOOKUP_TABLE default\n";
  for (std::size_t i = 0; i < n; ++i) os << ((b.inv_mass[i] == 0 && b.inv_inertia[i] == 0) ? 1 : 0) << '\n';
  detail::vtk_finish(os, "write_vtk_bodies");
}

/// The contacts of `sim` (Sim::contacts(), those of the last step): one VERTICES point per contact at the overlap
/// centroid x_c, POINT_DATA `force` (vector: the force on body j, fn·n̂ + ft·t̂; on i it is the opposite),
/// `normal` (n̂, from i to j), `fn`, `ft`, `area`, `length` (L_c), `sliding` (int), `body_i`, `body_j` (int).
template <class Sim>
void write_vtk_contacts(std::ostream& os, Sim const& sim, std::string const& title = "polygrain contacts") {
  detail::vtk_precision const precision(os);
  detail::vtk_header(os, title, double(sim.time()));
  auto const& cs = sim.contacts();
  std::size_t const n = cs.size();
  os << "POINTS " << n << " double\n";
  for (auto const& c : cs) detail::vtk_point(os, c.geometry.point);
  os << "VERTICES " << n << ' ' << 2 * n << '\n';
  for (std::size_t c = 0; c < n; ++c) os << "1 " << c << '\n';
  os << "POINT_DATA " << n << "\nVECTORS force double\n";
  for (auto const& c : cs) detail::vtk_point(os, c.force.fn * c.geometry.normal + c.force.ft * c.geometry.tangent);
  os << "VECTORS normal double\n";
  for (auto const& c : cs) detail::vtk_point(os, c.geometry.normal);
  auto scalar = [&](char const* name, char const* type, auto&& get) {
    os << "SCALARS " << name << ' ' << type << " 1\nLOOKUP_TABLE default\n";
    for (auto const& c : cs) os << get(c) << '\n';
  };
  scalar("fn", "double", [](auto const& c) { return double(c.force.fn); });
  scalar("ft", "double", [](auto const& c) { return double(c.force.ft); });
  scalar("area", "double", [](auto const& c) { return double(c.geometry.area); });
  scalar("length", "double", [](auto const& c) { return double(c.geometry.length); });
  scalar("sliding", "int", [](auto const& c) { return c.force.sliding ? 1 : 0; });
  scalar("body_i", "int", [](auto const& c) { return contact::first_of(c.key); });
  scalar("body_j", "int", [](auto const& c) { return contact::second_of(c.key); });
  detail::vtk_finish(os, "write_vtk_contacts");
}

/// The four walls of a biaxial box (boundary::biaxial_walls) as they stood at their last force evaluation: POINTS =
/// the two ends of each wall, the corners of the box (z = 0), one LINES cell per wall in the order left, right,
/// bottom, top (cell k is wall_sides[k]), FIELD `TIME` = `time` (pass sim.time(), as the other files do), `width`
/// and `height` of the box. CELL_DATA:
///   `side` (int: 0 left, 1 right, 2 bottom, 3 top), `control` (int: 0 fixed, 1 prescribed velocity, 2 servo),
///   `position` (the wall's coordinate: x for left/right, y for bottom/top), `velocity` (vector: the rate of that
///   coordinate along its axis), `normal` (vector: outward unit normal), `force` (vector: the force the grains
///   exert on the wall, fn·n̂), `fn` (Σ fn, dashpots included, compression positive), `stress` (fn / length),
///   `elastic_stress` (what a servo controls), `target_stress` (a servo's target, 0 otherwise), `length` (the side of
///   the box the wall closes) and `contacts` (int: polygons touching it).
/// Generic in the driver's template parameters: only its public accessors are used.
template <class S, class... P>
void write_vtk_walls(std::ostream& os, boundary::biaxial_walls<S, P...> const& walls, double time,
                     std::string const& title = "polygrain walls") {
  using boundary::wall_side;
  detail::vtk_precision const precision(os);
  detail::vtk_header(os, title, time, {{"width", double(walls.width())}, {"height", double(walls.height())}});
  double const x0 = double(walls.position(wall_side::left)), x1 = double(walls.position(wall_side::right));
  double const y0 = double(walls.position(wall_side::bottom)), y1 = double(walls.position(wall_side::top));
  os << "POINTS 8 double\n"
     << x0 << ' ' << y0 << " 0\n" << x0 << ' ' << y1 << " 0\n"   // left: x = x_min
     << x1 << ' ' << y0 << " 0\n" << x1 << ' ' << y1 << " 0\n"   // right: x = x_max
     << x0 << ' ' << y0 << " 0\n" << x1 << ' ' << y0 << " 0\n"   // bottom: y = y_min
     << x0 << ' ' << y1 << " 0\n" << x1 << ' ' << y1 << " 0\n";  // top: y = y_max
  os << "LINES 4 12\n2 0 1\n2 2 3\n2 4 5\n2 6 7\n";
  os << "CELL_DATA 4\n";
  auto scalar = [&](char const* name, char const* type, auto&& get) {
    os << "SCALARS " << name << ' ' << type << " 1\nLOOKUP_TABLE default\n";
    for (wall_side const side : boundary::wall_sides) os << get(side) << '\n';
  };
  // A vector along the wall's axis (x for left/right, y for bottom/top) of length `along`.
  auto axial = [&](char const* name, auto&& along) {
    os << "VECTORS " << name << " double\n";
    for (wall_side const side : boundary::wall_sides) {
      double const a = along(side);
      if (boundary::wall_axis(side) == 0) os << a << " 0 0\n";
      else os << "0 " << a << " 0\n";
    }
  };
  scalar("side", "int", [](wall_side s) { return int(boundary::wall_index(s)); });
  scalar("control", "int", [&](wall_side s) { return int(walls.control(s).mode()); });
  scalar("position", "double", [&](wall_side s) { return double(walls.position(s)); });
  axial("velocity", [&](wall_side s) { return double(walls.velocity(s)); });
  axial("normal", [](wall_side s) { return double(boundary::wall_outward_sign(s)); });
  axial("force", [&](wall_side s) { return boundary::wall_outward_sign(s) * double(walls.force(s)); });
  scalar("fn", "double", [&](wall_side s) { return double(walls.force(s)); });
  scalar("stress", "double", [&](wall_side s) { return double(walls.stress(s)); });
  scalar("elastic_stress", "double", [&](wall_side s) { return double(walls.elastic_stress(s)); });
  scalar("target_stress", "double", [&](wall_side s) { return double(walls.control(s).target_stress()); });
  scalar("length", "double", [&](wall_side s) { return double(walls.length(s)); });
  scalar("contacts", "int", [&](wall_side s) { return walls.contact_count(s); });
  detail::vtk_finish(os, "write_vtk_walls");
}

/// The external contour a stress-controlled boundary (boundary::stress_contour) loaded in its last step, at the
/// positions where the load was applied (stress_contour::load(): each contour segment moves with its owner between
/// recomputations). POINTS = the start of each segment in counter-clockwise order; one LINES cell per segment from
/// its start to the next segment's start, so the cells form one closed polyline (the end of segment k and the start
/// of k + 1 coincide to within the relative motion of neighbours since the last recomputation: docs/protocol.md).
/// FIELD `TIME` = `time`, `sigma1`, `sigma3` (the stresses applied from the next step on) and `area` (enclosed by
/// the segments). CELL_DATA per segment:
///   `force` (vector: the pressure force on it, −σ1·Δy x̂ + σ3·Δx ŷ, applied at its midpoint to its owner),
///   `traction` (vector: force / length), `normal` (vector: outward unit normal), `length`, `owner` (int: the
///   polygon whose edge it is) and `edge` (int: which edge of the owner, from vertex `edge` to `edge + 1`).
/// The boundary damping forces are not written (they vanish at rest; the owners' velocities are in the bodies
/// file). Before the first step there is no contour: the file then has no points and no cells.
template <class S, class... P>
void write_vtk_contour(std::ostream& os, boundary::stress_contour<S, P...> const& driver, double time,
                       std::string const& title = "polygrain contour") {
  detail::vtk_precision const precision(os);
  auto const& load = driver.load();
  std::size_t const n = load.segment_vectors.size();
  detail::vtk_header(os, title, time,
                     {{"sigma1", double(driver.sigma1())}, {"sigma3", double(driver.sigma3())}, {"area", double(load.area)}});
  os << "POINTS " << n << " double\n";
  if (n == 0) {
    detail::vtk_finish(os, "write_vtk_contour");
    return;
  }
  for (std::size_t k = 0; k < n; ++k) detail::vtk_point(os, load.points[k] - load.segment_vectors[k] / S(2));
  os << "LINES " << n << ' ' << 3 * n << '\n';
  for (std::size_t k = 0; k < n; ++k) os << "2 " << k << ' ' << (k + 1 == n ? 0 : k + 1) << '\n';
  os << "CELL_DATA " << n << '\n';
  auto length = [&](std::size_t k) { return double(load.segment_vectors[k].norm()); };
  auto vectors = [&](char const* name, auto&& get) {
    os << "VECTORS " << name << " double\n";
    for (std::size_t k = 0; k < n; ++k) {
      auto const [x, y] = get(k);
      os << x << ' ' << y << " 0\n";
    }
  };
  auto scalar = [&](char const* name, char const* type, auto&& get) {
    os << "SCALARS " << name << ' ' << type << " 1\nLOOKUP_TABLE default\n";
    for (std::size_t k = 0; k < n; ++k) os << get(k) << '\n';
  };
  vectors("force", [&](std::size_t k) { return std::pair(double(load.forces[k].x()), double(load.forces[k].y())); });
  vectors("traction", [&](std::size_t k) {
    double const l = length(k);
    return l > 0 ? std::pair(double(load.forces[k].x()) / l, double(load.forces[k].y()) / l) : std::pair(0.0, 0.0);
  });
  // The union lies to the left of a CCW segment d: the outward normal is d turned clockwise, (d_y, −d_x) / |d|.
  vectors("normal", [&](std::size_t k) {
    double const l = length(k);
    auto const& d = load.segment_vectors[k];
    return l > 0 ? std::pair(double(d.y()) / l, -double(d.x()) / l) : std::pair(0.0, 0.0);
  });
  scalar("length", "double", length);
  scalar("owner", "int", [&](std::size_t k) { return load.owners[k]; });
  auto const& segments = driver.contour().segments;
  scalar("edge", "int", [&](std::size_t k) { return k < segments.size() ? segments[k].edge : std::size_t(0); });
  detail::vtk_finish(os, "write_vtk_contour");
}

/// write_vtk_boundary(os, driver, time, title): the boundary file of a driver that has one, the overload set that
/// io::vtk_writer looks for. polygrain provides it for biaxial_walls (write_vtk_walls) and stress_contour
/// (write_vtk_contour); a driver of your own gets a boundary file in every snapshot by declaring the same function
/// for its type in its own namespace (found by argument-dependent lookup).
template <class S, class... P>
void write_vtk_boundary(std::ostream& os, boundary::biaxial_walls<S, P...> const& walls, double time,
                        std::string const& title) {
  write_vtk_walls(os, walls, time, title);
}
template <class S, class... P>
void write_vtk_boundary(std::ostream& os, boundary::stress_contour<S, P...> const& driver, double time,
                        std::string const& title) {
  write_vtk_contour(os, driver, time, title);
}

namespace detail {
template <class Driver, class = void>
struct has_vtk_boundary : std::false_type {};
template <class Driver>
struct has_vtk_boundary<Driver, std::void_t<decltype(write_vtk_boundary(std::declval<std::ostream&>(),
                                                                          std::declval<Driver const&>(), 0.0,
                                                                          std::declval<std::string const&>()))>>
    : std::true_type {};
}  // namespace detail

/// True when a boundary driver of type Driver has a write_vtk_boundary overload, i.e. when io::vtk_writer writes a
/// boundary file for a simulation driven by it (boundary::none: false, and no file).
template <class Driver>
inline constexpr bool writes_vtk_boundary_v = detail::has_vtk_boundary<Driver>::value;

}  // namespace polygrain::io
