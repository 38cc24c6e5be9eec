// The cone spanned by the directions of the zero-torque wrenches, the dual
// points at infinity (paper Sec. 3.1): it is the recession cone of the
// positive hull conv(A) + cone(Z) of kernels/n/ns_n.hpp, and its shape is
// what decides which lines can separate. One pass, O(n), every sign a cross
// or dot product of two input directions.
#pragma once

#include <vector>

#include "predicates/orient.hpp"

namespace fc {

template <class NT>
struct Direction {
  NT x, y;
};

enum class DirectionConeKind {
  Empty,      // no point at infinity
  Pointed,    // a wedge of angle < 180 degrees (a single ray when lo == hi)
  Line,       // one line through the origin, both ways: the hull contains lines
  HalfPlane,  // a line and one side: the hull is a half-plane
  Plane,      // positively spanning: the hull is the whole plane
};

template <class NT>
struct DirectionCone {
  DirectionConeKind kind = DirectionConeKind::Empty;
  // Pointed: the extreme rays, counterclockwise from lo to hi. Line and
  // HalfPlane: lo is the line's direction; HalfPlane: side = +1 if the cone
  // lies left of lo (cross(lo, x) >= 0), -1 if right.
  Direction<NT> lo, hi;
  int side = 0;
};

template <class NT>
int cross_sign(const Direction<NT>& a, const Direction<NT>& b) {
  return sign(cross2(a.x, a.y, b.x, b.y));
}
template <class NT>
int dot_sign(const Direction<NT>& a, const Direction<NT>& b) {
  return sign(NT(a.x * b.x + a.y * b.y));
}

template <class NT>
DirectionCone<NT> direction_cone(const std::vector<Direction<NT>>& z) {
  DirectionCone<NT> k;
  if (z.empty()) return k;
  const Direction<NT>& z0 = z[0];
  bool parallel = true, both_ways = false;
  for (const Direction<NT>& d : z) {
    if (cross_sign(z0, d) != 0) {
      parallel = false;
      break;
    }
    both_ways = both_ways || dot_sign(z0, d) < 0;
  }
  k.lo = k.hi = z0;
  if (parallel) {
    k.kind = both_ways ? DirectionConeKind::Line : DirectionConeKind::Pointed;
    return k;
  }
  k.kind = DirectionConeKind::Pointed;
  for (const Direction<NT>& d : z) {
    const int s1 = cross_sign(k.lo, d), s2 = cross_sign(d, k.hi);
    const bool inside = s1 >= 0 && s2 >= 0 && !(s1 == 0 && s2 == 0 && dot_sign(k.lo, d) < 0);
    if (inside) continue;
    if (s1 > 0 && s2 < 0) {  // past hi, within 180 degrees of lo
      k.hi = d;
      continue;
    }
    if (s1 < 0 && s2 > 0) {  // before lo, within 180 degrees of hi
      k.lo = d;
      continue;
    }
    if (s1 < 0 && s2 < 0) {  // strictly opposite the wedge: lo, hi, d span the plane
      k.kind = DirectionConeKind::Plane;
      return k;
    }
    // d is opposite lo (s1 == 0) or hi (s2 == 0): the cone contains that
    // line; it is a half-plane unless some direction lies on each side.
    const Direction<NT> line = s1 == 0 ? k.lo : k.hi;
    bool left = false, right = false;
    for (const Direction<NT>& e : z) {
      const int s = cross_sign(line, e);
      left = left || s > 0;
      right = right || s < 0;
    }
    k.lo = k.hi = line;
    k.kind = left && right ? DirectionConeKind::Plane : DirectionConeKind::HalfPlane;
    k.side = left ? 1 : -1;
    return k;
  }
  return k;
}

}  // namespace fc
