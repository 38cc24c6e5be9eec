// The cheapest exact stage of NS-hom: the grasp scaled to integers (the
// scaling of kernels/integer_cone_grasp.hpp: positions by one positive
// number, each cone edge by its own, which keeps the verdict) built straight
// from the rationals' limbs, without a GMP operation, into SmallInt
// (predicates/small_int.hpp) when NS-hom's bound allows, else into
// FixedInt<K> on the stack.
//
// Every input q is written A/B * 2^E with A, B odd (a double is exactly
// such a number, with |A| < 2^53 and B = 1). A group of numbers scaled by
// one factor (the six position coordinates; the two coordinates of an edge)
// is multiplied by the lcm of its odd denominators and by 2^-Emin, Emin the
// least exponent of the group's nonzero terms: a power of two is a positive
// factor like any other, so the 2^+-700 of the scaled corpus family costs
// nothing, where the integer scaling of the GMP stages makes integers of
// 700 bits of it. An edge from a normal n = (A/B 2^a, C/D 2^c) and
// mu = M/F 2^m, with G = lcm(B, D), is multiplied by G F 2^-min:
//   t1 = A (G/B) F 2^a   (nx)        t2 = M C (G/D) 2^(m+c)   (mu ny)
//   t3 = C (G/D) F 2^c   (ny)        t4 = M A (G/B) 2^(m+a)   (mu nx)
//   l = (t1 - t2, t3 + t4),  r = (t1 + t2, t3 - t4).
// A number whose odd parts exceed 62 bits, or a group whose exponents are
// so far apart that an integer would exceed 120 bits, is refused: the
// GMP-reading stage of kernels/fixed_width_grasp.hpp takes those grasps.
#pragma once

#include <gmpxx.h>

#include <algorithm>
#include <cstdint>
#include <optional>
#include <tuple>

#include "corpus/grasp.hpp"
#include "kernels/cone_grasp.hpp"
#include "kernels/fixed_width_grasp.hpp"
#include "predicates/small_int.hpp"

