// SPDX-License-Identifier: MIT
// size_study: the constants behind the paper's open questions against the sample's size, each with its spread over
// seeds (docs/reproduction.md, "Sample size"). For every size N×N and seed, two states at the preset's p are prepared
// and probed with the preset's protocol (only the side of the sample changes): q = 0 gives N0, E0, ν0, α0 and h, n_s
// there; q/p = 0.3 (one lobe, inside the stable range of every size measured) gives φ, ψ, h and n_s. The two points
// (n_s, h) give a two-state estimate of the hardening law h = h0 exp(−n_s/n0): the same law as Fig. 14's fit over the
// whole grid, from two states only (its own definition, the same at every size: a size trend in it is a size effect).
//   size_study [--fidelity smoke|quick|full] [--threads N] [--out DIR] [--runs 10:5,20:3,40:1] [--directions N]
// --runs lists size:seeds (seeds 1..seeds at that size); --directions (default 12: the trade study measured 12
// against 36 directions at 0.7° in φ and 0.01 % in E0, docs/tradeoffs.md) the probes per state.
// Every run is cached in <out>/runs/ (one file per size and seed, written atomically) and reused: a killed study
// resumes, and a later call with more sizes or seeds only runs what is new. Writes into --out: size_study.csv (one row
// per run), size_study_sizes.csv and size_study.md (mean ± SD per size over the runs at equilibrium) and
// summary.json; examples/figures/size_study.gp draws size_study.png.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "common/example_cli.hpp"
#include "common/lab_presets.hpp"
#include "common/probed_state.hpp"
#include "polygrain/analysis/state_elasticity.hpp"
#include "polygrain/analysis/state_flow_rule.hpp"
#include "polygrain/io/json_writer.hpp"
#include "polygrain/protocol/lab_simulation.hpp"

namespace analysis = polygrain::analysis;
namespace fs = std::filesystem;

