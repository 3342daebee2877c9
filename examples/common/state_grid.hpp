// SPDX-License-Identifier: MIT
// The shared run of Figs. 4–14: every stress state of the preset's grid prepared once, its contacts recorded and
// (for the probed states) Bardet probes in every direction, cached on disk so that each figure example reuses what
// an earlier one computed and an interrupted run resumes (docs/reproduction.md). States are prepared in parallel,
// then all probes of all states run on one thread pool; results never depend on the number of threads.
#pragma once

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "common/example_cli.hpp"
#include "common/lab_presets.hpp"
#include "polygrain/analysis/boundary_stress.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/engine/contact_record.hpp"
#include "polygrain/io/csv_writer.hpp"
#include "polygrain/io/progress_meter.hpp"
#include "polygrain/protocol/lab_simulation.hpp"
#include "polygrain/protocol/parallel_for.hpp"
#include "polygrain/protocol/prepare_state.hpp"
#include "polygrain/protocol/probe.hpp"
#include "polygrain/protocol/probe_set.hpp"

namespace examples {

/// One stress state of the grid.
struct grid_point {
  double p = 0, q_over_p = 0;
  bool probed = true;  ///< probes in every direction (Figs. 6–11, 14), or only the contacts (Fig. 12's extra states)
  std::string name() const {
    char b[64];
    std::snprintf(b, sizeof b, "p%.0f_qp%.2f", p / 1e3, q_over_p);
    return b;
  }
};

/// What the figures need of a state.
struct grid_state {
  grid_point point;
  bool relaxed = false;                 ///< the final relaxation of the preparation converged: an equilibrium
  bool all_relaxed = false;             ///< ... and so did the intermediate ones (after the isotropic phase)
  double preparation_time_ts = 0;
  std::size_t topology_changes = 0;
  double sigma11 = 0, sigma22 = 0, sigma12 = 0;  ///< boundary stress of the reference, Pa
  std::vector<polygrain::engine::contact_record<double>> contacts;
  std::vector<bool> on_contour;         ///< per polygon: owns a segment of the external contour
  std::vector<double> x, y;             ///< polygon centroids (Fig. 4)
  std::vector<polygrain::protocol::probe_result<double>> probes;  ///< Bardet, in direction order
};

/// The states every figure of the preset draws on: p = preset.pressure at each q/p of the grid (probed); the other
/// pressures of Fig. 14 (probed, coarser grid except at paper fidelity); q/p = 0.35 and 0.65 for Fig. 12 (contacts
/// only; 0.1 is in the grid).
inline std::vector<grid_point> grid_points(lab_preset const& preset) {
  std::vector<grid_point> g;
  for (double qp : preset.q_over_p) g.push_back({preset.pressure, qp, true});
  std::vector<double> other = preset.fidelity == "paper" ? preset.q_over_p
                              : preset.fidelity == "smoke" ? std::vector<double>{0.0}
                                                           : std::vector<double>{0.0, 0.2, 0.4, 0.6};
  for (double p : {preset.pressure / 2, preset.pressure * 2})
    for (double qp : other) g.push_back({p, qp, true});
  for (double qp : {0.35, 0.65}) g.push_back({preset.pressure, qp, false});
  return g;
}

namespace detail {

inline std::string unique_suffix() {
  std::random_device rd;
  return std::to_string(rd()) + std::to_string(rd());
}

inline std::vector<std::vector<double>> read_numbers(std::filesystem::path const& file) {
  std::ifstream in(file);
  if (!in) throw polygrain::io_error("state grid: cannot read '" + file.string() + "'");
  std::vector<std::vector<double>> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<double> row;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) row.push_back(std::strtod(cell.c_str(), nullptr));
    rows.push_back(std::move(row));
  }
  return rows;
}

