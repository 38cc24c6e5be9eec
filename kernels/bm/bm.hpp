// BM: the straightforward implementation of Brost and Mason's force-dual test
// (paper Sec. 4.1.1 and the end of Sec. 2; R. C. Brost and M. T. Mason,
// "Graphical analysis of planar rigid-body dynamics with multiple frictional
// contacts", ISRR 1989), written once over the number type NT.
//
// Method.
//  1. Take torques about an origin O that lies on no line of action of a
//     primitive wrench, so that every torque is nonzero and every dual point is
//     finite. O is the first of the candidates
//         O_j = c + s * (j, j^2),  j = 0, 1, ..., 12,
//     whose six torques all have a nonzero sign, where c is the centroid of
//     the three contact points (computed in NT) and s is the largest absolute
//     coordinate difference between two contacts divided by 64 (1 if all
//     contacts coincide). A torque whose sign NT cannot certify (an interval
//     or bounded number straddling zero) also rejects the candidate: any valid
//     origin gives the same verdict, so a doubtful one is simply skipped.
//  2. Dual points: a wrench (fx, fy, tau) with tau > 0 gives the positive
//     point (fx/tau, fy/tau); one with tau < 0 gives the dual point of -w,
//     which has the same coordinates (fx/tau, fy/tau) and the negative label.
//     Twelve divisions. All six of one sign: not force closure.
//  3. Graham's scan (fc::orient on fc::FlaggedPoint, all points finite) builds
//     the hull of the positive points P and of the negative points N (1 to 5
//     points each); repeated and collinear points are dropped, so a hull is a
//     point, a segment, or a strictly convex counterclockwise polygon.
//  4. Decide whether ri(conv P) and ri(conv N) meet and the six wrenches span
//     R^3 (below), with the paper's intersection detection (Sec. 3.3,
//     Algorithm 2; kernels/ns/segment_meets_hull.hpp is the same test on the
//     NS hulls) generalised from a segment to a polygon.
//
// Why step 4 is the right condition. A wrench with tau > 0 is a positive
// multiple of (p, 1) with p in P, one with tau < 0 a positive multiple of
// -(q, 1) with q in N. The wrenches fail to positively span R^3 iff some
// nonzero h = (a, c) has h.w >= 0 for all six, i.e. the affine function
// g(x) = a.x + c is >= 0 on P and <= 0 on N; with P and N both nonempty a = 0
// is impossible, so this says: a line weakly separates P from N. By the
// proper separation theorem such a line exists iff ri(conv P) and ri(conv N)
// are disjoint, or P u N lies on one line (the line itself separates). Hence
// force closure  <=>  ri(conv P) meets ri(conv N)  and  P u N spans the plane.
// By the dimensions (dP, dN) of the two hulls:
//   (0, 0), (0, 1), (1, 0)  never: a meeting point forces P u N onto a line;
//   (0, 2)                  the point strictly inside the polygon;
//   (1, 1)                  the segments cross transversally: each one's ends
//                           strictly on both sides of the other's line;
//   (1, 2)                  ri(segment) meets the open polygon: Algorithm 2;
//   (2, 2)                  the open polygons meet: some edge of N has its
//                           relative interior in the open polygon P
//                           (Algorithm 2, edge by edge), or else the boundary
//                           of N misses int P, so the connected int P lies
//                           wholly inside or wholly outside int N, and a point
//                           of int P (the centroid of three of its vertices)
//                           decides which.
// In exact arithmetic this is exact; the tests hold it to hull-exact on the
// generic and on every degenerate family.
//
// Why a candidate origin always exists. The torque of a wrench about O is zero
// iff O lies on the wrench's line of action: six lines. The 13 candidates lie
// on a parabola, which meets a line in at most two points, so the six lines
// hold at most 12 of them. This needs the cone edges to be nonzero, which
// holds for every normal-form contact (|n +- mu rot90(n)|^2 = (1 + mu^2)|n|^2)
// and for every valid cone-form contact. If nevertheless no candidate works
// (in exact arithmetic: a zero cone edge, outside the input's domain; in
// double: thirteen torques rounded to exactly zero), BM answers "not force
// closure"; if some candidate was rejected only because a sign was uncertain
// (or the sign of a coordinate difference needed for s was), it throws
// fc::Uncertain instead, which the policy turns into "undecided" (interval)
// or an exact rerun (filtered).
//
// What it cannot distinguish: nothing, in exact arithmetic (boundary grasps
// are not force closure, as docs/input.md requires). In double the divisions and
// the centroid round, so grasps close to the boundary can flip.
//
// Number types: double (the paper's build), fc::Interval, fc::BoundedDouble
// (filtered), mpq_class (exact) and fc::MpfrNumber<Bits> all work: the kernel
// uses + - * / and fc::sign only, divides only by torques whose sign is
// certified nonzero, and never compares computed values otherwise. Exact and
// filtered are always right. Interval never contradicts the truth but cannot
// certify an exact degeneracy (collinear or repeated dual points give
// orientations that are exactly zero): on our degenerate families it is
// undecided on 16-78% of grasps, on generic ones on none. Double and MPFR
// round the divisions and the centroid, so they can misjudge exact
// degeneracies (double: 0 errors on generic and circle grasps, up to 4% on
// the degenerate families).
#pragma once

