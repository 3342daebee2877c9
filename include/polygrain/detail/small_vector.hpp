// SPDX-License-Identifier: MIT
// Private: a vector of cheap-to-copy values (vec2, scalars, small PODs) that lives on the stack up to N elements and spills to the
// heap beyond. The hot path (overlap of two Voronoi cells, ≤ 16 vertices each) therefore never allocates,
// while polygons of any vertex count still work.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace polygrain::detail {

template <class T, std::size_t N>
class small_vector {
 public:
  using value_type = T;
  using size_type = std::size_t;
  using iterator = T*;
  using const_iterator = T const*;

  small_vector() = default;
  explicit small_vector(size_type n) { resize(n); }
  small_vector(small_vector const& o) { assign(o.begin(), o.end()); }
  small_vector& operator=(small_vector const& o) {
    if (this != &o) assign(o.begin(), o.end());
    return *this;
  }

  template <class It>
  void assign(It first, It last) {
    clear();
    for (; first != last; ++first) push_back(*first);
  }

  void push_back(T const& v) {
    if (m_size == capacity()) grow(m_size == 0 ? N : 2 * m_size);
    data()[m_size++] = v;
  }
  void pop_back() noexcept { --m_size; }
  /// New elements are left default-initialised (unspecified for scalars and Eigen vectors): every caller
  /// overwrites them, and the hot path should not pay for zeroing.
  void resize(size_type n) {
    if (n > capacity()) grow(n);
    m_size = n;
  }
  void clear() noexcept { m_size = 0; }
  void erase(size_type i) {
    std::copy(begin() + i + 1, end(), begin() + i);
    --m_size;
  }
  void reverse() noexcept { std::reverse(begin(), end()); }

  size_type size() const noexcept { return m_size; }
  bool empty() const noexcept { return m_size == 0; }
  size_type capacity() const noexcept { return m_heap.empty() ? N : m_heap.size(); }
  /// True while the elements live in the inline buffer (no heap allocation has happened).
  bool is_inline() const noexcept { return m_heap.empty(); }

  T* data() noexcept { return m_heap.empty() ? m_inline : m_heap.data(); }
  T const* data() const noexcept { return m_heap.empty() ? m_inline : m_heap.data(); }
  T& operator[](size_type i) noexcept { return data()[i]; }
  T const& operator[](size_type i) const noexcept { return data()[i]; }
  T& back() noexcept { return data()[m_size - 1]; }
  T const& back() const noexcept { return data()[m_size - 1]; }
  T* begin() noexcept { return data(); }
  T* end() noexcept { return data() + m_size; }
  T const* begin() const noexcept { return data(); }
  T const* end() const noexcept { return data() + m_size; }

 private:
  void grow(size_type n) {
    if (n <= capacity()) return;
    std::vector<T> bigger(n);
    std::copy(begin(), end(), bigger.begin());
    m_heap.swap(bigger);
  }

  T m_inline[N];
  std::vector<T> m_heap;  // empty while the inline buffer suffices
  size_type m_size = 0;
};

}  // namespace polygrain::detail
