// The convex hull of the four same-sign dual points of NS step 5 (paper
// Sec. 3.2, Algorithm 1), on oriented projective points, so vertices may be
// points at infinity.
//
// Fast path: when the four orientations t^p_1, t^p_2, t^q_1, t^q_2 are all
// nonzero, no three points are collinear, no two coincide and no two are
// antipodal at infinity (each of those makes some triple collinear, and the
// four t's test all four triples), and the hull is one of the paper's cases
// 3.2.1-3.2.3. As printed, the rule of Sec. 3.2.1 picks the orders of p and q
// from the wrong segment's signs (it yields a clockwise sequence) and the
// right-hand case of Sec. 3.2.3 says t^q_m = 0 where +1 is meant; the rules
// below are the corrected ones, and tests/test_four_point_hull.cpp checks
// every output against the definition of a counterclockwise hull.
//
// Slow path (some t is zero): co-punctual points are merged, hulls that
// contain a line are recognised (two antipodal points at infinity give a line,
// a half-plane or a strip; three directions that positively span the plane
// give the whole plane, Fig. 4b), and collinear triples keep their two
// extreme points (Algorithm 1's collinear branches).
#pragma once

#include <array>
#include <utility>

#include "predicates/orient.hpp"
#include "predicates/projective_relations.hpp"
#include "predicates/static_filter_double.hpp"  // its overloads of the relations

