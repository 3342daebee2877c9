// SPDX-License-Identifier: MIT
// The campaign (include/polygrain/campaign/): its records keep every number's bits and reject a damaged or foreign
// file by name; its tasks are pure functions (a stored result equals the protocol's call on the same inputs); the
// thread executor on 1 and 2 threads and in 3 slices writes byte-identical stores; a store damaged the way a kill,
// a disk or a user can damage it is repaired by a rerun to the same bytes; status_of and read_results tell what is
// missing. The process-level checks (MPI ranks, SIGTERM) are tests/campaign/check_executors.sh.
#include "catch.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>

#include "polygrain/campaign/campaign.hpp"
#include "polygrain/campaign/campaign_results.hpp"
#include "polygrain/campaign/campaign_status.hpp"
#include "polygrain/campaign/result_io.hpp"
#include "polygrain/campaign/run_campaign.hpp"
#include "polygrain/geometry/sample.hpp"
#include "polygrain/geometry/voronoi_tessellation.hpp"
#include "polygrain/protocol/lab_simulation.hpp"
#include "polygrain/protocol/probe_set.hpp"

namespace pc = polygrain::campaign;
namespace protocol = polygrain::protocol;
namespace fs = std::filesystem;

namespace {

using lab = protocol::lab_simulation<double>;

protocol::protocol_parameters<double> tiny_parameters() {
  protocol::protocol_parameters<double> p;
  p.alpha4 = 20;
  p.stage_fraction = 0.25;
  p.relaxation.window = 10;
  p.relaxation.max_time = 200;
  return p;
}

pc::campaign<lab> tiny_campaign(protocol::protocol_parameters<double> prm = tiny_parameters(),
                                std::string identity = "campaign_test 5x5 seed 1") {
  auto const sample = std::make_shared<polygrain::geometry::sample<double> const>(polygrain::geometry::build_sample(
      polygrain::geometry::voronoi_tessellation<double>(5, 5, prm.material.ell, 1)));
  auto const thetas = protocol::probe_directions<double>(3);
  std::vector<pc::campaign_state<double>> states{pc::state_at<double>("iso", 160e3, 0.0, thetas, 1e3),
                                                 pc::state_at<double>("shear", 160e3, 0.4, thetas, 1e3)};
  return pc::campaign<lab>(
      identity, states, prm, [sample, prm] { return protocol::make_lab_simulation(*sample, prm); },
      [](pc::campaign_state<double> const& s, lab const& sim, protocol::preparation_report<double> const&,
         fs::path const& dir) {
        std::ofstream(dir / "contacts.txt") << s.label << " " << sim.contacts().size() << "\n";
      });
}

struct scratch_folder {
  fs::path path;
  explicit scratch_folder(std::string const& name) {
    std::random_device rd;
    path = fs::temp_directory_path() / ("polygrain-campaign-test-" + name + "-" + std::to_string(rd()));
    fs::remove_all(path);
  }
  ~scratch_folder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

/// Every regular file under root, by relative path, with its bytes.
std::map<std::string, std::string> files_of(fs::path const& root) {
  std::map<std::string, std::string> out;
  for (auto const& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file()) out[fs::relative(e.path(), root).string()] = pc::campaign_store::read_bytes(e.path());
  return out;
}

pc::campaign_options quiet(unsigned threads = 1) {
  pc::campaign_options o;
  o.threads = threads;
  o.log = nullptr;
  o.progress = nullptr;
  return o;
}

void write_file(fs::path const& f, std::string const& bytes) { std::ofstream(f, std::ios::binary) << bytes; }

}  // namespace

TEST_CASE("campaign_record keeps every number's bits and rejects damaged or foreign text by name", "[campaign]") {
  pc::campaign_record r("0123456789abcdef", "probe s 1");
  double const d = 0.1 + 1e-17, tiny = std::numeric_limits<double>::denorm_min();
  float const f = 1.0f / 3.0f;
  long double const ld = 1.0L / 3.0L;
  r.number("d", d).number("tiny", tiny).number("neg0", -0.0).number("f", f).number("ld", ld);
  r.number("nan", std::numeric_limits<double>::quiet_NaN()).number("inf", -std::numeric_limits<double>::infinity());
  r.count("n", 18446744073709551615ull).flag("yes", true).text("why", "two\nlines");
  std::string const text = r.str();
  auto const back = pc::campaign_record::parse(text, "r.record", "0123456789abcdef", "probe s 1");
  CHECK(back.number<double>("d") == d);
  CHECK(back.number<double>("tiny") == tiny);
  CHECK(std::signbit(back.number<double>("neg0")));
  CHECK(back.number<float>("f") == f);
  CHECK(back.number<long double>("ld") == ld);
  CHECK(std::isnan(back.number<double>("nan")));
  CHECK(back.number<double>("inf") == -std::numeric_limits<double>::infinity());
  CHECK(back.count("n") == 18446744073709551615ull);
  CHECK(back.flag("yes"));
  CHECK(back.text("why") == "two lines");
  CHECK_THROWS_WITH(back.number<double>("absent"), Catch::Contains("r.record") && Catch::Contains("no value 'absent'"));

  auto rejects = [&](std::string const& bytes, std::string const& why, std::string const& fp = "0123456789abcdef",
                     std::string const& task = "probe s 1") {
    CHECK_THROWS_AS(pc::campaign_record::parse(bytes, "bad.record", fp, task), polygrain::io_error);
    CHECK_THROWS_WITH(pc::campaign_record::parse(bytes, "bad.record", fp, task),
                      Catch::Contains("bad.record") && Catch::Contains(why));
  };
  std::string flipped = text;
  flipped[text.find("n 1") + 2] = '2';
  rejects(flipped, "checksum does not match");
  rejects(text.substr(0, text.size() / 2), "truncated");
  rejects(text.substr(0, text.size() - 1), "truncated");
  rejects("hello\n", "not a campaign record");
  rejects(text, "foreign", "fedcba9876543210");
  rejects(text, "answers task 'probe s 1'", "0123456789abcdef", "probe s 2");
}

TEST_CASE("a probe result round-trips through its record, and one from an older store reads its new values as unknown",
          "[campaign]") {
  protocol::probe_result<double> x;
  x.theta = 30;
  x.dsigma = protocol::stress_increment<double>::from_direction(30.0, 1e3);
  x.total = {1e-6, 2e-6, 3e-9};
  x.plastic = {1e-7, 2e-7, 0};
  x.interior_total = {0.9e-6, 1.8e-6, 1e-9};
  x.interior_plastic = {0.8e-7, 1.6e-7, -1e-10};
  x.contour_changes = 3;
  x.steps = 1234;
  pc::campaign_record r("0123456789abcdef", "probe s 1");
  pc::write_probe_result(r, x);
  auto const back =
      pc::read_probe_result<double>(pc::campaign_record::parse(r.str(), "p", "0123456789abcdef", "probe s 1"));
  CHECK(back.interior_total.de == x.interior_total.de);
  CHECK(back.interior_plastic.d12 == x.interior_plastic.d12);
  CHECK(back.contour_changes == 3);
  CHECK(back.steps == 1234);
  // The same record without the values added later (a store written before them) is read, with them unknown.
  std::string old;
  std::istringstream lines(r.str());
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("interior_", 0) != 0 && line.rfind("contour_changes", 0) != 0 && line.rfind("checksum", 0) != 0)
      old += line + "\n";
  pc::campaign_record o("0123456789abcdef", "probe s 1");
  std::istringstream keep(old);
  std::string line;
  for (int k = 0; k < 3; ++k) std::getline(keep, line);  // magic, campaign, task
  while (std::getline(keep, line)) {
    auto const sp = line.find(' ');
    o.text(line.substr(0, sp), line.substr(sp + 1));
  }
  auto const older =
      pc::read_probe_result<double>(pc::campaign_record::parse(o.str(), "o", "0123456789abcdef", "probe s 1"));
  CHECK(older.total.de == x.total.de);
  CHECK(std::isnan(older.interior_total.de));
  CHECK(std::isnan(older.interior_plastic.dgamma));
  CHECK(older.contour_changes == protocol::probe_result<double>::unknown_count);
}

