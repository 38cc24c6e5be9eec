// The signs ns-n (kernels/n/ns_n.hpp) takes besides orient and compare_xy
// (predicates/orient.hpp, kernels/n/dual_hull.hpp), each a predicate of
// whole dual points and directions rather than an expression in the
// kernel: so that a number type can decide a predicate its double bound
// leaves uncertain by evaluating that predicate alone exactly
// (kernels/n/certified_n.hpp). Every one is homogeneous of degree 1 in each
// point (a point times a positive number keeps the sign) and invariant
// under diag(1, 1, L), L > 0, on the points (torques times one common
// factor); the exact stages and the power-of-two rescale rely on that.
#pragma once

#include "kernels/n/direction_cone.hpp"
#include "predicates/dual_point.hpp"
#include "predicates/orient.hpp"

namespace fc {

// The sign of how much farther left of the line a -> b the finite point q2
// lies than q1: with l = (a x b).xy, the sign of l.q2 / q2.w - l.q1 / q1.w,
// cross-multiplied by the positive w's.
template <class NT>
int farther_left_sign(const HomogeneousPoint<NT>& a, const HomogeneousPoint<NT>& b, const HomogeneousPoint<NT>& q1,
                      const HomogeneousPoint<NT>& q2) {
  const NT lx = a.y * b.w - a.w * b.y, ly = a.w * b.x - a.x * b.w;
  return sign(NT(lx * NT(q2.x * q1.w - q1.x * q2.w) + ly * NT(q2.y * q1.w - q1.y * q2.w)));
}

// The sign of n.p / p.w - n.q / q.w for finite points p, q and a direction
// n, cross-multiplied by the positive w's.
template <class NT>
int support_order_sign(const Direction<NT>& n, const HomogeneousPoint<NT>& p, const HomogeneousPoint<NT>& q) {
  const NT np = n.x * p.x + n.y * p.y, nq = n.x * q.x + n.y * q.y;
  return sign(NT(np * q.w - nq * p.w));
}

}  // namespace fc
