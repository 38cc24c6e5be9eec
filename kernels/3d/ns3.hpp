// The 3D three-contact force-closure test by reduction to the planar NS test
// (reduction3.hpp): collinear contacts and cones that do not cross the
// contact plane are not force closure; otherwise the planar NS decides on
// the slices. One template over the number type NT of the Grasp3View:
//   double, Interval, BoundedDouble, MpfrNumber<B>  everything in NT, the
//       slice roots included (fc::square_root);
//   SemiStaticDouble (the filtered policy's first stage)  the reduction, a
//       polynomial one, with semi-static error bounds; roots and the planar
//       test in BoundedDouble, certified from the semi-static bounds;
//   mpq_class  the reduction and every sign before the planar test exactly
//       in rationals (the collinearity test, the D signs, the polyhedral
//       slices); the planar test in mpq_class when no slice has a root (only
//       polyhedral cones), and in CORE::Expr (exact algebraic numbers) when
//       some circular cone's slice has edges r ± sqrt(E) k.
//
// Measured (build/tests/fc_tests "[.3d-bench]", 2 cores under a load of
// 6-10, so absolute figures are high and noisy): on 100,000 circular grasps
// (sphere of radius 100, inward normals, mu = 1120/6351; 92% decided by a
// cone missing the contact plane) ns per test: double 24-48, filtered
// 100-120 (about 2.1x double, no exact fallback), exact 14-35 us (the D
// signs in rationals settle most grasps). With mu = 3/2 (64% reach the
// planar test, which then runs in CORE::Expr) exact costs 90-230 us per
// grasp, double 117-157 ns. CORE::Expr is thus some 2-5 times dearer than
// the 2D exact NS in rationals (47 us); it is only the fallback of the
// filtered policy, which needed it on none of these grasps, so an exact
// squaring of each planar predicate (one derivation per predicate, over
// three distinct roots) was not worth its code.
#pragma once

#include "kernels/3d/reduction3.hpp"
#include "kernels/ns/ns.hpp"

namespace fc {

template <class PlanarKernel, class NT>
bool reduced_force_closure(const PlanarKernel& planar, const Grasp3View<NT>& g) {
  const Reduction3<NT> red = reduce3(g, Reduction3Scope::FirstFailure);
  if (red.kase != Reduction3Case::Planar) return false;
  if constexpr (std::is_same<NT, Rational>::value) {
    // Slices with irrational edges: the planar test in exact algebraic
    // numbers, and there always the division-free variant. Both variants
    // give the exact verdict in exact arithmetic (the tests check that they
    // agree everywhere else), but the paper's divides, and CORE's double
    // filter writes a warning to a file `Core_Diagnostics` whenever a
    // divisor's estimate underflows to zero (mu = 1e-165 does it; found by
    // the 3D verdict fuzzer): I/O a kernel must not do. The division-free
    // test never divides.
    if (red.needs_roots()) return NsHomogeneousKernel()(planar_grasp<CORE::Expr>(red));
  }
  return planar(planar_grasp<typename planar_number<NT>::type>(red));
}

// The reduction, then the paper's planar NS (divisions, flagged points).
struct Ns3Kernel {
  static constexpr bool reduces_to_planar = true;  // the 3D static stage applies
  template <class NT>
  bool operator()(const Grasp3View<NT>& g) const { return reduced_force_closure(NsKernel(), g); }
};

// The reduction, then the division-free planar NS.
struct Ns3HomogeneousKernel {
  static constexpr bool reduces_to_planar = true;
  template <class NT>
  bool operator()(const Grasp3View<NT>& g) const { return reduced_force_closure(NsHomogeneousKernel(), g); }
};

}  // namespace fc
