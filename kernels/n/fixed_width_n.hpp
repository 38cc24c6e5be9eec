// The exact stage of ns-n before GMP: the primitive wrenches scaled to
// integers (each wrench by its own positive integer, which keeps its ray,
// hence the verdict: kernels/n/n_cone_grasp.hpp) in FixedInt<K>, K 64-bit
// limbs on the stack, K chosen from the wrenches' bit lengths before a
// single predicate is evaluated. GMP's exact build (integer_n_wrenches)
// spends its time in allocation and in the rational arithmetic of the
// scaling; this one reads the input's limbs directly.
//
// Scaling without a gcd: the edge (ex, ey) is the integer edge of the
// three-contact fixed-width stage (kernels/fixed_width_grasp.hpp,
// detail::integer_edges, a positive multiple of the rational edge); with the
// position x = p/q, y = r/s the wrench (ex, ey, x ey - y ex) times q (when
// q = s) or q s is
//   (ex q, ey q, p ey - r ex)                 (q = s)
//   (ex q s, ey q s, p s ey - r q ex).
//
// The width. Let every integer wrench coordinate be below 2^W in magnitude;
// dual points and directions at infinity are wrenches or their negations,
// so their coordinates are too. ns-n (kernels/n/ns_n.hpp, dual_hull.hpp,
// direction_cone.hpp) then computes, partial sums and products included:
//   sign(tau), negations                          < 2^W;
//   compare_xy: x_a w_b - x_b w_a                 < 2^(2W+1);
//   cross_sign, dot_sign of two directions        < 2^(2W+1);
//   orient: each cross < 2^(2W+1), each w * cross < 2^(3W+1), the sum of
//   three < 2^(3W+3) (points at infinity have w = 0: no larger);
//   direction_has_overlap: n.p = nx px + ny py < 2^(2W+1), times a w
//   < 2^(3W+1), the difference < 2^(3W+2);
//   farther_left: (lx, ly) = a x b < 2^(2W+1), q2.x q1.w - q1.x q2.w
//   < 2^(2W+1), each product < 2^(4W+2), the sum < 2^(4W+3).
// So every value is below 2^(4W+3): K = ceil((4W + 3) / 64) limbs suffice,
// i.e. W <= 16K - 1; with at most kFixedWidthMaxLimbs = 16 limbs, W <= 255.
// Wider wrenches go to GMP. FixedInt throws on an overflow anyway, so a
// mistake in this count could only cost a detour through GMP.
#pragma once

#include <algorithm>
#include <optional>
#include <vector>

#include "corpus/n/n_grasp.hpp"
#include "kernels/fixed_width_grasp.hpp"
#include "kernels/wrenches.hpp"

namespace fc {

// The limbs ns-n needs for integer wrench coordinates below 2^w, and the
// largest w the fixed-width stage takes.
constexpr int fixed_width_n_limbs(int w) { return (4 * w + 3 + 63) / 64; }
constexpr int kFixedWidthNMaxBits = 16 * kFixedWidthMaxLimbs - 1;
static_assert(fixed_width_n_limbs(kFixedWidthNMaxBits) == kFixedWidthMaxLimbs &&
                  fixed_width_n_limbs(kFixedWidthNMaxBits + 1) > kFixedWidthMaxLimbs,
              "the widest wrenches the stage takes");

// The integer wrenches of one contact in WideInt, in out[0] (left edge) and
// out[1] (right edge; none for a frictionless contact); returns how many.
// Uncertain if a number does not fit.
inline int fixed_width_contact_wrenches(const Contact& c, Wrench<WideInt>* out) {
  ConeContact<WideInt> e;
  detail::integer_edges(c, e);
  const WideInt p = detail::wide_of(c.x.get_num()), r = detail::wide_of(c.y.get_num());
  const WideInt q = detail::wide_of(c.x.get_den());
  WideInt scale = q, tx = p, ty = r;
  if (!detail::same_integer(c.x.get_den(), c.y.get_den())) {
    const WideInt s = detail::wide_of(c.y.get_den());
    scale = q * s;
    tx = p * s;
    ty = r * q;
  }
  out[0] = {e.lx * scale, e.ly * scale, tx * e.ly - ty * e.lx};
  if (frictionless(c)) return 1;
  out[1] = {e.rx * scale, e.ry * scale, tx * e.ry - ty * e.rx};
  return 2;
}

// The integer wrenches in WideInt, in contact order, or nothing if a number
// does not fit.
inline std::optional<std::vector<Wrench<WideInt>>> fixed_width_n_wrenches(const NGrasp& g) {
  try {
    std::vector<Wrench<WideInt>> out;
    out.reserve(2 * g.contacts.size());
    for (const Contact& c : g.contacts) {
      Wrench<WideInt> w[2];
      const int count = fixed_width_contact_wrenches(c, w);
      for (int k = 0; k < count; ++k) out.push_back(w[k]);
    }
    return out;
  } catch (const Uncertain&) {
    return std::nullopt;
  }
}

// The largest bit length of the wrenches' coordinates (W above).
inline int wrench_bits(const std::vector<Wrench<WideInt>>& w) {
  int bits = 0;
  for (const Wrench<WideInt>& x : w) bits = std::max({bits, x.fx.bit_length(), x.fy.bit_length(), x.tau.bit_length()});
  return bits;
}

template <int K>
std::vector<Wrench<FixedInt<K>>> narrowed(const std::vector<Wrench<WideInt>>& w) {
  auto n = [](const WideInt& x) {
    WideInt::Limb l[kFixedWidthMaxLimbs];
    for (int i = 0; i < x.limbs(); ++i) l[i] = x.limb(i);
    return FixedInt<K>::from_limbs(l, x.limbs(), x.sign() < 0);
  };
  std::vector<Wrench<FixedInt<K>>> out;
  out.reserve(w.size());
  for (const Wrench<WideInt>& x : w) out.push_back({n(x.fx), n(x.fy), n(x.tau)});
  return out;
}

// The kernel's verdict on the fixed-width integer wrenches, or nothing when
// they need more than kFixedWidthMaxLimbs limbs (GMP decides those). The
// kernel must be one whose predicates the bound above covers (ns-n).
template <class Kernel>
std::optional<bool> fixed_width_n_force_closure(const Kernel& kernel, const NGrasp& g) {
  const std::optional<std::vector<Wrench<WideInt>>> wide = fixed_width_n_wrenches(g);
  if (!wide) return std::nullopt;
  const int bits = wrench_bits(*wide);
  if (bits > kFixedWidthNMaxBits) return std::nullopt;
  const int limbs = fixed_width_n_limbs(bits);
  try {
    if (limbs <= 4) return kernel(narrowed<4>(*wide));
    if (limbs <= 8) return kernel(narrowed<8>(*wide));
    if (limbs <= 12) return kernel(narrowed<12>(*wide));
    return kernel(*wide);
  } catch (const Uncertain&) {  // an overflow the bound rules out: GMP decides
  }
  return std::nullopt;
}

}  // namespace fc
