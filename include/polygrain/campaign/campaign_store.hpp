// SPDX-License-Identifier: MIT
// campaign_store: the folder a campaign's results live in, one file per task (docs/campaigns.md "The store"):
//   <root>/<state label>/reference.ckpt        the prepared laboratory (Sim::save)
//   <root>/<state label>/preparation.record    its preparation_report, with the checkpoint's size and checksum
//   <root>/<state label>/<recorder's files>    what the campaign's recorder wrote of the prepared laboratory
//   <root>/<state label>/probe-<d>.record      one probe result per direction
// Every file appears complete or not at all: a state's folder is written privately and renamed into place, a probe
// record is written to a private name and renamed. A killed run therefore leaves at most some private scratch
// names behind (*.tmp<digits>, ignored; safe to delete when no run is active) and loses only the tasks in flight. Several processes (task slices,
// ctest -j) may share a store: a task done twice gives the same bytes; of a state folder the first copy stays, of a
// probe record the last.
#pragma once

#include <cinttypes>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <system_error>

#include "polygrain/campaign/campaign_record.hpp"
#include "polygrain/campaign/prepared_state.hpp"
#include "polygrain/campaign/result_io.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/detail/fnv1a.hpp"

namespace polygrain::campaign {

class campaign_store {
 public:
  /// Creates `root` if needed. Rejections are reported on `log` (nullptr: silently).
  explicit campaign_store(std::filesystem::path root, std::FILE* log = stderr) : m_root(std::move(root)), m_log(log) {
    std::error_code ec;
    std::filesystem::create_directories(m_root, ec);
    if (ec || !std::filesystem::is_directory(m_root))
      throw io_error("campaign store: cannot create the folder '" + m_root.string() + "': " + ec.message());
  }

  std::filesystem::path const& root() const noexcept { return m_root; }
  std::filesystem::path path(std::string const& relative) const { return m_root / relative; }

  /// The record at `relative` if it is there, whole, and answers `task` of `fingerprint`. A file that is not (truncated,
  /// corrupt, foreign) is moved aside to <name>.rejected, reported by name on the log, and counted: the task is then
  /// missing and runs again.
  std::optional<campaign_record> find(std::string const& relative, std::string const& fingerprint,
                                      std::string const& task) {
    auto const file = path(relative);
    if (!std::filesystem::exists(file)) return std::nullopt;
    try {
      return campaign_record::parse(read_bytes(file), file.string(), fingerprint, task);
    } catch (io_error const& e) {
      reject(file, e.what());
      return std::nullopt;
    }
  }

  /// The preparation record of the state `label`, as find(); but a folder whose record is missing or unusable is moved
  /// aside whole (<label>.rejected), since its checkpoint and probes cannot be trusted without it.
  std::optional<campaign_record> find_preparation(std::string const& label, std::string const& fingerprint,
                                                  std::string const& task) {
    auto const dir = path(label), file = dir / "preparation.record";
    if (!std::filesystem::exists(dir)) return std::nullopt;
    if (!std::filesystem::exists(file)) {
      reject(dir, "the folder holds no preparation.record (left by an interrupted or foreign run)");
      return std::nullopt;
    }
    try {
      return campaign_record::parse(read_bytes(file), file.string(), fingerprint, task);
    } catch (io_error const& e) {
      reject(dir, e.what());
      return std::nullopt;
    }
  }

  /// What find() would find, without moving anything (the read-only check of status_of).
  enum class file_state { good, missing, unusable };
  file_state inspect(std::string const& relative, std::string const& fingerprint, std::string const& task) const {
    auto const file = path(relative);
    if (!std::filesystem::exists(file)) return file_state::missing;
    try {
      campaign_record::parse(read_bytes(file), file.string(), fingerprint, task);
      return file_state::good;
    } catch (io_error const&) {
      return file_state::unusable;
    }
  }

  /// The record at `relative`, or io_error naming the file and why it cannot be used (what the analysis calls:
  /// a missing result is an error there, not a task to run).
  campaign_record get(std::string const& relative, std::string const& fingerprint, std::string const& task) const {
    auto const file = path(relative);
    if (!std::filesystem::exists(file))
      throw io_error("campaign store: '" + file.string() + "' is missing (task '" + task + "' has not run: run the campaign)");
    return campaign_record::parse(read_bytes(file), file.string(), fingerprint, task);
  }

  /// Writes `record` to `relative` atomically (a private name, then a rename).
  void put(std::string const& relative, campaign_record const& record) const {
    auto const file = path(relative);
    std::filesystem::create_directories(file.parent_path());
    auto const tmp = file.string() + ".tmp" + unique_suffix();
    write_bytes(tmp, record.str());
    std::error_code ec;
    std::filesystem::rename(tmp, file, ec);
    if (ec) {
      std::filesystem::remove(tmp, ec);
      throw io_error("campaign store: cannot rename a record into place as '" + file.string() + "'");
    }
  }

