// SPDX-License-Identifier: MIT
// csv_writer: CSV files with a header row, numbers at round-trip precision; the format every example writes
// and the figure scripts read.
#pragma once

#include <fstream>
#include <initializer_list>
#include <limits>
#include <string>

#include "polygrain/core/error.hpp"

namespace polygrain::io {

class csv_writer {
 public:
  /// Opens (truncates) `path` and writes the header. Throws io_error naming the path if it cannot be opened.
  csv_writer(std::string const& path, std::initializer_list<char const*> columns) : m_path(path), m_out(path) {
    if (!m_out) throw io_error("csv_writer: cannot open '" + path + "' for writing");
    m_out.precision(std::numeric_limits<double>::max_digits10);
    for (auto c : columns) field(c);
    m_columns = m_count;
    end_row();
  }

  template <class T>
  csv_writer& field(T const& v) {
    if (m_count++ > 0) m_out << ',';
    m_out << v;
    return *this;
  }
  /// Ends the row; throws if it has a different number of fields than the header (a bug in the caller).
  void end_row() {
    if (m_columns != 0 && m_count != m_columns)
      throw error("csv_writer: row with " + std::to_string(m_count) + " fields in '" + m_path + "' with " +
                  std::to_string(m_columns) + " columns");
    m_out << '\n';
    m_count = 0;
    if (!m_out) throw io_error("csv_writer: write to '" + m_path + "' failed");
  }
  template <class... T>
  void row(T const&... v) {
    (field(v), ...);
    end_row();
  }
  /// An empty line between blocks of rows: gnuplot draws each block as its own polyline (CSV readers that
  /// skip empty lines are unaffected).
  void blank_line() {
    if (m_count != 0) throw error("csv_writer: blank_line() inside a row of '" + m_path + "'");
    m_out << '\n';
  }

 private:
  std::string m_path;
  std::ofstream m_out;
  std::size_t m_columns = 0, m_count = 0;
};

}  // namespace polygrain::io