template <class Sim>
void save_state(std::filesystem::path const& dir, grid_point const& pt, Sim const& sim,
                polygrain::protocol::preparation_report<double> const& rep) {
  namespace fs = std::filesystem;
  // A private scratch folder, renamed into place when complete: two processes (ctest -j) computing the same state
  // never see each other's half-written files; the first to finish wins, and the other's identical copy is dropped.
  fs::path const tmp = dir.string() + ".tmp" + unique_suffix();
  fs::create_directories(tmp);
  {
    std::ofstream ck(tmp / "reference.ckpt", std::ios::binary);
    sim.save(ck);
  }
  auto const& load = sim.boundary().load();
  auto const sigma = polygrain::analysis::boundary_stress(load.points, load.forces, load.area);
  {
    polygrain::io::csv_writer s((tmp / "state.csv").string(),
                                {"p", "q_over_p", "relaxed", "preparation_time_ts", "topology_changes", "sigma11",
                                 "sigma22", "sigma12", "all_relaxed"});
    s.row(pt.p, pt.q_over_p, int(rep.relaxation.converged), rep.time, rep.topology_changes, sigma(0, 0),
          sigma(1, 1), sigma(0, 1), int(rep.all_relaxed));
    polygrain::io::csv_writer b((tmp / "bodies.csv").string(), {"i", "x", "y", "on_contour"});
    for (std::size_t i = 0; i < sim.size(); ++i)
      b.row(i, sim.bodies().x[i].x(), sim.bodies().x[i].y(), int(sim.boundary().on_contour()[i]));
    polygrain::io::csv_writer c((tmp / "contacts.csv").string(),
                                {"i", "j", "xc", "yc", "bix", "biy", "bjx", "bjy", "nx", "ny", "area", "length", "fn",
                                 "ft", "fn_elastic", "ft_elastic", "sliding"});
    for (auto const& r : sim.contacts()) {
      auto const& g = r.geometry;
      c.row(polygrain::contact::first_of(r.key), polygrain::contact::second_of(r.key), g.point.x(), g.point.y(),
            g.branch_i.x(), g.branch_i.y(), g.branch_j.x(), g.branch_j.y(), g.normal.x(), g.normal.y(), g.area,
            g.length, r.force.fn, r.force.ft, r.force.fn_elastic, r.force.ft_elastic, int(r.force.sliding));
    }
  }
  std::error_code ec;
  fs::rename(tmp, dir, ec);
  if (ec) fs::remove_all(tmp);  // another process got there first
}

inline void save_probes(std::filesystem::path const& dir, std::vector<polygrain::protocol::probe_result<double>> const& pr) {
  std::string const tmp = (dir / ("probes.csv.tmp" + unique_suffix())).string();
  {
    polygrain::io::csv_writer c(tmp, {"theta", "dsigma", "l11", "l12", "l21", "l22", "u11", "u12", "u21", "u22",
                                      "loaded_converged", "unloaded_converged", "loaded_relax_ts",
                                      "unloaded_relax_ts", "steps"});
    for (auto const& r : pr)
      c.row(r.theta, r.dsigma.magnitude(), r.loaded(0, 0), r.loaded(0, 1), r.loaded(1, 0), r.loaded(1, 1),
            r.unloaded(0, 0), r.unloaded(0, 1), r.unloaded(1, 0), r.unloaded(1, 1), int(r.loaded_relaxation.converged),
            int(r.unloaded_relaxation.converged), r.loaded_relaxation.time, r.unloaded_relaxation.time, r.steps);
  }
  std::filesystem::rename(tmp, dir / "probes.csv");
}

