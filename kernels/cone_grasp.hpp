// A grasp as the kernels see it: for each contact, its point and the two edge
// directions of its friction cone, in the number type NT of the build.
//
// The input numbers (point, normal, mu, or the edges of a cone-form contact)
// are rounded to NT first, exactly as docs/input.md says a build sees its input;
// the edges n ± mu*rot90(n) are then computed in NT, so a double build's
// rounding of that step is part of its arithmetic, as in the paper's code.
#pragma once

#include <array>

#include "corpus/grasp.hpp"
#include "predicates/number_types.hpp"

namespace fc {

template <class NT>
struct ConeContact {
  NT x, y;    // contact point
  NT lx, ly;  // left cone edge,  n + mu*rot90(n), rot90(x, y) = (-y, x)
  NT rx, ry;  // right cone edge, n - mu*rot90(n)
};

template <class NT>
struct ConeGrasp {
  std::array<ConeContact<NT>, 3> c;
};

template <class NT>
ConeContact<NT> to_cone_contact(const Contact& in) {
  ConeContact<NT> out;
  out.x = from_rational<NT>(in.x);
  out.y = from_rational<NT>(in.y);
  if (in.form == Contact::Form::Cone) {
    out.lx = from_rational<NT>(in.lx);
    out.ly = from_rational<NT>(in.ly);
    out.rx = from_rational<NT>(in.rx);
    out.ry = from_rational<NT>(in.ry);
  } else {
    const NT nx = from_rational<NT>(in.nx), ny = from_rational<NT>(in.ny);
    const NT mu = from_rational<NT>(in.mu);
    // rot90(n) = (-ny, nx)
    out.lx = nx - mu * ny;
    out.ly = ny + mu * nx;
    out.rx = nx + mu * ny;
    out.ry = ny - mu * nx;
  }
  return out;
}

template <class NT>
ConeGrasp<NT> to_cone_grasp(const Grasp& g) {
  ConeGrasp<NT> out;
  for (int i = 0; i < 3; ++i) out.c[i] = to_cone_contact<NT>(g.contacts[i]);
  return out;
}

}  // namespace fc
