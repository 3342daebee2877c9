// SPDX-License-Identifier: MIT
// comparison: one number the paper quotes beside ours, with the tolerance of targets §3 and the verdict. Every
// figure example writes its list as "comparisons" in summary.json; the reproduction runner
// (scripts/report.sh) collects them into out/report.md and out/summary.json.
#pragma once

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "polygrain/core/error.hpp"
#include "polygrain/io/json_writer.hpp"

namespace examples {

struct comparison {
  std::string quantity;   ///< what is compared, e.g. "yield direction phi (deg)"
  double ours = 0;        ///< our number (NaN if it could not be computed: the verdict is then MISS)
  std::string paper;      ///< the paper's value as quoted, e.g. "87.2" or "30-40"
  std::string tolerance;  ///< the acceptance band of targets §3, e.g. "±8" or "27-43"
  bool match = false;     ///< ours lies in the band

  /// |ours − paper| ≤ tol.
  static comparison within(std::string quantity, double ours, double paper, double tol, std::string paper_text = "") {
    comparison c{std::move(quantity), ours, paper_text.empty() ? number(paper) : paper_text, "±" + number(tol), false};
    c.match = std::isfinite(ours) && std::abs(ours - paper) <= tol;
    return c;
  }
  /// lo ≤ ours ≤ hi.
  static comparison between(std::string quantity, double ours, double lo, double hi, std::string paper_text) {
    comparison c{std::move(quantity), ours, std::move(paper_text), number(lo) + " to " + number(hi), false};
    c.match = std::isfinite(ours) && ours >= lo && ours <= hi;
    return c;
  }
  /// A qualitative statement of the paper checked by a boolean of ours.
  static comparison holds(std::string quantity, double ours, bool ok, std::string paper_text, std::string rule) {
    return {std::move(quantity), ours, std::move(paper_text), std::move(rule), ok};
  }

  static std::string number(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.4g", v);
    return b;
  }
};

/// Writes "comparisons": [ {quantity, ours, paper, tolerance, verdict}, ... ] into an open JSON object, and the same
/// rows as out_dir/comparisons.tsv (tab-separated: quantities contain commas), which scripts/report.sh collects
/// into out/report.md without a JSON parser.
inline void write_comparisons(polygrain::io::json_writer& j, std::vector<comparison> const& list,
                              std::filesystem::path const& out_dir) {
  std::ofstream tsv(out_dir / "comparisons.tsv");
  if (!tsv) throw polygrain::io_error("write_comparisons: cannot write '" + (out_dir / "comparisons.tsv").string() + "'");
  tsv << "quantity\tours\tpaper\ttolerance\tverdict\n";
  for (auto const& c : list)
    tsv << c.quantity << '\t' << comparison::number(c.ours) << '\t' << c.paper << '\t' << c.tolerance << '\t'
        << (c.match ? "MATCH" : "MISS") << '\n';
  j.key("comparisons").begin_array();
  for (auto const& c : list)
    j.begin_object()
        .member("quantity", c.quantity)
        .member("ours", c.ours)
        .member("paper", c.paper)
        .member("tolerance", c.tolerance)
        .member("verdict", c.match ? "MATCH" : "MISS")
        .end_object();
  j.end_array();
}

}  // namespace examples
