// SPDX-License-Identifier: MIT
// contact_table<History>: the per-contact history of a simulation, keyed by canonical pair (i < j) and
// carried from step to step by an O(n) merge of sorted keys. Owned by the engine, never by a law.
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "polygrain/core/error.hpp"
#include "polygrain/detail/format.hpp"

namespace polygrain::contact {

using pair_key = std::uint64_t;

/// Canonical key of the pair {i, j}: the smaller index in the high word. Sorting keys sorts pairs by (i, j).
constexpr pair_key make_pair_key(std::uint32_t i, std::uint32_t j) noexcept {
  return i < j ? (pair_key(i) << 32) | j : (pair_key(j) << 32) | i;
}
constexpr std::uint32_t first_of(pair_key k) noexcept { return std::uint32_t(k >> 32); }
constexpr std::uint32_t second_of(pair_key k) noexcept { return std::uint32_t(k & 0xffffffffu); }

template <class History>
class contact_table {
  static_assert(std::is_trivially_copyable_v<History>, "contact_table: History must be trivially copyable");
  static constexpr bool stores_history = !std::is_empty_v<History>;

 public:
  using history_type = History;

  /// Replaces the contact set by `keys` (sorted ascending, unique: checked). A key present before keeps its
  /// history; a new key starts from History{} (a fresh contact); a key absent now is dropped.
  /// Allocation-free once the buffers have grown to the largest contact count seen.
  void update(std::vector<pair_key> const& keys) {
    for (std::size_t n = 1; n < keys.size(); ++n)
      if (!(keys[n - 1] < keys[n]))
        throw invalid_argument(polygrain::detail::concat(
            "contact_table::update: keys must be sorted ascending and unique; keys[", n, "] = (", first_of(keys[n]),
            ", ", second_of(keys[n]), ") follows keys[", n - 1, "] = (", first_of(keys[n - 1]), ", ",
            second_of(keys[n - 1]), ")"));
    m_next_keys.assign(keys.begin(), keys.end());
    if constexpr (stores_history) {
      m_next_history.resize(keys.size());
      std::size_t o = 0;
      for (std::size_t n = 0; n < keys.size(); ++n) {
        while (o < m_keys.size() && m_keys[o] < keys[n]) ++o;  // contact ended: dropped
        m_next_history[n] = (o < m_keys.size() && m_keys[o] == keys[n]) ? m_history[o] : History{};
      }
      m_history.swap(m_next_history);
    }
    m_keys.swap(m_next_keys);
  }

  /// Sets keys and histories as they were saved (checkpoint restore). `histories` is ignored for an empty
  /// History; otherwise it must match `keys` in length.
  void restore(std::vector<pair_key> keys, std::vector<History> histories) {
    if constexpr (stores_history)
      if (histories.size() != keys.size())
        throw invalid_argument(polygrain::detail::concat("contact_table::restore: ", keys.size(), " keys but ",
                                                         histories.size(), " histories"));
    update(keys);  // validates the order
    if constexpr (stores_history) m_history = std::move(histories);
  }
  /// The histories in key order (empty for an empty History).
  std::vector<History> const& histories() const noexcept { return m_history; }

  std::size_t size() const noexcept { return m_keys.size(); }
  pair_key key(std::size_t c) const noexcept { return m_keys[c]; }
  std::vector<pair_key> const& keys() const noexcept { return m_keys; }

  History& history(std::size_t c) noexcept {
    if constexpr (stores_history)
      return m_history[c];
    else
      return m_empty;
  }
  History const& history(std::size_t c) const noexcept {
    if constexpr (stores_history)
      return m_history[c];
    else
      return m_empty;
  }

  /// Bytes of history storage per contact: 0 for an empty History.
  static constexpr std::size_t history_bytes_per_contact() noexcept { return stores_history ? sizeof(History) : 0; }

 private:
  std::vector<pair_key> m_keys, m_next_keys;  // sorted: deterministic iteration and reduction order
  std::vector<History> m_history, m_next_history;
  History m_empty{};
};

}  // namespace polygrain::contact
