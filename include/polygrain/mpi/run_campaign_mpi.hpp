// SPDX-License-Identifier: MIT
// run_campaign_mpi(): the MPI executor of a campaign (docs/cluster.md), in the optional component polygrain::mpi
// (find_package(polygrain COMPONENTS mpi); it links MPI::MPI_CXX, which the core library never needs).
//
// Master–worker with dynamic scheduling: rank 0 owns the store and hands out one task at a time to ranks 1 … n−1,
// the longest first (campaign::cost); a state's probes become ready when its preparation arrives. Each worker gets a
// state's checkpoint once, restores its reference laboratory once and copies it for every probe of that state. Every
// result is written by the master as it arrives, so a killed run resumes losing only the tasks in flight; results
// are bitwise those of run_campaign on threads, whatever the number of ranks. A task that throws on any rank stops
// the whole run (MPI_Abort) after its error is printed; what was stored stays. With one rank, run_campaign runs.
#pragma once

#include <mpi.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <exception>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "polygrain/campaign/campaign_options.hpp"
#include "polygrain/campaign/campaign_store.hpp"
#include "polygrain/campaign/campaign_summary.hpp"
#include "polygrain/campaign/detail/schedule.hpp"
#include "polygrain/campaign/result_io.hpp"
#include "polygrain/campaign/run_campaign.hpp"
#include "polygrain/io/progress_meter.hpp"

