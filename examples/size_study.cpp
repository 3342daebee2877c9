// SPDX-License-Identifier: MIT
// size_study: the constants behind the paper's open questions against the sample's size, each with its spread over
// seeds (docs/examples/size_study.md; results in docs/reproduction.md, "Sample size"). For every size N×N and seed, two
// states at the preset's p are prepared and probed with the preset's protocol (only the side of the sample changes):
// q = 0 gives N0, E0, ν0, α0 and h, n_s there; q/p = 0.3 (one lobe of plastic response) gives φ, ψ, h and n_s. The two
// points (n_s, h) give a two-state estimate of the hardening law h = h0 exp(−n_s/n0): the law of Fig. 14's fit over
// the whole grid, from two states only (its own definition, the same at every size: a size trend in it is a size
// effect).
//   size_study [--fidelity smoke|quick|full] [--threads N] [--out DIR] [--runs 10:5,20:3,40:1] [--directions N]
// --runs lists size:seeds (seeds 1..seeds at that size) or size:first-last (a range of seeds, so that processes can
// share an output folder), each size once; --directions (default 12: the trade study measured 12 against 36
// directions at 0.7° in φ and 0.01 % in E0, docs/tradeoffs.md; at most 6 at smoke) the probes per state.
// Every run is cached in <out>/runs/ (one file per size and seed, written atomically, with the protocol it ran) and
// reused: a killed study resumes, and a later call with more sizes or seeds only runs what is new. Each state counts
// in the means only when it is at equilibrium (no preparation or probe of it at its relaxation cap). Writes into
// --out: size_study.csv (one row per run), size_study_sizes.csv and size_study.md (mean ± SD per size) and
// summary.json; examples/figures/size_study.gp draws size_study.png.
#include <algorithm>
#include <chrono>
#include <cctype>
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

#include "common/atomic_file.hpp"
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

/// The values of one run, in the order of the columns, with the state each belongs to: a state's values enter the
/// means only when that state is at equilibrium (the two-state law needs both; the bookkeeping is kept for every run
/// that ran).
enum class of_state { bookkeeping, iso, shear, both };
struct value_def {
  char const* name;
  of_state state;
};
constexpr int n_values = 15;
constexpr value_def values[n_values] = {
    {"cpu_s", of_state::bookkeeping}, {"unconverged_iso", of_state::bookkeeping},
    {"unconverged_shear", of_state::bookkeeping}, {"N0", of_state::iso}, {"E0", of_state::iso},
    {"nu0", of_state::iso}, {"alpha0", of_state::iso}, {"h_iso", of_state::iso}, {"ns_iso", of_state::iso},
    {"phi", of_state::shear}, {"psi", of_state::shear}, {"h", of_state::shear}, {"ns", of_state::shear},
    {"h0_two_state", of_state::both}, {"n0_two_state", of_state::both}};

int value_index(char const* name) {
  for (int k = 0; k < n_values; ++k)
    if (std::string(values[k].name) == name) return k;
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
  /// The q = 0 (resp. q/p = 0.3) state at equilibrium: the run ran and no preparation or probe of that state hit its
  /// relaxation cap.
  bool iso_equilibrium() const { return failure.empty() && (*this)["unconverged_iso"] == 0; }
  bool shear_equilibrium() const { return failure.empty() && (*this)["unconverged_shear"] == 0; }
  bool counts(of_state st) const {
    switch (st) {
      case of_state::bookkeeping: return failure.empty();
      case of_state::iso: return iso_equilibrium();
      case of_state::shear: return shear_equilibrium();
      case of_state::both: return iso_equilibrium() && shear_equilibrium();
    }
    return false;
  }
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
      std::string const label = "size_study " + std::to_string(at.lattice) + "x" + std::to_string(at.lattice) +
                                " seed " + std::to_string(at.seed);
      auto s = examples::prepare_and_probe(sim, p, qp * p, prm, directions, preset.magnitude, threads, label);
      s.prep_cpu += build;
      return s;
    };
    auto const iso = state(0.0);
    auto const shear = state(shear_qp);
    r["cpu_s"] = iso.prep_cpu + iso.probe_cpu + shear.prep_cpu + shear.probe_cpu;
    r["unconverged_iso"] = double(iso.relaxations_at_cap());
    r["unconverged_shear"] = double(shear.relaxations_at_cap());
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