inline grid_state load_state(std::filesystem::path const& dir, grid_point const& pt) {
  grid_state s;
  s.point = pt;
  auto const rows = read_numbers(dir / "state.csv");
  if (rows.size() != 1 || rows[0].size() != 9)
    throw polygrain::io_error("state grid: '" + (dir / "state.csv").string() +
                              "' is not a state written by this version (expected one row of 9 numbers); delete the "
                              "folder " + dir.parent_path().string() + " to recompute the grid");
  auto const& st = rows[0];
  s.relaxed = st.at(2) != 0;
  s.preparation_time_ts = st.at(3);
  s.topology_changes = std::size_t(st.at(4));
  s.sigma11 = st.at(5);
  s.sigma22 = st.at(6);
  s.sigma12 = st.at(7);
  s.all_relaxed = st.at(8) != 0;
  for (auto const& b : read_numbers(dir / "bodies.csv")) {
    s.x.push_back(b.at(1));
    s.y.push_back(b.at(2));
    s.on_contour.push_back(b.at(3) != 0);
  }
  for (auto const& c : read_numbers(dir / "contacts.csv")) {
    polygrain::engine::contact_record<double> r;
    r.key = polygrain::contact::make_pair_key(std::uint32_t(c.at(0)), std::uint32_t(c.at(1)));
    auto& g = r.geometry;
    g.point = {c.at(2), c.at(3)};
    g.branch_i = {c.at(4), c.at(5)};
    g.branch_j = {c.at(6), c.at(7)};
    g.normal = {c.at(8), c.at(9)};
    g.tangent = polygrain::perp(g.normal);
    g.area = c.at(10);
    g.length = c.at(11);
    r.force.fn = c.at(12);
    r.force.ft = c.at(13);
    r.force.fn_elastic = c.at(14);
    r.force.ft_elastic = c.at(15);
    r.force.sliding = c.at(16) != 0;
    s.contacts.push_back(r);
  }
  if (pt.probed) {
    for (auto const& row : read_numbers(dir / "probes.csv")) {
      polygrain::protocol::probe_result<double> r;
      r.theta = row.at(0);
      r.dsigma = polygrain::protocol::stress_increment<double>::from_direction(row.at(0), row.at(1));
      r.loaded << row.at(2), row.at(3), row.at(4), row.at(5);
      r.unloaded << row.at(6), row.at(7), row.at(8), row.at(9);
      r.loaded_relaxation.converged = row.at(10) != 0;
      r.unloaded_relaxation.converged = row.at(11) != 0;
      r.loaded_relaxation.time = row.at(12);
      r.unloaded_relaxation.time = row.at(13);
      r.steps = std::uint64_t(row.at(14));
      r.total = polygrain::analysis::strain_vector<double>::from_tensor(r.loaded);
      r.plastic = polygrain::analysis::strain_vector<double>::from_tensor(r.unloaded);
      r.elastic = polygrain::analysis::strain_vector<double>::from_tensor(r.loaded - r.unloaded);
      s.probes.push_back(r);
    }
  }
  return s;
}

}  // namespace detail

/// The cache folder of a run: <out>/../state-grid-<fidelity>-seed<seed>, shared by the figure examples that the
/// reproduction runner writes side by side into out/<name>.
inline std::filesystem::path grid_cache(example_options const& opt) {
  return opt.out.parent_path() / ("state-grid-" + opt.fidelity + "-seed" + std::to_string(opt.seed));
}

