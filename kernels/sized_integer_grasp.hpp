// The fixed-width exact stage of NS-hom at the width the input's sizes call
// for: the integer scaling of kernels/fixed_width_grasp.hpp (positions by the
// product of their distinct denominators, each edge by its own), but with
// the width K chosen from the bit lengths of the input's numerators and
// denominators before a single product is formed, and the integers built
// straight into FixedInt<K> from GMP's limbs: no 16-limb intermediate, no
// copy into a narrower type, no GMP call but reading the limbs. This is the
// route of grasps whose denominators are small but not powers of two and
// whose odd parts pass the 62 bits of kernels/small_integer_grasp.hpp: the
// benchmark's circle grasps (three distinct denominators of about 60 bits,
// numerators whose odd parts pass 62 bits), rational objects with a few
// distinct denominators.
//
// Why the width is known first. Let a position's numerator have a bits and
// the distinct position denominators d_1..d_m bits: its integer is
// num * (product of the other distinct denominators), below
// 2^(a + sum of the others' bits): p is the largest such sum. An edge from
// n = (a/b, c/d) and mu = e/f: with A = bits of a (plus those of d when
// b != d), C likewise, each coordinate (A f -+ e C and the like) is below
// 2^(max(A, C) + max(bits f, bits e) + 1): e is the largest such bound; a
// cone-form edge (x/b, y/d) is (x, y) when b = d, else (x d, y b). With
// every integer position below 2^p and every edge coordinate below 2^e, the
// proof of kernels/fixed_width_grasp.hpp bounds NS-hom's generic path
// (torques and orientations) by 2^(p + 3e + 8) and all of it by
// 2^(2p + 4e + 8); each built integer (below 2^max(p, e)) fits K limbs a
// fortiori. FixedInt still throws on an overflow, so a wrong count could
// only cost the detour through the next stage.
#pragma once

#include <gmpxx.h>

#include <algorithm>
#include <optional>

#include "corpus/grasp.hpp"
#include "kernels/cone_grasp.hpp"
#include "kernels/fixed_width_grasp.hpp"
#include "predicates/fixed_int.hpp"