// The cache: one text file per run, the values in hexfloat (exact), written to a temporary name and renamed. The
// "protocol" line is everything the run depends on (the preset with the run's size and seed, the directions, the
// sheared state): a file from another protocol is not reused.
constexpr char const* cache_magic = "polygrain-size-study-run 2";

std::string file_name(run_key const& at) {
  return "L" + std::to_string(at.lattice) + "_s" + std::to_string(at.seed) + ".txt";
}

std::string protocol_line(run_key const& at, examples::lab_preset preset, std::size_t directions) {
  preset.lattice = at.lattice;
  preset.seed = at.seed;
  preset.directions = directions;
  std::ostringstream os;
  polygrain::io::json_writer j(os);
  j.begin_object();
  preset.write(j);
  j.member("shear_q_over_p", shear_qp).end_object();
  std::string line = os.str();
  line.erase(std::remove(line.begin(), line.end(), '\n'), line.end());
  return line;
}

void write_cache(fs::path const& file, std::string const& protocol, run_result const& r) {
  std::ostringstream f;
  f << cache_magic << '\n' << "protocol " << protocol << '\n';
  for (int k = 0; k < n_values; ++k) {
    char b[96];
    std::snprintf(b, sizeof b, "%s %a\n", values[k].name, r.v[k]);
    f << b;
  }
  std::string failure = r.failure;  // one line
  std::replace(failure.begin(), failure.end(), '\n', ' ');
  f << "failure " << failure << '\n' << "end\n";
  examples::write_file_atomically(file, f.str(), "size_study");
}

/// The cached run, or false when there is none. A file that is damaged, truncated or of another protocol is
/// reported by name and recomputed.
bool read_cache(fs::path const& file, std::string const& protocol, run_result& r) {
  std::ifstream f(file);
  if (!f) return false;
  std::string line;
  bool ok = std::getline(f, line) && line == cache_magic && std::getline(f, line);
  if (ok && line != "protocol " + protocol) {
    std::fprintf(stderr, "size_study: '%s' is a run of another protocol (recomputed)\n", file.string().c_str());
    return false;
  }
  for (int k = 0; ok && k < n_values; ++k) {
    std::string name, value, extra;
    std::istringstream ls;
    ok = bool(std::getline(f, line));
    if (!ok) break;
    ls.str(line);
    ok = (ls >> name >> value) && !(ls >> extra) && name == values[k].name;
    if (!ok) break;
    char* end = nullptr;
    r.v[k] = std::strtod(value.c_str(), &end);
    ok = end != value.c_str() && *end == '\0';
  }
  ok = ok && std::getline(f, line) && line.rfind("failure ", 0) == 0;
  if (ok) r.failure = line.substr(8);
  ok = ok && std::getline(f, line) && line == "end" && !std::getline(f, line);
  if (!ok) {
    std::fprintf(stderr, "size_study: ignoring the damaged or foreign cache file '%s' (recomputed)\n",
                 file.string().c_str());
    r = run_result{};
    return false;
  }
  return true;
}

