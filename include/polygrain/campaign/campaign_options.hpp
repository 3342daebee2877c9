// SPDX-License-Identifier: MIT
// campaign_options: how an executor runs a campaign (threads, which slice, where it reports).
#pragma once

#include <cstdio>

#include "polygrain/campaign/task_slice.hpp"

namespace polygrain::campaign {

struct campaign_options {
  unsigned threads = 1;    ///< worker threads of run_campaign (run_campaign_mpi runs one task per worker rank)
  task_slice slice;        ///< the tasks to run: 1/1 = all
  /// Run the slice's preparations only (phase 1), e.g. the first array job of a batch run whose second array, started
  /// after it, runs the probes without any slice preparing a state another slice owns (docs/cluster.md).
  bool preparations_only = false;
  std::FILE* log = stderr;  ///< what ran, rejections, failed probes; nullptr: quiet
  std::FILE* progress = stderr;  ///< the progress meters (io::progress_meter); nullptr: none
  /// One CSV line "task,seconds" per task run (the measured cost of each task, for planning a cluster run,
  /// docs/cluster.md); nullptr: none. Timings never enter the store, whose files stay identical across executors.
  std::FILE* timings = nullptr;
};

}  // namespace polygrain::campaign
