// SPDX-License-Identifier: MIT
// campaign_record: the text format of everything a campaign store keeps besides checkpoints (a probe's result, a
// state's preparation): named values, numbers written exactly (C99 hexadecimal floating point), the campaign
// fingerprint and the task it answers, and a checksum over all of it. A truncated, edited or foreign file is told
// apart from a good one by name, never read as numbers (docs/campaigns.md "The store").
#pragma once

#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>

#include "polygrain/core/error.hpp"
#include "polygrain/detail/fnv1a.hpp"

namespace polygrain::campaign {

class campaign_record {
 public:
  static constexpr char const* magic = "polygrain campaign record 1";

  /// A record answering task `task` of the campaign (or state) whose fingerprint is `fingerprint`.
  campaign_record(std::string fingerprint, std::string task) : m_fingerprint(std::move(fingerprint)), m_task(std::move(task)) {}

  /// Exact for float, double and long double: written as a long double in hexadecimal (%La), read with strtold.
  template <class S>
  campaign_record& number(std::string const& key, S value) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%La", static_cast<long double>(value));
    return put(key, buf);
  }
  campaign_record& count(std::string const& key, std::uint64_t value) { return put(key, std::to_string(value)); }
  campaign_record& flag(std::string const& key, bool value) { return put(key, value ? "1" : "0"); }
  /// Text on one line (a newline becomes a space).
  campaign_record& text(std::string const& key, std::string value) {
    for (char& c : value)
      if (c == '\n' || c == '\r') c = ' ';
    return put(key, value);
  }

  template <class S>
  S number(std::string const& key) const {
    auto const& v = value(key);
    char* end = nullptr;
    long double const x = std::strtold(v.c_str(), &end);
    if (end == v.c_str() || *end != '\0') fail("'" + key + "' is not a number: '" + v + "'");
    return static_cast<S>(x);
  }
  std::uint64_t count(std::string const& key) const {
    auto const& v = value(key);
    if (v.empty() || v.find_first_not_of("0123456789") != std::string::npos) fail("'" + key + "' is not a count: '" + v + "'");
    return std::strtoull(v.c_str(), nullptr, 10);
  }
  bool flag(std::string const& key) const {
    auto const& v = value(key);
    if (v != "0" && v != "1") fail("'" + key + "' is not 0 or 1: '" + v + "'");
    return v == "1";
  }
  std::string const& text(std::string const& key) const { return value(key); }
  /// Whether the record holds `key` (a value added in a later version is read only where present).
  bool has(std::string const& key) const { return m_values.count(key) != 0; }

  std::string const& fingerprint() const noexcept { return m_fingerprint; }
  std::string const& task() const noexcept { return m_task; }

  /// The file's bytes: magic, fingerprint, task, the values in key order, and "checksum <FNV-1a of all before>".
  std::string str() const {
    std::string s = std::string(magic) + "\ncampaign " + m_fingerprint + "\ntask " + m_task + "\n";
    for (auto const& kv : m_values) s += kv.first + " " + kv.second + "\n";
    polygrain::detail::fnv1a h;
    h.text(s);
    char buf[40];
    std::snprintf(buf, sizeof buf, "checksum %016" PRIx64 "\n", h.h);
    return s + buf;
  }

  /// Parses `bytes` (the contents of the file `name`) and checks that it is whole and answers `task` of the campaign
  /// `fingerprint`; io_error naming `name` and what is wrong otherwise.
  static campaign_record parse(std::string const& bytes, std::string const& name, std::string const& fingerprint,
                               std::string const& task) {
    campaign_record r(fingerprint, task);
    r.m_name = name;
    auto const last = bytes.rfind("checksum ");
    if (bytes.compare(0, std::string(magic).size() + 1, std::string(magic) + "\n") != 0)
      r.fail("not a campaign record (its first line is not '" + std::string(magic) + "')");
    if (last == std::string::npos || bytes.size() != last + 9 + 16 + 1 || bytes.back() != '\n')
      r.fail("truncated (no checksum line at its end)");
    polygrain::detail::fnv1a h;
    h.bytes(bytes.data(), last);
    char buf[20];
    std::snprintf(buf, sizeof buf, "%016" PRIx64, h.h);
    if (bytes.compare(last + 9, 16, buf) != 0) r.fail("corrupt (its checksum does not match its contents)");
    std::istringstream in(bytes.substr(0, last));
    std::string line;
    std::getline(in, line);  // magic
    std::string got_fingerprint, got_task;
    if (!std::getline(in, line) || line.compare(0, 9, "campaign ") != 0) r.fail("no campaign line");
    got_fingerprint = line.substr(9);
    if (!std::getline(in, line) || line.compare(0, 5, "task ") != 0) r.fail("no task line");
    got_task = line.substr(5);
    if (got_fingerprint != fingerprint)
      r.fail("foreign (written by campaign " + got_fingerprint + ", not by this one, " + fingerprint +
             ": other states, parameters or sample)");
    if (got_task != task) r.fail("foreign (it answers task '" + got_task + "', not '" + task + "')");
    while (std::getline(in, line)) {
      auto const space = line.find(' ');
      if (space == std::string::npos || space == 0) r.fail("a line without 'key value': '" + line + "'");
      r.m_values[line.substr(0, space)] = line.substr(space + 1);
    }
    return r;
  }

 private:
  campaign_record& put(std::string const& key, std::string const& v) {
    if (key.empty() || key.find_first_of(" \n") != std::string::npos)
      throw invalid_argument("campaign_record: the key '" + key + "' is empty or holds a space or newline");
    m_values[key] = v;
    return *this;
  }
  std::string const& value(std::string const& key) const {
    auto const it = m_values.find(key);
    if (it == m_values.end()) fail("no value '" + key + "'");
    return it->second;
  }
  [[noreturn]] void fail(std::string const& why) const {
    throw io_error("campaign record '" + (m_name.empty() ? m_task : m_name) + "': " + why);
  }

  std::string m_fingerprint, m_task, m_name;
  std::map<std::string, std::string> m_values;
};

}  // namespace polygrain::campaign