namespace {

constexpr double nan_ = std::numeric_limits<double>::quiet_NaN();
constexpr double shear_qp = 0.3;

/// The measured constants of one run, in the order of the columns (names, units as written).
constexpr int n_values = 14;
constexpr char const* value_names[n_values] = {"cpu_s", "unconverged", "N0",    "E0",   "nu0",      "alpha0",
                                               "h_iso", "ns_iso",      "phi",   "psi",  "h",        "ns",
                                               "h0_two_state", "n0_two_state"};

int value_index(char const* name) {
  for (int k = 0; k < n_values; ++k)
    if (std::string(value_names[k]) == name) return k;
  throw std::logic_error(std::string("size_study: no value ") + name);
}

struct run_key {
  int lattice = 10;
  unsigned long long seed = 1;
};

struct run_result {
  run_key at;
  double v[n_values];
  std::string failure;  ///< a numerical_error of the model that stopped the run, "" when it ran
  run_result() { std::fill(std::begin(v), std::end(v), nan_); }
  double& operator[](char const* name) { return v[value_index(name)]; }
  double operator[](char const* name) const { return v[value_index(name)]; }
  /// At equilibrium: it ran, and no preparation or probe hit its relaxation cap (only these enter the means).
  bool equilibrium() const { return failure.empty() && (*this)["unconverged"] == 0; }
};

/// h = h0 exp(−n_s/n0) through two points (n_s, h); NaN unless h falls as n_s grows.
std::pair<double, double> two_state_law(double ns_a, double h_a, double ns_b, double h_b) {
  if (!(ns_b > ns_a) || !(h_a > h_b) || !(h_b > 0)) return {nan_, nan_};
  double const n0 = (ns_b - ns_a) / std::log(h_a / h_b);
  return {h_a * std::exp(ns_a / n0), n0};
}

run_result run_one(run_key const& at, examples::lab_preset preset, std::size_t directions, unsigned threads) {
  run_result r;
  r.at = at;
  preset.lattice = at.lattice;
  preset.seed = at.seed;
  auto const& prm = preset.protocol;
  double const p = preset.pressure;
  try {
    auto state = [&](double qp) {
      double const c0 = examples::process_cpu_seconds();
      auto sim = polygrain::protocol::make_lab_simulation(preset.sample(), prm);
      double const build = examples::process_cpu_seconds() - c0;
      auto s = examples::prepare_and_probe(sim, p, qp * p, prm, directions, preset.magnitude, threads);
      s.prep_cpu += build;
      return s;
    };
    auto const iso = state(0.0);
    auto const shear = state(shear_qp);
    double unconverged = (iso.prep_relaxed ? 0 : 1) + (shear.prep_relaxed ? 0 : 1);
    for (auto const* s : {&iso, &shear})
      for (auto const& pr : s->probes) unconverged += pr.converged() ? 0 : 1;
    r["cpu_s"] = iso.prep_cpu + iso.probe_cpu + shear.prep_cpu + shear.probe_cpu;
    r["unconverged"] = unconverged;
    r["N0"] = iso.N;
    auto const el = analysis::elasticity_of(iso.probes);
    r["E0"] = el.E();
    r["nu0"] = el.nu();
    r["alpha0"] = el.alpha();
    auto const flow_iso = analysis::flow_rule_of(iso.probes);
    if (flow_iso.analysed) r["h_iso"] = flow_iso.plastic.fit.h;
    r["ns_iso"] = iso.n_s;
    auto const flow_shear = analysis::flow_rule_of(shear.probes);
    if (flow_shear.analysed) {
      r["phi"] = flow_shear.plastic.fit.phi;
      r["psi"] = flow_shear.plastic.fit.psi;
      r["h"] = flow_shear.plastic.fit.h;
    }
    r["ns"] = shear.n_s;
    auto const [h0, n0] = two_state_law(r["ns_iso"], r["h_iso"], r["ns"], r["h"]);
    r["h0_two_state"] = h0;
    r["n0_two_state"] = n0;
  } catch (polygrain::numerical_error const& e) {
    r.failure = e.what();
  }
  return r;
}

// The cache: one text file per run, the values in hexfloat (exact), written to a temporary name and renamed.
constexpr char const* cache_magic = "polygrain-size-study-run 1";

std::string cache_key(run_key const& at, examples::lab_preset const& preset, std::size_t directions) {
  char b[160];
  std::snprintf(b, sizeof b, "L%d_s%llu_%s_a%g_d%zu_p%g", at.lattice, at.seed, preset.fidelity.c_str(),
                preset.protocol.alpha4, directions, preset.pressure);
  return b;
}

void write_cache(fs::path const& file, std::string const& key, run_result const& r) {
  fs::path const tmp = file.string() + ".tmp";
  {
    std::ofstream f(tmp);
    f << cache_magic << '\n' << "key " << key << '\n';
    for (int k = 0; k < n_values; ++k) {
      char b[96];
      std::snprintf(b, sizeof b, "%s %a\n", value_names[k], r.v[k]);
      f << b;
    }
    if (!r.failure.empty()) f << "failure " << r.failure << '\n';
    if (!f) throw polygrain::io_error("size_study: cannot write '" + tmp.string() + "'");
  }
  fs::rename(tmp, file);
}

/// The cached run of `key`, or false when there is none (a damaged or foreign file is reported and recomputed).
bool read_cache(fs::path const& file, std::string const& key, run_result& r) {
  std::ifstream f(file);
  if (!f) return false;
  std::string line;
  bool ok = std::getline(f, line) && line == cache_magic && std::getline(f, line) && line == "key " + key;
  int seen = 0;
  for (int k = 0; ok && k < n_values; ++k) {
    std::string name, value;
    ok = std::getline(f, line) && (std::istringstream(line) >> name >> value) && name == value_names[k];
    if (ok) r.v[k] = std::strtod(value.c_str(), nullptr), ++seen;
  }
  if (ok && std::getline(f, line) && line.rfind("failure ", 0) == 0) r.failure = line.substr(8);
  if (!ok || seen != n_values) {
    std::fprintf(stderr, "size_study: ignoring the damaged or foreign cache file '%s' (recomputed)\n",
                 file.string().c_str());
    return false;
  }
  return true;
}

/// "10:5,20:3" → (10, seeds 1..5), (20, seeds 1..3).
std::vector<run_key> parse_runs(char const* program, std::string const& text) {
  std::vector<run_key> runs;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    auto const colon = item.find(':');
    char* end = nullptr;
    long const n = colon == std::string::npos ? 0 : std::strtol(item.c_str(), &end, 10);
    long const seeds = colon == std::string::npos ? 0 : std::strtol(item.c_str() + colon + 1, nullptr, 10);
    if (colon == std::string::npos || end != item.c_str() + colon || n < 3 || n > 400 || seeds < 1 || seeds > 1000)
      examples::usage_error(program, "--runs expects size:seeds[,size:seeds...] with sizes 3 to 400 and 1 to 1000 "
                                     "seeds, got '" + item + "'");
    for (long s = 1; s <= seeds; ++s) runs.push_back({int(n), static_cast<unsigned long long>(s)});
  }
  if (runs.empty()) examples::usage_error(program, "--runs lists no run");
  return runs;
}

