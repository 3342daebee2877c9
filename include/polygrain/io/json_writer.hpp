// SPDX-License-Identifier: MIT
// json_writer: a small streaming writer for the summary.json files of the examples (numbers with round-trip
// precision, non-finite numbers written as null so that the file stays valid JSON).
#pragma once

#include <cmath>
#include <cstdio>
#include <limits>
#include <ostream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "polygrain/core/error.hpp"

namespace polygrain::io {

class json_writer {
 public:
  explicit json_writer(std::ostream& os) : m_os(os) {}

  json_writer& begin_object() { return open('{'); }
  json_writer& end_object() { return close('}'); }
  json_writer& begin_array() { return open('['); }
  json_writer& end_array() { return close(']'); }

  /// Object member name; the next value, object or array belongs to it.
  json_writer& key(std::string_view k) {
    separate();
    write_string(k);
    m_os << ':';
    m_after_key = true;
    return *this;
  }

  json_writer& value(double v) {
    separate();
    if (std::isfinite(v)) {
      std::ostringstream s;
      s.precision(std::numeric_limits<double>::max_digits10);
      s << v;
      m_os << s.str();
    } else {
      m_os << "null";
    }
    return *this;
  }
  json_writer& value(int v) { return raw(std::to_string(v)); }
  json_writer& value(long v) { return raw(std::to_string(v)); }
  json_writer& value(long long v) { return raw(std::to_string(v)); }
  json_writer& value(unsigned v) { return raw(std::to_string(v)); }
  json_writer& value(unsigned long v) { return raw(std::to_string(v)); }
  json_writer& value(unsigned long long v) { return raw(std::to_string(v)); }
  json_writer& value(bool v) { return raw(v ? "true" : "false"); }
  json_writer& value(std::string_view v) {
    separate();
    write_string(v);
    return *this;
  }
  json_writer& value(char const* v) { return value(std::string_view(v)); }

  /// key(k).value(v) in one call.
  template <class T>
  json_writer& member(std::string_view k, T const& v) {
    key(k);
    return value(v);
  }

  /// True once every opened object and array has been closed.
  bool complete() const noexcept { return m_first.empty() && m_written; }

 private:
  json_writer& raw(std::string const& text) {
    separate();
    m_os << text;
    return *this;
  }
  json_writer& open(char c) {
    separate();
    m_os << c;
    m_first.push_back(true);
    return *this;
  }
  json_writer& close(char c) {
    if (m_first.empty()) throw error("json_writer: closing more objects or arrays than were opened");
    m_first.pop_back();
    m_os << c;
    return *this;
  }
  void separate() {
    m_written = true;
    if (m_after_key) {
      m_after_key = false;
      return;
    }
    if (!m_first.empty()) {
      if (!m_first.back()) m_os << ',';
      m_first.back() = false;
    }
  }
  void write_string(std::string_view s) {
    m_os << '"';
    for (char c : s) {
      switch (c) {
        case '"': m_os << "\\\""; break;
        case '\\': m_os << "\\\\"; break;
        case '\n': m_os << "\\n"; break;
        case '\t': m_os << "\\t"; break;
        default:
          if (static_cast<unsigned char>(c) < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            m_os << buf;
          } else {
            m_os << c;
          }
      }
    }
    m_os << '"';
  }

  std::ostream& m_os;
  std::vector<bool> m_first;  // per open container: no element written yet
  bool m_after_key = false;
  bool m_written = false;
};

}  // namespace polygrain::io
