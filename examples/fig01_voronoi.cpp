// SPDX-License-Identifier: MIT
// Fig. 1 of the paper: the Voronoi construction of the polygons (one seed per cell of a square lattice, periodic
// tessellation), and the cell statistics the paper quotes: 6 edges on average, 98.7 % with 4–8 edges, mean area
// ℓ², a symmetric area distribution of width "0.36ℓ²", isotropic edges (docs/model.md §1.2, §2, §3).
//
// Fidelity: quick = statistics over 40 tessellations of 20 × 20 cells (16 000 cells, as many as the 10 seeds of
// 40 × 40 used for docs/model.md §1.2); paper = 40 tessellations of 40 × 40 (64 000 cells). Both take well under a
// second. Tessellation r uses the RNG seed --seed + r. The figure always shows the 20 × 20 tessellation of
// --seed (the size of the mechanical samples, docs/model.md §4), which in quick mode is the first of the statistics.
//
// Writes into --out: voronoi_polys.csv (figure cells: polygon, vertex, x, y), voronoi_seeds.csv (polygon, x, y,
// on_contour), voronoi_edges.csv (one row per cell edge, for plotting), voronoi_box.csv (the periodic
// rectangle), voronoi_stats.csv (quantity, value, ensemble SD) and summary.json (ours beside the paper's).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "common/comparison.hpp"
#include "common/example_cli.hpp"
#include "polygrain/geometry/polygon.hpp"
#include "polygrain/geometry/sample.hpp"
#include "polygrain/geometry/voronoi_tessellation.hpp"
#include "polygrain/io/csv_writer.hpp"
#include "polygrain/io/json_writer.hpp"

namespace geo = polygrain::geometry;
using v2 = polygrain::vec2<double>;

namespace {

// Statistics of one tessellation (or of the pooled ensemble): each edge is counted once per cell, i.e. twice,
// which changes no average.
struct cell_stats {
  double cells = 0, edges = 0;
  std::map<std::size_t, double> edge_histogram;  // number of edges → number of cells
  double area = 0, area2 = 0, area3 = 0;         // Σ A, Σ A², Σ A³
  double edge_count = 0, cos2 = 0, cos4 = 0;     // per edge (count-weighted)
  double length = 0, cos2_len = 0, cos4_len = 0;  // length-weighted
  double interior = 0, interior_neighbours = 0;   // polygons of the finite sample off the contour, their contacts