/// "10:5,20:3" → (10, seeds 1..5), (20, seeds 1..3); "40:2-3" → (40, seeds 2 and 3): a range of seeds, so that
/// separate processes (cores, jobs of an array) can share one output folder. Each size once.
std::vector<run_key> parse_runs(char const* program, std::string const& text) {
  std::vector<run_key> runs;
  std::vector<long> sizes;
  std::stringstream ss(text);
  std::string item;
  auto integer = [](std::string const& t, long& v) {
    char* end = nullptr;
    if (t.empty() || !std::isdigit(static_cast<unsigned char>(t[0]))) return false;
    v = std::strtol(t.c_str(), &end, 10);
    return *end == '\0';
  };
  while (std::getline(ss, item, ',')) {
    auto const colon = item.find(':');
    std::string const seeds = colon == std::string::npos ? "" : item.substr(colon + 1);
    auto const dash = seeds.find('-');
    long n = 0, first = 1, last = 0;
    bool const ok = colon != std::string::npos && integer(item.substr(0, colon), n) &&
                    (dash == std::string::npos ? integer(seeds, last)
                                               : integer(seeds.substr(0, dash), first) &&
                                                     integer(seeds.substr(dash + 1), last)) &&
                    n >= 3 && n <= 400 && first >= 1 && first <= last && last <= 1000;
    if (!ok)
      examples::usage_error(program, "--runs expects size:seeds or size:first-last[,...] with sizes 3 to 400 and "
                                     "seeds 1 to 1000, got '" + item + "'");
    if (std::find(sizes.begin(), sizes.end(), n) != sizes.end())
      examples::usage_error(program, "--runs lists the size " + std::to_string(n) + " twice");
    sizes.push_back(n);
    for (long s = first; s <= last; ++s) runs.push_back({int(n), static_cast<unsigned long long>(s)});
  }
  if (runs.empty() || text.back() == ',') examples::usage_error(program, "--runs lists no run or ends with ','");
  return runs;
}