TEST_CASE("task_slice parses K/N and splits the task list into disjoint, complete slices", "[campaign]") {
  auto const s = pc::task_slice::parse("2/3");
  CHECK(s.number == 2);
  CHECK(s.count == 3);
  for (std::size_t k = 0; k < 30; ++k) {
    int owners = 0;
    for (std::size_t n = 1; n <= 3; ++n) owners += pc::task_slice{n, 3}.contains(k);
    CHECK(owners == 1);
  }
  CHECK_THROWS_WITH((pc::task_slice{0, 3}.validate()), Catch::Contains("0/3"));
  CHECK_FALSE((pc::task_slice{1, 0}.contains(5)));
  for (char const* bad : {"0/3", "4/3", "1/0", "3", "/3", "1/", "a/b", "-1/3", "1/3x", "99999999999/99999999999"})
    CHECK_THROWS_WITH(pc::task_slice::parse(bad), Catch::Contains(std::string("'") + bad + "'"));
}

TEST_CASE("campaign refuses bad states and definitions with the name of what is wrong", "[campaign]") {
  CHECK_THROWS_WITH(pc::state_at<double>("a b", 1e5, 0.1), Catch::Contains("'a b'") && Catch::Contains("letters"));
  CHECK_THROWS_WITH(pc::state_at<double>("x", 1e5, 1.5), Catch::Contains("|q| <= p"));
  CHECK_THROWS_WITH(pc::state_at<double>("x", 1e5, 0.1, {0.0, 90.0}, 0.0), Catch::Contains("magnitude"));
  auto const prm = tiny_parameters();
  auto make = [] { return protocol::make_lab_simulation(polygrain::geometry::sample<double>{}, tiny_parameters()); };
  std::vector<pc::campaign_state<double>> twice{pc::state_at<double>("x", 1e5, 0.0), pc::state_at<double>("x", 1e5, 0.2)};
  CHECK_THROWS_WITH(pc::campaign<lab>("id", twice, prm, make), Catch::Contains("'x' is used twice"));
  CHECK_THROWS_WITH(pc::campaign<lab>("", {}, prm, make), Catch::Contains("identity is empty"));
  CHECK_THROWS_WITH(pc::campaign<lab>("id", {}, prm, nullptr), Catch::Contains("no laboratory factory"));
}