  void add(cell_stats const& o) {
    cells += o.cells;
    edges += o.edges;
    for (auto const& [n, c] : o.edge_histogram) edge_histogram[n] += c;
    area += o.area, area2 += o.area2, area3 += o.area3;
    edge_count += o.edge_count, cos2 += o.cos2, cos4 += o.cos4;
    length += o.length, cos2_len += o.cos2_len, cos4_len += o.cos4_len;
    interior += o.interior, interior_neighbours += o.interior_neighbours;
  }
  double mean_edges() const { return edges / cells; }
  double percent_4_to_8() const {
    double n = 0;
    for (auto const& [k, c] : edge_histogram)
      if (k >= 4 && k <= 8) n += c;
    return 100 * n / cells;
  }
  double mean_area() const { return area / cells; }
  double sd_area() const { return std::sqrt(std::max(0.0, area2 / cells - mean_area() * mean_area())); }
  double skewness_area() const {
    double const m = mean_area(), s = sd_area();
    double const m3 = area3 / cells - 3 * m * area2 / cells + 2 * m * m * m;
    return m3 / (s * s * s);
  }
  double mean_cos2() const { return cos2 / edge_count; }
  double mean_cos4() const { return cos4 / edge_count; }
  double mean_cos2_len() const { return cos2_len / length; }
  double mean_cos4_len() const { return cos4_len / length; }
  double interior_coordination() const { return interior_neighbours / interior; }
};

cell_stats measure(geo::tessellation<double> const& t) {
  cell_stats s;
  for (auto const& c : t.cells) {
    geo::polygon<double> const p(c.vertices);
    double const a = p.area() / (t.ell * t.ell);
    s.cells += 1;
    s.edges += double(c.vertices.size());
    s.edge_histogram[c.vertices.size()] += 1;
    s.area += a, s.area2 += a * a, s.area3 += a * a * a;
    for (std::size_t k = 0; k < c.vertices.size(); ++k) {
      v2 const d = c.vertices[(k + 1) % c.vertices.size()] - c.vertices[k];
      double const phi = std::atan2(d.y(), d.x()), len = d.norm() / t.ell;
      s.edge_count += 1;
      s.cos2 += std::cos(2 * phi), s.cos4 += std::cos(4 * phi);
      s.length += len;
      s.cos2_len += len * std::cos(2 * phi), s.cos4_len += len * std::cos(4 * phi);
    }
  }
  // Coordination of the finite (jagged) sample's interior polygons: N0 of the paper.
  auto const sample = geo::build_sample(t);
  std::vector<int> degree(sample.size(), 0);
  for (auto const& [a, b] : sample.neighbours) ++degree[a], ++degree[b];
  for (std::size_t k = 0; k < sample.size(); ++k)
    if (!sample.on_contour[k]) s.interior += 1, s.interior_neighbours += degree[k];
  return s;
}

// Mean and SD over the realizations of a per-tessellation quantity.
template <class F>
std::pair<double, double> ensemble(std::vector<cell_stats> const& runs, F f) {
  double s = 0, s2 = 0;
  for (auto const& r : runs) s += f(r);
  double const n = double(runs.size()), m = s / n;
  for (auto const& r : runs) s2 += (f(r) - m) * (f(r) - m);  // two passes: no cancellation for exact means
  return {m, n > 1 ? std::sqrt(s2 / (n - 1)) : 0.0};
}

}  // namespace

