// SPDX-License-Identifier: MIT
// run_campaign(): the thread executor of a campaign (docs/campaigns.md). Runs the tasks of options.slice that the
// store does not hold yet on options.threads threads, the longest first, writing each result as soon as it is done;
// a rerun after a kill resumes with what is missing. The bits of every result are those of any other executor.
#pragma once

#include <chrono>
#include <cstdio>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "polygrain/campaign/campaign_options.hpp"
#include "polygrain/campaign/campaign_store.hpp"
#include "polygrain/campaign/campaign_summary.hpp"
#include "polygrain/campaign/detail/schedule.hpp"
#include "polygrain/io/progress_meter.hpp"
#include "polygrain/protocol/parallel_for.hpp"
#include "polygrain/protocol/prepare_state.hpp"

namespace polygrain::campaign {

/// Phase 1 prepares the states the slice needs and the store lacks (a slice's probes may need a state whose
/// preparation task belongs to another slice: it is then prepared here too, with the same bits, and the first copy
/// stored wins). Phase 2 runs the slice's missing probes of every state that relaxed; the probes of a state that did
/// not relax are not applicable (docs/model.md erratum 24) and never run.
template <class Campaign>
campaign_summary run_campaign(Campaign const& c, campaign_store& store, campaign_options const& o = {}) {
  using S = typename Campaign::scalar_type;
  using clock = std::chrono::steady_clock;
  auto const start = clock::now();
  std::size_t const rejected0 = store.rejected();
  std::mutex log_mutex;
  auto log = [&](std::string const& line) {
    if (o.log == nullptr) return;
    std::lock_guard<std::mutex> lock(log_mutex);
    std::fprintf(o.log, "campaign: %s\n", line.c_str());
  };
  auto timing = [&](std::string const& task, clock::time_point t0) {
    if (o.timings == nullptr) return;
    std::lock_guard<std::mutex> lock(log_mutex);
    std::fprintf(o.timings, "%s,%.3f\n", task.c_str(), std::chrono::duration<double>(clock::now() - t0).count());
    std::fflush(o.timings);
  };
  o.slice.validate();
  campaign_summary sum;
  for (auto const& t : c.tasks())
    if (o.slice.contains(t.index)) ++sum.tasks;

  // What the store holds: the states (validated, their checkpoints too where probes remain) and the probes to run.
  auto const need = detail::needed_states(c, o);
  std::vector<detail::stored_state<S>> states(c.states().size());
  std::vector<std::string> checkpoints(c.states().size());
  std::vector<std::size_t> to_prepare, jobs;
  for (std::size_t s = 0; s < c.states().size(); ++s) {
    if (!need[s]) continue;
    states[s] = detail::find_state(c, store, s);
    if (states[s].record) {
      auto const missing = detail::probes_to_run(c, store, s, o, states[s], checkpoints[s], sum, log);
      jobs.insert(jobs.end(), missing.begin(), missing.end());
    }
    if (states[s].record)  // still: a checkpoint that did not match took the state aside
      sum.already_done += o.slice.contains(c.preparation_of(s).index);
    else
      to_prepare.push_back(s);
  }
  // Phase 1.
  if (!to_prepare.empty()) {
    detail::longest_first(to_prepare, [&](std::size_t s) { return c.cost(c.preparation_of(s)); });
    double ramps = 0;
    for (std::size_t s : to_prepare)
      ramps += double(protocol::preparation_stages(c.states()[s].p, c.states()[s].q, c.parameters()));
    log("preparing " + std::to_string(to_prepare.size()) + " state(s) into " + store.root().string());
    io::progress_meter meter("campaign: preparation ramps", ramps, o.progress);
    protocol::parallel_for(to_prepare.size(), o.threads, [&](std::size_t m) {
      std::size_t const s = to_prepare[m];
      auto const& t = c.preparation_of(s);
      auto const t0 = clock::now();
      auto const prepared = c.prepare(s, &meter);
      store.put_state(c.states()[s].label, prepared, campaign_record(c.fingerprint(t), c.task_id(t)));
      timing(c.task_id(t), t0);
    });
    meter.finish();
    for (std::size_t s : to_prepare) {
      states[s] = detail::find_state(c, store, s);
      if (!states[s].record)
        throw io_error("campaign: the state '" + c.states()[s].label + "' was prepared but its record in " +
                       store.root().string() + " cannot be read back");
      auto const missing = detail::probes_to_run(c, store, s, o, states[s], checkpoints[s], sum, log);
      if (!states[s].record)
        throw io_error("campaign: the checkpoint of '" + c.states()[s].label + "', just written to " +
                       store.root().string() + ", does not match its record (is the store's disk failing?)");
      jobs.insert(jobs.end(), missing.begin(), missing.end());
    }
    sum.prepared = to_prepare.size();
  }
  // Phase 2.
  if (!jobs.empty()) {
    detail::longest_first(jobs, [&](std::size_t k) {
      auto const& t = c.tasks()[k];
      return c.cost(t, &states[t.state].report);
    });
    log(std::to_string(jobs.size()) + " probe(s)");
    // One reference laboratory per state, restored once; every probe copies it.
    std::vector<std::optional<typename Campaign::simulation_type>> references(c.states().size());
    for (std::size_t k : jobs) {
      auto const s = c.tasks()[k].state;
      if (!references[s]) references[s].emplace(c.reference(s, checkpoints[s]));
    }
    io::progress_meter meter("campaign: probes", double(jobs.size()), o.progress);
    std::vector<unsigned char> failed(jobs.size(), 0);
    protocol::parallel_for(jobs.size(), o.threads, [&](std::size_t n) {
      auto const& t = c.tasks()[jobs[n]];
      auto const t0 = clock::now();
      auto const outcome = c.probe(t, *references[t.state]);
      if (outcome.failed()) {
        failed[n] = 1;
        log(c.task_id(t) + " (theta = " + std::to_string(double(outcome.result.theta)) + "): probe failed: " + outcome.failure);
      }
      store.put(c.record_path(t), detail::probe_record(c, t, outcome));
      timing(c.task_id(t), t0);
      meter.add(1);
    });
    meter.finish();
    sum.probed = jobs.size();
    for (auto f : failed) sum.failed_probes += f;
  }
  sum.rejected = store.rejected() - rejected0;
  sum.seconds = std::chrono::duration<double>(clock::now() - start).count();
  return sum;
}

}  // namespace polygrain::campaign
