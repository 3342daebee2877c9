// SPDX-License-Identifier: MIT
// The command line shared by every figure example: --fidelity smoke|quick|full|paper, --seed N, --threads N,
// --out DIR, --lattice N. smoke is the tiny preset the ctest smoke tests run (every code path, numbers not meaningful); full and
// paper share the paper's sample size (20×20) and grid, full with the loading time rate_check supports at that
// size, paper with the literal α4 = 10⁴ (docs/reproduction.md, "Presets").
// Unknown options and bad values stop the program with a message naming them (exit code 2).
#pragma once

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>

namespace examples {

struct example_options {
  /// "smoke" (seconds, ctest), "quick" (minutes, the README's main job), "full" (hours: the paper's sample and grid)
  /// or "paper" (days: full with the paper's α4 = 10⁴, for clusters)
  std::string fidelity = "quick";
  unsigned long long seed = 1;
  unsigned threads = 1;
  std::filesystem::path out;  ///< output folder, created if missing
  /// The sample's side in polygrains (N×N Voronoi cells), overriding the preset's; 0: the preset's. The size
  /// study's knob (docs/reproduction.md, "Sample size"): a run at another size keeps every other setting of its preset.
  int lattice = 0;
  bool paper() const { return fidelity == "paper"; }
  bool smoke() const { return fidelity == "smoke"; }
  /// The paper's scale (20×20 samples, 36 directions, finer steps): full and paper.
  bool paper_scale() const { return fidelity == "full" || fidelity == "paper"; }
};

/// Whether an example takes --lattice N: the laboratory examples (those whose sample is the lab preset's) do; the
/// others would ignore it, so they refuse it.
enum class lattice_option { refused, accepted };

[[noreturn]] inline void usage_error(char const* program, std::string const& what) {
  std::cerr << program << ": " << what << "\nusage: " << program
            << " [--fidelity smoke|quick|full|paper] [--seed N] [--threads N] [--out DIR] [--lattice N (laboratory examples)]\n";
  std::exit(2);
}

inline example_options parse_options(int argc, char** argv, std::string const& default_out,
                                     lattice_option lattice = lattice_option::refused) {
  example_options o;
  o.out = default_out;
  for (int i = 1; i < argc; ++i) {
    std::string const arg = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) usage_error(argv[0], "option " + arg + " needs a value");
      return argv[++i];
    };
    auto number = [&](std::string const& v) -> unsigned long long {
      try {
        std::size_t used = 0;
        unsigned long long const n = std::stoull(v, &used);
        if (used != v.size() || v.empty() || v[0] == '-') throw std::invalid_argument(v);
        return n;
      } catch (std::exception const&) {
        usage_error(argv[0], "option " + arg + " expects a non-negative integer, got '" + v + "'");
      }
    };
    if (arg == "--fidelity") {
      o.fidelity = next();
      if (o.fidelity != "smoke" && o.fidelity != "quick" && o.fidelity != "full" && o.fidelity != "paper")
        usage_error(argv[0], "--fidelity expects smoke, quick, full or paper, got '" + o.fidelity + "'");
    } else if (arg == "--seed") {
      o.seed = number(next());
    } else if (arg == "--threads") {
      o.threads = static_cast<unsigned>(number(next()));
      if (o.threads == 0) usage_error(argv[0], "--threads expects at least 1");
    } else if (arg == "--out") {
      o.out = next();
    } else if (arg == "--lattice") {
      if (lattice == lattice_option::refused)
        usage_error(argv[0], "--lattice is not an option of this example (its sample is not the laboratory preset's)");
      auto const n = number(next());
      // Below 3×3 no polygon is interior (nothing to count); above 400×400 the tessellation alone needs gigabytes.
      if (n < 3 || n > 400) usage_error(argv[0], "--lattice expects a side of 3 to 400 polygons, got " + std::to_string(n));
      o.lattice = int(n);
    } else if (arg == "--help" || arg == "-h") {
      usage_error(argv[0], "help");
    } else {
      usage_error(argv[0], "unknown option '" + arg + "'");
    }
  }
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) usage_error(argv[0], "cannot create output folder '" + o.out.string() + "': " + ec.message());
  return o;
}

/// The whole of main() for an example whose work, run(argc, argv), may throw: an error ends the program with
/// "<program>: <what>" on stderr and exit code 1, instead of std::terminate's abort.
template <class Run>
int main_reporting_errors(char const* program, int argc, char** argv, Run&& run) {
  try {
    return run(argc, argv);
  } catch (std::exception const& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return 1;
  }
}

}  // namespace examples