TEST_CASE("campaign tasks are the protocol's calls; executors and slices write byte-identical stores", "[campaign]") {
  auto const c = tiny_campaign();
  REQUIRE(c.tasks().size() == 2 + 6);
  scratch_folder a("threads1"), b("threads2"), s("slices");
  pc::campaign_store store_a(a.path, nullptr), store_b(b.path, nullptr), store_s(s.path, nullptr);
  auto const sum = pc::run_campaign(c, store_a, quiet(1));
  CHECK(sum.tasks == 8);
  CHECK(sum.prepared == 2);
  CHECK(sum.probed == 6);  // both states relax
  CHECK(sum.rejected == 0);
  pc::run_campaign(c, store_b, quiet(2));
  for (std::size_t k = 1; k <= 3; ++k) {
    auto o = quiet(1);
    o.slice = {k, 3};
    pc::run_campaign(c, store_s, o);
  }
  auto const reference = files_of(a.path);
  CHECK(reference.count("iso/reference.ckpt") == 1);
  CHECK(reference.at("shear/contacts.txt").rfind("shear ", 0) == 0);  // the recorder's file
  CHECK(files_of(b.path) == reference);
  CHECK(files_of(s.path) == reference);

  // A second run finds everything done and changes nothing.
  auto const again = pc::run_campaign(c, store_a, quiet(2));
  CHECK(again.already_done + again.not_probed == 8);
  CHECK(again.prepared + again.probed == 0);
  CHECK(files_of(a.path) == reference);

  // The stored results are the protocol's functions of the same inputs, bit for bit.
  auto const results = pc::read_results(c, store_a);
  auto const prm = tiny_parameters();
  auto const sample = polygrain::geometry::build_sample(polygrain::geometry::voronoi_tessellation<double>(5, 5, prm.material.ell, 1));
  for (std::size_t k = 0; k < 2; ++k) {
    auto const& st = c.states()[k];
    auto sim = protocol::make_lab_simulation(sample, prm);
    auto const rep = protocol::prepare_state(sim, st.p, st.q, prm);
    CHECK(rep.steps == results.states[k].preparation.steps);
    CHECK(rep.relaxation.strain_drift == results.states[k].preparation.relaxation.strain_drift);
    if (!rep.relaxation.converged) continue;
    std::istringstream ck(pc::campaign_store::read_bytes(results.states[k].folder / "reference.ckpt"));
    auto reference_lab = protocol::make_lab_simulation(sample, prm);
    reference_lab.load(ck);
    REQUIRE(results.states[k].probes.size() == 3);
    for (std::size_t d = 0; d < 3; ++d) {
      auto const direct = protocol::bardet_probe(reference_lab, st.reference, st.directions[d], st.magnitude, prm);
      auto const& stored = results.states[k].probes[d];
      CHECK(stored.loaded == direct.loaded);
      CHECK(stored.unloaded == direct.unloaded);
      CHECK(stored.steps == direct.steps);
      CHECK(stored.dsigma.dq == direct.dsigma.dq);
      CHECK(stored.loaded_relaxation.time == direct.loaded_relaxation.time);
    }
  }
}