struct size_summary {
  int lattice = 0;
  std::size_t runs = 0, iso_counted = 0, shear_counted = 0, both_counted = 0;  ///< runs; states at equilibrium
  double mean[n_values], sd[n_values];                        ///< sample mean and SD (n − 1) of the counted values
  std::size_t n[n_values];                                    ///< how many values each mean is of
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
    for (auto const& r : results)
      if (r.at.lattice == L) {
        ++s.runs;
        s.iso_counted += r.counts(of_state::iso);
        s.shear_counted += r.counts(of_state::shear);
        s.both_counted += r.counts(of_state::both);
      }
    for (int k = 0; k < n_values; ++k) {
      std::vector<double> v;
      for (auto const& r : results)
        if (r.at.lattice == L && r.counts(values[k].state) && std::isfinite(r.v[k])) v.push_back(r.v[k]);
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
  bool runs_given = false;
  std::size_t directions = examples::study_directions;
  std::vector<char*> rest{argv[0]};
  for (int i = 1; i < argc; ++i) {
    std::string const a = argv[i];
    if (a == "--seed") examples::usage_error(argv[0], "size_study sets the seeds itself: use --runs size:seeds");
    if ((a == "--runs" || a == "--directions") && i + 1 >= argc) examples::usage_error(argv[0], a + " needs a value");
    if (a == "--runs") {
      runs_text = argv[++i];
      runs_given = true;
    } else if (a == "--directions") {
      char* end = nullptr;
      long const d = std::strtol(argv[++i], &end, 10);
      if (end == argv[i] || *end != '\0' || d < 5 || d > 360)
        examples::usage_error(argv[0], std::string("--directions expects 5 to 360 (the Fourier fits need >= 5), got '") +
                                           argv[i] + "'");
      directions = std::size_t(d);
    } else {
      rest.push_back(argv[i]);
    }
  }
  // --lattice is refused by parse_options: the sizes come from --runs.
  auto const opt = examples::parse_options(int(rest.size()), rest.data(), "out/size_study");
  if (opt.paper()) examples::usage_error(argv[0], "size_study runs at smoke, quick or full (paper: days per run)");
  auto preset = examples::make_lab_preset(opt);
  if (!runs_given) runs_text = opt.smoke() ? "4:2,5:1" : "10:3,20:3";
  if (runs_text.empty()) examples::usage_error(argv[0], "--runs is empty");
  if (opt.smoke()) directions = std::min<std::size_t>(directions, 6);  // seconds: the ctest smoke run
  preset.directions = directions;
  auto const runs = parse_runs(argv[0], runs_text);

  fs::create_directories(opt.out / "runs");
  std::fprintf(stderr, "size_study: %zu runs (%s) with the %s protocol (alpha4 %g), %zu directions, p = %g kPa, %u threads\n",
               runs.size(), runs_text.c_str(), opt.fidelity.c_str(), preset.protocol.alpha4, directions,
               preset.pressure / 1e3, opt.threads);
  auto const wall0 = std::chrono::steady_clock::now();
  std::vector<run_result> results;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    auto const& at = runs[k];
    std::string const protocol = protocol_line(at, preset, directions);
    fs::path const file = opt.out / "runs" / file_name(at);
    run_result r;
    char const* how = "cached";
    if (!read_cache(file, protocol, r)) {
      how = "ran";
      std::fprintf(stderr, "[%zu/%zu] %dx%d seed %llu: running\n", k + 1, runs.size(), at.lattice, at.lattice, at.seed);
      r = run_one(at, preset, directions, opt.threads);
      write_cache(file, protocol, r);
    }
    r.at = at;
    double const elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    if (!r.failure.empty())
      std::fprintf(stderr, "[%zu/%zu] %dx%d seed %llu (%s): FAILED: %s; elapsed %.0f s\n", k + 1, runs.size(),
                   at.lattice, at.lattice, at.seed, how, r.failure.c_str(), elapsed);
    else
      std::fprintf(stderr,
                   "[%zu/%zu] %dx%d seed %llu (%s): %.0f cpu s, N0 %.4f, E0 %.4g MPa, nu0 %.4f, alpha0 %.4f, phi %.1f, "
                   "psi %.1f, h %.4g MPa, h(q=0) %.4g MPa%s%s; elapsed %.0f s\n",
                   k + 1, runs.size(), at.lattice, at.lattice, at.seed, how, r["cpu_s"], r["N0"], r["E0"] / 1e6,
                   r["nu0"], r["alpha0"], r["phi"], r["psi"], r["h"] / 1e6, r["h_iso"] / 1e6,
                   r.iso_equilibrium() ? "" : " (q = 0 not at equilibrium: listed, not in the means)",
                   r.shear_equilibrium() ? "" : " (q/p = 0.3 not at equilibrium: listed, not in the means)", elapsed);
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
    csv << "lattice,seed,iso_equilibrium,shear_equilibrium";
    for (auto const& d : values) csv << ',' << d.name;
    csv << ",failure\n";
    for (auto const& r : results) {
      csv << r.at.lattice << ',' << r.at.seed << ',' << int(r.iso_equilibrium()) << ',' << int(r.shear_equilibrium());
      for (double v : r.v) csv << ',' << cell(v);
      std::string f = r.failure;
      std::replace(f.begin(), f.end(), '"', '\'');
      csv << ',' << (f.empty() ? "" : "\"" + f + "\"") << '\n';
    }
  }
  {
    std::ofstream csv(opt.out / "size_study_sizes.csv");
    csv << "lattice,runs,iso_counted,shear_counted";
    for (auto const& d : values) csv << ',' << d.name << "_mean," << d.name << "_sd," << d.name << "_n";
    csv << '\n';
    for (auto const& s : sizes) {
      csv << s.lattice << ',' << s.runs << ',' << s.iso_counted << ',' << s.shear_counted;
      for (int k = 0; k < n_values; ++k) csv << ',' << cell(s.mean[k]) << ',' << cell(s.sd[k]) << ',' << s.n[k];
      csv << '\n';
    }
  }
  {
    std::ofstream md(opt.out / "size_study.md");
    md << "| size | runs | q = 0 / q/p = 0.3 at equilibrium | CPU s per run | N0 | E0 (MPa) | ν0 | α0 | h at q = 0 (GPa) | "
          "n_s at q = 0 | φ (°) | ψ (°) | h (MPa) | n_s | h0, two states (GPa) | n0, two states |\n"
       << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    // mean ± SD over the states at equilibrium (the SD needs two), with the count where it is not every such state
    auto pm = [](size_summary const& s, char const* name, double scale, char const* spec) {
      int const k = value_index(name);
      std::string out = num(s.mean[k] / scale, spec);
      if (std::isfinite(s.sd[k])) out += " ± " + num(s.sd[k] / scale, spec);
      std::size_t const expected = values[k].state == of_state::shear ? s.shear_counted
                                   : values[k].state == of_state::iso ? s.iso_counted
                                                                      : s.both_counted;
      if (s.n[k] != expected) out += " (n = " + std::to_string(s.n[k]) + ")";
      return out;
    };
    for (auto const& s : sizes) {
      md << "| " << s.lattice << "×" << s.lattice << " | " << s.runs << " | " << s.iso_counted << " / "
         << s.shear_counted << " | " << num(s.mean[value_index("cpu_s")], "%.0f") << " | " << pm(s, "N0", 1, "%.3f")
         << " | " << pm(s, "E0", 1e6, "%.1f") << " | " << pm(s, "nu0", 1, "%.3f") << " | " << pm(s, "alpha0", 1, "%.3f")
         << " | " << pm(s, "h_iso", 1e9, "%.2f") << " | " << pm(s, "ns_iso", 1, "%.3f") << " | "
         << pm(s, "phi", 1, "%.1f") << " | " << pm(s, "psi", 1, "%.1f") << " | " << pm(s, "h", 1e6, "%.0f") << " | "
         << pm(s, "ns", 1, "%.3f") << " | " << pm(s, "h0_two_state", 1e9, "%.1f") << " | "
         << pm(s, "n0_two_state", 1, "%.3f") << " |\n";
    }
    md << "\nmean ± sample SD over the states at equilibrium (a state with a preparation or probe at its relaxation "
          "cap is listed in size_study.csv, not in the means):\n";
    for (auto const& r : results) {
      if (!r.failure.empty()) {
        md << "- " << r.at.lattice << "×" << r.at.lattice << " seed " << r.at.seed << ": failed: " << r.failure << '\n';
        continue;
      }
      if (!r.iso_equilibrium())
        md << "- " << r.at.lattice << "×" << r.at.lattice << " seed " << r.at.seed << ", q = 0: "
           << num(r["unconverged_iso"], "%.0f") << " relaxations at their cap\n";
      if (!r.shear_equilibrium())
        md << "- " << r.at.lattice << "×" << r.at.lattice << " seed " << r.at.seed << ", q/p = 0.3: "
           << num(r["unconverged_shear"], "%.0f") << " relaxations at their cap\n";
    }
  }
  std::ofstream js(opt.out / "summary.json");
  polygrain::io::json_writer j(js);
  j.begin_object().member("example", "size_study").member("threads", opt.threads);
  j.key("preset").begin_object();
  preset.write(j);
  j.end_object();
  j.member("preset_overridden", "lattice and seed: per run (runs); directions: probe_directions")
      .member("runs", runs_text)
      .member("probe_directions", static_cast<unsigned long long>(directions))
      .member("states", "q = 0: N0, E0, nu0, alpha0, h_iso, ns_iso; q/p = 0.3: phi, psi, h, ns; p = the preset's")
      .member("two_state_law", "h = h0 exp(-n_s/n0) through (ns_iso, h_iso) and (ns, h)")
      .member("means", "sample mean and SD (n - 1) over the states at equilibrium (no relaxation at its cap)");
  j.key("sizes").begin_array();
  for (auto const& s : sizes) {
    j.begin_object()
        .member("lattice", s.lattice)
        .member("runs", static_cast<unsigned long long>(s.runs))
        .member("iso_at_equilibrium", static_cast<unsigned long long>(s.iso_counted))
        .member("shear_at_equilibrium", static_cast<unsigned long long>(s.shear_counted));
    for (int k = 0; k < n_values; ++k) {
      j.key(values[k].name).begin_object().member("mean", s.mean[k]).member("sd", s.sd[k]);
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
