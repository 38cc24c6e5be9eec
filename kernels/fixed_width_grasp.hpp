// The exact stage of NS-hom before GMP: the grasp scaled to integers
// (positions by one positive integer, each cone edge by its own, which keeps
// the verdict: kernels/integer_cone_grasp.hpp) in FixedInt<K>, K 64-bit limbs
// on the stack, K chosen before a single product of the kernel is formed
// from the bit lengths of the integers and the degree of NS-hom's predicates.
//
// Scaling without a gcd: positions are multiplied by the product L of their
// distinct denominators (x = a/b becomes a * L/b, the product of the other
// distinct denominators); an edge from a normal n = (a/b, c/d) and
// mu = e/f is multiplied by b f when b = d (the common case), else by b d f:
//   l = (a f - e c, c f + e a), r = (a f + e c, c f - e a)          (b = d)
//   l = (a d f - e c b, c b f + e a d), r = (a d f + e c b, c b f - e a d);
// an edge given directly, (a/b, c/d), by b when b = d, else by b d.
//
// The width. Let every integer position coordinate be below 2^p in
// magnitude and every edge coordinate below 2^e. NS-hom then computes:
//   d = p_i - p_0 < 2^(p+1); tau = dx ly - dy lx < 2^(p+e+2) =: 2^W;
//   dual points (+-e, +-tau): x, y < 2^e, w < 2^W; interior points (sum of
//   two): x, y < 2^(e+1), w < 2^(W+1);
//   orient: each cross < 2^(2e+3), each w * cross < 2^(p+3e+6), the sum of
//   three < 2^(p+3e+8);
//   same_point: cross(hx, hw) < 2^(e+W+1) = 2^(p+2e+3); the other relations'
//   cross and dot products of edges < 2^(2e+1);
//   between (on dual points): n = a x b has |n.x|, |n.y| < 2^(e+W+1),
//   |n.z| < 2^(2e+1), and alpha, beta < 2 * 2^(2(e+W+1)) + 2^(4e+2)
//   < 2^(2e+2W+4) = 2^(2p+4e+8).
// Every intermediate (partial sums and products included) is below the
// final bound of its expression, so all of NS-hom stays below 2^(2p+4e+8):
// K = ceil((2p + 4e + 8) / 64) limbs suffice, at most kMaxLimbs; wider
// inputs go to GMP. FixedInt throws on an overflow anyway, so a mistake in
// this count could only cost a detour through GMP.
#pragma once

#include <gmpxx.h>

#include <optional>
#include <type_traits>

#include "corpus/grasp.hpp"
#include "kernels/cone_grasp.hpp"
#include "predicates/fixed_int.hpp"

