// SPDX-License-Identifier: MIT
// save_checkpoint / load_checkpoint: a simulation's dynamic state to and from a file (simulation::save/load
// with the file handling and the error messages that name the path).
#pragma once

#include <fstream>
#include <string>

#include "polygrain/core/error.hpp"

namespace polygrain::engine {

template <class Simulation>
void save_checkpoint(Simulation const& sim, std::string const& path) {
  std::ofstream os(path, std::ios::binary | std::ios::trunc);
  if (!os) throw io_error("save_checkpoint: cannot open '" + path + "' for writing");
  sim.save(os);
  os.close();
  if (!os) throw io_error("save_checkpoint: writing '" + path + "' failed");
}

template <class Simulation>
void load_checkpoint(Simulation& sim, std::string const& path) {
  std::ifstream is(path, std::ios::binary);
  if (!is) throw io_error("load_checkpoint: cannot open '" + path + "' (missing or unreadable)");
  sim.load(is, "checkpoint '" + path + "'");
}

}  // namespace polygrain::engine
