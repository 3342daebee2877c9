// SPDX-License-Identifier: MIT
// Table I of the paper: the principal modes of loading by stress direction θ, with the 135°/315° rows
// corrected (docs/model.md erratum 6). Each row's mode, named from the signs of our dσ1 and dσ3, is compared with
// the paper's row after that correction. Writes table1_loading_modes.csv, summary.json and comparisons.tsv.
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "common/comparison.hpp"
#include "common/example_cli.hpp"
#include "polygrain/io/csv_writer.hpp"
#include "polygrain/io/json_writer.hpp"
#include "polygrain/protocol/loading_mode.hpp"
#include "polygrain/protocol/stress_increment.hpp"

namespace pp = polygrain::protocol;

namespace {
// The paper's Table I as printed, for the comparison in summary.json.
char const* const paper_rows[8] = {"isotropic compression", "axial loading",       "pure shear",
                                   "lateral loading",       "isotropic expansion", "axial stretching",
                                   "pure shear",            "lateral stretching"};
// The same table after docs/model.md erratum 6: the 135° and 315° rows exchanged.
char const* const corrected_rows[8] = {"isotropic compression", "axial loading",       "pure shear",
                                       "lateral stretching",    "isotropic expansion", "axial stretching",
                                       "pure shear",            "lateral loading"};
char const* sign(double v) { return v > 0 ? ">0" : (v < 0 ? "<0" : "=0"); }
}  // namespace

static int run_example(int argc, char** argv) {
  auto const opt = examples::parse_options(argc, argv, "out/table1_loading_modes");
  double const magnitude = 1.0;  // kPa; the table is about signs, any |dσ| > 0 gives the same modes
  polygrain::io::csv_writer csv((opt.out / "table1_loading_modes.csv").string(),
                                {"theta_deg", "dp", "dq", "dsigma1", "dsigma3", "mode"});
  std::ofstream js(opt.out / "summary.json");
  polygrain::io::json_writer j(js);
  j.begin_object().member("figure", "Table I").member("fidelity", opt.fidelity).member("magnitude_kPa", magnitude);
  j.key("rows").begin_array();
  std::printf("%6s  %-22s %-8s %-8s %-8s %-8s  %s\n", "theta", "mode", "dp", "dq", "dsigma1", "dsigma3",
              "paper's row");
  int swapped = 0;
  std::vector<examples::comparison> comparisons;
  for (int k = 0; k < 8; ++k) {
    double const theta = 45.0 * k;
    auto const s = pp::stress_increment<double>::from_direction(theta, magnitude);
    char const* mode = pp::name(pp::principal_loading_mode(theta));
    csv.row(theta, s.dp, s.dq, s.dsigma1, s.dsigma3, mode);
    bool const same = std::string(mode).rfind(paper_rows[k], 0) == 0;
    swapped += !same;
    bool const as_corrected = std::string(mode).rfind(corrected_rows[k], 0) == 0;
    char id[32], what[96];
    std::snprintf(id, sizeof id, "table1.theta%03.0f", theta);
    std::snprintf(what, sizeof what, "mode at theta = %.0f deg (ours: %s; theta in the ours column)", theta, mode);
    comparisons.push_back(examples::comparison::holds(
        id, what, theta, as_corrected, corrected_rows[k],
        same ? "same mode" : "same mode as the corrected row (the paper prints " + std::string(paper_rows[k]) + ")"));
    std::printf("%5.0f°  %-22s %-8s %-8s %-8s %-8s  %s%s\n", theta, mode, sign(s.dp), sign(s.dq), sign(s.dsigma1),
                sign(s.dsigma3), paper_rows[k], same ? "" : "  (corrected: docs/model.md erratum 6)");
    j.begin_object()
        .member("theta_deg", theta)
        .member("mode", mode)
        .member("dp", s.dp)
        .member("dq", s.dq)
        .member("dsigma1", s.dsigma1)
        .member("dsigma3", s.dsigma3)
        .member("paper_mode", paper_rows[k])
        .member("status", same ? "MATCH" : "CORRECTED")
        .end_object();
  }
  j.end_array();
  j.member("rows_differing_from_paper", swapped)
      .member("note", "the paper's 135° and 315° rows are swapped: 135° gives dσ1 = 0, dσ3 < 0 (lateral stretching)");
  examples::write_comparisons(j, comparisons, opt.out);
  j.end_object();
  js << '\n';
  return swapped == 2 ? 0 : 1;  // exactly the two erratum rows differ
}

// An error (a bad option value aside, which exits with 2) ends the program with "table1_loading_modes: <what>" and exit code 1.
int main(int argc, char** argv) { return examples::main_reporting_errors("table1_loading_modes", argc, argv, run_example); }
