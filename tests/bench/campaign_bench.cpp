// SPDX-License-Identifier: MIT
// What a campaign task costs, for planning a cluster run (docs/cluster.md): a 20×20 campaign (p = 160 kPa, q/p = 0 and
// 0.4, 12 Bardet directions, α4 = 100) run by run_campaign on the given threads into a scratch store, with each task's
// wall time; the distribution of probe times split into ramps and relaxations and extrapolated to α4 = 10⁴ (the ramps
// scale with α4, the relaxations do not); the bytes per task (checkpoint, packed preparation, probe record); and a
// simulated longest-first schedule of the paper's grid (24 states × 36 directions, preparations first) on 16 … 1024
// worker ranks, task times drawn from the measured ones.  [--quick: 10×10, 6 directions] [--threads N]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <numeric>
#include <queue>
#include <random>
#include <string>
#include <vector>

#include "polygrain/campaign/campaign.hpp"
#include "polygrain/campaign/campaign_results.hpp"
#include "polygrain/campaign/run_campaign.hpp"
#include "polygrain/geometry/sample.hpp"
#include "polygrain/geometry/voronoi_tessellation.hpp"
#include "polygrain/protocol/lab_simulation.hpp"
#include "polygrain/protocol/probe_set.hpp"

namespace {

namespace pc = polygrain::campaign;
namespace protocol = polygrain::protocol;

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  double const x = q * double(v.size() - 1);
  std::size_t const k = std::size_t(x);
  return k + 1 < v.size() ? v[k] + (x - double(k)) * (v[k + 1] - v[k]) : v.back();
}

