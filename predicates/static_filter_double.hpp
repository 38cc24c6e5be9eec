// The static filter of the division-free NS (ns-hom): plain double
// arithmetic, and one constant error bound per predicate, compared with the
// computed value. Shewchuk's and CGAL's static filters in the form NS-hom
// needs: the bounds are constants because the input is first brought to unit
// size (kernels/static_filter_grasp.hpp), so no magnitude is carried through
// the arithmetic (what SemiStaticDouble does, at one extra operation per
// operation) and the filtered build costs the double build plus a compare per
// sign.
//
// The contract (what the wrapper establishes before the kernel runs): a
// planar cone grasp whose
//   positions   computed |x~| < 2, |x~ - x| <= dP = 2^-51,
//   edges       computed |e~| < 2 (each coordinate), |e~ - e| <= dE = 2^-47,
// x, e the exact values of the same (power-of-two scaled) grasp. And the
// kernel's only signs are those NS-hom takes on the generic path: torques
// tau = d x e (d = p_i - p_0) and orientations of three homogeneous dual
// points. Every other relation (coincidence, order along a line, directions
// at infinity) is reached only after an orientation is exactly zero, which a
// static filter never certifies; for that reason they throw fc::Uncertain here
// (overloads below), and so does any sign the filter cannot certify.
//
// Error model: u = 2^-53; each +, -, * commits at most u|result| + 2^-1074
// (the subnormal term is below 2^-1000 of every margin left below and is not
// written out). For a product of a~ = a + alpha, b~ = b + beta with |a| <= A,
// |b| <= B: |fl(a~ b~) - ab| <= A beta + B alpha + alpha beta + u (A + alpha)(B + beta);
// for a sum the errors add, plus u |result|.
//
// Torque. |d| <= 4.01, error <= 2 dP + 4.01u < 2^-49; |e| <= 2.01.
// Each product: 4.01 * 2^-47 + 2.01 * 2^-49 + 8.1u < 1.17 * 2^-45; the
// difference: 2 * 1.17 * 2^-45 + 16.2u < 2.4 * 2^-45 < 2^-43.7.
//   kTorque = 2^-43 (1.6x margin), and |tau| <= 16.1.
// Orientation det[a; b; c] = a.w (b x c) - b.w (a x c) + c.w (a x b) over
// points of three kinds: dual points (x, y) = +-e, w = +-tau; points at
// infinity (+-e, 0); the interior point s1 + s2 of two dual points
// (|x|, |y| <= 4.02, error <= 2 dE + 4.02u < 1.04 * 2^-46; |w| <= 32.2,
// error <= 2 kTorque + 32.2u < 1.02 * 2^-42). Taking the worst kind for all
// three: each 2D cross (b x c) has |.| <= 32.4 and error
// 2 (2 * 4.02 * 1.04 * 2^-46 + 16.2u) + 32.4u < 0.27 * 2^-40; each term
// w (b x c): 32.2 * 0.27 * 2^-40 + 32.4 * 1.02 * 2^-42 + 1044u < 17 * 2^-40;
// three terms and two roundings of sums below 3200: < 52 * 2^-40 < 2^-34.2.
//   kOrient = 2^-33 (2.3x margin).
// A value whose magnitude exceeds its bound has the sign of the exact value;
// otherwise the sign is uncertain (an exact zero included: the filter never
// certifies 0).
#pragma once

#include <cmath>

#include "predicates/orient.hpp"
#include "predicates/sign.hpp"

namespace fc {

class StaticFilterDouble {
 public:
  static constexpr double kTorque = 0x1p-43;
  static constexpr double kOrient = 0x1p-33;
  // The input contract above.
  static constexpr double kPositionError = 0x1p-51;
  static constexpr double kEdgeError = 0x1p-47;

  StaticFilterDouble() = default;
  StaticFilterDouble(double v) : v_(v) {}  // NOLINT: implicit on purpose (constants, NT(0))
  double value() const { return v_; }

  friend StaticFilterDouble operator+(StaticFilterDouble a, StaticFilterDouble b) { return a.v_ + b.v_; }
  friend StaticFilterDouble operator-(StaticFilterDouble a, StaticFilterDouble b) { return a.v_ - b.v_; }
  friend StaticFilterDouble operator-(StaticFilterDouble a) { return -a.v_; }
  friend StaticFilterDouble operator*(StaticFilterDouble a, StaticFilterDouble b) { return a.v_ * b.v_; }

 private:
  double v_ = 0.0;
};

// The sign of a torque (and of a dual point's w, which is +-tau or exactly 0).
inline int sign(const StaticFilterDouble& x) {
  if (x.value() > StaticFilterDouble::kTorque) return 1;
  if (x.value() < -StaticFilterDouble::kTorque) return -1;
  throw Uncertain();
}

using StaticFilterPoint = HomogeneousPoint<StaticFilterDouble>;

// The orientation, the same expression as the generic orient() (the bound is
// derived for this evaluation order), with its own bound.
FC_HOT_INLINE int orient(const StaticFilterPoint& a, const StaticFilterPoint& b, const StaticFilterPoint& c) {
  const double d = a.w.value() * (b.x.value() * c.y.value() - b.y.value() * c.x.value()) -
                   b.w.value() * (a.x.value() * c.y.value() - a.y.value() * c.x.value()) +
                   c.w.value() * (a.x.value() * b.y.value() - a.y.value() * b.x.value());
  if (d > StaticFilterDouble::kOrient) return 1;
  if (d < -StaticFilterDouble::kOrient) return -1;
  throw Uncertain();
}

// The degenerate relations have no static bound: the next stage decides.
inline bool same_point(const StaticFilterPoint&, const StaticFilterPoint&) { throw Uncertain(); }
inline bool antipodal_at_infinity(const StaticFilterPoint&, const StaticFilterPoint&) { throw Uncertain(); }
inline bool directions_positively_span(const StaticFilterPoint&, const StaticFilterPoint&, const StaticFilterPoint&) {
  throw Uncertain();
}
inline bool between(const StaticFilterPoint&, const StaticFilterPoint&, const StaticFilterPoint&) {
  throw Uncertain();
}

}  // namespace fc
