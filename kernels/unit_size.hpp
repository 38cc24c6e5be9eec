// Cone grasps of any number of contacts brought near unit size by powers of
// two, for the semi-static filter stage, and its input range check; written
// once over the contacts (`cone(contact)` is a contact's ConeContact), used
// by the three-contact grasps (kernels/evaluate.hpp) and the N-contact ones
// (kernels/n/evaluate_n.hpp).
//
// The force-closure verdict is unchanged when every position is multiplied
// by one positive number (a similarity) and each cone edge by its own (the
// same ray). By powers of two this is exact on normal doubles, and the
// semi-static bound scales with it, so a grasp whose numbers are far from
// unit size (the scaled corpus families: 2^+-700, 2^+-600) can still be
// decided by the filter.
#pragma once

#include <algorithm>
#include <cmath>

#include "kernels/cone_grasp.hpp"
#include "predicates/semi_static_double.hpp"

namespace fc {

// SemiStaticDouble's bound holds only for inputs of moderate magnitude.
template <class Contacts, class Cone>
bool cones_in_semi_static_range(const Contacts& contacts, Cone cone) {
  bool ok = true;
  for (const auto& k : contacts) {
    const ConeContact<SemiStaticDouble>& c = cone(k);
    for (const SemiStaticDouble* v : {&c.x, &c.y, &c.lx, &c.ly, &c.rx, &c.ry})
      ok &= SemiStaticDouble::in_safe_range(v->magnitude());
  }
  return ok;
}

// Scales positions by a common 2^a and each edge by its own 2^b to bring
// the largest of each group into [1, 2), in place; false (the contacts then
// hold a partly scaled grasp: callers scale a copy) if some number is not
// finite, subnormal, a nonzero input that rounded to zero, or would
// underflow when scaled (there scaling would hide a rounding the bound does
// not cover).
template <class Contacts, class Cone>
bool rescale_cones_to_unit_size(Contacts& contacts, Cone cone) {
  for (auto& k : contacts) {
    const ConeContact<SemiStaticDouble>& c = cone(k);
    for (const SemiStaticDouble* v : {&c.x, &c.y, &c.lx, &c.ly, &c.rx, &c.ry}) {
      const double m = v->magnitude();
      if (!(m == 0.0 || std::isnormal(m)) || !std::isfinite(v->value())) return false;
    }
  }
  auto exponent_of = [](double a, double b) { return std::max(a, b) == 0.0 ? 0 : std::ilogb(std::max(a, b)); };
  // A number far below the largest of its group would underflow, perhaps to
  // an exact-looking zero: then the scaling is refused.
  bool exact = true;
  auto scale = [&exact](SemiStaticDouble& v, int k) {
    const double m = std::ldexp(v.magnitude(), k);
    exact = exact && (v.magnitude() == 0.0 || std::isnormal(m));
    v = SemiStaticDouble(std::ldexp(v.value(), k), m);
  };
  double positions = 0;
  for (auto& k : contacts) positions = std::max({positions, cone(k).x.magnitude(), cone(k).y.magnitude()});
  const int a = -exponent_of(positions, 0);
  for (auto& k : contacts) {
    ConeContact<SemiStaticDouble>& c = cone(k);
    scale(c.x, a);
    scale(c.y, a);
    const int left = -exponent_of(c.lx.magnitude(), c.ly.magnitude());
    const int right = -exponent_of(c.rx.magnitude(), c.ry.magnitude());
    scale(c.lx, left);
    scale(c.ly, left);
    scale(c.rx, right);
    scale(c.ry, right);
  }
  return exact;
}

}  // namespace fc