struct size_summary {
  int lattice = 0;
  std::size_t runs = 0, counted = 0;
  double mean[n_values], sd[n_values];
  std::size_t n[n_values];
};

std::vector<size_summary> summarise(std::vector<run_result> const& results) {
  std::vector<int> sizes;
  for (auto const& r : results)
    if (std::find(sizes.begin(), sizes.end(), r.at.lattice) == sizes.end()) sizes.push_back(r.at.lattice);
  std::sort(sizes.begin(), sizes.end());
  std::vector<size_summary> out;
  for (int L : sizes) {
    size_summary s;
    s.lattice = L;
    for (int k = 0; k < n_values; ++k) {
      std::vector<double> v;
      for (auto const& r : results) {
        if (r.at.lattice != L) continue;
        if (k == 0) ++s.runs, s.counted += r.equilibrium() ? 1 : 0;
        // Equilibrium states only; the cost and the count of unconverged relaxations are over every run that ran.
        bool const bookkeeping = k == value_index("cpu_s") || k == value_index("unconverged");
        bool const use = bookkeeping ? r.failure.empty() : r.equilibrium();
        if (use && std::isfinite(r.v[k])) v.push_back(r.v[k]);
      }
      double m = 0, s2 = 0;
      for (double x : v) m += x;
      m = v.empty() ? nan_ : m / double(v.size());
      for (double x : v) s2 += (x - m) * (x - m);
      s.mean[k] = m;
      s.sd[k] = v.size() > 1 ? std::sqrt(s2 / double(v.size() - 1)) : nan_;
      s.n[k] = v.size();
    }
    out.push_back(s);
  }
  return out;
}

std::string num(double v, char const* spec) {
  if (!std::isfinite(v)) return "–";
  char b[64];
  std::snprintf(b, sizeof b, spec, v);
  return b;
}

