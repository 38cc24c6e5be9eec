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

// The integer-scaled exact grasp (the N form of kernels/integer_cone_grasp.hpp):
// all positions times one positive integer, each edge times its own. The
// wrench rays, hence the verdict, are unchanged; GMP integers need no gcds.
inline NConeGrasp<mpz_class> to_integer_n_cone_grasp(const NGrasp& g) {
  const NConeGrasp<mpq_class> q = to_n_cone_grasp<mpq_class>(g);
  mpz_class l = 1;
  for (const auto& c : q.c) {
    detail::lcm_into(l, c.cone.x);
    detail::lcm_into(l, c.cone.y);
  }
  NConeGrasp<mpz_class> out;
  out.c.resize(q.c.size());
  for (std::size_t i = 0; i < q.c.size(); ++i) {
    const ConeContact<mpq_class>& c = q.c[i].cone;
    ConeContact<mpz_class>& o = out.c[i].cone;
    out.c[i].frictionless = q.c[i].frictionless;
    o.x = detail::scaled(c.x, l);
    o.y = detail::scaled(c.y, l);
    mpz_class el = 1, er = 1;
    detail::lcm_into(el, c.lx);
    detail::lcm_into(el, c.ly);
    detail::lcm_into(er, c.rx);
    detail::lcm_into(er, c.ry);
    o.lx = detail::scaled(c.lx, el);
    o.ly = detail::scaled(c.ly, el);
    o.rx = detail::scaled(c.rx, er);
    o.ry = detail::scaled(c.ry, er);
  }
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

}  // namespace fc
