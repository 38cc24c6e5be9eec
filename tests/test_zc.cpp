// kernels/zc, Zheng and Chew's numerical ray shooting: obvious verdicts;
// agreement with hull-exact at the default epsilon on the generic circle
// corpus (the evidence for the default); the paper's remark that errors
// appear once epsilon exceeds 7e-3, shown on a grasp that epsilon = 1e-2
// gets wrong and 7e-3 and the default get right; the one-sidedness of its
// errors; the rank test on a flat hull; and the long double instantiation.
#include <catch2/catch.hpp>

#include <gmpxx.h>

#include <cstdint>
#include <vector>

#include "corpus/circle_sampler.hpp"
#include "corpus/grasp.hpp"
#include "corpus/grasp_families.hpp"
#include "kernels/cone_grasp.hpp"
#include "kernels/evaluate.hpp"
#include "kernels/hull_exact.hpp"
#include "kernels/zc/zc.hpp"
#include "family_grasps.hpp"
#include "hand_built_grasps.hpp"
#include "test_support.hpp"

using fc::Grasp;
using fc::ZcStop;
using fc::test::grasp;
using fc::test::normal;

namespace {

fc::ConeGrasp<double> in_double(const Grasp& g) { return fc::to_cone_grasp<double>(g); }

// Near the boundary, origin outside: found by a seeded search over small
// integer grasps with the paper's mu. hull-exact says NOT FC; the default run
// of ZC puts the exit point X at t* ~ 0.9863 (|PX| = 0.9863 |PO|: the origin
// lies 1.4% beyond the boundary along the ray from the centroid). With
// epsilon = 1e-2 the Newton iterate at t ~ 1.11 is already within 1% of
// |Pq| of the hull (the ray meets the exit facet at a grazing angle), so ZC
// stops there, past the origin, and says FC.
Grasp near_boundary_outside() {
  return grasp(normal("-1", "1", "-1", "0", "1120/6351"), normal("7", "0", "2", "-3", "1120/6351"),
               normal("-9", "-4", "3", "2", "1120/6351"));
}

}  // namespace

TEST_CASE("ZC: clear force closure and clear non-force closure", "[zc]") {
  REQUIRE(fc::hull_exact_force_closure(fc::test::circle_120("1")));
  REQUIRE_FALSE(fc::hull_exact_force_closure(fc::test::all_push_right()));
  REQUIRE_FALSE(fc::hull_exact_force_closure(fc::test::push_right_spread()));
  CHECK(fc::zc_force_closure(in_double(fc::test::circle_120("1"))));
  CHECK_FALSE(fc::zc_force_closure(in_double(fc::test::all_push_right())));
  CHECK_FALSE(fc::zc_force_closure(in_double(fc::test::push_right_spread())));
  CHECK(fc::evaluate<fc::precision::Double>(fc::ZcKernel{}, fc::test::circle_120("1")) == fc::Verdict::ForceClosure);
  CHECK(fc::evaluate<fc::precision::Double>(fc::ZcKernel{}, fc::test::all_push_right()) ==
        fc::Verdict::NotForceClosure);

  const auto in = fc::zc_ray_shoot(in_double(fc::test::circle_120("1")), fc::ZC_DEFAULT_EPSILON);
  CHECK(in.stop == ZcStop::ReachedBoundary);
  CHECK(in.exit_parameter > 1);
  const auto out = fc::zc_ray_shoot(in_double(fc::test::push_right_spread()), fc::ZC_DEFAULT_EPSILON);
  CHECK(out.stop == ZcStop::PassedOrigin);
  CHECK(out.exit_parameter <= 1);
  // All wrenches of all_push_right have fx = 1: a flat hull, rejected unshot.
  CHECK(fc::zc_ray_shoot(in_double(fc::test::all_push_right()), fc::ZC_DEFAULT_EPSILON).stop ==
        ZcStop::NotFullDimensional);
}