TEST_CASE("a damaged store is repaired by a rerun: missing, corrupt, foreign and scratch files", "[campaign]") {
  auto const c = tiny_campaign();
  scratch_folder a("reference"), d("damaged");
  pc::campaign_store store_a(a.path, nullptr);
  pc::run_campaign(c, store_a, quiet(2));
  auto const reference = files_of(a.path);
  fs::copy(a.path, d.path, fs::copy_options::recursive);
  // What a kill leaves (tasks in flight never written, a private scratch file), what a disk or an edit leaves (a
  // changed byte, a cut file), and a file of another task copied over this one.
  fs::remove(d.path / "iso/probe-000.record");
  write_file(d.path / "iso/probe-001.record.tmp12345", "half a record");
  std::string rec = pc::campaign_store::read_bytes(d.path / "iso/probe-002.record");
  rec[rec.size() / 2] ^= 1;
  write_file(d.path / "iso/probe-002.record", rec);
  fs::copy_file(d.path / "iso/probe-001.record", d.path / "shear/probe-000.record", fs::copy_options::overwrite_existing);

  pc::campaign_store store_d(d.path, nullptr);
  auto const status = pc::status_of(c, store_d);  // reads only
  CHECK_FALSE(status.complete());
  CHECK(status.missing == std::vector<std::string>{"probe iso 0", "probe iso 2", "probe shear 0"});
  CHECK(status.unusable == 2);
  CHECK(fs::exists(d.path / "iso/probe-002.record"));
  CHECK_THROWS_WITH(pc::read_results(c, store_d), Catch::Contains("iso/probe-000.record") && Catch::Contains("missing"));

  auto const sum = pc::run_campaign(c, store_d, quiet(1));
  CHECK(sum.probed == 3);
  CHECK(sum.rejected == 2);
  CHECK(fs::exists(d.path / "iso/probe-002.record.rejected"));
  CHECK(fs::exists(d.path / "shear/probe-000.record.rejected"));
  CHECK(pc::status_of(c, store_d).complete());
  auto without_aside = [](fs::path const& root) {
    auto f = files_of(root);
    for (auto it = f.begin(); it != f.end();)
      it = it->first.find(".rejected") != std::string::npos || it->first.find(".tmp") != std::string::npos ? f.erase(it)
                                                                                                          : std::next(it);
    return f;
  };
  CHECK(without_aside(d.path) == reference);

  // A corrupt checkpoint, found by the run that needs it (a probe of its state is missing), takes its state folder
  // aside; the same run prepares the state again and runs its probes, to the same bytes.
  std::string ck = pc::campaign_store::read_bytes(d.path / "shear/reference.ckpt");
  ck[ck.size() / 3] ^= 4;
  write_file(d.path / "shear/reference.ckpt", ck);
  fs::remove(d.path / "shear/probe-001.record");
  pc::campaign_store store_e(d.path, nullptr);
  auto const again = pc::run_campaign(c, store_e, quiet(2));
  CHECK(again.rejected == 1);
  CHECK(again.prepared == 1);
  CHECK(again.probed == 3);
  CHECK(files_of(d.path / "shear") == files_of(a.path / "shear"));

  // A folder in the way of a preparation without a usable record (here: its record deleted) goes aside whole.
  fs::remove(d.path / "iso/preparation.record");
  pc::campaign_store store_g(d.path, nullptr);
  auto const third = pc::run_campaign(c, store_g, quiet(2));
  CHECK(third.prepared == 1);
  CHECK(third.probed == 3);
  CHECK(without_aside(d.path) == reference);

  // Another campaign (other parameters, same labels) finds every file foreign and never uses it.
  auto prm = tiny_parameters();
  prm.alpha4 = 25;
  auto const other = tiny_campaign(prm);
  pc::campaign_store store_f(d.path, nullptr);
  auto const st3 = pc::status_of(other, store_f);
  CHECK(st3.done == 0);
  CHECK(st3.missing.size() == 8);
  CHECK(st3.unusable == 2);  // the two preparation records; the probes are missing with their states
}