namespace fc {

constexpr int kFixedWidthMaxLimbs = 16;
using WideInt = FixedInt<kFixedWidthMaxLimbs>;

// The limbs NS-hom needs for integer positions below 2^p and edges below 2^e.
constexpr int fixed_width_limbs(int p, int e) { return (2 * p + 4 * e + 8 + 63) / 64; }

namespace detail {

static_assert(std::is_same<mp_limb_t, WideInt::Limb>::value && GMP_NAIL_BITS == 0,
              "FixedInt reads GMP's limbs directly");

// The integer z, or Uncertain if it has more limbs than a WideInt.
inline WideInt wide_of(const mpz_class& z) {
  const mpz_srcptr p = z.get_mpz_t();
  return WideInt::from_limbs(mpz_limbs_read(p), static_cast<int>(mpz_size(p)), mpz_sgn(p) < 0);
}
inline bool same_integer(const mpz_class& a, const mpz_class& b) { return mpz_cmp(a.get_mpz_t(), b.get_mpz_t()) == 0; }

inline void integer_edges(const Contact& in, ConeContact<WideInt>& o) {
  if (in.form == Contact::Form::Cone) {
    auto edge = [](const mpq_class& x, const mpq_class& y, WideInt& ox, WideInt& oy) {
      const WideInt a = wide_of(x.get_num()), c = wide_of(y.get_num());
      if (same_integer(x.get_den(), y.get_den())) {
        ox = a;
        oy = c;
      } else {
        ox = a * wide_of(y.get_den());
        oy = c * wide_of(x.get_den());
      }
    };
    edge(in.lx, in.ly, o.lx, o.ly);
    edge(in.rx, in.ry, o.rx, o.ry);
    return;
  }
  const WideInt e = wide_of(in.mu.get_num()), f = wide_of(in.mu.get_den());
  WideInt a = wide_of(in.nx.get_num()), c = wide_of(in.ny.get_num());
  if (!same_integer(in.nx.get_den(), in.ny.get_den())) {
    // Over b d f: a d f and c b f, and the mu terms e c b and e a d.
    const WideInt b = wide_of(in.nx.get_den()), d = wide_of(in.ny.get_den());
    a = a * d;
    c = c * b;
  }
  const WideInt af = a * f, cf = c * f, ec = e * c, ea = e * a;
  o.lx = af - ec;
  o.ly = cf + ea;
  o.rx = af + ec;
  o.ry = cf - ea;
}

}  // namespace detail

// The integer-scaled grasp in WideInt, or nothing if a number does not fit.
inline std::optional<ConeGrasp<WideInt>> to_fixed_width_grasp(const Grasp& g) {
  try {
    const mpz_class* den[6];
    int distinct = 0;
    for (const Contact& c : g.contacts)
      for (const mpq_class* q : {&c.x, &c.y}) {
        bool seen = false;
        for (int k = 0; k < distinct && !seen; ++k) seen = detail::same_integer(*den[k], q->get_den());
        if (!seen) den[distinct++] = &q->get_den();
      }
    WideInt dens[6];
    for (int k = 0; k < distinct; ++k) dens[k] = detail::wide_of(*den[k]);
    auto position = [&](const mpq_class& q) {
      WideInt r = detail::wide_of(q.get_num());
      for (int k = 0; k < distinct; ++k)
        if (!detail::same_integer(*den[k], q.get_den())) r = r * dens[k];
      return r;
    };
    ConeGrasp<WideInt> out;
    for (int i = 0; i < 3; ++i) {
      out.c[i].x = position(g.contacts[i].x);
      out.c[i].y = position(g.contacts[i].y);
      detail::integer_edges(g.contacts[i], out.c[i]);
    }
    return out;
  } catch (const Uncertain&) {
    return std::nullopt;
  }
}

// The limbs NS-hom needs on this integer grasp: all of it (the bound
// above), and its generic path alone (torques and orientations, below
// 2^(p+3e+8)), which is all most grasps take.
struct FixedWidthLimbs {
  int generic = 0, all = 0;
};
inline FixedWidthLimbs fixed_width_limbs(const ConeGrasp<WideInt>& g) {
  int p = 0, e = 0;
  for (const auto& c : g.c) {
    p = std::max({p, c.x.bit_length(), c.y.bit_length()});
    e = std::max({e, c.lx.bit_length(), c.ly.bit_length(), c.rx.bit_length(), c.ry.bit_length()});
  }
  return {(p + 3 * e + 8 + 63) / 64, fixed_width_limbs(p, e)};
}

template <int K>
ConeGrasp<FixedInt<K>> narrowed(const ConeGrasp<WideInt>& g) {
  auto n = [](const WideInt& x) {
    WideInt::Limb l[kFixedWidthMaxLimbs];
    for (int i = 0; i < x.limbs(); ++i) l[i] = x.limb(i);
    return FixedInt<K>::from_limbs(l, x.limbs(), x.sign() < 0);
  };
  ConeGrasp<FixedInt<K>> out;
  for (int i = 0; i < 3; ++i) {
    const auto& c = g.c[i];
    out.c[i] = {n(c.x), n(c.y), n(c.lx), n(c.ly), n(c.rx), n(c.ry)};
  }
  return out;
}

// The kernel's verdict in fixed-width integers, or nothing when the grasp
// needs more than kFixedWidthMaxLimbs limbs (GMP decides those). The kernel
// must be one whose predicates the bound above covers (NS-hom).
template <class Kernel>
std::optional<bool> fixed_width_force_closure(const Kernel& kernel, const Grasp& g) {
  const std::optional<ConeGrasp<WideInt>> wide = to_fixed_width_grasp(g);
  if (!wide) return std::nullopt;
  // First at the generic path's width: a degenerate path that outgrows it
  // throws on the overflow, and the grasp is decided again at the full one.
  const FixedWidthLimbs need = fixed_width_limbs(*wide);
  for (const int limbs : {need.generic, need.all}) {
    try {
      if (limbs <= 4) return kernel(narrowed<4>(*wide));
      if (limbs <= 8) return kernel(narrowed<8>(*wide));
      if (limbs <= 12) return kernel(narrowed<12>(*wide));
      if (limbs <= kFixedWidthMaxLimbs) return kernel(*wide);
    } catch (const Uncertain&) {  // an overflow: wider, or GMP decides
    }
    if (need.generic == need.all) break;
  }
  return std::nullopt;
}

}  // namespace fc
