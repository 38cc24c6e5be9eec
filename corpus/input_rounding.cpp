#include "corpus/input_rounding.hpp"

#include <cmath>
#include <stdexcept>

#include "predicates/number_types.hpp"

namespace fc {
namespace {

mpq_class rounded(const mpq_class& q) {
  const double d = nearest_double(q);
  if (!std::isfinite(d)) throw std::domain_error("rounded_grasp: a number is out of the range of double");
  return mpq_class(d);
}

}  // namespace

Contact rounded_contact(const Contact& c) {
  Contact r = c;
  r.x = rounded(c.x);
  r.y = rounded(c.y);
  if (c.form == Contact::Form::Normal) {
    r.nx = rounded(c.nx);
    r.ny = rounded(c.ny);
    r.mu = rounded(c.mu);
  } else {
    r.lx = rounded(c.lx);
    r.ly = rounded(c.ly);
    r.rx = rounded(c.rx);
    r.ry = rounded(c.ry);
  }
  return r;
}

Grasp rounded_grasp(const Grasp& g) {
  Grasp r;
  for (int i = 0; i < 3; ++i) r.contacts[i] = rounded_contact(g.contacts[i]);
  r.expected = g.expected;
  return r;
}

}  // namespace fc
