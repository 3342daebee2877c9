// SPDX-License-Identifier: MIT
// vtk_writer: snapshots of a simulation as legacy ASCII VTK POLYDATA files that ParaView (and VisIt) open:
// the polygons with per-cell id, velocity and angular velocity, the contacts as points with force vectors, and a
// `.vtk.series` file per kind that ParaView loads as one time series.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <ostream>
#include <string>
#include <system_error>
#include <vector>

#include "polygrain/contact/contact_table.hpp"
#include "polygrain/core/error.hpp"

namespace polygrain::io {

namespace detail {

inline void vtk_header(std::ostream& os, std::string const& title, double time) {
  os << "# vtk DataFile Version 3.0\n";
  // The title is one line of at most 256 characters.
  std::string t = title.substr(0, 255);
  for (auto& c : t)
    if (c == '\n' || c == '\r') c = ' ';
  os << t << "\nASCII\nDATASET POLYDATA\n";
  // Field data TIME: ParaView shows it as the time of the file when it is opened on its own.
  os << "FIELD FieldData 1\nTIME 1 1 double\n" << time << '\n';
}

}  // namespace detail

/// The polygons of `sim` at the state of its last force evaluation (Sim::world_vertices): POINTS = all world
/// vertices (z = 0), one POLYGONS cell per body in body order, CELL_DATA `id` (int, the body index), `velocity`
/// (vector, z = 0), `angular_velocity` (scalar), `fixed` (int, 1 for a body of prescribed motion).
template <class Sim>
void write_vtk_bodies(std::ostream& os, Sim const& sim, std::string const& title = "polygrain bodies") {
  os.precision(std::numeric_limits<double>::max_digits10);
  detail::vtk_header(os, title, double(sim.time()));
  std::size_t const n = sim.size();
  std::size_t points = 0;
  for (std::size_t i = 0; i < n; ++i) points += sim.world_vertices(i).size();
  os << "POINTS " << points << " double\n";
  for (std::size_t i = 0; i < n; ++i)
    for (auto const& p : sim.world_vertices(i)) os << double(p.x()) << ' ' << double(p.y()) << " 0\n";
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
  for (std::size_t i = 0; i < n; ++i) os << double(b.v[i].x()) << ' ' << double(b.v[i].y()) << " 0\n";
  os << "SCALARS angular_velocity double 1\nLOOKUP_TABLE default\n";
  for (std::size_t i = 0; i < n; ++i) os << double(b.omega[i]) << '\n';
  os << "SCALARS fixed int 1\nLOOKUP_TABLE default\n";
  for (std::size_t i = 0; i < n; ++i) os << ((b.inv_mass[i] == 0 && b.inv_inertia[i] == 0) ? 1 : 0) << '\n';
  if (!os) throw io_error("write_vtk_bodies: write failed");
}

/// The contacts of `sim` (Sim::contacts(), those of the last step): one VERTICES point per contact at the overlap
/// centroid x_c, POINT_DATA `force` (vector: the force on body j, fn·n̂ + ft·t̂; on i it is the opposite),
/// `normal` (n̂, from i to j), `fn`, `ft`, `area`, `length` (L_c), `sliding` (int), `body_i`, `body_j` (int).
template <class Sim>
void write_vtk_contacts(std::ostream& os, Sim const& sim, std::string const& title = "polygrain contacts") {
  os.precision(std::numeric_limits<double>::max_digits10);
  detail::vtk_header(os, title, double(sim.time()));
  auto const& cs = sim.contacts();
  std::size_t const n = cs.size();
  os << "POINTS " << n << " double\n";
  for (auto const& c : cs) os << double(c.geometry.point.x()) << ' ' << double(c.geometry.point.y()) << " 0\n";
  os << "VERTICES " << n << ' ' << 2 * n << '\n';
  for (std::size_t c = 0; c < n; ++c) os << "1 " << c << '\n';
  os << "POINT_DATA " << n << "\nVECTORS force double\n";
  for (auto const& c : cs) {
    auto const f = c.force.fn * c.geometry.normal + c.force.ft * c.geometry.tangent;
    os << double(f.x()) << ' ' << double(f.y()) << " 0\n";
  }
  os << "VECTORS normal double\n";
  for (auto const& c : cs) os << double(c.geometry.normal.x()) << ' ' << double(c.geometry.normal.y()) << " 0\n";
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
  if (!os) throw io_error("write_vtk_contacts: write failed");
}

/// Writes numbered snapshots into a folder: <prefix>_0000.vtk (bodies) and <prefix>_contacts_0000.vtk, and after
/// each snapshot rewrites <prefix>.vtk.series and <prefix>_contacts.vtk.series, the JSON file-series format of
/// ParaView ≥ 5.5 (open the .series file: one time series with the simulation times; the numbered files also
/// open as a group on their own).
///
///     polygrain::io::vtk_writer out(dir);          // creates dir
///     for (...) { sim.run(dt, k); out.write(sim); }
class vtk_writer {
 public:
  /// Throws io_error naming the folder if it cannot be created.
  explicit vtk_writer(std::filesystem::path folder, std::string prefix = "snapshot")
      : m_folder(std::move(folder)), m_prefix(std::move(prefix)) {
    std::error_code ec;
    std::filesystem::create_directories(m_folder, ec);
    if (ec || !std::filesystem::is_directory(m_folder))
      throw io_error("vtk_writer: cannot create the folder '" + m_folder.string() + "': " + ec.message());
  }

