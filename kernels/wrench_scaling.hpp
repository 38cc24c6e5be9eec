// Exact power-of-two rescaling of wrenches before a linear program (liu, zw;
// the units alone, wrench_units, also for the 6D lp of kernels/3d/lp6.hpp):
// GLPK's tolerances are absolute, so its verdicts would otherwise depend on
// the units of force and length.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "kernels/wrenches.hpp"
#include "predicates/sign.hpp"

namespace fc {

// How wrenches are scaled before an LP, always by powers of two (exact):
//   None         as given;
//   Uniform      one power of two bringing the largest |coordinate| into [1, 2);
//   ForceTorque  one for the forces (largest |fx|, |fy|) and one for the
//                torques: a change of force unit and of length unit, so the
//                LP sees bit-identical numbers for every power-of-two choice
//                of units.
enum class WrenchScaling { None, Uniform, ForceTorque };

enum class WrenchCheck { Ok, NotFinite, AllZero };

// The powers of two that multiply the force and the torque coordinates, for
// wrenches of any dimension whose largest |force coordinate| is F and largest
// |torque coordinate| is T (not both zero).
struct WrenchUnits {
  double force = 1.0, torque = 1.0;
};
inline WrenchUnits wrench_units(double F, double T, WrenchScaling scaling) {
  WrenchUnits u;
  if (scaling == WrenchScaling::Uniform) {
    u.force = u.torque = std::ldexp(1.0, -std::ilogb(std::max(F, T)));
  } else if (scaling == WrenchScaling::ForceTorque) {
    u.force = sign(F) > 0 ? std::ldexp(1.0, -std::ilogb(F)) : 1.0;
    u.torque = sign(T) > 0 ? std::ldexp(1.0, -std::ilogb(T)) : 1.0;
  }
  return u;
}

// Writes the scaled wrenches into `out`; NotFinite (GLPK has no defined
// behaviour on inf/NaN) and AllZero (no hull interior) leave it unspecified.
inline WrenchCheck scale_wrenches(const Wrench<double>* w, std::size_t n, WrenchScaling scaling,
                                  std::vector<Wrench<double>>& out) {
  double F = 0.0, T = 0.0;  // the largest |force coordinate| and |torque|
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(w[i].fx) || !std::isfinite(w[i].fy) || !std::isfinite(w[i].tau)) return WrenchCheck::NotFinite;
    F = std::max({F, std::fabs(w[i].fx), std::fabs(w[i].fy)});
    T = std::max(T, std::fabs(w[i].tau));
  }
  if (sign(F) == 0 && sign(T) == 0) return WrenchCheck::AllZero;
  const WrenchUnits u = wrench_units(F, T, scaling);
  out.resize(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = {u.force * w[i].fx, u.force * w[i].fy, u.torque * w[i].tau};
  return WrenchCheck::Ok;
}

}  // namespace fc
