// SPDX-License-Identifier: MIT
// comparison: one number the paper quotes beside ours, with its tolerance band (docs/model.md §3), its verdict,
// a stable id and its class. Every figure example writes its list as "comparisons" in summary.json and as
// comparisons.tsv; the reproduction runner (scripts/report.sh) collects them into out/report.md and
// out/summary.json, where only `measured` rows are counted, each id once (docs/reproduction.md, "How rows are
// counted").
#pragma once

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "polygrain/core/error.hpp"
#include "polygrain/io/json_writer.hpp"

namespace examples {

/// What a row is worth. Only `measured` rows are counted in the totals; the others are listed.
enum class row_class {
  measured,      ///< an independent number of ours against a number (or a stated fact) of the paper
  derived,       ///< a closed-form function of other rows (e.g. q/p at ψ = 90° from the ψ line)
  diagnostic,    ///< a residual or a check of the very fit or protocol that produced measured rows
  project_rule,  ///< a criterion the paper does not state (e.g. |a1| ≤ 2 SE for "a1 = 0")
  alternative,   ///< another reading of a measured row (another extraction or fit), reported beside it
};

inline char const* to_string(row_class c) {
  switch (c) {
    case row_class::measured:
      return "measured";
    case row_class::derived:
      return "derived";
    case row_class::diagnostic:
      return "diagnostic";
    case row_class::project_rule:
      return "project rule";
    case row_class::alternative:
      return "alternative";
  }
  return "?";
}

enum class verdict {
  match,        ///< ours lies in the band
  miss,         ///< ours lies outside the band (or could not be computed: NaN)
  not_reached,  ///< the state the paper's number belongs to was not reached (it did not relax): no number of ours
};

inline char const* to_string(verdict v) {
  switch (v) {
    case verdict::match:
      return "MATCH";
    case verdict::miss:
      return "MISS";
    case verdict::not_reached:
      return "NOT REACHED";
  }
  return "?";
}

struct comparison {
  std::string id;         ///< stable across runs and examples: the same number shown twice has the same id
  std::string quantity;   ///< what is compared, e.g. "yield direction phi (deg)"
  double ours = 0;        ///< our number (NaN when it could not be computed or the state was not reached)
  std::string paper;      ///< the paper's value as quoted, e.g. "87.2" or "30-40"
  std::string tolerance;  ///< the acceptance band (docs/model.md §3), e.g. "±8" or "27 to 43"
  verdict result = verdict::miss;
  row_class kind = row_class::measured;
  /// The band as numbers, lo <= ours <= hi (within, between); NaN for a qualitative row (holds), whose rule is
  /// only text. scripts/ensemble.sh takes an ensemble's verdict on the mean against this band.
  double lo = std::numeric_limits<double>::quiet_NaN();
  double hi = std::numeric_limits<double>::quiet_NaN();
  std::string basis;  ///< derived: the ids it is a function of; alternative: the id it stands beside and why; ...

  bool match() const { return result == verdict::match; }

  /// |ours − paper| ≤ tol.
  static comparison within(std::string id, std::string quantity, double ours, double paper, double tol,
                           std::string paper_text = "") {
    auto c = make(std::move(id), std::move(quantity), ours, paper_text.empty() ? number(paper) : paper_text,
                  "±" + number(tol));
    c.lo = paper - tol;
    c.hi = paper + tol;
    c.result = std::isfinite(ours) && std::abs(ours - paper) <= tol ? verdict::match : verdict::miss;
    return c;
  }
  /// lo ≤ ours ≤ hi.
  static comparison between(std::string id, std::string quantity, double ours, double lo, double hi,
                            std::string paper_text) {
    auto c = make(std::move(id), std::move(quantity), ours, std::move(paper_text), number(lo) + " to " + number(hi));
    c.lo = lo;
    c.hi = hi;
    c.result = std::isfinite(ours) && ours >= lo && ours <= hi ? verdict::match : verdict::miss;
    return c;
  }
  /// A qualitative statement of the paper checked by a boolean of ours.
  static comparison holds(std::string id, std::string quantity, double ours, bool ok, std::string paper_text,
                          std::string rule) {
    auto c = make(std::move(id), std::move(quantity), ours, std::move(paper_text), std::move(rule));
    c.result = ok ? verdict::match : verdict::miss;
    return c;
  }

