// ns-n: the force-dual test for any number of planar contacts (paper Sec.
// 3.4), division-free and in O(N log N), written once over the number type.
//
// Dual points (paper Sec. 2), homogeneous as in ns-hom: a wrench w = (f, tau)
// with tau > 0 is the positive point w, one with tau < 0 the negative point
// -w, one with tau = 0 the point at infinity in the direction f (positive,
// as paper step 3 says). Let A be the positive finite points, B the negative
// ones, Z the directions at infinity, K = cone(Z).
//
// The condition tested. The wrenches fail to positively span R^3 iff some
// c = (a, b, d) != 0 has c . w >= 0 for every wrench. With n = -(a, b) this
// reads: max_A n.x <= -d <= min_B n.x and n.z <= 0 for z in Z; (a, b) = 0
// means A or B is empty. So, with A and B nonempty, force closure iff
//     G(n) = max_A n.x - min_B n.x > 0   for every n != 0 in the polar
//     cone K° = {n : n.z <= 0 for all z in Z},
// i.e. no line weakly separates the positive hull conv(A) + K from conv(B);
// G is the support function of the Minkowski difference D = conv(A) -
// conv(B) + K, and the condition is "the origin is in the interior of D",
// the paper's Minkowski-difference test, which also requires the hulls'
// relative interiors to meet and the dual points not to lie on one line
// (docs/input.md: a flat hull is not force closure). G is piecewise linear
// on the circle of directions; its minimum over the arc K° is at an end of
// the arc or at a breakpoint, and the breakpoints are the outward normals of
// the edges of conv(A) and the inward normals of the edges of conv(B). So
// it suffices to test:
//   - for each edge a -> a' of conv(A) whose normal lies in K°: some vertex
//     of conv(B) strictly left of it (inside); likewise for each edge of
//     conv(B) and the vertices of conv(A): EdgeSeparates otherwise;
//   - the ends of the arc K° (when K is not empty): G > 0 there.
// The extreme vertex for the edges in counterclockwise order moves
// monotonically (rotating calipers), so after the two hulls (O(N log N))
// the test is O(N).
//
// Every degenerate hull case, by name (NsNTrace records which one a grasp
// took; the tests build each):
//   EmptySide            no positive or no negative dual point (every torque
//                        >= 0, or every torque <= 0): not force closure;
//   repeated points      merged by the hull (HullShape counts distinct ones);
//   collinear points     a hull that is a Segment has both directed edges;
//   SinglePoints         both hulls single points and no point at infinity:
//                        every dual point on one line, never force closure;
//   points at infinity   by the shape of K (kernels/n/direction_cone.hpp):
//     ZeroTorqueWedge      K pointed: the positive hull has two rays; the
//                          arc K° has two ends, edges are filtered by it;
//     ZeroTorqueLine       K a line: the positive hull contains lines; K° is
//                          two opposite directions, tested directly;
//     ZeroTorqueHalfPlane  K a half-plane: so is the hull; K° one direction;
//     ZeroTorqueSpan       K is the plane: the positive hull is the whole
//                          plane and meets any negative point: force closure.
// Each sign is that of a polynomial of degree <= 10 in the input numbers.
#pragma once

#include <cstddef>
#include <vector>

#include "kernels/n/direction_cone.hpp"
#include "kernels/n/dual_predicates_n.hpp"
#include "kernels/n/dual_hull.hpp"
#include "kernels/n/n_cone_grasp.hpp"