int run_example(int argc, char** argv) {
  std::string runs_text;
  std::size_t directions = 12;
  std::vector<char*> rest{argv[0]};
  for (int i = 1; i < argc; ++i) {
    std::string const a = argv[i];
    if ((a == "--runs" || a == "--directions") && i + 1 >= argc) examples::usage_error(argv[0], a + " needs a value");
    if (a == "--runs") {
      runs_text = argv[++i];
    } else if (a == "--directions") {
      char* end = nullptr;
      long const d = std::strtol(argv[++i], &end, 10);
      if (*end != '\0' || d < 5 || d > 360)
        examples::usage_error(argv[0], std::string("--directions expects 5 to 360 (the Fourier fits need >= 5), got '") +
                                           argv[i] + "'");
      directions = std::size_t(d);
    } else {
      rest.push_back(argv[i]);
    }
  }
  auto const opt = examples::parse_options(int(rest.size()), rest.data(), "out/size_study");
  if (opt.paper()) examples::usage_error(argv[0], "size_study runs at smoke, quick or full (paper: days per run)");
  if (opt.lattice > 0) examples::usage_error(argv[0], "size_study sets the size itself: use --runs size:seeds");
  auto const preset = examples::make_lab_preset(opt);
  if (runs_text.empty()) runs_text = opt.smoke() ? "4:2,5:1" : "10:3,20:3";
  if (opt.smoke()) directions = std::min<std::size_t>(directions, 6);
  auto const runs = parse_runs(argv[0], runs_text);

  fs::create_directories(opt.out / "runs");
  std::fprintf(stderr, "size_study: %zu runs (%s) with the %s protocol (alpha4 %g), %zu directions, p = %g kPa, %u threads\n",
               runs.size(), runs_text.c_str(), opt.fidelity.c_str(), preset.protocol.alpha4, directions,
               preset.pressure / 1e3, opt.threads);
  auto const wall0 = std::chrono::steady_clock::now();
  std::vector<run_result> results;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    auto const& at = runs[k];
    std::string const key = cache_key(at, preset, directions);
    fs::path const file = opt.out / "runs" / (key + ".txt");
    run_result r;
    r.at = at;
    char const* how = "cached";
    if (!read_cache(file, key, r)) {
      how = "ran";
      std::fprintf(stderr, "[%zu/%zu] %dx%d seed %llu: running\n", k + 1, runs.size(), at.lattice, at.lattice, at.seed);
      r = run_one(at, preset, directions, opt.threads);
      write_cache(file, key, r);
    }
    double const elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    if (!r.failure.empty())
      std::fprintf(stderr, "[%zu/%zu] %dx%d seed %llu (%s): FAILED: %s; elapsed %.0f s\n", k + 1, runs.size(),
                   at.lattice, at.lattice, at.seed, how, r.failure.c_str(), elapsed);
    else
      std::fprintf(stderr,
                   "[%zu/%zu] %dx%d seed %llu (%s): %.0f cpu s, N0 %.4f, E0 %.4g MPa, nu0 %.4f, alpha0 %.4f, phi %.1f, "
                   "psi %.1f, h %.4g MPa, h(q=0) %.4g MPa%s; elapsed %.0f s\n",
                   k + 1, runs.size(), at.lattice, at.lattice, at.seed, how, r["cpu_s"], r["N0"], r["E0"] / 1e6,
                   r["nu0"], r["alpha0"], r["phi"], r["psi"], r["h"] / 1e6, r["h_iso"] / 1e6,
                   r.equilibrium() ? "" : " (not at equilibrium: listed, not in the means)", elapsed);
    results.push_back(r);
  }
  auto const sizes = summarise(results);

  auto cell = [](double v) {
    char b[64];
    std::snprintf(b, sizeof b, "%.17g", v);
    return std::isfinite(v) ? std::string(b) : std::string("nan");
  };
  {
    std::ofstream csv(opt.out / "size_study.csv");
    csv << "lattice,seed,equilibrium";
    for (auto n : value_names) csv << ',' << n;
    csv << ",failure\n";
    for (auto const& r : results) {
      csv << r.at.lattice << ',' << r.at.seed << ',' << (r.equilibrium() ? 1 : 0);
      for (double v : r.v) csv << ',' << cell(v);
      std::string f = r.failure;
      std::replace(f.begin(), f.end(), '"', '\'');
      csv << ',' << (f.empty() ? "" : "\"" + f + "\"") << '\n';
    }
  }
  {
    std::ofstream csv(opt.out / "size_study_sizes.csv");
    csv << "lattice,runs,counted";
    for (auto n : value_names) csv << ',' << n << "_mean," << n << "_sd," << n << "_n";
    csv << '\n';
    for (auto const& s : sizes) {
      csv << s.lattice << ',' << s.runs << ',' << s.counted;
      for (int k = 0; k < n_values; ++k) csv << ',' << cell(s.mean[k]) << ',' << cell(s.sd[k]) << ',' << s.n[k];
      csv << '\n';
    }
  }
  {
    std::ofstream md(opt.out / "size_study.md");
    md << "| size | runs at equilibrium / all | CPU s per run | N0 | E0 (MPa) | ν0 | α0 | φ (°) | ψ (°) | h (MPa) | n_s | "
          "h at q = 0 (GPa) | n_s at q = 0 | h0, two states (GPa) | n0, two states |\n"
       << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    // mean ± SD (over the runs at equilibrium; the SD needs two of them)
    auto pm = [](size_summary const& s, char const* name, double scale, char const* spec) {
      int const k = value_index(name);
      std::string out = num(s.mean[k] / scale, spec);
      if (std::isfinite(s.sd[k])) out += " ± " + num(s.sd[k] / scale, spec);
      return out;
    };
    for (auto const& s : sizes) {
      md << "| " << s.lattice << "×" << s.lattice << " | " << s.counted << " / " << s.runs << " | "
         << num(s.mean[value_index("cpu_s")], "%.0f") << " | " << pm(s, "N0", 1, "%.3f") << " | "
         << pm(s, "E0", 1e6, "%.1f") << " | " << pm(s, "nu0", 1, "%.3f") << " | " << pm(s, "alpha0", 1, "%.3f") << " | "
         << pm(s, "phi", 1, "%.1f") << " | " << pm(s, "psi", 1, "%.1f") << " | " << pm(s, "h", 1e6, "%.0f") << " | "
         << pm(s, "ns", 1, "%.3f") << " | " << pm(s, "h_iso", 1e9, "%.2f") << " | " << pm(s, "ns_iso", 1, "%.3f")
         << " | " << pm(s, "h0_two_state", 1e9, "%.1f") << " | " << pm(s, "n0_two_state", 1, "%.3f") << " |\n";
    }
    md << "\nRuns not at equilibrium (a preparation or probe at its relaxation cap) or failed: listed in "
          "size_study.csv, not in the means.\n";
    for (auto const& r : results)
      if (!r.equilibrium())
        md << "- " << r.at.lattice << "×" << r.at.lattice << " seed " << r.at.seed << ": "
           << (r.failure.empty() ? num(r["unconverged"], "%.0f") + " relaxations at their cap" : "failed: " + r.failure)
           << '\n';
  }
  std::ofstream js(opt.out / "summary.json");
  polygrain::io::json_writer j(js);
  j.begin_object().member("example", "size_study").member("threads", opt.threads);
  j.key("preset").begin_object();
  preset.write(j);
  j.end_object();
  j.member("runs", runs_text)
      .member("probe_directions", static_cast<unsigned long long>(directions))
      .member("states", "q = 0: N0, E0, nu0, alpha0, h_iso, ns_iso; q/p = 0.3: phi, psi, h, ns; p = the preset's")
      .member("two_state_law", "h = h0 exp(-n_s/n0) through (ns_iso, h_iso) and (ns, h)")
      .member("means", "over the runs at equilibrium only (no relaxation at its cap)");
  j.key("sizes").begin_array();
  for (auto const& s : sizes) {
    j.begin_object()
        .member("lattice", s.lattice)
        .member("runs", static_cast<unsigned long long>(s.runs))
        .member("counted", static_cast<unsigned long long>(s.counted));
    for (int k = 0; k < n_values; ++k) {
      j.key(value_names[k]).begin_object().member("mean", s.mean[k]).member("sd", s.sd[k]);
      j.member("n", static_cast<unsigned long long>(s.n[k])).end_object();
    }
    j.end_object();
  }
  j.end_array().end_object();
  js << '\n';
  std::fprintf(stderr, "size_study: wrote %s/size_study.{csv,md}, size_study_sizes.csv, summary.json\n",
               opt.out.string().c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return examples::main_reporting_errors("size_study", argc, argv, run_example); }