TEST_CASE("a preparation that fails with a numerical_error is recorded, and its probes are not applicable",
          "[campaign]") {
  auto const prm = tiny_parameters();
  auto const sample = std::make_shared<polygrain::geometry::sample<double> const>(polygrain::geometry::build_sample(
      polygrain::geometry::voronoi_tessellation<double>(5, 5, prm.material.ell, 1)));
  // 1 nPa: below what double resolves at this kn (prepare_state refuses it with a numerical_error).
  std::vector<pc::campaign_state<double>> states{
      pc::state_at<double>("unresolvable", 1e-9, 0.0, protocol::probe_directions<double>(3), 1e-12)};
  pc::campaign<lab> c("campaign_test failed preparation", states, prm,
                      [sample, prm] { return protocol::make_lab_simulation(*sample, prm); });
  scratch_folder a("failed");
  pc::campaign_store store(a.path, nullptr);
  auto const sum = pc::run_campaign(c, store, quiet(1));
  CHECK(sum.prepared == 1);
  CHECK(sum.not_probed == 3);
  auto const st = pc::status_of(c, store);
  CHECK(st.complete());
  CHECK(st.not_applicable == 3);
  auto const results = pc::read_results(c, store);
  CHECK_THAT(results.states[0].failure, Catch::Contains("prepare_state"));
  CHECK_FALSE(results.states[0].relaxed());
  auto const rerun = pc::run_campaign(c, store, quiet(1));  // recorded: never retried
  CHECK(rerun.prepared == 0);
}

TEST_CASE("a state that does not relax is prepared, and its probes are not applicable", "[campaign]") {
  auto prm = tiny_parameters();
  prm.relaxation.max_time = prm.relaxation.window;  // one window: the criteria cannot hold yet
  prm.relaxation.unbalanced_force = 1e-30;
  auto const c = tiny_campaign(prm, "campaign_test unrelaxed");
  scratch_folder a("unrelaxed");
  pc::campaign_store store(a.path, nullptr);
  auto const sum = pc::run_campaign(c, store, quiet(2));
  CHECK(sum.prepared == 2);
  CHECK(sum.probed == 0);
  CHECK(sum.not_probed == 6);
  auto const st = pc::status_of(c, store);
  CHECK(st.complete());
  CHECK(st.not_applicable == 6);
  auto const results = pc::read_results(c, store);
  CHECK_FALSE(results.states[0].relaxed());
  CHECK(results.states[0].probes.empty());
}

TEST_CASE("a packed prepared state round-trips and a cut one is refused by name", "[campaign]") {
  pc::prepared_state<double> st;
  st.report.p = 1.5e5;
  st.report.steps = 1234;
  st.report.relaxation.converged = true;
  st.checkpoint = std::string("\0\1binary\n\n12\n", 14);
  st.files = {{"a.csv", "x,y\n1,2\n"}, {"empty", ""}};
  auto const bytes = pc::pack_prepared_state(st, "00000000000000aa", "prepare s");
  auto const back = pc::unpack_prepared_state<double>(bytes, "message", "00000000000000aa", "prepare s");
  CHECK(back.report.p == st.report.p);
  CHECK(back.report.steps == 1234);
  CHECK(back.relaxed());
  CHECK(back.checkpoint == st.checkpoint);
  CHECK(back.files == st.files);
  CHECK_THROWS_WITH(pc::unpack_prepared_state<double>(bytes.substr(0, bytes.size() - 3), "message", "00000000000000aa", "prepare s"),
                    Catch::Contains("message"));
  CHECK_THROWS_WITH(pc::unpack_prepared_state<double>(bytes, "message", "00000000000000bb", "prepare s"),
                    Catch::Contains("foreign"));
}