namespace fc {

enum class NsNCase {
  EmptySide,
  SinglePoints,
  NoZeroTorque,  // K empty, the general case
  ZeroTorqueWedge,
  ZeroTorqueLine,
  ZeroTorqueHalfPlane,
  ZeroTorqueSpan,
};

struct NsNTrace {
  NsNCase path = NsNCase::EmptySide;
  HullShape positive = HullShape::Point, negative = HullShape::Point;
  std::size_t positive_vertices = 0, negative_vertices = 0;
  bool force_closure = false;
};

namespace ns_n_detail {

template <class NT>
using HP = HomogeneousPoint<NT>;

// farther_left_sign (kernels/n/dual_predicates_n.hpp) for the calipers.
// Which of two nearly equally far vertices the calipers keep does not
// matter, only that the one kept is certainly inside when some vertex is; so
// an uncertain comparison here (a number type that cannot decide,
// fc::Uncertain) is not passed on: it sets *doubt, and the caller passes
// Uncertain on only if it would otherwise conclude "separated".
template <class NT>
int farther_left(const HP<NT>& a, const HP<NT>& b, const HP<NT>& q1, const HP<NT>& q2, bool* doubt) {
  try {
    return farther_left_sign(a, b, q1, q2);
  } catch (const Uncertain&) {
    *doubt = true;
    return 0;
  }
}

// For each edge h[i] -> h[i+1] of the counterclockwise hull h that
// wanted(a, a') selects: does some vertex of `other` lie strictly left of
// its line? False as soon as one selected edge has none (its line weakly
// separates). A segment has its two directed edges, a point none.
template <class NT, class Wanted>
bool every_edge_has_other_inside(const std::vector<HP<NT>>& h, const std::vector<HP<NT>>& other, Wanted wanted) {
  const std::size_t m = h.size(), k = other.size();
  if (m < 2) return true;
  const bool calipers = m >= 3 && k >= 3;
  std::size_t j = 0;
  // An advance that stopped at an uncertain step may leave j short of the
  // farthest vertex, and for the next edge j may then sit on the far side's
  // decreasing arc, where "advance on a certain gain" stops at once at a
  // vertex that is not the farthest: a certain "separated" that is wrong
  // (interval builds said 0 on force-closure grasps). So after a doubt the
  // next edge scans every vertex again.
  bool lagging = false;
  for (std::size_t i = 0; i < m; ++i) {
    const HP<NT>& a = h[i];
    const HP<NT>& b = h[(i + 1) % m];
    bool doubt = false;
    if (calipers && i > 0 && !lagging) {
      // The farthest vertex for this edge is at or after the previous one;
      // advance only on a certain gain, so j never passes the farthest.
      for (std::size_t steps = 0; steps < k && farther_left(a, b, other[j], other[(j + 1) % k], &doubt) > 0; ++steps)
        j = (j + 1) % k;
    } else {
      j = 0;
      for (std::size_t t = 1; t < k; ++t)
        if (farther_left(a, b, other[j], other[t], &doubt) > 0) j = t;
    }
    lagging = doubt;
    if (!wanted(a, b) || orient(a, b, other[j]) > 0) continue;
    // Near-ties were passed: the next vertex may be the farther one.
    if (doubt && k > 1 && orient(a, b, other[(j + 1) % k]) > 0) continue;
    if (doubt) throw Uncertain();
    return false;
  }
  return true;
}

// G(n) > 0 for the direction n = (nx, ny): max over A of n.x beats min over
// B of n.x, the values n.x = (n . (x, y)) / w compared cross-multiplied.
template <class NT>
bool direction_has_overlap(const NT& nx, const NT& ny, const std::vector<HP<NT>>& a, const std::vector<HP<NT>>& b) {
  const Direction<NT> n{nx, ny};
  auto greater = [&](const HP<NT>& p, const HP<NT>& q) { return support_order_sign(n, p, q) > 0; };
  std::size_t ia = 0, ib = 0;
  for (std::size_t t = 1; t < a.size(); ++t)
    if (greater(a[t], a[ia])) ia = t;
  for (std::size_t t = 1; t < b.size(); ++t)
    if (greater(b[ib], b[t])) ib = t;
  return greater(a[ia], b[ib]);
}

}  // namespace ns_n_detail

// The test on the primitive wrenches themselves (any positive multiples of
// them give the same trace).
template <class NT>
NsNTrace ns_n_trace_of_wrenches(const std::vector<Wrench<NT>>& wrenches) {
  using namespace ns_n_detail;
  NsNTrace t;
  std::vector<HP<NT>> pos, neg;
  std::vector<Direction<NT>> zero;
  for (const Wrench<NT>& w : wrenches) {
    const int s = sign(w.tau);
    if (s > 0) pos.push_back({w.fx, w.fy, w.tau});
    else if (s < 0) neg.push_back({NT(-w.fx), NT(-w.fy), NT(-w.tau)});
    else zero.push_back({w.fx, w.fy});
  }
  if (pos.empty() || neg.empty()) return t;  // EmptySide

  const DirectionCone<NT> k = direction_cone(zero);
  if (k.kind == DirectionConeKind::Plane) {
    t.path = NsNCase::ZeroTorqueSpan;
    t.force_closure = true;
    return t;
  }
  const std::vector<HP<NT>> ha = dual_hull(pos), hb = dual_hull(neg);
  t.positive_vertices = ha.size();
  t.negative_vertices = hb.size();
  t.positive = hull_shape(ha.size());
  t.negative = hull_shape(hb.size());

  const HP<NT> lo{k.lo.x, k.lo.y, NT(0)}, hi{k.hi.x, k.hi.y, NT(0)};
  switch (k.kind) {
    case DirectionConeKind::Empty: {
      t.path = NsNCase::NoZeroTorque;
      if (ha.size() == 1 && hb.size() == 1) {
        t.path = NsNCase::SinglePoints;
        return t;
      }
      auto all = [](const HP<NT>&, const HP<NT>&) { return true; };
      t.force_closure = every_edge_has_other_inside(ha, hb, all) && every_edge_has_other_inside(hb, ha, all);
      return t;
    }
    case DirectionConeKind::Pointed: {
      t.path = NsNCase::ZeroTorqueWedge;
      // The arc K° runs from rot90(hi) to rot-90(lo); an edge's outward
      // normal lies in it iff lo and hi point weakly to the hull's side of
      // the edge (for conv(B): to the other side).
      auto in_arc_a = [&](const HP<NT>& a, const HP<NT>& b) { return orient(a, b, lo) >= 0 && orient(a, b, hi) >= 0; };
      auto in_arc_b = [&](const HP<NT>& a, const HP<NT>& b) { return orient(a, b, lo) <= 0 && orient(a, b, hi) <= 0; };
      t.force_closure = direction_has_overlap(NT(-k.hi.y), k.hi.x, ha, hb) &&
                        direction_has_overlap(k.lo.y, NT(-k.lo.x), ha, hb) &&
                        every_edge_has_other_inside(ha, hb, in_arc_a) && every_edge_has_other_inside(hb, ha, in_arc_b);
      return t;
    }
    case DirectionConeKind::Line:
      // K° = the two normals of the line.
      t.path = NsNCase::ZeroTorqueLine;
      t.force_closure = direction_has_overlap(NT(-k.lo.y), k.lo.x, ha, hb) &&
                        direction_has_overlap(k.lo.y, NT(-k.lo.x), ha, hb);
      return t;
    case DirectionConeKind::HalfPlane: {
      // K = {x : side * cross(lo, x) >= 0}; K° = the outward normal.
      t.path = NsNCase::ZeroTorqueHalfPlane;
      const NT nx = k.side > 0 ? k.lo.y : NT(-k.lo.y), ny = k.side > 0 ? NT(-k.lo.x) : k.lo.x;
      t.force_closure = direction_has_overlap(nx, ny, ha, hb);
      return t;
    }
    case DirectionConeKind::Plane: break;
  }
  return t;
}

template <class NT>
NsNTrace ns_n_trace(const NConeGrasp<NT>& g) {
  return ns_n_trace_of_wrenches(n_primitive_wrenches(g));
}

template <class NT>
bool ns_n_force_closure(const NConeGrasp<NT>& g) {
  return ns_n_trace(g).force_closure;
}

// The kernel as a function object, for evaluate_n<Policy>(kernel, grasp).
struct NsNKernel {
  static constexpr bool division_free = true;  // every sign is a polynomial's
  // Each wrench times its own positive number: the rays are unchanged, so
  // the exact build may run on integer wrenches (integer_n_wrenches).
  static constexpr bool exact_on_integers = true;
  // Every sign is an input's or one of the point predicates of
  // kernels/n/dual_predicates_n.hpp, orient or compare_xy: the certified
  // stage (kernels/n/certified_n.hpp) may decide them one by one.
  static constexpr bool certifies_predicates = true;
  template <class NT>
  bool operator()(const NConeGrasp<NT>& g) const { return ns_n_force_closure(g); }
  template <class NT>
  bool operator()(const std::vector<Wrench<NT>>& w) const { return ns_n_trace_of_wrenches(w).force_closure; }
};

}  // namespace fc
