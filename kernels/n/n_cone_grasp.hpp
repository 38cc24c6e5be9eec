// An N-contact grasp as the N-contact kernels see it, in the number type NT
// of the build, and its primitive wrenches. The counterpart of
// kernels/cone_grasp.hpp (whose rounding rule it follows: inputs rounded to
// NT, edges n +- mu rot90(n) computed in NT) for any number of contacts; a
// frictionless contact (mu = 0) has one wrench, along its normal.
#pragma once

#include <gmpxx.h>

#include <vector>

#include "corpus/n/n_grasp.hpp"
#include "kernels/cone_grasp.hpp"
#include "kernels/integer_cone_grasp.hpp"
#include "kernels/wrenches.hpp"

namespace fc {

template <class NT>
struct NConeContact {
  ConeContact<NT> cone;       // a frictionless contact has l = r = its normal
  bool frictionless = false;  // then only the left edge is a wrench
};

template <class NT>
struct NConeGrasp {
  std::vector<NConeContact<NT>> c;
};

template <class NT>
NConeGrasp<NT> to_n_cone_grasp(const NGrasp& g) {
  NConeGrasp<NT> out;
  out.c.reserve(g.contacts.size());
  for (const Contact& c : g.contacts) out.c.push_back({to_cone_contact<NT>(c), frictionless(c)});
  return out;
}

// The primitive wrenches (fx, fy, p x f), torques about the coordinate
// origin: two a contact, one for a frictionless contact, in contact order.
template <class NT>
std::vector<Wrench<NT>> n_primitive_wrenches(const NConeGrasp<NT>& g) {
  std::vector<Wrench<NT>> w;
  w.reserve(2 * g.c.size());
  for (const NConeContact<NT>& k : g.c) {
    const ConeContact<NT>& c = k.cone;
    w.push_back({c.lx, c.ly, NT(c.x * c.ly - c.y * c.lx)});
    if (!k.frictionless) w.push_back({c.rx, c.ry, NT(c.x * c.ry - c.y * c.rx)});
  }
  return w;
}

// The exact wrenches, each times the lcm of its own denominators: positive
// multiples, so the wrench rays (hence the verdict) are unchanged, and GMP
// integers need no gcds. Per wrench, not one factor for all positions: a
// common denominator of N contacts grows with N (contacts on a circle with
// 64-bit denominators gave 8,000-bit integers at N = 128).
inline std::vector<Wrench<mpz_class>> integer_n_wrenches(const NGrasp& g) {
  const std::vector<Wrench<mpq_class>> q = n_primitive_wrenches(to_n_cone_grasp<mpq_class>(g));
  std::vector<Wrench<mpz_class>> out(q.size());
  for (std::size_t i = 0; i < q.size(); ++i) {
    mpz_class l = 1;
    detail::lcm_into(l, q[i].fx);
    detail::lcm_into(l, q[i].fy);
    detail::lcm_into(l, q[i].tau);
    out[i] = {detail::scaled(q[i].fx, l), detail::scaled(q[i].fy, l), detail::scaled(q[i].tau, l)};
  }
  return out;
}

}  // namespace fc
