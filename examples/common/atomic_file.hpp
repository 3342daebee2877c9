// SPDX-License-Identifier: MIT
// write_file_atomically(): a result file that is either complete or absent. The text goes to <file>.tmp, which is
// closed and checked (a full disk fails here, not later) and then renamed over <file>: a run killed midway leaves
// at most a stray .tmp, never a truncated file that a resumed run would read back (the caches of tradeoffs and
// size_study).
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include "polygrain/core/error.hpp"

namespace examples {

inline void write_file_atomically(std::filesystem::path const& file, std::string const& text, std::string const& who) {
  std::filesystem::path const tmp = file.string() + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    f << text;
    f.close();
    if (!f) throw polygrain::io_error(who + ": cannot write '" + tmp.string() + "'");
  }
  std::filesystem::rename(tmp, file);
}

}  // namespace examples
