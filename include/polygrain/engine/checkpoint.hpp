// SPDX-License-Identifier: MIT
// Checkpoints: a simulation's dynamic state (simulation::state(), engine/simulation_state.hpp) to and from a
// binary stream (write_checkpoint / read_checkpoint, which simulation::save / load call) or a file
// (save_checkpoint / load_checkpoint, whose errors name the path). The format is in docs/engine.md, "Checkpoints".
#pragma once

#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <istream>
#include <optional>
#include <ostream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "polygrain/contact/contact_table.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/core/vec2.hpp"
#include "polygrain/detail/format.hpp"
#include "polygrain/engine/detail/binary_io.hpp"
#include "polygrain/engine/detail/type_tag.hpp"

namespace polygrain::engine {

/// Format version written by write_checkpoint. Versions 1 (no type names) and 2 (names that GCC could spell two ways
/// for one type, see detail/type_tag.hpp) are still read, checked by sizes only.
inline constexpr std::uint32_t checkpoint_format_version = 3;

namespace detail {

inline constexpr char checkpoint_magic[8] = {'P', 'G', 'R', 'N', 'C', 'K', 'P', 'T'};

template <class S>
void write_points(binary_writer& w, std::vector<vec2<S>> const& c) {
  std::vector<std::array<S, 2>> flat(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) flat[i] = {c[i].x(), c[i].y()};
  w.array(flat);
}
template <class S>
void read_points(binary_reader& r, std::vector<vec2<S>>& c, std::uint64_t n) {
  auto const flat = r.template array<std::array<S, 2>>(n);
  if (flat.size() != n) throw io_error(r.what() + ": corrupt (a body column has the wrong length)");
  c.resize(flat.size());
  for (std::size_t i = 0; i < flat.size(); ++i) c[i] = vec2<S>(flat[i][0], flat[i][1]);
}
// A type name longer than this is refused on writing (deep template nesting), so that every checkpoint written
// can be read back, and a corrupt length cannot make the reader allocate without bound.
inline constexpr std::size_t checkpoint_max_name = 1 << 16;

inline void write_string(binary_writer& w, std::string const& s) {
  if (s.size() > checkpoint_max_name)
    throw io_error(polygrain::detail::concat("write_checkpoint: a type name of ", s.size(), " characters (at most ",
                                             checkpoint_max_name, "): ", s.substr(0, 200), "..."));
  w.array(std::vector<char>(s.begin(), s.end()));
}
inline std::string read_string(binary_reader& r) {
  auto const chars = r.template array<char>(checkpoint_max_name);
  return std::string(chars.begin(), chars.end());
}

/// What a checkpoint's writer was: the three types whose layout the file depends on, and their sizes.
struct checkpoint_types {
  std::string scalar, law, integrator;  // empty in a version-1 file; not compared in a version-2 file
  std::uint32_t scalar_size{}, history_size{}, integrator_size{};

