// Triple numbering: the C(n, 3) triples i < j < k < n of n items (contacts of
// a 2D object, of a 3D mesh) in lexicographic order, numbered from 0. The
// study, the caches and the campaigns all name a triple by this index, so it
// lives below every layer that does.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <stdexcept>

namespace fc {

// C(m, 2) and C(m, 3); 0 below 2 and 3.
constexpr std::uint64_t choose2(std::uint64_t m) { return m < 2 ? 0 : m * (m - 1) / 2; }
constexpr std::uint64_t choose3(std::uint64_t m) { return m < 3 ? 0 : m * (m - 1) / 2 * (m - 2) / 3; }

// C(n, 3), the number of three-contact grasps of n contacts.
constexpr std::size_t triple_count(std::size_t n) { return static_cast<std::size_t>(choose3(n)); }

inline std::uint64_t triple_index(std::size_t n, std::size_t i, std::size_t j, std::size_t k) {
  return choose3(n) - choose3(n - i) + choose2(n - 1 - i) - choose2(n - j) + (k - j - 1);
}

// The inverse of triple_index; throws std::out_of_range past C(n, 3).
inline std::array<std::size_t, 3> triple_at(std::size_t n, std::uint64_t index) {
  if (index >= choose3(n)) throw std::out_of_range("triple_at: index beyond C(n, 3)");
  std::size_t i = 0;
  while (index >= choose2(n - 1 - i)) index -= choose2(n - 1 - i), ++i;
  std::size_t j = i + 1;
  while (index >= n - 1 - j) index -= n - 1 - j, ++j;
  return {i, j, static_cast<std::size_t>(j + 1 + index)};
}

// Calls f(i, j, k) for every i < j < k < n in lexicographic (index) order.
template <class F>
void for_each_triple(std::size_t n, F&& f) {
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t k = j + 1; k < n; ++k) f(i, j, k);
}

}  // namespace fc
