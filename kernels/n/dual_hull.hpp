// The convex hull of finite dual points of the plane tau = 1 in homogeneous
// coordinates (x, y, w), w > 0, without a division: Andrew's monotone chain,
// the lexicographic order compared as x_a w_b - x_b w_a (then y), turns as
// fc::orient (the 3x3 determinant). Repeated points are merged and collinear
// ones dropped, so the hull is one point, a segment (two vertices: every
// point collinear), or a strictly convex counterclockwise polygon; that is
// what the separation test of kernels/n/ns_n.hpp relies on. O(n log n).
//
// The sort is our own bottom-up merge sort on indices: std::sort (and
// std::stable_sort's insertion pass) may run out of bounds when a double
// build's comparisons are not transitive; a merge never does.
#pragma once

#include <cstddef>
#include <vector>

#include "predicates/dual_point.hpp"
#include "predicates/orient.hpp"

namespace fc {

enum class HullShape { Point, Segment, Polygon };

inline HullShape hull_shape(std::size_t vertices) {
  return vertices <= 1 ? HullShape::Point : vertices == 2 ? HullShape::Segment : HullShape::Polygon;
}

// Lexicographic order of finite points: the sign of x_a/w_a - x_b/w_b, then
// of y_a/w_a - y_b/w_b, each cross-multiplied by the positive w's.
template <class NT>
int compare_xy(const HomogeneousPoint<NT>& a, const HomogeneousPoint<NT>& b) {
  const int sx = sign(NT(a.x * b.w - b.x * a.w));
  if (sx != 0) return sx;
  return sign(NT(a.y * b.w - b.y * a.w));
}

// Stable bottom-up merge sort of `index` by less(i, j); reads only inside
// the vectors, whatever less answers.
template <class Less>
void merge_sort_indices(std::vector<std::size_t>& index, Less less) {
  const std::size_t n = index.size();
  std::vector<std::size_t> buffer(n);
  for (std::size_t width = 1; width < n; width *= 2) {
    for (std::size_t lo = 0; lo < n; lo += 2 * width) {
      const std::size_t mid = lo + width < n ? lo + width : n;
      const std::size_t hi = lo + 2 * width < n ? lo + 2 * width : n;
      std::size_t i = lo, j = mid, k = lo;
      while (i < mid && j < hi) buffer[k++] = less(index[j], index[i]) ? index[j++] : index[i++];
      while (i < mid) buffer[k++] = index[i++];
      while (j < hi) buffer[k++] = index[j++];
    }
    index.swap(buffer);
  }
}

// The hull's vertices, counterclockwise (empty input: empty output).
template <class NT>
std::vector<HomogeneousPoint<NT>> dual_hull(const std::vector<HomogeneousPoint<NT>>& p) {
  std::vector<std::size_t> order(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) order[i] = i;
  merge_sort_indices(order, [&p](std::size_t a, std::size_t b) { return compare_xy(p[a], p[b]) < 0; });
  // Repeated points (co-punctual wrenches) are one point.
  std::vector<std::size_t> u;
  u.reserve(order.size());
  for (std::size_t i : order)
    if (u.empty() || compare_xy(p[u.back()], p[i]) != 0) u.push_back(i);
  std::vector<HomogeneousPoint<NT>> out;
  if (u.size() <= 1) {
    for (std::size_t i : u) out.push_back(p[i]);
    return out;
  }
  // Lower chain left to right, upper chain back; a turn that is not strictly
  // counterclockwise drops the middle point.
  std::vector<std::size_t> h(2 * u.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    while (k >= 2 && orient(p[h[k - 2]], p[h[k - 1]], p[u[i]]) <= 0) --k;
    h[k++] = u[i];
  }
  for (std::size_t i = u.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && orient(p[h[k - 2]], p[h[k - 1]], p[u[i]]) <= 0) --k;
    h[k++] = u[i];
  }
  out.reserve(k - 1);
  for (std::size_t i = 0; i + 1 < k; ++i) out.push_back(p[h[i]]);
  return out;
}

}  // namespace fc