TEST_CASE("ZC at the default epsilon agrees with hull-exact on generic grasps", "[zc][differential]") {
  // The default's evidence: no disagreement on 100,000 circle grasps
  // (radius 100, mu 1120/6351, seed 1) for any epsilon from 1e-2 down to
  // 1e-12, and none on 20,000 generic-family grasps for epsilon <= 1e-5
  // (errors there start at 1e-4: 3 of 20,000). The default 1e-6 keeps a
  // factor 10 on the harder corpus. Here a 20,000-grasp prefix of the circle
  // corpus and 5,000 generic-family grasps; allowed disagreements: none.
  const auto seed = fc::test::seed(1);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  long disagreements = 0, force_closure = 0;
  for (const Grasp& g : fc::circle_grasps(20000, seed, mpq_class(100), mpq_class(1120, 6351))) {
    const bool truth = fc::hull_exact_force_closure(g);
    force_closure += truth;
    disagreements += fc::zc_force_closure(in_double(g)) != truth;
  }
  for (const Grasp& g : fc::test::family_grasps(fc::GraspFamily::Generic, 5000, seed))
    disagreements += fc::zc_force_closure(in_double(g)) != fc::hull_exact_force_closure(g);
  CHECK(force_closure > 5000);
  CHECK(disagreements == 0);
}

TEST_CASE("ZC errs once epsilon is too large: 1e-2 wrong, 7e-3 and the default right", "[zc][epsilon]") {
  const Grasp g = near_boundary_outside();
  REQUIRE_FALSE(fc::hull_exact_force_closure(g));
  const auto d = in_double(g);
  CHECK_FALSE(fc::zc_force_closure(d));
  CHECK_FALSE(fc::zc_force_closure(d, 7e-3));
  CHECK(fc::zc_force_closure(d, 1e-2));  // the error
  // The default run certifies the origin is past X: a cut at t <= 1.
  const auto exact_enough = fc::zc_ray_shoot(d, fc::ZC_DEFAULT_EPSILON);
  CHECK(exact_enough.stop == ZcStop::PassedOrigin);
  CHECK(exact_enough.exit_parameter < 0.99);
  const auto loose = fc::zc_ray_shoot(d, 1e-2);
  CHECK(loose.stop == ZcStop::ReachedBoundary);
  CHECK(loose.exit_parameter > 1);
}

TEST_CASE("ZC's epsilon errors are one-sided: false FC only (iterates approach X from outside)", "[zc][epsilon]") {
  const auto seed = fc::test::seed(2);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  long false_fc = 0, false_not = 0, default_errors = 0;
  for (const Grasp& g : fc::test::family_grasps(fc::GraspFamily::Generic, 3000, seed)) {
    const bool truth = fc::hull_exact_force_closure(g);
    const bool loose = fc::zc_force_closure(in_double(g), 1e-2);
    false_fc += loose && !truth;
    false_not += !loose && truth;
    default_errors += fc::zc_force_closure(in_double(g)) != truth;
  }
  INFO("epsilon 1e-2 on 3000 generic-family grasps: " << false_fc << " false FC");
  // The generic family's wrenches mix forces ~1e2 with torques ~1e4, so the
  // relative band epsilon |PX| is wide there: many errors, all of one kind.
  CHECK(false_fc > 30);
  CHECK(false_not == 0);
  CHECK(default_errors == 0);
}

TEST_CASE("ZC: a flat hull through the origin fails the rank test (NOT FC)", "[zc][boundary]") {
  // Co-punctual contacts (copunctual_flat): the origin is in the relative
  // interior of a flat hull, so a ray inside the plane would reach it before
  // the boundary; the rank test says NOT FC first.
  const Grasp g = fc::test::copunctual_flat();
  REQUIRE_FALSE(fc::hull_exact_force_closure(g));
  const auto r = fc::zc_ray_shoot(in_double(g), fc::ZC_DEFAULT_EPSILON);
  CHECK(r.stop == ZcStop::NotFullDimensional);
  CHECK_FALSE(r.force_closure);
}

TEST_CASE("ZC in long double agrees with hull-exact on circle grasps", "[zc]") {
  const auto seed = fc::test::seed(3);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  long disagreements = 0;
  for (const Grasp& g : fc::circle_grasps(3000, seed, mpq_class(100), mpq_class(1120, 6351))) {
    const fc::ConeGrasp<double> d = in_double(g);
    fc::ConeGrasp<long double> l;
    for (int i = 0; i < 3; ++i)
      l.c[i] = {d.c[i].x, d.c[i].y, d.c[i].lx, d.c[i].ly, d.c[i].rx, d.c[i].ry};
    disagreements += fc::zc_force_closure(l) != fc::hull_exact_force_closure(g);
  }
  CHECK(disagreements == 0);
}
