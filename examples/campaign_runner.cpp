// SPDX-License-Identifier: MIT
// campaign_runner: the state grid of Figs. 4–14 (examples/common/state_grid.hpp) as a polygrain::campaign, run on
// threads, under MPI, or as one slice of a batch job, into the store the figure examples read
// (out/campaign-<fidelity>-seed<N>). docs/cluster.md shows how to run the paper's grid on a cluster.
//
//   campaign_runner [--fidelity F] [--seed N] [--threads N] [--out DIR]   all missing tasks, on N threads
//   campaign_runner --task K/N ...        slice K of N (every N-th task from K): one line of a SLURM array
//   campaign_runner --prepare-only ...   the slice's preparations only (a first array job; the probes follow)
//   campaign_runner --status ...          the merge/complete check: what is done and what is missing; exit 3 if not
//   complete campaign_runner --timings FILE ...    append "task,seconds" for each task run campaign_runner --seeds N
//   ...         an ensemble: the grids of seeds 1..N one after the other, each into the store
//                                         that `scripts/reproduce.sh --seeds N` reads
//                                         (<out>/../seeds/seed<k>/campaign-*)
//   mpiexec -n R campaign_runner ...      master–worker over R ranks (needs the build with MPI: polygrain::mpi)
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "common/example_cli.hpp"
#include "common/lab_presets.hpp"
#include "common/state_grid.hpp"
#include "polygrain/campaign/campaign_status.hpp"
#include "polygrain/campaign/run_campaign.hpp"
#if defined(POLYGRAIN_CAMPAIGN_RUNNER_MPI)
#include "polygrain/mpi/run_campaign_mpi.hpp"
#endif