/// Longest-first list scheduling with the preparations first (a probe may start once its state is done): wall time.
double simulate(std::vector<double> const& prep, std::vector<std::vector<double>> const& probes, std::size_t ranks) {
  std::priority_queue<double, std::vector<double>, std::greater<double>> free_at;
  for (std::size_t r = 0; r < ranks; ++r) free_at.push(0);
  std::vector<std::size_t> order(prep.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return prep[a] > prep[b]; });
  std::vector<double> ready(prep.size());
  for (std::size_t s : order) {
    double const t = free_at.top();
    free_at.pop();
    ready[s] = t + prep[s];
    free_at.push(ready[s]);
  }
  struct job {
    double cost, ready;
  };
  std::vector<job> jobs;
  for (std::size_t s = 0; s < probes.size(); ++s)
    for (double c : probes[s]) jobs.push_back({c, ready[s]});
  std::sort(jobs.begin(), jobs.end(), [](job const& a, job const& b) { return a.cost > b.cost; });
  double end = 0;
  for (auto const& j : jobs) {
    double const t = std::max(free_at.top(), j.ready);
    free_at.pop();
    free_at.push(t + j.cost);
    end = std::max(end, t + j.cost);
  }
  while (!free_at.empty()) {
    end = std::max(end, free_at.top());
    free_at.pop();
  }
  return end;
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  unsigned threads = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) quick = true;
    else if (std::strcmp(argv[i], "--threads") == 0 && i + 1 < argc) threads = unsigned(std::atoi(argv[++i]));
  }
  int const n = quick ? 10 : 20;
  std::size_t const directions = quick ? 6 : 12;
  protocol::protocol_parameters<double> prm;
  prm.alpha4 = 100;
  prm.relaxation.window = 20;
  prm.relaxation.max_time = 2000;
  auto const sample = std::make_shared<polygrain::geometry::sample<double> const>(polygrain::geometry::build_sample(
      polygrain::geometry::voronoi_tessellation<double>(n, n, prm.material.ell, 1)));
  auto const thetas = protocol::probe_directions<double>(directions);
  std::vector<pc::campaign_state<double>> states{pc::state_at<double>("qp0.0", 160e3, 0.0, thetas, 1e3),
                                                 pc::state_at<double>("qp0.4", 160e3, 0.4, thetas, 1e3)};
  pc::campaign<protocol::lab_simulation<double>> c("campaign_bench " + std::to_string(n), states, prm,
                                                   [sample, prm] { return protocol::make_lab_simulation(*sample, prm); });
  auto const root = std::filesystem::temp_directory_path() / ("polygrain-campaign-bench-" + std::to_string(n));
  std::filesystem::remove_all(root);
  auto const timings_file = root.string() + ".timings.csv";
  std::FILE* timings = std::fopen(timings_file.c_str(), "w");
  pc::campaign_store store(root);
  pc::campaign_options o;
  o.threads = threads;
  o.timings = timings;
  auto const sum = pc::run_campaign(c, store, o);
  std::fclose(timings);
  std::map<std::string, double> seconds;
  {
    std::FILE* in = std::fopen(timings_file.c_str(), "r");
    char line[256];
    while (in && std::fgets(line, sizeof line, in)) {
      std::string const s(line);
      auto const comma = s.rfind(',');
      seconds[s.substr(0, comma)] = std::atof(s.c_str() + comma + 1);
    }
    if (in) std::fclose(in);
  }
  auto const results = pc::read_results(c, store);
  double const dt = prm.time_step(), ramp_steps = 2 * std::round(prm.loading_time() / dt);
  std::vector<double> probe_s, probe_1e4, prep_s, prep_1e4, us_per_step;
  for (std::size_t s = 0; s < states.size(); ++s) {
    auto const& st = results.states[s];
    double const ps = seconds.at(c.task_id(c.preparation_of(s)));
    double const us = 1e6 * ps / double(st.preparation.steps);
    prep_s.push_back(ps);
    // Preparation ramps: stages × α4; relaxations stay.
    double const prep_ramps = double(st.preparation.stages) * std::round(prm.loading_time() / dt);
    prep_1e4.push_back(ps + us * 1e-6 * prep_ramps * (1e4 / prm.alpha4 - 1));
    for (std::size_t d = 0; d < st.probes.size(); ++d) {
      double const t = seconds.at("probe " + states[s].label + " " + std::to_string(d));
      double const per = t / double(st.probes[d].steps);
      us_per_step.push_back(1e6 * per);
      probe_s.push_back(t);
      probe_1e4.push_back(t + per * ramp_steps * (1e4 / prm.alpha4 - 1));
    }
  }
  std::printf("campaign: %dx%d, alpha4 = %g, 2 states x %zu directions, %u thread(s): %.1f s in all (%zu prepared, %zu probed)\n\n",
              n, n, prm.alpha4, directions, threads, sum.seconds, sum.prepared, sum.probed);
  std::printf("%-28s %9s %9s %9s %9s %9s\n", "task times (s)", "min", "median", "mean", "p90", "max");
  auto row = [](char const* what, std::vector<double> const& v) {
    std::printf("%-28s %9.1f %9.1f %9.1f %9.1f %9.1f\n", what, *std::min_element(v.begin(), v.end()), quantile(v, 0.5),
                std::accumulate(v.begin(), v.end(), 0.0) / double(v.size()), quantile(v, 0.9),
                *std::max_element(v.begin(), v.end()));
  };
  row("probe, alpha4 = 100", probe_s);
  row("probe, alpha4 = 1e4 (extrap.)", probe_1e4);
  row("preparation, alpha4 = 100", prep_s);
  row("preparation, 1e4 (extrap.)", prep_1e4);
  std::printf("us per step (probes): median %.1f\n\n", quantile(us_per_step, 0.5));
  auto const& p0 = results.states[0];
  std::string const ckpt = store.read_bytes(p0.folder / "reference.ckpt");
  std::string const rec = store.read_bytes(p0.folder / "probe-000.record");
  std::printf("bytes per task: checkpoint %zu (sent once per worker and state), probe result %zu, preparation "
              "record %zu\n\n", ckpt.size(), rec.size(), store.read_bytes(p0.folder / "preparation.record").size());
  // The paper's grid: 24 probed states × 36 directions; task times drawn from the measured (α4 = 10⁴) ones.
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<std::size_t> pick_probe(0, probe_1e4.size() - 1), pick_prep(0, prep_1e4.size() - 1);
  std::vector<double> prep(24);
  std::vector<std::vector<double>> probes(24, std::vector<double>(36));
  double work = 0;
  for (std::size_t s = 0; s < 24; ++s) {
    prep[s] = prep_1e4[pick_prep(rng)];
    work += prep[s];
    for (auto& t : probes[s]) work += (t = probe_1e4[pick_probe(rng)]);
  }
  std::printf("paper grid (24 states x 36 probes, alpha4 = 1e4): %.1f CPU-hours\n", work / 3600);
  std::printf("%10s %12s %12s %12s\n", "workers", "wall (h)", "efficiency", "ideal (h)");
  for (std::size_t r : {1u, 2u, 16u, 64u, 256u, 1024u}) {
    double const wall = simulate(prep, probes, r);
    std::printf("%10zu %12.2f %12.2f %12.2f\n", r, wall / 3600, work / (double(r) * wall), work / double(r) / 3600);
  }
  std::filesystem::remove_all(root);
  return 0;
}
