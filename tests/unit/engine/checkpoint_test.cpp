// SPDX-License-Identifier: MIT
// engine/checkpoint.hpp and simulation::state()/restore(): a run continues bitwise identically from a checkpoint
// or a restored state; bad checkpoints are refused with errors naming the file and, for another law, integrator
// or scalar type, both sets of type names; format version 1 (before the type names) is still read.
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "catch.hpp"
#include "support/busy_packing.hpp"
#include "polygrain/contact/paper_law.hpp"
#include "polygrain/engine/checkpoint.hpp"
#include "polygrain/engine/simulation.hpp"
#include "polygrain/engine/state_hash.hpp"
#include "polygrain/integrate/gear.hpp"
#include "polygrain/integrate/velocity_verlet.hpp"

namespace contact = polygrain::contact;
namespace engine = polygrain::engine;
namespace integrate = polygrain::integrate;
using Catch::Matchers::Contains;
using polygrain_test::busy_packing;
using polygrain_test::unit_paper_law;

namespace {

constexpr double dt_packing = 0.0015;  // stable for gear5 with the paper's damping (simulation_test.cpp)

template <class S>
using paper_sim = polygrain::simulation<contact::paper_law<S>, integrate::gear5<S>>;

// The paper's law under another name: the same history layout (same sizes), so only the type name tells them apart.
struct relabelled_paper_law : contact::paper_law<double> {
  explicit relabelled_paper_law(contact::paper_law<double> const& law) : contact::paper_law<double>(law) {}
};

// A law whose type name is about 90 000 characters long (an integer sequence of 15 000 values in its name).
template <class Tag>
struct tagged_law : contact::paper_law<double> {
  explicit tagged_law(contact::paper_law<double> const& law) : contact::paper_law<double>(law) {}
};
using long_named_law = tagged_law<std::make_integer_sequence<int, 15000>>;

std::uint64_t fnv1a(std::string const& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

// The same checkpoint in format version 1, as polygrain 0.1.0 wrote it: no type names, then a new checksum.
std::string as_version_1(std::string const& v2) {
  std::size_t pos = 8;  // after the magic
  std::string out = v2.substr(0, pos);
  std::uint32_t const one = 1;
  out.append(reinterpret_cast<char const*>(&one), 4);
  pos += 4;
  out.append(v2, pos, 12);  // the three sizes
  pos += 12;
  for (int k = 0; k < 3; ++k) {  // skip the three names: u64 length + chars
    std::uint64_t len = 0;
    std::memcpy(&len, v2.data() + pos, 8);
    pos += 8 + len;
  }
  out.append(v2, pos, v2.size() - 8 - pos);
  std::uint64_t const sum = fnv1a(out);
  out.append(reinterpret_cast<char const*>(&sum), 8);
  return out;
}

}  // namespace

TEST_CASE("checkpoint: a run continues bitwise identically after a checkpoint", "[engine][checkpoint]") {
  auto const scene = busy_packing<double>(5);
  paper_sim<double> reference(scene, unit_paper_law<double>());
  reference.run(dt_packing, 120);
  std::stringstream saved;
  reference.save(saved);
  reference.run(dt_packing, 120);

  paper_sim<double> resumed(scene, unit_paper_law<double>());
  resumed.load(saved);
  CHECK(resumed.step_count() == 120);
  resumed.run(dt_packing, 120);
  CHECK(engine::state_hash(resumed.bodies()) == engine::state_hash(reference.bodies()));
  CHECK(resumed.time() == reference.time());
  CHECK(resumed.contact_table().keys() == reference.contact_table().keys());

  // Through a file, too.
  std::string const path = "polygrain_checkpoint_test.bin";
  engine::save_checkpoint(reference, path);
  paper_sim<double> from_file(scene, unit_paper_law<double>());
  engine::load_checkpoint(from_file, path);
  CHECK(engine::state_hash(from_file.bodies()) == engine::state_hash(reference.bodies()));
  std::remove(path.c_str());
}

TEST_CASE("checkpoint: state() and restore() continue a run bitwise identically", "[engine][checkpoint]") {
  auto const scene = busy_packing<double>(5);
  paper_sim<double> sim(scene, unit_paper_law<double>());
  sim.run(dt_packing, 80);
  auto const saved = sim.state();
  sim.run(dt_packing, 80);
  auto const hash = engine::state_hash(sim.bodies());
  auto const keys = sim.contact_table().keys();

  paper_sim<double> other(scene, unit_paper_law<double>());
  other.restore(saved);
  CHECK(other.step_count() == 80);
  other.run(dt_packing, 80);
  CHECK(engine::state_hash(other.bodies()) == hash);
  CHECK(other.contact_table().keys() == keys);

  // A state that does not fit: refused by name, the simulation unchanged.
  paper_sim<double> small(busy_packing<double>(5, 4), unit_paper_law<double>());
  auto const before = engine::state_hash(small.bodies());
  REQUIRE_THROWS_WITH(small.restore(saved), Contains("simulation::restore: the state has 100 bodies, this simulation 16"));
  auto bad = saved;
  bad.integrator_state.pop_back();
  REQUIRE_THROWS_WITH(other.restore(bad), Contains("the integrator state has 99 entries for 100 bodies"));
  bad = saved;
  bad.bodies.shape[3] = 7;
  REQUIRE_THROWS_WITH(other.restore(bad), Contains("body 3 has shape 7 in the state, 3 here"));
  CHECK(engine::state_hash(small.bodies()) == before);
}

TEST_CASE("checkpoint: bad checkpoints give clear errors and leave the simulation unchanged", "[engine][checkpoint]") {
  auto const scene = busy_packing<double>(5);
  paper_sim<double> sim(scene, unit_paper_law<double>());
  sim.run(dt_packing, 20);
  std::stringstream good;
  sim.save(good);
  std::string const bytes = good.str();
  paper_sim<double> target(scene, unit_paper_law<double>());
  auto const before = engine::state_hash(target.bodies());
  auto load = [&](std::string const& data) {
    std::istringstream is(data);
    target.load(is, "test checkpoint");
  };
  REQUIRE_THROWS_WITH(load(bytes.substr(0, bytes.size() / 2)), Contains("test checkpoint: truncated"));
  std::string corrupt = bytes;
  corrupt[bytes.size() / 2] ^= 0x40;
  REQUIRE_THROWS_WITH(load(corrupt), Contains("corrupt"));
  std::string foreign = bytes;
  foreign[0] = 'X';
  REQUIRE_THROWS_WITH(load(foreign), Contains("not a polygrain checkpoint"));
  std::string version = bytes;
  version[8] = 99;
  REQUIRE_THROWS_WITH(load(version), Contains("format version 99, this build reads versions 1 to 3"));
  CHECK(engine::state_hash(target.bodies()) == before);
  REQUIRE_THROWS_WITH(engine::load_checkpoint(target, "/nonexistent/dir/ckpt.bin"), Contains("cannot open"));

  // Another scene.
  paper_sim<double> small(busy_packing<double>(5, 4), unit_paper_law<double>());
  std::stringstream of_small;
  small.save(of_small);
  REQUIRE_THROWS_WITH(load(of_small.str()), Contains("holds 16 bodies with"));
  CHECK(engine::state_hash(target.bodies()) == before);
}

TEST_CASE("checkpoint: another scalar type, law or integrator is named, the writer's and the reader's",
          "[engine][checkpoint]") {
  paper_sim<double> target(busy_packing<double>(5), unit_paper_law<double>());
  auto load = [&](auto const& writer) {
    std::stringstream ss;
    writer.save(ss);
    target.load(ss, "test checkpoint");
  };
  using floats = polygrain::simulation<contact::paper_law<float>, integrate::gear5<float>>;
  REQUIRE_THROWS_WITH(load(floats(busy_packing<float>(5), unit_paper_law<float>())),
                      Contains("test checkpoint: written by a simulation of scalar float, law ") &&
                          Contains("; this simulation has scalar double, law "));
  // Same sizes, another law: only the names tell, and they do.
  using relabelled = polygrain::simulation<relabelled_paper_law, integrate::gear5<double>>;
  REQUIRE_THROWS_WITH(load(relabelled(busy_packing<double>(5), relabelled_paper_law(unit_paper_law<double>()))),
                      Contains("relabelled_paper_law") && Contains("law polygrain::contact::composite_law<"));
  using verlet = polygrain::simulation<contact::paper_law<double>, integrate::velocity_verlet<double>>;
  REQUIRE_THROWS_WITH(load(verlet(busy_packing<double>(5), unit_paper_law<double>())),
                      Contains("integrator polygrain::integrate::velocity_verlet<double") &&
                          Contains("integrator polygrain::integrate::gear<5"));
}

TEST_CASE("checkpoint: format version 1 is still read, and a mismatch in it reported by sizes",
          "[engine][checkpoint]") {
  auto const scene = busy_packing<double>(5);
  paper_sim<double> sim(scene, unit_paper_law<double>());
  sim.run(dt_packing, 50);
  std::stringstream ss;
  sim.save(ss);
  std::istringstream v1(as_version_1(ss.str()));
  paper_sim<double> resumed(scene, unit_paper_law<double>());
  resumed.load(v1, "v1 checkpoint");
  CHECK(engine::state_hash(resumed.bodies()) == engine::state_hash(sim.bodies()));
  sim.run(dt_packing, 30);
  resumed.run(dt_packing, 30);
  CHECK(engine::state_hash(resumed.bodies()) == engine::state_hash(sim.bodies()));

  using floats = polygrain::simulation<contact::paper_law<float>, integrate::gear5<float>>;
  floats f(busy_packing<float>(5), unit_paper_law<float>());
  std::stringstream fs;
  f.save(fs);
  std::istringstream f1(as_version_1(fs.str()));
  REQUIRE_THROWS_WITH(resumed.load(f1, "v1 checkpoint"),
                      Contains("an unnamed writer (format version 1) with scalar/history/integrator sizes 4/4/") &&
                          Contains("this simulation has scalar double"));
}

TEST_CASE("checkpoint: a type's name spells its defaulted template arguments, in every translation unit",
          "[engine][checkpoint]") {
  // With __PRETTY_FUNCTION__, GCC named velocity_verlet<double> "velocity_verlet<double>" in one TU and
  // "velocity_verlet<double, polygrain::integrate::force_dependence::positions>" in another (the one that had named
  // it through make_lab_simulation's default argument): a checkpoint written by one program could not be read by
  // another built from the same sources. The demangled typeid name spells every argument.
  auto const tag = engine::detail::type_tag<integrate::velocity_verlet<double>>();
  CHECK(tag == engine::detail::type_tag<integrate::velocity_verlet<double, integrate::force_dependence::positions>>());
  CHECK_THAT(tag, Contains("velocity_verlet<double, ") && Contains("force_dependence"));
}

TEST_CASE("checkpoint: format version 2 is read with its names unchecked (GCC spelled them two ways)",
          "[engine][checkpoint]") {
  auto const scene = busy_packing<double>(5);
  paper_sim<double> sim(scene, unit_paper_law<double>());
  sim.run(dt_packing, 20);
  std::stringstream ss;
  sim.save(ss);
  std::string v2 = ss.str();
  v2[8] = 2;
  std::size_t const name = 8 + 4 + 12 + 8;  // the first character of the scalar type's name
  v2[name] = v2[name] == 'x' ? 'y' : 'x';   // another spelling
  v2.resize(v2.size() - 8);
  std::uint64_t const sum = fnv1a(v2);
  v2.append(reinterpret_cast<char const*>(&sum), 8);
  std::istringstream in(v2);
  paper_sim<double> resumed(scene, unit_paper_law<double>());
  resumed.load(in, "v2 checkpoint");
  CHECK(engine::state_hash(resumed.bodies()) == engine::state_hash(sim.bodies()));
}

TEST_CASE("checkpoint: a type name too long to read back is refused when writing", "[engine][checkpoint]") {
  polygrain::simulation<long_named_law, integrate::gear5<double>> sim(busy_packing<double>(5, 4),
                                                                      long_named_law(unit_paper_law<double>()));
  std::stringstream ss;
  REQUIRE_THROWS_WITH(sim.save(ss), Contains("write_checkpoint: a type name of ") && Contains("(at most 65536)"));
}

TEST_CASE("checkpoint: the bytes of an empty state type are written as zeros, not as whatever memory held",
          "[engine][checkpoint]") {
  // Two runs of one program wrote different checkpoints of one state: the 1 byte of each empty per-body state
  // (an integrator without history) was uninitialised memory.
  struct nothing {};
  std::vector<nothing> v(5);
  std::memset(static_cast<void*>(v.data()), 0xAB, v.size());  // what the memory might hold
  std::ostringstream os;
  engine::detail::binary_writer w(os);
  w.array(v);
  std::string const bytes = os.str();
  REQUIRE(bytes.size() == 8 + 5);
  CHECK(bytes.substr(8) == std::string(5, '\0'));
}
