// The orientation of three points of the force-dual plane, any of which may be
// at infinity (paper Sec. 3.1): +1 if (a, b, c) turn counterclockwise, i.e. c
// lies left of the directed line a -> b; -1 if clockwise; 0 if collinear.
// For ordinary points this is sgn((b - a) x (c - a)), the paper's
// sgn(ab x ac).
//
// Homogeneous points: the sign of det[a; b; c]. With w >= 0 this is exactly
// the paper's extended cross product, rules 1-4 included (the three-infinite
// case gives 0): every rule is the determinant with some w set to 0.
// Flagged points: the paper's rules, one branch per pattern of flags, so that
// the "NS" build computes what the paper's implementation computes.
#pragma once

// number_types.hpp declares every fc::sign overload; they must be visible
// here, before the templates below are defined (mpq_class is not in namespace
// fc, so argument-dependent lookup would not find its overload later).
#include "predicates/dual_point.hpp"
#include "predicates/number_types.hpp"
#include "support/compiler_hints.hpp"

namespace fc {

// Cross product of two plane vectors, the one primitive everything uses.
template <class NT>
inline NT cross2(const NT& ax, const NT& ay, const NT& bx, const NT& by) {
  return ax * by - ay * bx;
}

template <class NT>
FC_HOT_INLINE int orient(const HomogeneousPoint<NT>& a, const HomogeneousPoint<NT>& b, const HomogeneousPoint<NT>& c) {
  // Expanded along the w column; the w == 1 case is (b-a)x(c-a).
  const NT d = a.w * cross2(b.x, b.y, c.x, c.y) - b.w * cross2(a.x, a.y, c.x, c.y) +
               c.w * cross2(a.x, a.y, b.x, b.y);
  return sign(d);
}

template <class NT>
FC_HOT_INLINE int orient(const FlaggedPoint<NT>& a, const FlaggedPoint<NT>& b, const FlaggedPoint<NT>& c) {
  // The rule for each pattern of flags, as selections rather than a switch:
  // NS calls this with flag patterns that vary from call to call, and an
  // indirect jump on them mispredicts most of the time. Each selected operand
  // is the very value the rule uses, so the result is the rule's, bit for bit.
  if (!a.infinite) {
    // All ordinary: (b-a)x(c-a). c at infinity: (b-a)x w(c). b at infinity:
    // w(b)x(c-a). Both: w(b)x w(c).
    const NT xx = b.infinite ? b.x : NT(b.x - a.x), xy = b.infinite ? b.y : NT(b.y - a.y);
    const NT yx = c.infinite ? c.x : NT(c.x - a.x), yy = c.infinite ? c.y : NT(c.y - a.y);
    return sign(cross2(xx, xy, yx, yy));
  }
  if (b.infinite) {
    // a, b at infinity: w(a)x w(b); all three: collinear.
    return c.infinite ? 0 : sign(cross2(a.x, a.y, b.x, b.y));
  }
  // a at infinity: (c-b)x w(a); a and c at infinity: w(c)x w(a).
  const NT xx = c.infinite ? c.x : NT(c.x - b.x), xy = c.infinite ? c.y : NT(c.y - b.y);
  return sign(cross2(xx, xy, a.x, a.y));
}

}  // namespace fc