  /// Writes snapshot number count() of `sim` (bodies and contacts) and updates both series files.
  template <class Sim>
  void write(Sim const& sim) {
    std::string const bodies = numbered(m_prefix), contacts = numbered(m_prefix + "_contacts");
    {
      std::ofstream os = open(bodies);
      write_vtk_bodies(os, sim, m_prefix + " bodies, snapshot " + std::to_string(m_times.size()));
    }
    {
      std::ofstream os = open(contacts);
      write_vtk_contacts(os, sim, m_prefix + " contacts, snapshot " + std::to_string(m_times.size()));
    }
    m_times.push_back(double(sim.time()));
    write_series(m_prefix, m_prefix);
    write_series(m_prefix + "_contacts", m_prefix + "_contacts");
  }

  std::size_t count() const noexcept { return m_times.size(); }
  std::filesystem::path const& folder() const noexcept { return m_folder; }
  /// The path of body snapshot k (k < count()).
  std::filesystem::path bodies_file(std::size_t k) const { return m_folder / numbered(m_prefix, k); }
  std::filesystem::path contacts_file(std::size_t k) const { return m_folder / numbered(m_prefix + "_contacts", k); }
  std::filesystem::path series_file() const { return m_folder / (m_prefix + ".vtk.series"); }

 private:
  std::string numbered(std::string const& stem) const { return numbered(stem, m_times.size()); }
  static std::string numbered(std::string const& stem, std::size_t k) {
    char digits[32];
    std::snprintf(digits, sizeof digits, "_%04zu.vtk", k);
    return stem + digits;
  }
  std::ofstream open(std::string const& name) const {
    std::ofstream os(m_folder / name);
    if (!os) throw io_error("vtk_writer: cannot open '" + (m_folder / name).string() + "' for writing");
    return os;
  }
  void write_series(std::string const& series, std::string const& stem) const {
    std::ofstream os = open(series + ".vtk.series");
    os.precision(std::numeric_limits<double>::max_digits10);
    os << "{\n  \"file-series-version\" : \"1.0\",\n  \"files\" : [\n";
    for (std::size_t k = 0; k < m_times.size(); ++k)
      os << "    { \"name\" : \"" << numbered(stem, k) << "\", \"time\" : " << m_times[k] << " }"
         << (k + 1 < m_times.size() ? ",\n" : "\n");
    os << "  ]\n}\n";
    if (!os) throw io_error("vtk_writer: write to '" + (m_folder / (series + ".vtk.series")).string() + "' failed");
  }

  std::filesystem::path m_folder;
  std::string m_prefix;
  std::vector<double> m_times;
};

}  // namespace polygrain::io