  /// The same row with its class and the reason for it (the ids it derives from, what it stands beside, ...).
  comparison as(row_class k, std::string why) && {
    kind = k;
    basis = std::move(why);
    return std::move(*this);
  }
  /// The same row with a note for the report, e.g. where the cause of a known miss is measured (after the basis).
  comparison noting(std::string note) && {
    basis = basis.empty() ? std::move(note) : basis + "; " + note;
    return std::move(*this);
  }
  /// The row needs a state that must be an equilibrium: unchanged if `reached`, else no number of ours and the
  /// verdict NOT REACHED, with `why` in the basis.
  comparison needs_state(bool reached, std::string why) && {
    if (!reached) {
      ours = std::numeric_limits<double>::quiet_NaN();
      result = verdict::not_reached;
      basis = basis.empty() ? std::move(why) : basis + "; " + why;
    }
    return std::move(*this);
  }

  static comparison make(std::string id, std::string quantity, double ours, std::string paper, std::string tol) {
    comparison c;
    c.id = std::move(id);
    c.quantity = std::move(quantity);
    c.ours = ours;
    c.paper = std::move(paper);
    c.tolerance = std::move(tol);
    return c;
  }

  static std::string number(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.4g", v);
    return b;
  }
  /// Enough digits to read the same double back (nan, inf and -inf as printf spells them).
  static std::string exact(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.17g", v);
    return b;
  }
};

/// Writes "comparisons": [ {id, class, quantity, ours, paper, tolerance, verdict, lo, hi, basis}, ... ] into an open
/// JSON object, and the same rows as out_dir/comparisons.tsv (tab-separated: quantities contain commas), which
/// scripts/report.sh collects into out/report.md without a JSON parser. `ours` is written with 17 significant
/// digits in the TSV, so that scripts/ensemble.sh averages the numbers themselves, not their rounding. Throws on a row
/// without an id or with a tab or newline in a field (it would corrupt the TSV).
inline void write_comparisons(polygrain::io::json_writer& j, std::vector<comparison> const& list,
                              std::filesystem::path const& out_dir) {
  for (auto const& c : list) {
    if (c.id.empty()) throw polygrain::invalid_argument("write_comparisons: a row has no id: '" + c.quantity + "'");
    for (auto const* f : {&c.id, &c.quantity, &c.paper, &c.tolerance, &c.basis})
      if (f->find_first_of("\t\n") != std::string::npos)
        throw polygrain::invalid_argument("write_comparisons: tab or newline in row '" + c.id + "': '" + *f + "'");
  }
  std::ofstream tsv(out_dir / "comparisons.tsv");
  if (!tsv)
    throw polygrain::io_error("write_comparisons: cannot write '" + (out_dir / "comparisons.tsv").string() + "'");
  tsv << "id\tclass\tquantity\tours\tpaper\ttolerance\tverdict\tlo\thi\tbasis\n";
  for (auto const& c : list)
    tsv << c.id << '\t' << to_string(c.kind) << '\t' << c.quantity << '\t' << comparison::exact(c.ours) << '\t'
        << c.paper << '\t' << c.tolerance << '\t' << to_string(c.result) << '\t' << comparison::exact(c.lo) << '\t'
        << comparison::exact(c.hi) << '\t' << c.basis << '\n';
  j.key("comparisons").begin_array();
  for (auto const& c : list)
    j.begin_object()
        .member("id", c.id)
        .member("class", to_string(c.kind))
        .member("quantity", c.quantity)
        .member("ours", c.ours)
        .member("paper", c.paper)
        .member("tolerance", c.tolerance)
        .member("verdict", to_string(c.result))
        .member("lo", c.lo)
        .member("hi", c.hi)
        .member("basis", c.basis)
        .end_object();
  j.end_array();
}

}  // namespace examples