  /// A prepared state as the folder `label` (see the layout above), written privately and renamed into place. If the
  /// folder appeared meanwhile with a good record of the same task (another process finished it first), it is kept
  /// and this copy dropped; a folder in the way without one is moved aside and this copy put in its place.
  template <class S>
  void put_state(std::string const& label, prepared_state<S> const& st, campaign_record record) {
    namespace fs = std::filesystem;
    fs::path const dir = path(label), tmp = dir.string() + ".tmp" + unique_suffix();
    fs::create_directories(tmp);
    write_bytes(tmp / "reference.ckpt", st.checkpoint);
    for (auto const& f : st.files) {
      if (f.first.empty() || f.first.find('/') != std::string::npos || f.first == "reference.ckpt" ||
          f.first == "preparation.record" || f.first.rfind("probe-", 0) == 0)
        throw invalid_argument("campaign store: the recorder's file name '" + f.first + "' is not allowed");
      write_bytes(tmp / f.first, f.second);
    }
    write_preparation_report(record, st.report);
    record.count("checkpoint.bytes", st.checkpoint.size())
        .text("checkpoint.checksum", checksum_of(st.checkpoint))
        .text("failure", st.failure.empty() ? "-" : st.failure);
    write_bytes(tmp / "preparation.record", record.str());
    std::error_code ec, ignored;
    fs::rename(tmp, dir, ec);
    if (!ec) return;
    if (inspect(label + "/preparation.record", record.fingerprint(), record.task()) == file_state::good) {
      fs::remove_all(tmp, ignored);
      return;
    }
    reject(dir, "in the way of a new preparation of '" + record.task() + "' (no usable preparation.record)");
    fs::rename(tmp, dir, ec);
    if (ec) {
      fs::remove_all(tmp, ignored);
      throw io_error("campaign store: cannot rename a prepared state into place as '" + dir.string() + "': " + ec.message());
    }
  }

  /// The checkpoint bytes of the state `label`, checked against the size and checksum its preparation record holds;
  /// io_error naming the file otherwise.
  std::string checkpoint(std::string const& label, campaign_record const& preparation) const {
    auto const file = path(label) / "reference.ckpt";
    if (!std::filesystem::exists(file)) throw io_error("campaign store: '" + file.string() + "' is missing");
    std::string bytes = read_bytes(file);
    if (bytes.size() != preparation.count("checkpoint.bytes") || checksum_of(bytes) != preparation.text("checkpoint.checksum"))
      throw io_error("campaign store: '" + file.string() + "' does not match the size and checksum in its "
                     "preparation.record (corrupt or replaced)");
    return bytes;
  }

  /// Moves the state folder `label` aside (<label>.rejected-<n>), reporting why: its preparation record or checkpoint
  /// cannot be used, and every probe in it depends on them.
  void reject_state(std::string const& label, std::string const& why) { reject(path(label), why); }

  /// Files moved aside by find() and reject_state() through this object.
  std::size_t rejected() const noexcept { return m_rejected; }

  static std::string checksum_of(std::string const& bytes) {
    polygrain::detail::fnv1a h;
    h.text(bytes);
    char buf[20];
    std::snprintf(buf, sizeof buf, "%016" PRIx64, h.h);
    return buf;
  }

  static std::string read_bytes(std::filesystem::path const& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw io_error("campaign store: cannot read '" + file.string() + "'");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }

 private:
  static std::string unique_suffix() {
    std::random_device rd;
    return std::to_string(rd()) + std::to_string(rd());
  }
  static void write_bytes(std::filesystem::path const& file, std::string const& bytes) {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), std::streamsize(bytes.size()));
    out.close();
    if (!out) throw io_error("campaign store: cannot write '" + file.string() + "'");
  }
  void reject(std::filesystem::path const& what, std::string const& why) {
    std::lock_guard<std::mutex> lock(m_mutex);
    auto aside = what.string() + ".rejected";
    std::error_code ec;
    for (int n = 1; std::filesystem::exists(aside); ++n) aside = what.string() + ".rejected-" + std::to_string(n);
    std::filesystem::rename(what, aside, ec);
    ++m_rejected;
    if (m_log != nullptr)
      std::fprintf(m_log, "campaign store: rejected '%s': %s; moved to '%s', the task runs again\n", what.string().c_str(),
                   why.c_str(), aside.c_str());
  }

  std::filesystem::path m_root;
  std::FILE* m_log;
  std::mutex m_mutex;
  std::size_t m_rejected = 0;
};

}  // namespace polygrain::campaign
