// SPDX-License-Identifier: MIT
// task_slice: "slice K of N" of a campaign's task list, for batch schedulers: a SLURM array job or a GNU parallel line
// per slice, all writing into the same store (docs/cluster.md).
#pragma once

#include <cstddef>
#include <cstdlib>
#include <string>

#include "polygrain/core/error.hpp"

namespace polygrain::campaign {

struct task_slice {
  std::size_t number = 1;  ///< K, from 1
  std::size_t count = 1;   ///< N ≥ 1; 1/1 is the whole campaign

  /// Task k (0-based index in campaign::tasks()) belongs to slice K/N when k mod N = K − 1: every N-th task from K,
  /// so that each slice gets its share of the preparations and of every state's probes.
  bool contains(std::size_t task_index) const noexcept { return count > 0 && task_index % count == number - 1; }
  /// invalid_argument unless 1 ≤ K ≤ N (what parse() guarantees; the executors check a slice built by hand).
  void validate() const {
    if (count < 1 || number < 1 || number > count)
      throw invalid_argument("task slice " + str() + ": expected 1 <= K <= N");
  }
  bool whole() const noexcept { return count == 1; }
  std::string str() const { return std::to_string(number) + "/" + std::to_string(count); }

  /// "K/N" with 1 ≤ K ≤ N; invalid_argument quoting the text otherwise.
  static task_slice parse(std::string const& text) {
    auto fail = [&] {
      throw invalid_argument("task slice '" + text + "': expected K/N with integers 1 <= K <= N (e.g. 2/8)");
    };
    auto const slash = text.find('/');
    if (slash == std::string::npos || slash == 0 || slash + 1 >= text.size()) fail();
    for (std::size_t i = 0; i < text.size(); ++i)
      if (i != slash && (text[i] < '0' || text[i] > '9')) fail();
    if (slash > 9 || text.size() - slash - 1 > 9) fail();
    task_slice s;
    s.number = std::strtoull(text.substr(0, slash).c_str(), nullptr, 10);
    s.count = std::strtoull(text.substr(slash + 1).c_str(), nullptr, 10);
    if (s.count < 1 || s.number < 1 || s.number > s.count) fail();
    return s;
  }
};

}  // namespace polygrain::campaign