static int run_example(int argc, char** argv) {
  auto const opt = examples::parse_options(argc, argv, "out/fig01_voronoi");
  int const n = opt.paper_scale() ? 40 : 20;  // lattice of the statistics
  int const realizations = 40;
  int const figure_n = 20;
  double const ell = 1;  // everything below is in units of ℓ
  auto const start = std::chrono::steady_clock::now();
  std::fprintf(stderr, "fig01: %d periodic tessellations of %d x %d cells (seeds %llu ... %llu)\n", realizations, n,
               n, opt.seed, opt.seed + realizations - 1);

  auto last_report = start;
  std::vector<cell_stats> runs;
  cell_stats pooled;
  for (int r = 0; r < realizations; ++r) {
    auto const t = geo::voronoi_tessellation(n, n, ell, opt.seed + std::uint64_t(r));
    runs.push_back(measure(t));
    pooled.add(runs.back());
    auto const now = std::chrono::steady_clock::now();
    if (now - last_report > std::chrono::seconds(1)) {  // progress only for runs slower than this machine's 0.3 s
      std::fprintf(stderr, "fig01: %d/%d tessellations\n", r + 1, realizations);
      last_report = now;
    }
  }

  // The figure: complete cells of the 20 × 20 tessellation of --seed, their seeds, and the periodic rectangle.
  {
    auto const t = geo::voronoi_tessellation(figure_n, figure_n, ell, opt.seed);
    auto const sample = geo::build_sample(t);
    polygrain::io::csv_writer polys((opt.out / "voronoi_polys.csv").string(), {"polygon", "vertex", "x", "y"});
    polygrain::io::csv_writer seeds((opt.out / "voronoi_seeds.csv").string(), {"polygon", "x", "y", "on_contour"});
    polygrain::io::csv_writer edges((opt.out / "voronoi_edges.csv").string(),
                                    {"polygon", "edge", "x0", "y0", "x1", "y1", "neighbour", "shift_x", "shift_y",
                                     "periodic"});
    for (std::size_t k = 0; k < t.size(); ++k) {
      auto const& c = t.cells[k];
      seeds.row(k, c.seed.x(), c.seed.y(), sample.on_contour[k] ? 1 : 0);
      for (std::size_t m = 0; m < c.vertices.size(); ++m) {
        auto const& a = c.vertices[m];
        auto const& b = c.vertices[(m + 1) % c.vertices.size()];
        auto const& e = c.edges[m];
        polys.row(k, m, a.x(), a.y());
        edges.row(k, m, a.x(), a.y(), b.x(), b.y(), e.neighbour, e.shift_x, e.shift_y, e.periodic() ? 1 : 0);
      }
    }
    polygrain::io::csv_writer box((opt.out / "voronoi_box.csv").string(), {"x", "y"});
    double const w = t.width(), h = t.height();
    box.row(0.0, 0.0), box.row(w, 0.0), box.row(w, h), box.row(0.0, h), box.row(0.0, 0.0);
  }

  // Statistics: the pooled value (all cells of all tessellations) and the SD of the per-tessellation values.
  struct quantity {
    char const* name;
    double (cell_stats::*get)() const;
  };
  std::vector<quantity> const quantities = {
      {"mean_edges", &cell_stats::mean_edges},
      {"percent_4_to_8_edges", &cell_stats::percent_4_to_8},
      {"area_mean_ell2", &cell_stats::mean_area},
      {"area_sd_ell2", &cell_stats::sd_area},
      {"area_skewness", &cell_stats::skewness_area},
      {"cos2phi_edges", &cell_stats::mean_cos2},
      {"cos4phi_edges", &cell_stats::mean_cos4},
      {"cos2phi_edges_length_weighted", &cell_stats::mean_cos2_len},
      {"cos4phi_edges_length_weighted", &cell_stats::mean_cos4_len},
      {"interior_coordination_N0", &cell_stats::interior_coordination},
  };
  std::map<std::string, std::pair<double, double>> value;  // name → (pooled, ensemble SD)
  {
    polygrain::io::csv_writer csv((opt.out / "voronoi_stats.csv").string(), {"quantity", "value", "ensemble_sd"});
    for (auto const& q : quantities) {
      double const sd = ensemble(runs, [&](cell_stats const& r) { return (r.*q.get)(); }).second;
      value[q.name] = {(pooled.*q.get)(), sd};
      csv.row(q.name, (pooled.*q.get)(), sd);
    }
    double const w = std::sqrt(2.0) * pooled.sd_area();
    value["area_gaussian_width_w_ell2"] = {w, std::sqrt(2.0) * value["area_sd_ell2"].second};
    csv.row("area_gaussian_width_w_ell2", w, value["area_gaussian_width_w_ell2"].second);
    for (auto const& [k, c] : pooled.edge_histogram) {
      std::string const name = "fraction_with_" + std::to_string(k) + "_edges";
      double const sd = ensemble(runs, [&](cell_stats const& r) {
                          auto const it = r.edge_histogram.find(k);
                          return it == r.edge_histogram.end() ? 0.0 : it->second / r.cells;
                        }).second;
      csv.row(name, c / pooled.cells, sd);
    }
  }

  // summary.json: every statistic with its ensemble SD ("results"), and the paper's numbers beside ours
  // ("comparisons", bands of docs/model.md §3). "Isotropic" is one statement of the paper: one row, the larger of
  // |<cos 2phi>| and |<cos 4phi>| of the edges, against the band 0.01 used for both harmonics. The square lattice
  // leaves a real 4-fold imprint of +0.0083 in <cos 4phi> (1000 seeds of 40 x 40; docs/voronoi.md).
  std::ofstream js(opt.out / "summary.json");
  polygrain::io::json_writer j(js);
  j.begin_object();
  j.member("figure", "Fig. 1: Voronoi construction of the polygons (periodic jittered lattice)");
  j.key("parameters").begin_object();
  j.member("fidelity", opt.fidelity)
      .member("nx", n)
      .member("ny", n)
      .member("ell", ell)
      .member("tessellations", realizations)
      .member("cells", pooled.cells)
      .member("first_seed", opt.seed)
      .member("last_seed", opt.seed + realizations - 1)
      .member("figure_nx", figure_n)
      .member("figure_ny", figure_n)
      .member("figure_seed", opt.seed)
      .member("generator", "mt19937_64(seed); per lattice cell, row by row: u, v = uniform01 (top 53 bits)")
      .end_object();
  j.key("results").begin_array();
  for (char const* q : {"mean_edges", "percent_4_to_8_edges", "area_mean_ell2", "area_sd_ell2",
                        "area_gaussian_width_w_ell2", "area_skewness", "cos2phi_edges", "cos4phi_edges",
                        "cos2phi_edges_length_weighted", "cos4phi_edges_length_weighted", "interior_coordination_N0"}) {
    auto const [ours, sd] = value[q];
    j.begin_object().member("quantity", q).member("ours", ours).member("ensemble_sd", sd).end_object();
  }
  j.end_array();
  using examples::comparison;
  using examples::row_class;
  double const anisotropy = std::max(std::abs(value["cos2phi_edges"].first), std::abs(value["cos4phi_edges"].first));
  std::vector<comparison> const comparisons = {
      comparison::within("voronoi.mean_edges", "mean number of edges per cell", value["mean_edges"].first, 6, 0.005),
      comparison::within("voronoi.percent_4_to_8", "cells with 4 to 8 edges (%)", value["percent_4_to_8_edges"].first,
                         98.7, 0.7, "98.7 %"),
      comparison::within("voronoi.area_mean", "mean cell area (l^2)", value["area_mean_ell2"].first, 1, 1e-12, "l^2"),
      comparison::within("voronoi.area_spread", "area spread w = sqrt(2) SD (l^2), of exp(-(A - l^2)^2 / w^2)",
                         value["area_gaussian_width_w_ell2"].first, 0.36, 0.03, "'variance 0.36 l^2'")
          .as(row_class::measured, "the paper's 0.36 l^2 read as the width w (docs/model.md erratum 22)"),
      comparison::holds("voronoi.isotropic_edges", "edge orientations: max(|<cos 2phi>|, |<cos 4phi>|), per edge",
                        anisotropy, anisotropy <= 0.01, "isotropic", "<= 0.01"),
      comparison::between("voronoi.N0_neighbours", "neighbours per interior cell of the unloaded sample",
                          value["interior_coordination_N0"].first, 5.9, 6.1, "6.0")
          .as(row_class::alternative, "beside fabric.N0 (fig04): Voronoi neighbours before loading, not contacts at "
                                      "q = 0"),
  };
  examples::write_comparisons(j, comparisons, opt.out);
  j.end_object();
  js << '\n';
  bool all_match = true;
  for (auto const& c : comparisons) all_match = all_match && c.match();

  double const seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(stderr,
               "fig01: %.0f cells in %.2f s: mean edges %.4f, 4-8 edges %.2f %%, area mean %.12f SD %.4f (w %.4f) "
               "skew %.3f, <cos2phi> %.4f <cos4phi> %.4f, interior N0 %.3f -> %s\n",
               pooled.cells, seconds, pooled.mean_edges(), pooled.percent_4_to_8(), pooled.mean_area(),
               pooled.sd_area(), std::sqrt(2.0) * pooled.sd_area(), pooled.skewness_area(), pooled.mean_cos2(),
               pooled.mean_cos4(), pooled.interior_coordination(), all_match ? "all MATCH" : "some MISS");
  return 0;
}

// An error (a bad option value aside, which exits with 2) ends the program with "fig01_voronoi: <what>" and exit code 1.
int main(int argc, char** argv) { return examples::main_reporting_errors("fig01_voronoi", argc, argv, run_example); }