namespace fc {

namespace detail {

// An integer of the input as GMP holds it: its limbs, read in place.
struct LimbView {
  const mp_limb_t* limb = nullptr;
  int count = 0;
  bool negative = false;
  int bits = 0;  // |z| < 2^bits
};

inline LimbView limb_view(mpz_srcptr z) {
  LimbView v;
  v.count = static_cast<int>(mpz_size(z));
  if (v.count == 0) return v;
  v.limb = mpz_limbs_read(z);
  v.negative = mpz_sgn(z) < 0;
  v.bits = 64 * v.count - __builtin_clzll(v.limb[v.count - 1]);
  return v;
}

inline bool same_magnitude(const LimbView& a, const LimbView& b) {
  if (a.count != b.count) return false;
  for (int i = 0; i < a.count; ++i)
    if (a.limb[i] != b.limb[i]) return false;
  return true;
}

template <int K>
FixedInt<K> fixed_of(const LimbView& v) {
  return FixedInt<K>::from_limbs(v.limb, v.count, v.negative);
}

// One contact's numbers, read once.
struct ContactLimbs {
  LimbView xn, xd, yn, yd;  // position
  // Normal form: nx, ny, mu; cone form: lx, ly, rx, ry (num, den each).
  LimbView q[4][2];
  int q_count = 0;
};

inline void read_contact(const Contact& c, ContactLimbs& out) {
  out.xn = limb_view(c.x.get_num_mpz_t());
  out.xd = limb_view(c.x.get_den_mpz_t());
  out.yn = limb_view(c.y.get_num_mpz_t());
  out.yd = limb_view(c.y.get_den_mpz_t());
  const mpq_class* q[4];
  if (c.form == Contact::Form::Cone) {
    q[0] = &c.lx, q[1] = &c.ly, q[2] = &c.rx, q[3] = &c.ry;
    out.q_count = 4;
  } else {
    q[0] = &c.nx, q[1] = &c.ny, q[2] = &c.mu;
    out.q_count = 3;
  }
  for (int k = 0; k < out.q_count; ++k) {
    out.q[k][0] = limb_view(q[k]->get_num_mpz_t());
    out.q[k][1] = limb_view(q[k]->get_den_mpz_t());
  }
}

// The bound on the bits of the contact's edge coordinates (see above).
inline int edge_bits(const ContactLimbs& c) {
  auto pair_bits = [](const LimbView* x, const LimbView* y, int& bx, int& by) {
    const bool same = same_magnitude(x[1], y[1]);
    bx = x[0].bits + (same ? 0 : y[1].bits);
    by = y[0].bits + (same ? 0 : x[1].bits);
  };
  int bx, by;
  if (c.q_count == 4) {
    int cx, cy;
    pair_bits(c.q[0], c.q[1], bx, by);
    pair_bits(c.q[2], c.q[3], cx, cy);
    return std::max({bx, by, cx, cy});
  }
  pair_bits(c.q[0], c.q[1], bx, by);
  return std::max(bx, by) + std::max(c.q[2][0].bits, c.q[2][1].bits) + 1;
}

// The distinct position denominators of a grasp and the bounds p, e.
struct GraspLimbs {
  ContactLimbs c[3];
  const LimbView* den[6];
  int distinct = 0;
  int p = 0, e = 0;
};

inline void read_grasp(const Grasp& g, GraspLimbs& out) {
  for (int i = 0; i < 3; ++i) read_contact(g.contacts[i], out.c[i]);
  int den_bits = 0;
  for (const ContactLimbs& c : out.c)
    for (const LimbView* d : {&c.xd, &c.yd}) {
      bool seen = false;
      for (int k = 0; k < out.distinct && !seen; ++k) seen = same_magnitude(*out.den[k], *d);
      if (!seen) {
        out.den[out.distinct++] = d;
        den_bits += d->bits;
      }
    }
  for (const ContactLimbs& c : out.c) {
    // num * (the other distinct denominators): den_bits less its own.
    out.p = std::max({out.p, c.xn.bits + den_bits - c.xd.bits, c.yn.bits + den_bits - c.yd.bits});
    out.e = std::max(out.e, edge_bits(c));
  }
}

template <int K>
void build_edges(const ContactLimbs& in, ConeContact<FixedInt<K>>& o) {
  using F = FixedInt<K>;
  // (x/b, y/d) scaled by b (b = d) or b d.
  auto pair = [](const LimbView* x, const LimbView* y, F& ox, F& oy) {
    ox = fixed_of<K>(x[0]);
    oy = fixed_of<K>(y[0]);
    if (!same_magnitude(x[1], y[1])) {
      ox = ox * fixed_of<K>(y[1]);
      oy = oy * fixed_of<K>(x[1]);
    }
  };
  if (in.q_count == 4) {
    pair(in.q[0], in.q[1], o.lx, o.ly);
    pair(in.q[2], in.q[3], o.rx, o.ry);
    return;
  }
  F a, c;
  pair(in.q[0], in.q[1], a, c);
  const F e = fixed_of<K>(in.q[2][0]), f = fixed_of<K>(in.q[2][1]);
  const F af = a * f, cf = c * f, ec = e * c, ea = e * a;
  o.lx = af - ec;
  o.ly = cf + ea;
  o.rx = af + ec;
  o.ry = cf - ea;
}

template <int K>
ConeGrasp<FixedInt<K>> build_sized(const GraspLimbs& g) {
  using F = FixedInt<K>;
  F dens[6];
  for (int k = 0; k < g.distinct; ++k) dens[k] = fixed_of<K>(*g.den[k]);
  auto position = [&](const LimbView& num, const LimbView& den) {
    F r = fixed_of<K>(num);
    for (int k = 0; k < g.distinct; ++k)
      if (!same_magnitude(*g.den[k], den)) r = r * dens[k];
    return r;
  };
  ConeGrasp<F> out;
  for (int i = 0; i < 3; ++i) {
    out.c[i].x = position(g.c[i].xn, g.c[i].xd);
    out.c[i].y = position(g.c[i].yn, g.c[i].yd);
    build_edges<K>(g.c[i], out.c[i]);
  }
  return out;
}

// The least of the widths 4, 8, 12, 16 limbs that holds `bits`, 0 past 16.
inline int sized_limbs(int bits) {
  for (const int k : {4, 8, 12, kFixedWidthMaxLimbs})
    if (bits <= 64 * k) return k;
  return 0;
}

// The kernel on the grasp built at `limbs` limbs; nothing on an overflow.
template <class Kernel>
std::optional<bool> sized_run(const Kernel& kernel, const GraspLimbs& g, int limbs) {
  try {
    switch (limbs) {
      case 4: return kernel(build_sized<4>(g));
      case 8: return kernel(build_sized<8>(g));
      case 12: return kernel(build_sized<12>(g));
      case kFixedWidthMaxLimbs: return kernel(build_sized<kFixedWidthMaxLimbs>(g));
      default: break;
    }
  } catch (const Uncertain&) {  // an overflow: wider, or the next stage decides
  }
  return std::nullopt;
}

}  // namespace detail

// The kernel's verdict in fixed-width integers of the width the input's
// sizes call for, or nothing when NS-hom's bound passes 16 limbs (or, which
// the bound rules out, an operation overflows). First at the generic path's
// width; a degenerate path that outgrows it throws on the overflow and the
// grasp is decided again at the full width. The kernel must be one whose
// predicates the bound covers (NS-hom).
template <class Kernel>
std::optional<bool> sized_integer_force_closure(const Kernel& kernel, const Grasp& g) {
  detail::GraspLimbs limbs;
  detail::read_grasp(g, limbs);
  const int generic = detail::sized_limbs(limbs.p + 3 * limbs.e + 8);
  const int all = detail::sized_limbs(2 * limbs.p + 4 * limbs.e + 8);
  if (generic == 0) return std::nullopt;
  if (const std::optional<bool> v = detail::sized_run(kernel, limbs, generic)) return v;
  if (all == generic) return std::nullopt;
  return detail::sized_run(kernel, limbs, all);
}

}  // namespace fc
