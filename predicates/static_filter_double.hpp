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
// static filter never certifies; for that reason they are uncertain here
// (overloads below), and so is any sign the filter cannot certify (thrown or
// flagged, by the form: see below).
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
//
// Two forms with the same arithmetic and bounds:
//   StaticFilterDouble    throws fc::Uncertain on an uncertain sign (any
//                         kernel, any caller);
//   FlaggingStaticDouble  the no-throw protocol of predicates/sign.hpp: an
//                         uncertain sign is flagged and answered by the sign
//                         of the computed value, taken as +1 or -1 (never 0).
// Why NS-hom (kernels/ns/ns.hpp) may run on FlaggingStaticDouble to its end
// on ANY such sequence of signs, and why an unflagged run is the exact one:
//  - every sign it returns is +1 or -1, torques and orientations alike;
//  - step 2 stores the four torque signs once (s[0..3]) and derives every
//    count and index from that array, so with positive + negative = 4 and
//    both >= 1 (else it returns) each grouping puts exactly 4 points in the
//    hull array and 2 in the segment, whatever the signs;
//  - four_point_hull sees four nonzero orientations, so it takes the generic
//    hull (fixed indices 0..3, 3 or 4 vertices) and never the degenerate
//    hull (the only code with data-dependent index searches, e.g. a base
//    point that may not exist); the degenerate relations below are thus
//    unreachable, and if reached they flag and answer false;
//  - segment_meets_hull then runs on a Polygon of 3 or 4 vertices: loops
//    bounded by the vertex count, indices within its cycle arrays;
//  - everything else is arithmetic on doubles: no division, no index taken
//    from a value; an inf or NaN only makes signs uncertain (NaN compares
//    false with the bound), never UB.
// So the run ends, with some verdict; if no sign was flagged, every sign it
// took is the exact one, nonzero, so the exact evaluation takes the same
// (generic) path and returns the same verdict.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

#include "predicates/orient.hpp"
#include "predicates/sign.hpp"
#include "support/compiler_hints.hpp"


namespace fc {

namespace detail {
struct ThrowOnUncertain {
  [[noreturn]] static int uncertain(double) { throw Uncertain(); }
};
struct FlagOnUncertain {
  // Out of line and cold: the certain branch stays a compare and a select.
  static int uncertain(double v) {
    flag_uncertain_sign();
    return v > 0.0 ? 1 : -1;
  }
};
}  // namespace detail

template <class OnUncertain>
class BasicStaticFilterDouble {
 public:
  static constexpr double kTorque = 0x1p-43;
  static constexpr double kOrient = 0x1p-33;
  // The input contract above.
  static constexpr double kPositionError = 0x1p-51;
  static constexpr double kEdgeError = 0x1p-47;

  BasicStaticFilterDouble() = default;
  BasicStaticFilterDouble(double v) : v_(v) {}  // NOLINT: implicit on purpose (constants, NT(0))
  double value() const { return v_; }

  friend BasicStaticFilterDouble operator+(BasicStaticFilterDouble a, BasicStaticFilterDouble b) {
    return a.v_ + b.v_;
  }
  friend BasicStaticFilterDouble operator-(BasicStaticFilterDouble a, BasicStaticFilterDouble b) {
    return a.v_ - b.v_;
  }
  friend BasicStaticFilterDouble operator-(BasicStaticFilterDouble a) { return -a.v_; }
  friend BasicStaticFilterDouble operator*(BasicStaticFilterDouble a, BasicStaticFilterDouble b) {
    return a.v_ * b.v_;
  }

  // The sign of v under `bound`, or OnUncertain's answer. One predictable
  // branch (on certainty, nearly always taken the same way) and a
  // branch-free sign: the signs of orientations are data, and a branch on
  // each (v > bound, then v < -bound) mispredicts about every other call,
  // which made this build cost twice the double one (whose sign is
  // branch-free). NaN fails the compare: uncertain.
  static int certified_sign(double v, double bound) {
    if (FC_UNLIKELY(!(std::fabs(v) > bound))) return OnUncertain::uncertain(v);
    return sign_bit_sign(v);
  }
  // +1 or -1 from the sign bit, in integer operations: GCC turns
  // 2 * (v > 0) - 1 back into a branch.
  static int sign_bit_sign(double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    return 1 - 2 * static_cast<int>(bits >> 63);
  }

 private:
  double v_ = 0.0;
};

using StaticFilterDouble = BasicStaticFilterDouble<detail::ThrowOnUncertain>;
using FlaggingStaticDouble = BasicStaticFilterDouble<detail::FlagOnUncertain>;

// The sign of a torque (and of a dual point's w, which is +-tau or exactly 0).
template <class U>
inline int sign(const BasicStaticFilterDouble<U>& x) {
  return BasicStaticFilterDouble<U>::certified_sign(x.value(), BasicStaticFilterDouble<U>::kTorque);
}

using StaticFilterPoint = HomogeneousPoint<StaticFilterDouble>;
using FlaggingStaticPoint = HomogeneousPoint<FlaggingStaticDouble>;

// The orientation, the same expression as the generic orient() (the bound is
// derived for this evaluation order), with its own bound.
template <class U>
FC_HOT_INLINE int orient(const HomogeneousPoint<BasicStaticFilterDouble<U>>& a,
                         const HomogeneousPoint<BasicStaticFilterDouble<U>>& b,
                         const HomogeneousPoint<BasicStaticFilterDouble<U>>& c) {
  const double d = a.w.value() * (b.x.value() * c.y.value() - b.y.value() * c.x.value()) -
                   b.w.value() * (a.x.value() * c.y.value() - a.y.value() * c.x.value()) +
                   c.w.value() * (a.x.value() * b.y.value() - a.y.value() * b.x.value());
  return BasicStaticFilterDouble<U>::certified_sign(d, BasicStaticFilterDouble<U>::kOrient);
}

// The degenerate relations have no static bound: the next stage decides.
// (For FlaggingStaticDouble they are unreachable, see above; reached, they
// flag the run and answer false.)
template <class U>
inline bool no_static_relation() {
  BasicStaticFilterDouble<U>::certified_sign(0.0, 1.0);
  return false;
}
template <class U>
inline bool same_point(const HomogeneousPoint<BasicStaticFilterDouble<U>>&,
                       const HomogeneousPoint<BasicStaticFilterDouble<U>>&) {
  return no_static_relation<U>();
}
template <class U>
inline bool antipodal_at_infinity(const HomogeneousPoint<BasicStaticFilterDouble<U>>&,
                                  const HomogeneousPoint<BasicStaticFilterDouble<U>>&) {
  return no_static_relation<U>();
}
template <class U>
inline bool directions_positively_span(const HomogeneousPoint<BasicStaticFilterDouble<U>>&,
                                       const HomogeneousPoint<BasicStaticFilterDouble<U>>&,
                                       const HomogeneousPoint<BasicStaticFilterDouble<U>>&) {
  return no_static_relation<U>();
}
template <class U>
inline bool between(const HomogeneousPoint<BasicStaticFilterDouble<U>>&,
                    const HomogeneousPoint<BasicStaticFilterDouble<U>>&,
                    const HomogeneousPoint<BasicStaticFilterDouble<U>>&) {
  return no_static_relation<U>();
}

}  // namespace fc