#include <array>
#include <utility>

#include "kernels/cone_grasp.hpp"
#include "predicates/dual_point.hpp"
#include "predicates/orient.hpp"
#include "predicates/sign.hpp"

namespace fc {
namespace bm {

template <class NT>
using Point = FlaggedPoint<NT>;

// At most five points of one sign (six of one sign are rejected earlier).
template <class NT>
struct Hull {
  std::array<Point<NT>, 6> v;  // counterclockwise, strictly convex
  int count = 0;               // 1 point, 2 segment, >= 3 polygon
  const Point<NT>& operator[](int i) const { return v[i]; }
};

template <class NT>
Point<NT> finite_point(const NT& x, const NT& y) {
  Point<NT> p;
  p.x = x;
  p.y = y;
  p.infinite = false;
  return p;
}

template <class NT>
bool same_point(const Point<NT>& a, const Point<NT>& b) {
  return sign(NT(a.x - b.x)) == 0 && sign(NT(a.y - b.y)) == 0;
}

// Graham's scan on n <= 6 finite points. The pivot is the lowest point (then
// leftmost); the others are sorted by angle about it (orient), ties on one ray
// by distance, nearest first, and points equal to the pivot are dropped. The
// scan pops on orient <= 0, which drops collinear and repeated points, also on
// the first and the last ray. Insertion sort: tiny input, and it stays in
// bounds even if rounding makes the comparisons inconsistent (std::sort need
// not).
template <class NT>
Hull<NT> graham_scan(const std::array<Point<NT>, 6>& in, int n) {
  Hull<NT> h;
  if (n <= 2) {  // nothing to sort: a point, or a segment unless the two coincide
    for (int i = 0; i < n; ++i) h.v[h.count++] = in[i];
    if (n == 2 && same_point(in[0], in[1])) h.count = 1;
    return h;
  }
  int pivot = 0;
  for (int i = 1; i < n; ++i) {
    const int dy = sign(NT(in[i].y - in[pivot].y));
    if (dy < 0 || (dy == 0 && sign(NT(in[i].x - in[pivot].x)) < 0)) pivot = i;
  }
  const Point<NT>& p0 = in[pivot];

  // Sort and scan pointers; copy the vertices at the end.
  std::array<const Point<NT>*, 6> rest;
  int m = 0;
  for (int i = 0; i < n; ++i) {
    if (i == pivot || same_point(in[i], p0)) continue;
    rest[m++] = &in[i];
  }
  auto before = [&p0](const Point<NT>& a, const Point<NT>& b) {
    const int o = orient(p0, a, b);
    if (o != 0) return o > 0;
    // Same ray from the pivot (the pivot is lowest, so never opposite rays).
    const NT ax = a.x - p0.x, ay = a.y - p0.y, bx = b.x - p0.x, by = b.y - p0.y;
    const NT d = (ax * ax + ay * ay) - (bx * bx + by * by);
    return sign(d) < 0;
  };
  for (int i = 1; i < m; ++i) {
    for (int j = i; j > 0 && before(*rest[j], *rest[j - 1]); --j) std::swap(rest[j], rest[j - 1]);
  }

  std::array<const Point<NT>*, 6> stack;
  int top = 0;
  stack[top++] = &p0;
  for (int i = 0; i < m; ++i) {
    while (top >= 2 && orient(*stack[top - 2], *stack[top - 1], *rest[i]) <= 0) --top;
    stack[top++] = rest[i];
  }
  for (int i = 0; i < top; ++i) h.v[i] = *stack[i];
  h.count = top;
  return h;
}

// m strictly inside the polygon (count >= 3, counterclockwise).
template <class NT>
bool strictly_inside(const Hull<NT>& poly, const Point<NT>& m) {
  const int k = poly.count;
  for (int i = 0; i < k; ++i) {
    if (orient(poly[i], poly[(i + 1) % k], m) <= 0) return false;
  }
  return true;
}

// Does ri(s1 s2) meet the open polygon (count >= 3)? Algorithm 2 of Sec. 3.3
// on finite points: case 1 the midpoint strictly inside; case 2 s crosses the
// relative interior of an edge transversally; case 3 s passes through a
// vertex whose neighbours lie strictly on both sides of s. Complete: if ri(s)
// meets the open polygon but its midpoint does not lie in it, ri(s) crosses the
// boundary at a point of ri(s) where it enters the interior, inside an edge
// (case 2) or at a vertex (case 3). The midpoint test asks for strictly
// positive orientations, not merely equal ones as printed.
template <class NT>
bool segment_meets_polygon(const Hull<NT>& poly, const Point<NT>& s1, const Point<NT>& s2) {
  const int k = poly.count;
  int ts[6];
  int left = 0, right = 0;
  for (int i = 0; i < k; ++i) {
    ts[i] = orient(s1, s2, poly[i]);
    left += ts[i] > 0;
    right += ts[i] < 0;
  }
  if (left == 0 || right == 0) return false;  // the line of s misses the open polygon

  const Point<NT> m = finite_point<NT>(NT((s1.x + s2.x) / NT(2)), NT((s1.y + s2.y) / NT(2)));
  if (strictly_inside(poly, m)) return true;  // case 1

  for (int i = 0; i < k; ++i) {
    const int next = (i + 1) % k;
    if (orient(poly[i], poly[next], s1) * orient(poly[i], poly[next], s2) >= 0) continue;
    if (ts[i] * ts[next] < 0) return true;  // case 2
    const int prev = (i + k - 1) % k;
    if (ts[i] == 0 && ts[prev] * ts[next] < 0) return true;  // case 3
  }
  return false;
}

// Two segments whose relative interiors cross at one point (not collinear).
template <class NT>
bool segments_cross(const Point<NT>& a1, const Point<NT>& a2, const Point<NT>& b1, const Point<NT>& b2) {
  return orient(a1, a2, b1) * orient(a1, a2, b2) < 0 && orient(b1, b2, a1) * orient(b1, b2, a2) < 0;
}

// Step 4: ri(conv P) meets ri(conv N) and P u N spans the plane.
template <class NT>
bool relative_interiors_meet(const Hull<NT>& a, const Hull<NT>& b) {
  const Hull<NT>& lo = a.count <= b.count ? a : b;  // the lower-dimensional one first
  const Hull<NT>& hi = a.count <= b.count ? b : a;
  if (lo.count == 0) return false;  // an empty side
  if (hi.count < 3) {
    if (lo.count < 2) return false;  // point + point or point + segment: collinear
    return segments_cross(lo[0], lo[1], hi[0], hi[1]);
  }
  if (lo.count == 1) return strictly_inside(hi, lo[0]);
  if (lo.count == 2) return segment_meets_polygon(hi, lo[0], lo[1]);
  for (int i = 0; i < lo.count; ++i) {
    if (segment_meets_polygon(hi, lo[i], lo[(i + 1) % lo.count])) return true;
  }
  const Point<NT> m = finite_point<NT>(NT((hi[0].x + hi[1].x + hi[2].x) / NT(3)),
                                       NT((hi[0].y + hi[1].y + hi[2].y) / NT(3)));
  return strictly_inside(lo, m);
}

template <class NT>
NT absolute(const NT& x) {
  return sign(x) < 0 ? NT(-x) : x;
}

template <class NT>
NT larger(const NT& a, const NT& b) {
  return sign(NT(a - b)) < 0 ? b : a;
}

// The offset unit s of the candidate origins (see the header comment).
template <class NT>
NT candidate_step(const ConeGrasp<NT>& g) {
  NT s(0);
  for (int i = 1; i < 3; ++i) {
    for (int j = 0; j < i; ++j) {
      s = larger<NT>(s, absolute<NT>(NT(g.c[i].x - g.c[j].x)));
      s = larger<NT>(s, absolute<NT>(NT(g.c[i].y - g.c[j].y)));
    }
  }
  if (sign(s) == 0) return NT(1);
  return s / NT(64);
}

constexpr int kCandidateOrigins = 13;

// The six primitive wrenches with torques about the chosen origin.
template <class NT>
struct OriginWrenches {
  std::array<NT, 6> fx, fy, tau;
  std::array<int, 6> s{};  // sign(tau), all nonzero when origin >= 0
  int origin = -1;         // index j of the candidate O_j used, -1 if none worked
};

// Step 1. Throws fc::Uncertain only if no candidate works and some candidate
// failed for an uncertain sign.
template <class NT>
OriginWrenches<NT> wrenches_about_candidate_origin(const ConeGrasp<NT>& g) {
  OriginWrenches<NT> out;
  for (int i = 0; i < 3; ++i) {
    out.fx[2 * i] = g.c[i].lx;
    out.fy[2 * i] = g.c[i].ly;
    out.fx[2 * i + 1] = g.c[i].rx;
    out.fy[2 * i + 1] = g.c[i].ry;
  }
  const NT cx = (g.c[0].x + g.c[1].x + g.c[2].x) / NT(3);
  const NT cy = (g.c[0].y + g.c[1].y + g.c[2].y) / NT(3);
  bool uncertain = false;
  NT step(0);
  for (int j = 0; j < kCandidateOrigins; ++j) {
    NT ox = cx, oy = cy;
    if (j > 0) {
      if (j == 1) step = candidate_step(g);
      ox = cx + NT(j) * step;
      oy = cy + NT(j * j) * step;
    }
    bool nonzero = true;
    try {
      for (int w = 0; w < 6 && nonzero; ++w) {
        const ConeContact<NT>& c = g.c[w / 2];
        const NT dx = c.x - ox, dy = c.y - oy;
        out.tau[w] = cross2<NT>(dx, dy, out.fx[w], out.fy[w]);
        out.s[w] = sign(out.tau[w]);
        nonzero = out.s[w] != 0;
      }
    } catch (const Uncertain&) {
      nonzero = false;
      uncertain = true;
    }
    if (nonzero) {
      out.origin = j;
      return out;
    }
  }
  if (uncertain) throw Uncertain();
  return out;
}

}  // namespace bm

template <class NT>
bool bm_force_closure(const ConeGrasp<NT>& g) {
  const bm::OriginWrenches<NT> w = bm::wrenches_about_candidate_origin(g);
  if (w.origin < 0) return false;  // only with a zero cone edge (or thirteen torques rounded to zero)

  // Step 2: twelve divisions.
  std::array<bm::Point<NT>, 6> pos, neg;
  int np = 0, nn = 0;
  for (int i = 0; i < 6; ++i) {
    const bm::Point<NT> d = bm::finite_point<NT>(NT(w.fx[i] / w.tau[i]), NT(w.fy[i] / w.tau[i]));
    if (w.s[i] > 0) pos[np++] = d; else neg[nn++] = d;
  }
  if (np == 0 || nn == 0) return false;  // all wrenches in one open half-space of tau

  // Steps 3 and 4.
  const bm::Hull<NT> hp = bm::graham_scan(pos, np);
  const bm::Hull<NT> hn = bm::graham_scan(neg, nn);
  return bm::relative_interiors_meet(hp, hn);
}

struct BmKernel {
  template <class NT>
  bool operator()(const ConeGrasp<NT>& g) const { return bm_force_closure(g); }
};

}  // namespace fc
