// SPDX-License-Identifier: MIT
// vtk_writer: snapshots of a simulation as numbered legacy ASCII VTK POLYDATA files that ParaView (and VisIt) open,
// with a `.vtk.series` file per kind that ParaView loads as one time series: the polygons, the contacts, and the
// boundary (the walls of a biaxial box or the loaded external contour) when the simulation's driver has one.
// Including this header also gives the free functions of io/vtk_files.hpp (write_vtk_bodies, write_vtk_contacts,
// write_vtk_walls, write_vtk_contour). docs/output.md describes every file and field.
#pragma once

#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <system_error>
#include <type_traits>
#include <utility>
#include <vector>

#include "polygrain/core/error.hpp"
#include "polygrain/io/vtk_files.hpp"

namespace polygrain::io {

/// Writes numbered snapshots into a folder: <prefix>_0000.vtk (bodies), <prefix>_contacts_0000.vtk and, when the
/// simulation's boundary driver has a boundary file (writes_vtk_boundary_v: biaxial_walls, stress_contour),
/// <prefix>_boundary_0000.vtk; after each snapshot it rewrites <prefix>.vtk.series, <prefix>_contacts.vtk.series
/// and <prefix>_boundary.vtk.series, the JSON file-series format of ParaView ≥ 5.5 (open a .series file: one
/// time series with the simulation times; the numbered files also open as a group on their own). The boundary
/// is detected at compile time: a scene without one writes no boundary file and compiles no boundary code.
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
      throw io_error("vtk_writer: cannot create the folder '" + m_folder.string() + "': " +
                     (ec ? ec.message() : std::string("a file of that name exists")));
  }

  /// Writes snapshot number count() of `sim` (bodies, contacts and, if its driver has one, the boundary) and
  /// updates the series files. Throws io_error naming the file that cannot be opened or written.
  template <class Sim>
  void write(Sim const& sim) {
    std::size_t const k = m_times.size();
    std::string const number = ", snapshot " + std::to_string(k);
    write_file(numbered(m_prefix, k), [&](std::ostream& os) { write_vtk_bodies(os, sim, m_prefix + " bodies" + number); });
    write_file(numbered(contacts_stem(), k),
               [&](std::ostream& os) { write_vtk_contacts(os, sim, m_prefix + " contacts" + number); });
    using driver_type = std::decay_t<decltype(sim.boundary())>;
    if constexpr (writes_vtk_boundary_v<driver_type>) {
      write_file(numbered(boundary_stem(), k), [&](std::ostream& os) {
        write_vtk_boundary(os, sim.boundary(), double(sim.time()), m_prefix + " boundary" + number);
      });
      m_boundary_snapshots.push_back(k);
    }
    m_times.push_back(double(sim.time()));
    std::vector<std::size_t> all(m_times.size());
    for (std::size_t s = 0; s < all.size(); ++s) all[s] = s;
    write_series(m_prefix, all);
    write_series(contacts_stem(), all);
    if (!m_boundary_snapshots.empty()) write_series(boundary_stem(), m_boundary_snapshots);
  }

  /// Snapshots written so far.
  std::size_t count() const noexcept { return m_times.size(); }
  /// Snapshots that have a boundary file (all of them for a simulation with walls or a stress contour, else 0).
  std::size_t boundary_count() const noexcept { return m_boundary_snapshots.size(); }
  std::filesystem::path const& folder() const noexcept { return m_folder; }
  /// The path of body snapshot k (k < count()).
  std::filesystem::path bodies_file(std::size_t k) const { return m_folder / numbered(m_prefix, k); }
  std::filesystem::path contacts_file(std::size_t k) const { return m_folder / numbered(contacts_stem(), k); }
  /// The path of boundary snapshot k (written only when the simulation's driver has a boundary file).
  std::filesystem::path boundary_file(std::size_t k) const { return m_folder / numbered(boundary_stem(), k); }
  /// The series of the bodies, <prefix>.vtk.series: the file to open in ParaView.
  std::filesystem::path series_file() const { return m_folder / (m_prefix + ".vtk.series"); }
  std::filesystem::path contacts_series_file() const { return m_folder / (contacts_stem() + ".vtk.series"); }
  std::filesystem::path boundary_series_file() const { return m_folder / (boundary_stem() + ".vtk.series"); }

 private:
  std::string contacts_stem() const { return m_prefix + "_contacts"; }
  std::string boundary_stem() const { return m_prefix + "_boundary"; }
  static std::string numbered(std::string const& stem, std::size_t k) {
    char digits[32];
    std::snprintf(digits, sizeof digits, "_%04zu.vtk", k);
    return stem + digits;
  }

  // Opens m_folder/name, lets `body` write it, closes it and checks every stage, naming the file in the error.
  template <class Body>
  void write_file(std::string const& name, Body&& body) const {
    std::filesystem::path const path = m_folder / name;
    std::ofstream os(path);
    if (!os) throw io_error("vtk_writer: cannot open '" + path.string() + "' for writing");
    try {
      body(os);
    } catch (io_error const& e) {
      throw io_error(std::string(e.what()) + " in '" + path.string() + "'");
    }
    os.close();
    if (!os) throw io_error("vtk_writer: writing '" + path.string() + "' failed");
  }

  void write_series(std::string const& stem, std::vector<std::size_t> const& snapshots) const {
    write_file(stem + ".vtk.series", [&](std::ostream& os) {
      os.precision(std::numeric_limits<double>::max_digits10);
      os << "{\n  \"file-series-version\" : \"1.0\",\n  \"files\" : [\n";
      for (std::size_t s = 0; s < snapshots.size(); ++s)
        os << "    { \"name\" : \"" << numbered(stem, snapshots[s]) << "\", \"time\" : " << m_times[snapshots[s]]
           << " }" << (s + 1 < snapshots.size() ? ",\n" : "\n");
      os << "  ]\n}\n";
    });
  }

  std::filesystem::path m_folder;
  std::string m_prefix;
  std::vector<double> m_times;                    // simulation time of every snapshot
  std::vector<std::size_t> m_boundary_snapshots;  // the snapshots that have a boundary file
};

}  // namespace polygrain::io