namespace {

struct runner_options {
  polygrain::campaign::task_slice slice;
  bool status = false;
  bool prepare_only = false;
  std::string timings;
  unsigned seeds = 0;  ///< 0: the one seed of --seed; else the ensemble of seeds 1..seeds
  bool seed_given = false;
};

/// Takes the runner's own options out of argv (the rest are the examples' common ones).
runner_options take_runner_options(int& argc, char** argv) {
  runner_options r;
  int out = 1;
  for (int i = 1; i < argc; ++i) {
    std::string const arg = argv[i];
    if ((arg == "--task" || arg == "--timings" || arg == "--seeds") && i + 1 >= argc)
      examples::usage_error(argv[0], arg + " needs a value");
    if (arg == "--seeds") {
      std::string const v = argv[++i];
      char* end = nullptr;
      unsigned long const n = std::strtoul(v.c_str(), &end, 10);
      if (v.empty() || *end != '\0' || v[0] == '-' || n < 2 || n > 10000)
        examples::usage_error(argv[0], "--seeds expects a number of seeds from 2 to 10000, got '" + v + "'");
      r.seeds = static_cast<unsigned>(n);
    } else if (arg == "--task") {
      try {
        r.slice = polygrain::campaign::task_slice::parse(argv[++i]);
      } catch (std::exception const& e) {
        examples::usage_error(argv[0], e.what());
      }
    } else if (arg == "--timings") {
      r.timings = argv[++i];
    } else if (arg == "--status") {
      r.status = true;
    } else if (arg == "--prepare-only") {
      r.prepare_only = true;
    } else {
      if (arg == "--seed") r.seed_given = true;
      argv[out++] = argv[i];
    }
  }
  argc = out;
  if (r.seeds > 0 && r.seed_given)
    examples::usage_error(argv[0], "--seeds N runs seeds 1..N; it cannot be combined with --seed");
  return r;
}

bool launched_by_mpiexec() {
  for (char const* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"})
    if (std::getenv(v) != nullptr) return true;
  return false;
}

void print_summary(polygrain::campaign::campaign_summary const& s, std::string const& store) {
  std::printf(
      "campaign_runner: %zu task(s) in the slice: %zu already done, %zu prepared, %zu probed (%zu failed), "
      "%zu not applicable, %zu file(s) rejected; %.1f s; store %s\n",
      s.tasks, s.already_done, s.prepared, s.probed, s.failed_probes, s.not_probed, s.rejected, s.seconds,
      store.c_str());
}

/// One seed's grid: run, slice, status or MPI as the options say. Returns the exit code (3: --status, incomplete).
int run_one(runner_options const& ro, examples::example_options const& opt);

int run(int argc, char** argv) {
  auto const ro = take_runner_options(argc, argv);
  auto const opt = examples::parse_options(argc, argv, "out/campaign_runner", examples::lattice_option::accepted);
  if (ro.status && launched_by_mpiexec())
    throw polygrain::invalid_argument("campaign_runner: --status is a serial check; run it without mpiexec");
  bool const mpi = launched_by_mpiexec();
  if (mpi) {
#if defined(POLYGRAIN_CAMPAIGN_RUNNER_MPI)
    MPI_Init(&argc, &argv);
#else
    throw polygrain::error(
        "campaign_runner was launched by mpiexec but built without MPI (polygrain::mpi was not "
        "found when it was configured: install libopenmpi-dev and reconfigure)");
#endif
  }
  int rc = 0;
  if (ro.seeds == 0) {
    rc = run_one(ro, opt);
  } else {
    for (unsigned k = 1; k <= ro.seeds; ++k) {
      auto member = opt;
      member.seed = k;
      member.out = examples::ensemble_member_out(opt.out, k);
      if (!mpi) std::printf("campaign_runner: seed %u of %u\n", k, ro.seeds);
      int const r = run_one(ro, member);
      if (r != 0) rc = r;
    }
  }
#if defined(POLYGRAIN_CAMPAIGN_RUNNER_MPI)
  if (mpi) MPI_Finalize();
#endif
  return rc;
}

int run_one(runner_options const& ro, examples::example_options const& opt) {
  auto const preset = examples::make_lab_preset(opt);
  auto const c = examples::make_grid_campaign(preset, examples::grid_points(preset));
  auto const root = examples::grid_cache(opt);
  std::FILE* timings = nullptr;
  if (!ro.timings.empty()) {
    timings = std::fopen(ro.timings.c_str(), "a");
    if (timings == nullptr)
      throw polygrain::io_error("campaign_runner: cannot open '" + ro.timings + "' for appending");
  }
  polygrain::campaign::campaign_options o;
  o.threads = opt.threads;
  o.slice = ro.slice;
  o.preparations_only = ro.prepare_only;
  o.timings = timings;
  int rc = 0;
  if (ro.status) {
    polygrain::campaign::campaign_store store(root);
    auto const st = polygrain::campaign::status_of(c, store, ro.slice);
    std::printf(
        "campaign_runner: %s: %zu task(s) in slice %s: %zu done, %zu not applicable, %zu missing (%zu of "
        "them with an unusable file)\n",
        root.string().c_str(), st.tasks, ro.slice.str().c_str(), st.done, st.not_applicable, st.missing.size(),
        st.unusable);
    for (auto const& m : st.missing) std::printf("  missing: %s\n", m.c_str());
    rc = st.complete() ? 0 : 3;
  } else if (launched_by_mpiexec()) {
#if defined(POLYGRAIN_CAMPAIGN_RUNNER_MPI)
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    if (rank != 0) {
      o.log = nullptr;
      o.progress = nullptr;
      o.timings = nullptr;
    }
    auto const s = polygrain::mpi::run_campaign_mpi(c, root, MPI_COMM_WORLD, o);
    if (rank == 0) print_summary(s, root.string());
#endif
  } else {
    polygrain::campaign::campaign_store store(root);
    print_summary(polygrain::campaign::run_campaign(c, store, o), root.string());
  }
  if (timings != nullptr) std::fclose(timings);
  return rc;
}

}  // namespace

int main(int argc, char** argv) { return examples::main_reporting_errors("campaign_runner", argc, argv, run); }