  template <class Sim>
  static checkpoint_types of() {
    using S = typename Sim::scalar_type;
    using aux = typename Sim::integrator_type::per_body_type;
    return {type_tag<S>(),  type_tag<typename Sim::law_type>(), type_tag<typename Sim::integrator_type>(),
            sizeof(S),      sizeof(typename Sim::history_type), sizeof(aux)};
  }
  bool tagged() const { return !scalar.empty(); }
  std::string describe() const {
    if (!tagged())
      return polygrain::detail::concat("an unnamed writer (format version 1) with scalar/history/integrator sizes ",
                                       scalar_size, "/", history_size, "/", integrator_size, " bytes");
    return polygrain::detail::concat("scalar ", scalar, ", law ", law, ", integrator ", integrator);
  }
};

template <class Sim>
std::uint64_t world_vertex_count(Sim const& sim) {
  std::uint64_t nv = 0;
  for (std::size_t i = 0; i < sim.size(); ++i) nv += sim.world_vertices(i).size();
  return nv;
}

}  // namespace detail

/// Writes the complete dynamic state of `sim` (Sim::state()): time, step count, every body column, the
/// integrator's auxiliary state, the contact keys and histories, gravity, the names of the scalar type, the law
/// and the integrator, and a checksum. Loaded into a simulation built from the same scene and policies, the run
/// continues bitwise identically to one never interrupted.
template <class Sim>
void write_checkpoint(std::ostream& os, Sim const& sim) {
  using S = typename Sim::scalar_type;
  using aux_type = typename Sim::integrator_type::per_body_type;
  static_assert(std::is_trivially_copyable_v<aux_type>,
                "write_checkpoint: the integrator's per_body_type must be trivially copyable to be saved");
  auto const st = sim.state();
  auto const types = detail::checkpoint_types::of<Sim>();
  detail::binary_writer w(os);
  w.bytes(detail::checkpoint_magic, sizeof detail::checkpoint_magic);
  w.value(checkpoint_format_version);
  w.value(types.scalar_size);
  w.value(types.history_size);
  w.value(types.integrator_size);
  detail::write_string(w, types.scalar);
  detail::write_string(w, types.law);
  detail::write_string(w, types.integrator);
  auto const& b = st.bodies;
  w.value(std::uint64_t(b.size()));
  w.value(detail::world_vertex_count(sim));
  w.value(st.time);
  w.value(st.steps);
  w.value(std::uint8_t(st.initialized));
  w.value(std::uint8_t(st.gravity.has_value()));
  vec2<S> const g = st.gravity.value_or(vec2<S>::Zero());
  w.value(g.x());
  w.value(g.y());
  detail::write_points(w, b.x);
  w.array(b.theta);
  detail::write_points(w, b.v);
  w.array(b.omega);
  detail::write_points(w, b.f);
  w.array(b.tau);
  w.array(b.mass);
  w.array(b.inertia);
  w.array(b.inv_mass);
  w.array(b.inv_inertia);
  w.array(st.integrator_state);
  w.array(st.contacts.keys());
  w.array(st.contacts.histories());
  std::uint64_t const sum = w.checksum();
  w.value(sum);
}

/// Restores into `sim` a state written by write_checkpoint (format version 1, 2 or 3). Throws io_error starting with
/// `name` for a truncated or corrupt stream, a foreign file, an unknown format version, or a state that does not
/// fit this simulation: another scalar type, law or integrator (both sets of names are given), or another
/// number of bodies or vertices. Everything is read and checked before `sim` changes; on error it is unchanged.
template <class Sim>
void read_checkpoint(std::istream& is, Sim& sim, std::string const& name = "checkpoint") {
  using S = typename Sim::scalar_type;
  using aux_type = typename Sim::integrator_type::per_body_type;
  using history_type = typename Sim::history_type;
  detail::binary_reader r(is, name);
  char magic[sizeof detail::checkpoint_magic];
  r.bytes(magic, sizeof magic);
  if (std::memcmp(magic, detail::checkpoint_magic, sizeof magic) != 0)
    throw io_error(name + ": not a polygrain checkpoint (bad magic bytes)");
  auto const version = r.template value<std::uint32_t>();
  if (version < 1 || version > checkpoint_format_version)
    throw io_error(polygrain::detail::concat(name, ": checkpoint format version ", version,
                                             ", this build reads versions 1 to ", checkpoint_format_version));
  detail::checkpoint_types file;
  file.scalar_size = r.template value<std::uint32_t>();
  file.history_size = r.template value<std::uint32_t>();
  file.integrator_size = r.template value<std::uint32_t>();
  if (version >= 2) {
    file.scalar = detail::read_string(r);
    file.law = detail::read_string(r);
    file.integrator = detail::read_string(r);
  }
  auto const mine = detail::checkpoint_types::of<Sim>();
  bool const sizes_differ = file.scalar_size != mine.scalar_size || file.history_size != mine.history_size ||
                            file.integrator_size != mine.integrator_size;
  bool const names_differ =
      version >= 3 && file.tagged() && (file.scalar != mine.scalar || file.law != mine.law || file.integrator != mine.integrator);
  if (sizes_differ || names_differ)
    throw io_error(polygrain::detail::concat(name, ": written by a simulation of ", file.describe(),
                                             "; this simulation has ", mine.describe(),
                                             ". A checkpoint is read by the scene and policies that wrote it"));
  auto const n = r.template value<std::uint64_t>(), nv = r.template value<std::uint64_t>();
  if (n != sim.size() || nv != detail::world_vertex_count(sim))
    throw io_error(polygrain::detail::concat(name, ": holds ", n, " bodies with ", nv,
                                             " vertices, this simulation has ", sim.size(), " with ",
                                             detail::world_vertex_count(sim)));
  auto st = sim.state();  // keeps what a checkpoint does not hold (the shape of each body)
  auto& b = st.bodies;
  st.time = r.template value<S>();
  st.steps = r.template value<std::uint64_t>();
  st.initialized = r.template value<std::uint8_t>() != 0;
  bool const has_gravity = r.template value<std::uint8_t>() != 0;
  S const gx = r.template value<S>(), gy = r.template value<S>();
  st.gravity = has_gravity ? std::optional<vec2<S>>(vec2<S>(gx, gy)) : std::nullopt;
  detail::read_points(r, b.x, n);
  b.theta = r.template array<S>(n);
  detail::read_points(r, b.v, n);
  b.omega = r.template array<S>(n);
  detail::read_points(r, b.f, n);
  b.tau = r.template array<S>(n);
  b.mass = r.template array<S>(n);
  b.inertia = r.template array<S>(n);
  b.inv_mass = r.template array<S>(n);
  b.inv_inertia = r.template array<S>(n);
  st.integrator_state = r.template array<aux_type>(n);
  std::uint64_t const max_contacts = n * (n - 1) / 2 + 1;
  auto keys = r.template array<contact::pair_key>(max_contacts);
  auto histories = r.template array<history_type>(max_contacts);
  std::uint64_t const expected = r.checksum();
  if (r.template value<std::uint64_t>() != expected) throw io_error(name + ": corrupt (checksum mismatch)");
  for (auto const* column : {&b.theta, &b.omega, &b.tau, &b.mass, &b.inertia, &b.inv_mass, &b.inv_inertia})
    if (column->size() != n) throw io_error(name + ": corrupt (a body column has the wrong length)");
  if (st.integrator_state.size() != n) throw io_error(name + ": corrupt (integrator state of the wrong length)");
  try {
    st.contacts.restore(std::move(keys), std::move(histories));
  } catch (error const& e) {
    throw io_error(name + ": corrupt contact table (" + e.what() + ")");
  }
  try {
    sim.restore(std::move(st));
  } catch (error const& e) {
    throw io_error(name + ": does not fit this simulation (" + e.what() + ")");
  }
}

/// write_checkpoint into the file `path` (created or truncated). Throws io_error naming the path.
template <class Sim>
void save_checkpoint(Sim const& sim, std::string const& path) {
  std::ofstream os(path, std::ios::binary | std::ios::trunc);
  if (!os) throw io_error("save_checkpoint: cannot open '" + path + "' for writing");
  write_checkpoint(os, sim);
  os.close();
  if (!os) throw io_error("save_checkpoint: writing '" + path + "' failed");
}

/// read_checkpoint from the file `path`; errors name it ("checkpoint '<path>': ...").
template <class Sim>
void load_checkpoint(Sim& sim, std::string const& path) {
  std::ifstream is(path, std::ios::binary);
  if (!is) throw io_error("load_checkpoint: cannot open '" + path + "' (missing or unreadable)");
  read_checkpoint(is, sim, "checkpoint '" + path + "'");
}

}  // namespace polygrain::engine
