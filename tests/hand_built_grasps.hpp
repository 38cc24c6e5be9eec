// Hand-built grasps that several kernel tests share, each with the derivation
// of its exact verdict beside it: clear force closure, clear non-force
// closure, and grasps exactly on the boundary or with a flat hull, where the
// kernels' blind spots show. Grasps only one test uses stay in that test.
#pragma once

#include "corpus/grasp.hpp"
#include "test_support.hpp"

namespace fc::test {

// --- Force closure ------------------------------------------------------------

// Three contacts on the circle of radius 100 at about 0, 120 and 240 degrees
// (exact rational points: 33^2 + 56^2 = 65^2, so (-660/13, +-1120/13) is on
// the circle, at 120.5 and 239.5 degrees), inward normals n_i = -p_i.
//
// Verdict: force closure for EVERY mu > 0. Torques about the centre: p_i x
// n_i = 0, and p_i x rot90(n_i) = -p_i x rot90(p_i) = -|p_i|^2, so the edge
// n_i - mu rot90(n_i) has torque +mu 10^4 and n_i + mu rot90(n_i) has -mu 10^4.
// With lambda = (1320, 1300, 1300) > 0, sum lambda_i n_i = 0 (first
// coordinate -132000 + 2 * 1300 * 660/13 = 0), hence also sum lambda_i
// rot90(n_i) = 0. So sum lambda_i (right edge)_i = (0, 0, +) and sum
// lambda_i (left edge)_i = (0, 0, -): the cone of the wrenches contains both
// torque directions. Each left + right edge pair gives (2 n_i, 0), and the
// n_i positively span the plane (a positive combination is 0 and n_0, n_1
// are independent), so the cone contains the plane tau = 0 as well: it is
// R^3. A tiny mu changes nothing in this argument (the three normals' lines
// of action meet at the centre, but friction still supplies both torques).
// At mu = 1 the margin is wide.
inline Grasp circle_120(const char* mu) {
  return grasp(normal("100", "0", "-100", "0", mu),
               normal("-660/13", "1120/13", "660/13", "-1120/13", mu),
               normal("-660/13", "-1120/13", "660/13", "1120/13", mu));
}

// Antipodal fingers at (-1, 0), (1, 0), normals (1, 0), (-1, 0), mu = 1/2,
// plus a third finger at (0, 3) pushing down. The four wrenches of the first
// two, (1, m, -m), (1, -m, m), (-1, -m, -m), (-1, m, m) with m = 1/2, sum to
// zero and any three of them are independent (det = 4 m^2), so the origin is
// the centroid of a full tetrahedron: strictly inside already. More wrenches
// only enlarge the hull: force closure, whatever the third finger does.
inline Grasp antipodal_plus_third() {
  return grasp(normal("-1", "0", "1", "0", "1/2"), normal("1", "0", "-1", "0", "1/2"),
               normal("0", "3", "0", "-1", "1/2"));
}

// --- Not force closure, far from the boundary ---------------------------------

// Every normal is (1, 0) and mu = 1/2: every edge has fx = 1 > 0, so the plane
// fx = 0 separates the origin strictly from all six wrenches: NOT FC, and
// far from the boundary. All six wrenches lie in the plane fx = 1: the hull is
// flat (a kernel with a rank test rejects it before anything else).
inline Grasp all_push_right() {
  return grasp(normal("0", "0", "1", "0", "1/2"), normal("0", "3", "1", "0", "1/2"),
               normal("2", "-1", "1", "0", "1/2"));
}

// Every edge has fx >= 1 (normals (2,1), (2,-1), (1,0) turned by at most
// atan(1/5)): the plane fx = 0 separates the origin from the hull, NOT FC.
// Unlike all_push_right, whose wrenches all have fx = 1 (a flat hull), this
// hull is full-dimensional.
inline Grasp push_right_spread() {
  return grasp(normal("0", "0", "2", "1", "1/5"), normal("0", "3", "2", "-1", "1/5"),
               normal("2", "-1", "1", "0", "1/5"));
}

// Normals (1,4), (-1,4), (0,1) with mu = 1/5: every cone edge n +- mu*rot90(n)
// has fy > 0 (e.g. (1,4) gives (0.2, 4.2) and (1.8, 3.8)), so no
// combination of contact forces has fy < 0. Not force closure.
inline Grasp all_forces_up() {
  return grasp(normal("-1", "0", "1", "4", "1/5"), normal("1", "0", "-1", "4", "1/5"),
               normal("0", "3", "0", "1", "1/5"));
}

// Both edges of every contact turn counterclockwise from the direction
// towards the centre, so every torque about the centre is > 0: torques
// (x fy - y fx) are 100, 200 | 100, 200 | 100, 300. The forces alone span the
// plane, but no negative torque can be produced: NOT force closure.
inline Grasp all_torques_positive() {
  return grasp(cone("100", "0", "-1", "1", "-1", "2"), cone("0", "100", "-1", "-1", "-2", "-1"),
               cone("-100", "-100", "1", "0", "2", "-1"));
}

// Paper Fig. 8: three contacts at x = 0, 1, 3 on one flat face y = 0, equal
// normals (0, 1). Every force has fy = 1 (edges (-mu, 1), (mu, 1)), so all
// wrenches lie in the plane fy = 1 (a flat hull) away from the origin. NOT
// force closure, for every mu.
inline Grasp fig8_flat_face(const char* mu) {
  return grasp(normal("0", "0", "0", "1", mu), normal("1", "0", "0", "1", mu), normal("3", "0", "0", "1", mu));
}

// --- Exactly on the boundary, or a flat hull through the origin ---------------

// Origin on a facet. Contact 0 at (0,0) with edges (0,1), (1,0) and contact
// 1 at (1,1) with edge (-1,-1) give three wrenches of zero torque:
// (0,1,0), (1,0,0), (-1,-1,0), whose centroid is the origin. The other three
// wrenches have positive torque: contact 1's edge (-1,0) at (1,1) has
// tau = 1*0 - 1*(-1) = 1, contact 2 at (0,2) has tau = 0 - 2*(-1) = 2 for
// both its edges (-1,-1) and (-1,0). So tau >= 0 on the hull, the plane
// tau = 0 supports it, and the origin is in the relative interior of that
// facet: on the boundary, NOT FC.
inline Grasp facet_boundary() {
  return grasp(cone("0", "0", "0", "1", "1", "0"), cone("1", "1", "-1", "-1", "-1", "0"),
               cone("0", "2", "-1", "-1", "-1", "0"));
}

// Origin on an edge. With every contact on the x axis, tau = x*fy. The
// wrenches are (1,1,0), (1,0,0) at (0,0); (-1,0,0), (-1,1,2) at (2,0);
// (-1,1,1), (0,1,1) at (1,0). All have fy >= 0 and tau >= 0, so the hull lies
// in the wedge fy >= 0, tau >= 0, and it holds the origin as the midpoint of
// (1,0,0) and (-1,0,0), which lie on the wedge's edge: NOT FC.
inline Grasp edge_boundary() {
  return grasp(cone("0", "0", "1", "1", "1", "0"), cone("2", "0", "-1", "0", "-1", "1"),
               cone("1", "0", "-1", "1", "0", "1"));
}

// A hull of lower dimension (paper Sec. 4.2: degenerate hulls). All three
// contacts at (1,2): every wrench is (f, p x f) with the same p, a linear
// image of the force, so the six wrenches lie in one plane through the
// origin. The normals (1,0), (-1,1), (-1,-1) already positively span the
// plane (1*(1,0) + (-1,1)/2 + (-1,-1)/2 = 0), so the origin is in the relative
// interior of a flat hull: NOT FC.
inline Grasp copunctual_flat() {
  return grasp(normal("1", "2", "1", "0", "1/2"), normal("1", "2", "-1", "1", "1/2"),
               normal("1", "2", "-1", "-1", "1/2"));
}

// The same kind of hull with the paper's mu: all three contacts at the origin
// with normals (1,0), (-1,0), (0,1), mu = 1120/6351. Zero torques, and the
// forces positively span the plane tau = 0, so the origin is in the relative
// interior of a flat hull: NOT FC.
inline Grasp copunctual_at_origin() {
  const char* m = "1120/6351";
  return grasp(normal("0", "0", "1", "0", m), normal("0", "0", "-1", "0", m), normal("0", "0", "0", "1", m));
}

}  // namespace fc::test
