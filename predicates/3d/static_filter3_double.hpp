// The static filter of the spatial reduction (kernels/3d/reduction3.hpp):
// plain double arithmetic on the input brought to unit size, and one
// constant error bound per predicate, compared with the computed value.
// The pattern of predicates/static_filter_double.hpp (Shewchuk's and CGAL's
// static filters) for the signs the reduction takes before the planar test:
//   the contact plane's normal m = (p_1 - p_0) x (p_2 - p_0)  (collinearity),
//   a circular cone's crossing term D = mu^2 |n|^2 |m|^2 - (1 + mu^2)(n.m)^2,
//   a polyhedral edge's height h = e.m over the contact plane.
// They have different degrees, so one number type with one sign() cannot
// carry all three bounds (SemiStaticDouble carries a magnitude per value
// instead, at one more operation per operation): each predicate here is a
// function in a fixed evaluation order, and its bound is derived for that
// order.
//
// The contract (what kernels/3d/static_filter_grasp3.hpp establishes): every
// input coordinate is its exact value, scaled by a power of two, rounded to
// nearest; positions by one common power of two and each normal and each
// edge by its own, so that computed |p~_k|, |n~_k|, |e~_k| < 2 (the largest
// coordinate of each group in [1, 2)); mu is not scaled and 0 <= mu~ <= 2.
// Then |x~ - x| <= u |x| + eta, u = 2^-53, where eta = 2^-175 covers
// coordinates that are subnormal before or after the scaling (the wrapper
// scales by at most 2^900, see kernels/static_filter_grasp.hpp). The exact
// |x| exceed the bounds 2 above by a factor at most 1 + u; over the degrees
// below (at most 12) that is a factor below 1 + 2^-48, which the margins
// absorb, as they absorb eta and the 2^-1074 an operation may commit in the
// subnormal range (both below 2^-140 of every bound).
//
// Error lemma (Higham, Ch. 3). Evaluate an expression of +, -, * on inputs
// that each carry one rounding (1 + delta), |delta| <= u. Give each input
// k = 1, a sum or difference k = max(k_a, k_b) + 1, a product
// k = k_a + k_b + 1. Every monomial of the computed value then carries at
// most k factors (1 + delta_i), so |computed - exact| <= gamma_k A,
// gamma_k = k u / (1 - k u), where A is the expression evaluated exactly on
// the absolute values of the inputs with every - read as +.
//
// Plane normal (plane_normal3): u_j = p1_j - p0_j, w_j = p2_j - p0_j
// (k = 2, |.| <= 4); m_0 = u_1 w_2 - u_2 w_1 and its two rotations (k = 6,
// A <= 32): error <= gamma_6 32 < 193 u < 2^-45.4.
//   kPlaneNormal = 2^-44 (2.6x margin). |m_j| <= 32.
// Crossing term (cone_crossing3), in this order:
//   mm = (m0 m0 + m1 m1) + m2 m2             k = 15, A <= 3072
//   nn = (n0 n0 + n1 n1) + n2 n2             k = 5,  A <= 12
//   nm = (n0 m0 + n1 m1) + n2 m2             k = 10, A <= 192
//   mu2 = mu mu                              k = 3,  A <= 4
//   a = (mu2 nn) mm                          k = 25, A <= 147456
//   b = (1 + mu2) (nm nm)                    k = 26, A <= 5 * 36864 = 184320
//   D = a - b                                k = 27, A <= 331776
// error <= gamma_27 331776 < 8957953 u < 2^-29.9.
//   kCrossing = 2^-29 (1.87x margin).
// Edge height (edge_height3): h = (e0 m0 + e1 m1) + e2 m2, k = 10,
// A <= 3 * 2 * 32 = 192: error <= gamma_10 192 < 1921 u < 2^-42.09.
//   kEdgeHeight = 2^-41 (2.1x margin).
// A value whose magnitude exceeds its bound has the sign of the exact value;
// otherwise the sign is uncertain (an exact zero included: the filter never
// certifies 0), and the next stage of the filtered policy decides.
#pragma once

#include <array>

namespace fc {

using StaticVector3 = std::array<double, 3>;

struct StaticFilter3 {
  static constexpr double kPlaneNormal = 0x1p-44;
  static constexpr double kCrossing = 0x1p-29;
  static constexpr double kEdgeHeight = 0x1p-41;
  // The contract's largest friction coefficient (mu is not scaled).
  static constexpr double kMaxFriction = 2.0;
};

// The sign a static bound certifies: +1 or -1, or 0 when |v| <= bound,
// which means "uncertain" (a static filter never certifies a zero).
inline int static_sign(double v, double bound) {
  if (v > bound) return 1;
  if (v < -bound) return -1;
  return 0;
}

// m = (p1 - p0) x (p2 - p0), the order the bound above is derived for.
inline StaticVector3 plane_normal3(const StaticVector3& p0, const StaticVector3& p1, const StaticVector3& p2) {
  const double u0 = p1[0] - p0[0], u1 = p1[1] - p0[1], u2 = p1[2] - p0[2];
  const double w0 = p2[0] - p0[0], w1 = p2[1] - p0[1], w2 = p2[2] - p0[2];
  return {u1 * w2 - u2 * w1, u2 * w0 - u0 * w2, u0 * w1 - u1 * w0};
}

// Certified non-collinear contacts: some coordinate of m is beyond its bound.
inline bool certified_plane(const StaticVector3& m) {
  return static_sign(m[0], StaticFilter3::kPlaneNormal) != 0 || static_sign(m[1], StaticFilter3::kPlaneNormal) != 0 ||
         static_sign(m[2], StaticFilter3::kPlaneNormal) != 0;
}

// D of a circular cone (kernels/3d/cone_slice.hpp), the order above.
inline double cone_crossing3(const StaticVector3& n, double mu, const StaticVector3& m) {
  const double mm = (m[0] * m[0] + m[1] * m[1]) + m[2] * m[2];
  const double nn = (n[0] * n[0] + n[1] * n[1]) + n[2] * n[2];
  const double nm = (n[0] * m[0] + n[1] * m[1]) + n[2] * m[2];
  const double mu2 = mu * mu;
  return (mu2 * nn) * mm - (1.0 + mu2) * (nm * nm);
}

// h = e.m, the order above.
inline double edge_height3(const StaticVector3& e, const StaticVector3& m) {
  return (e[0] * m[0] + e[1] * m[1]) + e[2] * m[2];
}

}  // namespace fc