namespace fc {

namespace detail {

using Word = SmallInt::Word;
constexpr int kSmallGroupBits = 120;  // an integer of the built grasp stays below 2^120

// q = odd * 2^exp (odd = 0 for q = 0).
struct OddPower {
  std::int64_t odd = 0;
  long exp = 0;
};

// z = odd * 2^exp with |odd| < 2^62; false if the odd part is longer.
inline bool odd_power_of(mpz_srcptr z, OddPower& out) {
  const std::size_t n = mpz_size(z);
  if (n == 0) {
    out = {};
    return true;
  }
  const mp_limb_t low = mpz_getlimbn(z, 0);
  const long tz = low != 0 ? __builtin_ctzll(low) : static_cast<long>(mpz_scan1(z, 0));
  const mp_limb_t top = mpz_getlimbn(z, static_cast<mp_size_t>(n - 1));
  const long bits = 64 * static_cast<long>(n) - __builtin_clzll(top);
  if (bits - tz > 62) return false;
  const auto i = static_cast<mp_size_t>(tz / 64);
  const int sh = static_cast<int>(tz % 64);
  mp_limb_t v = mpz_getlimbn(z, i) >> sh;
  if (sh != 0 && static_cast<std::size_t>(i + 1) < n) v |= mpz_getlimbn(z, i + 1) << (64 - sh);
  const auto m = static_cast<std::int64_t>(v);
  out.odd = mpz_sgn(z) < 0 ? -m : m;
  out.exp = tz;
  return true;
}

// q = num/den * 2^exp with num, den odd (den > 0).
struct OddRational {
  std::int64_t num = 0, den = 1;
  long exp = 0;
};

inline bool odd_rational_of(const mpq_class& q, OddRational& out) {
  OddPower a, b;
  if (!odd_power_of(q.get_num_mpz_t(), a) || !odd_power_of(q.get_den_mpz_t(), b)) return false;
  out.num = a.odd;
  out.den = b.odd;
  out.exp = a.exp - b.exp;
  return true;
}

inline int word_bits(Word v) { return SmallInt::of(v).bit_length(); }

// a * b, false on an overflow past kSmallGroupBits.
inline bool mul_small(Word a, Word b, Word& out) {
  return !__builtin_mul_overflow(a, b, &out) && word_bits(out) <= kSmallGroupBits;
}

// lcm of two odd positive numbers below 2^62, false past 2^62.
inline bool lcm_small(std::int64_t a, std::int64_t b, std::int64_t& out) {
  if (a == b || b == 1) {
    out = a;
    return true;
  }
  if (a == 1) {
    out = b;
    return true;
  }
  std::int64_t x = a, y = b;
  while (y != 0) {
    const std::int64_t t = x % y;
    x = y;
    y = t;
  }
  Word l = static_cast<Word>(a / x) * b;
  if (l >= (static_cast<Word>(1) << 62)) return false;
  out = static_cast<std::int64_t>(l);
  return true;
}

// One group scaled by one factor: terms t_k 2^(e_k) -> t_k 2^(e_k - min e),
// the zero terms left alone. False if an integer would pass kSmallGroupBits.
inline bool align_group(Word* t, const long* e, int n) {
  long lo = 0;
  bool any = false;
  for (int k = 0; k < n; ++k)
    if (t[k] != 0) {
      lo = any ? std::min(lo, e[k]) : e[k];
      any = true;
    }
  for (int k = 0; k < n; ++k) {
    if (t[k] == 0) continue;
    const long shift = e[k] - lo;
    if (shift > kSmallGroupBits || word_bits(t[k]) + shift > kSmallGroupBits) return false;
    t[k] = t[k] * (static_cast<Word>(1) << shift);
  }
  return true;
}

inline bool small_edges(const Contact& in, ConeContact<SmallInt>& o) {
  Word t[4];
  long e[4];
  if (in.form == Contact::Form::Cone) {
    for (auto [x, y, ox, oy] : {std::tuple{&in.lx, &in.ly, &o.lx, &o.ly}, std::tuple{&in.rx, &in.ry, &o.rx, &o.ry}}) {
      OddRational a, b;
      std::int64_t l;
      if (!odd_rational_of(*x, a) || !odd_rational_of(*y, b) || !lcm_small(a.den, b.den, l)) return false;
      if (!mul_small(a.num, l / a.den, t[0]) || !mul_small(b.num, l / b.den, t[1])) return false;
      e[0] = a.exp;
      e[1] = b.exp;
      if (!align_group(t, e, 2)) return false;
      *ox = SmallInt::of(t[0]);
      *oy = SmallInt::of(t[1]);
    }
    return true;
  }
  OddRational nx, ny, mu;
  std::int64_t g;
  if (!odd_rational_of(in.nx, nx) || !odd_rational_of(in.ny, ny) || !odd_rational_of(in.mu, mu) ||
      !lcm_small(nx.den, ny.den, g))
    return false;
  const Word ax = static_cast<Word>(nx.num) * (g / nx.den);  // A (G/B): below 2^124
  const Word cy = static_cast<Word>(ny.num) * (g / ny.den);  // C (G/D)
  if (word_bits(ax) > 62 || word_bits(cy) > 62) return false;  // keeps the products below in range
  if (!mul_small(ax, mu.den, t[0]) || !mul_small(cy, mu.num, t[1]) || !mul_small(cy, mu.den, t[2]) ||
      !mul_small(ax, mu.num, t[3]))
    return false;
  e[0] = nx.exp;
  e[1] = mu.exp + ny.exp;
  e[2] = ny.exp;
  e[3] = mu.exp + nx.exp;
  if (!align_group(t, e, 4)) return false;
  // Sums of two terms below 2^120: exact in a Word.
  o.lx = SmallInt::of(t[0] - t[1]);
  o.ly = SmallInt::of(t[2] + t[3]);
  o.rx = SmallInt::of(t[0] + t[1]);
  o.ry = SmallInt::of(t[2] - t[3]);
  return true;
}

}  // namespace detail

// The integer-scaled grasp in 128-bit words; false, `out` unspecified, when
// a number is refused (see above).
inline bool to_small_integer_grasp(const Grasp& g, ConeGrasp<SmallInt>& out) {
  detail::OddRational pos[6];
  std::int64_t l = 1;
  for (int i = 0; i < 3; ++i) {
    if (!detail::odd_rational_of(g.contacts[i].x, pos[2 * i]) ||
        !detail::odd_rational_of(g.contacts[i].y, pos[2 * i + 1]))
      return false;
    if (!detail::lcm_small(l, pos[2 * i].den, l) || !detail::lcm_small(l, pos[2 * i + 1].den, l)) return false;
  }
  detail::Word t[6];
  long e[6];
  for (int k = 0; k < 6; ++k) {
    if (!detail::mul_small(pos[k].num, l / pos[k].den, t[k])) return false;
    e[k] = pos[k].exp;
  }
  if (!detail::align_group(t, e, 6)) return false;
  for (int i = 0; i < 3; ++i) {
    out.c[i].x = SmallInt::of(t[2 * i]);
    out.c[i].y = SmallInt::of(t[2 * i + 1]);
    if (!detail::small_edges(g.contacts[i], out.c[i])) return false;
  }
  return true;
}

// NS-hom's bounds in bits for the built grasp (kernels/fixed_width_grasp.hpp):
// every intermediate below 2^(2p + 4e + 8), those of its generic path
// (torques, orientations) below 2^(p + 3e + 8).
struct NsHomBoundBits {
  int generic = 0, all = 0;
};
inline NsHomBoundBits ns_hom_bound_bits(const ConeGrasp<SmallInt>& g) {
  int p = 0, e = 0;
  for (const auto& c : g.c) {
    p = std::max({p, c.x.bit_length(), c.y.bit_length()});
    e = std::max({e, c.lx.bit_length(), c.ly.bit_length(), c.rx.bit_length(), c.ry.bit_length()});
  }
  return {p + 3 * e + 8, 2 * p + 4 * e + 8};
}

template <int K>
ConeGrasp<FixedInt<K>> widened(const ConeGrasp<SmallInt>& g) {
  auto w = [](const SmallInt& x) {
    const SmallInt::Word v = x.value();
    const unsigned __int128 m = v < 0 ? -static_cast<unsigned __int128>(v) : static_cast<unsigned __int128>(v);
    const typename FixedInt<K>::Limb l[2] = {static_cast<std::uint64_t>(m), static_cast<std::uint64_t>(m >> 64)};
    return FixedInt<K>::from_limbs(l, 2, v < 0);
  };
  ConeGrasp<FixedInt<K>> out;
  for (int i = 0; i < 3; ++i) {
    const auto& c = g.c[i];
    out.c[i] = {w(c.x), w(c.y), w(c.lx), w(c.ly), w(c.rx), w(c.ry)};
  }
  return out;
}

// The kernel's verdict from the limbs of the input, or nothing when a number
// is refused or the bound needs more than max_bits (at most 8 limbs) bits:
// the next exact stage decides. Each width is tried first at the generic
// path's bound; a degenerate path that outgrows it throws on the overflow
// and runs again at the full bound. The filtered policy asks for 127
// (SmallInt only, a few times the double build: cheaper than trying its
// inexact stages first), the exact one for all 8 limbs. The kernel must be
// one whose predicates the bound covers (NS-hom).
template <class Kernel>
std::optional<bool> small_integer_force_closure(const Kernel& kernel, const Grasp& g, int max_bits = 8 * 64) {
  ConeGrasp<SmallInt> small;
  if (!to_small_integer_grasp(g, small)) return std::nullopt;
  const NsHomBoundBits need = ns_hom_bound_bits(small);
  for (const int bits : {need.generic, need.all}) {
    if (bits > max_bits) break;
    try {
      if (bits <= 127) return kernel(small);
      if (bits <= 4 * 64) return kernel(widened<4>(small));
      if (bits <= 8 * 64) return kernel(widened<8>(small));
    } catch (const Uncertain&) {  // an overflow: wider, or the next stage decides
    }
    if (need.generic == need.all) break;
  }
  return std::nullopt;
}

}  // namespace fc
