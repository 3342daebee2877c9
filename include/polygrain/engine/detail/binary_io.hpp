// SPDX-License-Identifier: MIT
// Private: the byte streams of checkpoints. Writes raw little-endian-as-in-memory values with a running
// FNV-1a checksum; reads them back with a clear io_error on truncation.
#pragma once

#include <cstdint>
#include <cstring>
#include <istream>
#include <ostream>
#include <string>
#include <type_traits>
#include <vector>

#include "polygrain/core/error.hpp"
#include "polygrain/detail/fnv1a.hpp"

namespace polygrain::engine::detail {

class binary_writer {
 public:
  explicit binary_writer(std::ostream& os) : m_os(os) {}
  template <class T>
  void value(T const& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes(&v, sizeof(T));
  }
  template <class T>
  void array(std::vector<T> const& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    value(std::uint64_t(v.size()));
    if (v.empty()) return;
    if constexpr (std::is_empty_v<T>) {
      // The byte of an empty type (an integrator or law without state) is never initialised: writing it would
      // put stack garbage into the file, so that two runs of one program wrote different checkpoints (and
      // checksums) of the same state. Zeros instead; the reader ignores them.
      std::vector<unsigned char> const zeros(sizeof(T) * v.size(), 0);
      bytes(zeros.data(), zeros.size());
    } else {
      bytes(v.data(), sizeof(T) * v.size());
    }
  }
  void bytes(void const* p, std::size_t n) {
    m_sum.bytes(p, n);
    m_os.write(reinterpret_cast<char const*>(p), std::streamsize(n));
    if (!m_os) throw io_error("checkpoint: write failed");
  }
  std::uint64_t checksum() const noexcept { return m_sum.h; }

 private:
  std::ostream& m_os;
  polygrain::detail::fnv1a m_sum;
};

class binary_reader {
 public:
  binary_reader(std::istream& is, std::string what) : m_is(is), m_what(std::move(what)) {}
  template <class T>
  T value() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    bytes(&v, sizeof(T));
    return v;
  }
  template <class T>
  std::vector<T> array(std::uint64_t max_count) {
    static_assert(std::is_trivially_copyable_v<T>);
    auto const n = value<std::uint64_t>();
    if (n > max_count)
      throw io_error(m_what + ": corrupt (an array of " + std::to_string(n) + " elements where at most " +
                     std::to_string(max_count) + " are possible)");
    std::vector<T> v(n);
    if (n) bytes(v.data(), sizeof(T) * n);
    return v;
  }
  void bytes(void* p, std::size_t n) {
    m_is.read(static_cast<char*>(p), std::streamsize(n));
    if (m_is.gcount() != std::streamsize(n))
      throw io_error(m_what + ": truncated (ended after " + std::to_string(m_read + std::size_t(m_is.gcount())) +
                     " bytes)");
    m_sum.bytes(p, n);
    m_read += n;
  }
  std::uint64_t checksum() const noexcept { return m_sum.h; }
  std::string const& what() const noexcept { return m_what; }

 private:
  std::istream& m_is;
  std::string m_what;
  polygrain::detail::fnv1a m_sum;
  std::size_t m_read = 0;
};

}  // namespace polygrain::engine::detail