namespace polygrain::mpi {

namespace detail {
enum message_tag : int { task_tag = 1, state_tag = 2, stop_tag = 3, result_tag = 4, error_tag = 5 };

inline std::string u64_bytes(std::uint64_t v) {
  std::string b(8, '\0');
  std::memcpy(b.data(), &v, 8);
  return b;
}
inline std::uint64_t u64_of(std::string const& b) {
  if (b.size() < 8) throw io_error("campaign (MPI): a message shorter than its 8-byte header");
  std::uint64_t v = 0;
  std::memcpy(&v, b.data(), 8);
  return v;
}
inline void send_bytes(std::string const& b, int dest, int tag, MPI_Comm comm) {
  if (b.size() > std::size_t(std::numeric_limits<int>::max()))
    throw io_error("campaign (MPI): a message of " + std::to_string(b.size()) + " bytes exceeds MPI's int count");
  MPI_Send(b.data(), int(b.size()), MPI_CHAR, dest, tag, comm);
}
/// Waits for the next message from `source` without spinning a core (Open MPI's blocking receive polls, which on an
/// oversubscribed node takes the CPU from the ranks that compute): MPI_Iprobe every millisecond, then receive it.
inline std::string receive(MPI_Comm comm, int source, MPI_Status& status) {
  int flag = 0;
  for (;;) {
    MPI_Iprobe(source, MPI_ANY_TAG, comm, &flag, &status);
    if (flag) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  int n = 0;
  MPI_Get_count(&status, MPI_CHAR, &n);
  std::string b(std::size_t(n), '\0');
  MPI_Recv(b.data(), n, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, comm, MPI_STATUS_IGNORE);
  return b;
}
[[noreturn]] inline void abort_run(MPI_Comm comm, std::FILE* log, std::string const& what) {
  std::fprintf(log ? log : stderr, "campaign (MPI): %s\ncampaign (MPI): stopping every rank; rerun to resume\n", what.c_str());
  std::fflush(log ? log : stderr);
  MPI_Abort(comm, 1);
  std::abort();  // not reached
}

template <class Campaign>
void worker(Campaign const& c, MPI_Comm comm) {
  std::map<std::size_t, typename Campaign::simulation_type> references;
  for (;;) {
    MPI_Status st;
    std::string const msg = receive(comm, 0, st);
    if (st.MPI_TAG == stop_tag) return;
    std::string task_name = "a message";
    try {
      std::uint64_t const k = u64_of(msg);
      if (st.MPI_TAG == state_tag) {
        references.erase(std::size_t(k));
        references.emplace(std::size_t(k), c.reference(std::size_t(k), msg.substr(8)));
        continue;
      }
      auto const& t = c.tasks().at(std::size_t(k));
      task_name = c.task_id(t);
      std::string payload;
      if (t.is_probe()) {
        auto const ref = references.find(t.state);
        if (ref == references.end()) throw io_error("no checkpoint of '" + c.states()[t.state].label + "' was sent");
        payload = campaign::detail::probe_record(c, t, c.probe(t, ref->second)).str();
      } else {
        payload = campaign::pack_prepared_state(c.prepare(t.state), c.fingerprint(t), c.task_id(t));
      }
      send_bytes(u64_bytes(k) + payload, 0, result_tag, comm);
    } catch (std::exception const& e) {
      int rank = 0;
      MPI_Comm_rank(comm, &rank);
      send_bytes("rank " + std::to_string(rank) + ", " + task_name + ": " + e.what(), 0, error_tag, comm);
    }
  }
}
}  // namespace detail

/// Runs options.slice of `c` into the store at `store_root` on every rank of `user_comm` (collective: every rank
/// calls it with the same campaign; the executor talks on a duplicate of it). options.threads is not used by the
/// workers (one task per rank at a time). The summary is rank 0's (the other ranks return an empty one).
template <class Campaign>
campaign::campaign_summary run_campaign_mpi(Campaign const& c, std::filesystem::path const& store_root,
                                            MPI_Comm user_comm, campaign::campaign_options const& o = {}) {
  o.slice.validate();
  // A communicator of its own, so that no message of the caller's can be taken for a task or a result.
  struct duplicate {
    MPI_Comm comm = MPI_COMM_NULL;
    explicit duplicate(MPI_Comm from) { MPI_Comm_dup(from, &comm); }
    ~duplicate() { MPI_Comm_free(&comm); }
  } const own(user_comm);
  MPI_Comm const comm = own.comm;
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  if (size == 1) {
    campaign::campaign_store store(store_root, o.log);
    return campaign::run_campaign(c, store, o);
  }
  if (rank != 0) {
    detail::worker(c, comm);
    return {};
  }
  using S = typename Campaign::scalar_type;
  using clock = std::chrono::steady_clock;
  auto const start = clock::now();
  campaign::campaign_summary sum;
  std::vector<clock::time_point> started(c.tasks().size());
  try {
    campaign::campaign_store store(store_root, o.log);
    auto log = [&](std::string const& line) {
      if (o.log != nullptr) std::fprintf(o.log, "campaign (MPI): %s\n", line.c_str());
    };
    for (auto const& t : c.tasks()) sum.tasks += o.slice.contains(t.index);
    auto const need = campaign::detail::needed_states(c, o);
    std::vector<campaign::detail::stored_state<S>> states(c.states().size());
    std::vector<std::string> checkpoints(c.states().size());
    std::vector<std::size_t> ready;
    auto probes_of = [&](std::size_t s) {
      auto const missing = campaign::detail::probes_to_run(c, store, s, o, states[s], checkpoints[s], sum, log);
      ready.insert(ready.end(), missing.begin(), missing.end());
    };
    for (std::size_t s = 0; s < c.states().size(); ++s) {
      if (!need[s]) continue;
      states[s] = campaign::detail::find_state(c, store, s);
      if (!states[s].record) {
        ready.push_back(c.preparation_of(s).index);
      } else {
        probes_of(s);
        if (states[s].record)
          sum.already_done += o.slice.contains(c.preparation_of(s).index);
        else  // its checkpoint did not match its record: the state went aside, prepare it again
          ready.push_back(c.preparation_of(s).index);
      }
    }
    auto cost = [&](std::size_t k) {
      auto const& t = c.tasks()[k];
      return c.cost(t, states[t.state].record ? &states[t.state].report : nullptr);
    };
    log(std::to_string(ready.size()) + " task(s) ready on " + std::to_string(size - 1) + " worker rank(s)");
    io::progress_meter meter("campaign (MPI): tasks", double(ready.size()), o.progress);
    std::deque<int> idle;
    for (int w = 1; w < size; ++w) idle.push_back(w);
    std::vector<std::set<std::size_t>> has_state(static_cast<std::size_t>(size));
    std::size_t busy = 0;
    for (;;) {
      while (!idle.empty() && !ready.empty()) {
        std::size_t best = 0;  // the longest ready task; the earliest of equals
        for (std::size_t r = 1; r < ready.size(); ++r)
          if (cost(ready[r]) > cost(ready[best])) best = r;
        std::size_t const k = ready[best];
        ready.erase(ready.begin() + std::ptrdiff_t(best));
        int const w = idle.front();
        idle.pop_front();
        auto const& t = c.tasks()[k];
        if (t.is_probe() && has_state[std::size_t(w)].insert(t.state).second)
          detail::send_bytes(detail::u64_bytes(t.state) + checkpoints[t.state], w, detail::state_tag, comm);
        detail::send_bytes(detail::u64_bytes(k), w, detail::task_tag, comm);
        started[k] = clock::now();
        ++busy;
      }
      if (busy == 0) break;
      MPI_Status st;
      std::string const msg = detail::receive(comm, MPI_ANY_SOURCE, st);
      if (st.MPI_TAG == detail::error_tag) detail::abort_run(comm, o.log, msg);
      std::size_t const k = std::size_t(detail::u64_of(msg));
      auto const& t = c.tasks().at(k);
      std::string const from = "the result of '" + c.task_id(t) + "' from rank " + std::to_string(st.MPI_SOURCE);
      if (t.is_probe()) {
        auto const record = campaign::campaign_record::parse(msg.substr(8), from, c.fingerprint(t), c.task_id(t));
        store.put(c.record_path(t), record);
        ++sum.probed;
        if (record.text("failure") != "-") {
          ++sum.failed_probes;
          log(c.task_id(t) + ": probe failed: " + record.text("failure"));
        }
      } else {
        auto const prepared = campaign::unpack_prepared_state<S>(msg.substr(8), from, c.fingerprint(t), c.task_id(t));
        store.put_state(c.states()[t.state].label, prepared, campaign::campaign_record(c.fingerprint(t), c.task_id(t)));
        states[t.state] = campaign::detail::find_state(c, store, t.state);
        if (!states[t.state].record)
          throw io_error("the state '" + c.states()[t.state].label + "' was stored but cannot be read back");
        ++sum.prepared;
        std::size_t const before = ready.size();
        probes_of(t.state);
        if (!states[t.state].record)
          throw io_error("the checkpoint of '" + c.states()[t.state].label + "', just stored, does not match its record");
        meter.add_total(double(ready.size() - before));
      }
      if (o.timings != nullptr) {
        std::fprintf(o.timings, "%s,%.3f\n", c.task_id(t).c_str(),
                     std::chrono::duration<double>(clock::now() - started[k]).count());
        std::fflush(o.timings);
      }
      meter.add(1);
      idle.push_back(st.MPI_SOURCE);
      --busy;
    }
    meter.finish();
    sum.rejected = store.rejected();
  } catch (std::exception const& e) {
    detail::abort_run(comm, o.log, e.what());
  }
  for (int w = 1; w < size; ++w) detail::send_bytes(std::string(), w, detail::stop_tag, comm);
  sum.seconds = std::chrono::duration<double>(clock::now() - start).count();
  return sum;
}

}  // namespace polygrain::mpi