/// Every state of `points`, from the cache where present, computed (and cached) where not.
inline std::vector<grid_state> load_or_run_grid(lab_preset const& preset, std::vector<grid_point> const& points,
                                                example_options const& opt) {
  namespace fs = std::filesystem;
  namespace protocol = polygrain::protocol;
  fs::path const cache = grid_cache(opt);
  fs::create_directories(cache);
  auto const& prm = preset.protocol;
  // Phase 1: the reference states (in parallel over states).
  std::vector<std::size_t> missing;
  double stages = 0;
  for (std::size_t k = 0; k < points.size(); ++k)
    if (!fs::exists(cache / points[k].name() / "state.csv")) {
      missing.push_back(k);
      stages += double(protocol::preparation_stages(points[k].p, points[k].p * points[k].q_over_p, prm));
    }
  if (!missing.empty()) {
    std::fprintf(stderr, "state grid: preparing %zu of %zu states into %s\n", missing.size(), points.size(),
                 cache.string().c_str());
    polygrain::io::progress_meter meter("state grid: preparation ramps", stages);
    auto const sample = preset.sample();
    protocol::parallel_for(missing.size(), opt.threads, [&](std::size_t m) {
      auto const& pt = points[missing[m]];
      auto sim = protocol::make_lab_simulation(sample, prm);
      auto const rep = protocol::prepare_state(sim, pt.p, pt.p * pt.q_over_p, prm, &meter);
      detail::save_state(cache / pt.name(), pt, sim, rep);
    });
    meter.finish();
  }
  // Phase 2: the probes of every probed state without probes.csv, all on one pool.
  struct job {
    std::size_t state, direction;
  };
  std::vector<job> jobs;
  auto const thetas = protocol::probe_directions<double>(preset.directions);
  // A state whose preparation did not relax is not probed (docs/model.md §4 and errata 24: near failure the reference
  // is not an equilibrium, and a probe from it measures the collapse); it gets an empty probes.csv.
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (!points[k].probed || fs::exists(cache / points[k].name() / "probes.csv")) continue;
    if (!detail::load_state(cache / points[k].name(), {points[k].p, points[k].q_over_p, false}).relaxed) {
      std::fprintf(stderr, "state grid: %s did not relax: not probed\n", points[k].name().c_str());
      detail::save_probes(cache / points[k].name(), {});
      continue;
    }
    for (std::size_t d = 0; d < thetas.size(); ++d) jobs.push_back({k, d});
  }
  if (!jobs.empty()) {
    std::fprintf(stderr, "state grid: %zu probes\n", jobs.size());
    polygrain::io::progress_meter meter("state grid: probes", double(jobs.size()));
    std::vector<protocol::lab_simulation<double>> references;
    std::vector<std::size_t> slot(points.size(), std::size_t(-1));
    auto const sample = preset.sample();
    for (auto const& jb : jobs) {
      if (slot[jb.state] != std::size_t(-1)) continue;
      slot[jb.state] = references.size();
      references.push_back(protocol::make_lab_simulation(sample, prm));
      std::ifstream ck(cache / points[jb.state].name() / "reference.ckpt", std::ios::binary);
      references.back().load(ck, (cache / points[jb.state].name() / "reference.ckpt").string());
    }
    std::vector<protocol::probe_result<double>> results(jobs.size());
    protocol::parallel_for(jobs.size(), opt.threads, [&](std::size_t n) {
      auto const& pt = points[jobs[n].state];
      protocol::reference_stress<double> const ref{pt.p * (1 + pt.q_over_p), pt.p * (1 - pt.q_over_p)};
      try {
        results[n] = protocol::bardet_probe(references[slot[jobs[n].state]], ref, thetas[jobs[n].direction],
                                            preset.magnitude, prm);
      } catch (polygrain::numerical_error const& e) {
        // The sample collapsed during this probe (e.g. a load beyond the yield surface near failure): a failed
        // probe, recorded as not converged with NaN strains, not the end of the grid.
        std::fprintf(stderr, "state grid: %s, theta = %g: probe failed: %s\n", pt.name().c_str(),
                     thetas[jobs[n].direction], e.what());
        auto& r = results[n];
        r.theta = thetas[jobs[n].direction];
        r.dsigma = protocol::stress_increment<double>::from_direction(r.theta, preset.magnitude);
        r.loaded.setConstant(std::numeric_limits<double>::quiet_NaN());
        r.unloaded.setConstant(std::numeric_limits<double>::quiet_NaN());
      }
      meter.add(1);
    });
    meter.finish();
    for (std::size_t k = 0; k < points.size(); ++k) {
      if (slot[k] == std::size_t(-1)) continue;
      std::vector<protocol::probe_result<double>> mine;
      for (std::size_t n = 0; n < jobs.size(); ++n)
        if (jobs[n].state == k) mine.push_back(results[n]);
      detail::save_probes(cache / points[k].name(), mine);
    }
  }
  std::vector<grid_state> out;
  for (auto const& pt : points) out.push_back(detail::load_state(cache / pt.name(), pt));
  return out;
}

}  // namespace examples