namespace fc {

struct DualHull {
  enum class Kind {
    Polygon,     // vertex[0..count) counterclockwise; count 1 or 2 is degenerate
    WholePlane,  // the hull covers the plane: every segment meets it
    Line,        // the line through `base` along the infinite point `along`
    HalfPlane,   // points y with side * orient(base, along, y) > 0
    Strip,       // side * orient(base, along, y) > 0 and side * orient(other, along, y) < 0
  };
  Kind kind = Kind::Polygon;
  std::array<int, 4> vertex{};  // indices into the input points
  int count = 0;
  int base = -1, along = -1, other = -1, side = 0;
};

namespace detail {

inline DualHull polygon(std::initializer_list<int> v) {
  DualHull h;
  for (int i : v) h.vertex[h.count++] = i;
  return h;
}

// Of distinct collinear points (indices), the two extreme ones.
template <class P>
std::pair<int, int> collinear_extremes(const std::array<P, 4>& pts, const int* idx, int n) {
  int e1 = idx[0], e2 = idx[1];
  for (int k = 2; k < n; ++k) {
    const int x = idx[k];
    if (between(pts[e1], pts[x], pts[e2])) continue;
    if (between(pts[x], pts[e1], pts[e2])) {
      e1 = x;
    } else {
      e2 = x;
    }
  }
  return {e1, e2};
}

template <class P>
DualHull counterclockwise_triangle(const std::array<P, 4>& pts, int a, int b, int c) {
  return orient(pts[a], pts[b], pts[c]) > 0 ? polygon({a, b, c}) : polygon({b, a, c});
}

// Paper Sec. 3.2.1-3.2.3 for p = (p1, p2), q = (q1, q2) with all t nonzero.
inline DualHull generic_four_point_hull(int p1, int p2, int q1, int q2, int tp1, int tp2, int tq1, int tq2) {
  if (tp1 == tp2 && tq1 == tq2) {
    // 3.2.1: p and q are opposite edges. The p edge runs so that q lies on
    // its left, the q edge so that p lies on its left.
    const int pa = tp1 > 0 ? p1 : p2, pb = tp1 > 0 ? p2 : p1;
    const int qa = tq1 > 0 ? q1 : q2, qb = tq1 > 0 ? q2 : q1;
    return polygon({pa, pb, qa, qb});
  }
  if (tp1 != tp2 && tq1 != tq2) {
    // 3.2.2: the segments cross; q_m is the one right of p1 -> p2.
    const int qm = tp1 < 0 ? q1 : q2, qn = tp1 < 0 ? q2 : q1;
    return polygon({p1, qm, p2, qn});
  }
  if (tp1 == tp2) {
    // 3.2.3: both q on one side of p, the line of q splits p: the q nearer to
    // segment p is inside. On the left (tp = +1) the far q_m has t^q_m = -1.
    if (tp1 > 0) return polygon({p1, p2, tq1 < 0 ? q1 : q2});
    return polygon({p2, p1, tq1 > 0 ? q1 : q2});
  }
  // 3.2.3 with the roles of p and q exchanged.
  if (tq1 > 0) return polygon({q1, q2, tp1 < 0 ? p1 : p2});
  return polygon({q2, q1, tp1 > 0 ? p1 : p2});
}

// Some triple is collinear: coincidences, lines at infinity, collinear points.
template <class P>
DualHull degenerate_four_point_hull(const std::array<P, 4>& pts) {
  int idx[4];
  int n = 0;
  for (int i = 0; i < 4; ++i) {
    bool repeated = false;
    for (int j = 0; j < n && !repeated; ++j) repeated = same_point(pts[idx[j]], pts[i]);
    if (!repeated) idx[n++] = i;
  }

  int inf[4], ninf = 0, finite = -1;
  for (int k = 0; k < n; ++k) {
    if (pts[idx[k]].at_infinity()) {
      inf[ninf++] = idx[k];
    } else if (finite < 0) {
      finite = idx[k];
    }
  }
  for (int a = 0; a < ninf; ++a) {
    for (int b = a + 1; b < ninf; ++b) {
      if (!antipodal_at_infinity(pts[inf[a]], pts[inf[b]])) continue;
      // The hull contains the whole line through `finite` along inf[a].
      DualHull h;
      h.base = finite;
      h.along = inf[a];
      for (int k = 0; k < n; ++k) {
        const int x = idx[k];
        if (x != finite && x != inf[a] && x != inf[b]) h.other = x;
      }
      h.side = h.other < 0 ? 0 : orient(pts[h.base], pts[h.along], pts[h.other]);
      if (h.side == 0) {
        h.kind = DualHull::Kind::Line;
      } else {
        h.kind = pts[h.other].at_infinity() ? DualHull::Kind::HalfPlane : DualHull::Kind::Strip;
      }
      return h;
    }
  }
  if (ninf == 3 && directions_positively_span(pts[inf[0]], pts[inf[1]], pts[inf[2]])) {
    DualHull h;
    h.kind = DualHull::Kind::WholePlane;
    return h;
  }

  // A pointed hull of n distinct points.
  if (n <= 2) return n == 1 ? polygon({idx[0]}) : polygon({idx[0], idx[1]});
  if (n == 3) {
    if (orient(pts[idx[0]], pts[idx[1]], pts[idx[2]]) != 0)
      return counterclockwise_triangle(pts, idx[0], idx[1], idx[2]);
    auto [e1, e2] = collinear_extremes(pts, idx, 3);
    return polygon({e1, e2});
  }
  // n == 4, p = (0, 1), q = (2, 3). Either all four are collinear or exactly
  // one t is zero (two zeros force the four points onto one line).
  const int tp1 = orient(pts[0], pts[1], pts[2]), tp2 = orient(pts[0], pts[1], pts[3]);
  const int tq1 = orient(pts[2], pts[3], pts[0]), tq2 = orient(pts[2], pts[3], pts[1]);
  if (tp1 == 0 && tp2 == 0) {
    auto [e1, e2] = collinear_extremes(pts, idx, 4);
    return polygon({e1, e2});
  }
  int line[3], off;
  if (tp1 == 0) {
    line[0] = 0; line[1] = 1; line[2] = 2; off = 3;
  } else if (tp2 == 0) {
    line[0] = 0; line[1] = 1; line[2] = 3; off = 2;
  } else if (tq1 == 0) {
    line[0] = 2; line[1] = 3; line[2] = 0; off = 1;
  } else if (tq2 == 0) {
    line[0] = 2; line[1] = 3; line[2] = 1; off = 0;
  } else {
    return generic_four_point_hull(0, 1, 2, 3, tp1, tp2, tq1, tq2);
  }
  auto [e1, e2] = collinear_extremes(pts, line, 3);
  return counterclockwise_triangle(pts, e1, e2, off);
}

}  // namespace detail

// Hull of pts[0..3]; p = (pts[0], pts[1]), q = (pts[2], pts[3]) as in the paper.
template <class P>
DualHull four_point_hull(const std::array<P, 4>& pts) {
  const int tp1 = orient(pts[0], pts[1], pts[2]), tp2 = orient(pts[0], pts[1], pts[3]);
  const int tq1 = orient(pts[2], pts[3], pts[0]), tq2 = orient(pts[2], pts[3], pts[1]);
  if (tp1 == 0 || tp2 == 0 || tq1 == 0 || tq2 == 0) return detail::degenerate_four_point_hull(pts);
  return detail::generic_four_point_hull(0, 1, 2, 3, tp1, tp2, tq1, tq2);
}

}  // namespace fc
