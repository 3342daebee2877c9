// SPDX-License-Identifier: MIT
// Private: the 64-bit FNV-1a hash, shared by state_hash, the checkpoints' checksum and the campaign records.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>

namespace polygrain::detail {

struct fnv1a {
  std::uint64_t h = 0xcbf29ce484222325ull;

  void bytes(void const* p, std::size_t n) noexcept {
    auto const* c = static_cast<unsigned char const*>(p);
    for (std::size_t k = 0; k < n; ++k) {
      h ^= c[k];
      h *= 0x100000001b3ull;
    }
  }
  void text(std::string const& s) noexcept { bytes(s.data(), s.size()); }
  /// The value's bytes; of an x87 long double only the 10 significant ones (the rest is padding with unspecified
  /// contents).
  template <class T>
  void add(T const& v) noexcept {
    static_assert(std::is_trivially_copyable_v<T>);
    unsigned char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    constexpr std::size_t n =
        std::is_same_v<T, long double> && std::numeric_limits<long double>::digits == 64 ? 10 : sizeof(T);
    bytes(b, n);
  }
};

}  // namespace polygrain::detail
