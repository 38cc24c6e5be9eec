// kernels/ccd, the force-closure question put to libccd (GJK and MPR): the
// library is the double build; obvious verdicts; agreement with hull-exact on
// generic grasps; what it says on exact boundary grasps (FC: a binary
// intersection query counts touching as intersecting); where its answers on
// the degenerate families differ from hull-exact; and the iteration cap that
// keeps MPR from looping forever on co-punctual grasps.
#include <catch2/catch.hpp>

#include <ccd/ccd.h>
#include <ccd/config.h>

#include <gmpxx.h>

#include <chrono>
#include <cstdint>
#include <type_traits>

#include "corpus/circle_sampler.hpp"
#include "corpus/grasp.hpp"
#include "corpus/grasp_families.hpp"
#include "kernels/ccd/ccd.hpp"
#include "kernels/cone_grasp.hpp"
#include "kernels/evaluate.hpp"
#include "kernels/gjk/gjk.hpp"
#include "kernels/hull_exact.hpp"
#include "family_grasps.hpp"
#include "hand_built_grasps.hpp"
#include "test_support.hpp"

using fc::CcdMethod;
using fc::Contact;
using fc::Grasp;

namespace {

bool ccd(const Grasp& g, CcdMethod m) { return fc::ccd_force_closure(fc::to_cone_grasp<double>(g), m); }

// "Origin in the closed hull", exactly: exact GJK, which tests/test_gjk.cpp
// holds to an independent Caratheodory oracle. It shares nothing with libccd.
bool origin_in_closed_hull(const Grasp& g) { return fc::GjkKernel{}(fc::to_cone_grasp<mpq_class>(g)); }

// One contact three times (GraspFamily::Repeated, seed 103, grasp 34): the
// six wrenches are two, each three times, so the hull is a segment, and
// libccd 2.1's MPR never leaves its loops on it without our cap.
Grasp triple_contact() {
  const Contact c = fc::test::normal("-1", "-5", "-1", "-3", "7/3");
  return fc::test::grasp(c, c, c);
}

}  // namespace

TEST_CASE("libccd is the double build", "[ccd]") {
#if !defined(CCD_DOUBLE) || defined(CCD_SINGLE)
  FAIL("ccd/config.h does not define CCD_DOUBLE");
#endif
  STATIC_REQUIRE(std::is_same<ccd_real_t, double>::value);
}

TEST_CASE("ccd: clear force closure and clear non-force closure, GJK and MPR", "[ccd]") {
  REQUIRE(fc::hull_exact_force_closure(fc::test::circle_120("1")));
  REQUIRE_FALSE(fc::hull_exact_force_closure(fc::test::push_right_spread()));
  for (CcdMethod m : {CcdMethod::Gjk, CcdMethod::Mpr}) {
    INFO((m == CcdMethod::Gjk ? "GJK" : "MPR"));
    CHECK(ccd(fc::test::circle_120("1"), m));
    CHECK_FALSE(ccd(fc::test::push_right_spread(), m));
  }
  CHECK(fc::ccd_force_closure(fc::to_cone_grasp<double>(fc::test::circle_120("1"))));  // the default: GJK
  CHECK(fc::evaluate<fc::precision::Double>(fc::CcdGjkKernel{}, fc::test::circle_120("1")) ==
        fc::Verdict::ForceClosure);
  CHECK(fc::evaluate<fc::precision::Double>(fc::CcdMprKernel{}, fc::test::push_right_spread()) ==
        fc::Verdict::NotForceClosure);
}

TEST_CASE("ccd agrees with hull-exact on generic grasps", "[ccd][differential]") {
  // Allowed disagreements: none, for GJK and MPR. Measured: none on 100,000
  // circle grasps (radius 100, mu 1120/6351, seed 1) and 20,000 generic-family
  // grasps; libccd's absolute tolerances (DBL_EPSILON on squared lengths,
  // 1e-4 for MPR's portal) are far below the margins of generic grasps.
  const auto seed = fc::test::seed(1);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  long gjk = 0, mpr = 0;
  auto tally = [&](const Grasp& g) {
    const bool truth = fc::hull_exact_force_closure(g);
    gjk += ccd(g, CcdMethod::Gjk) != truth;
    mpr += ccd(g, CcdMethod::Mpr) != truth;
  };
  for (const Grasp& g : fc::circle_grasps(20000, seed, mpq_class(100), mpq_class(1120, 6351))) tally(g);
  for (const Grasp& g : fc::test::family_grasps(fc::GraspFamily::Generic, 5000, seed)) tally(g);
  CHECK(gjk == 0);
  CHECK(mpr == 0);
}

TEST_CASE("ccd calls exact boundary grasps FC (touching counts as intersecting)", "[ccd][boundary]") {
  // libccd's GJK returns "intersect" when the origin is within DBL_EPSILON
  // (squared) of a simplex triangle ("touching contact", doSimplex3/4) and
  // MPR when it is on the portal (portalEncapsulesOrigin counts a zero
  // distance as inside). These grasps have the origin exactly on a facet, on an
  // edge, and inside a flat hull, with small-integer wrenches that double
  // holds exactly: both say FC, where hull-exact says NOT FC.
  const struct {
    const char* name;
    Grasp g;
  } cases[] = {{"origin on a facet", fc::test::facet_boundary()},
               {"origin on an edge", fc::test::edge_boundary()},
               {"flat hull through the origin", fc::test::copunctual_flat()}};
  for (const auto& c : cases) {
    INFO(c.name);
    REQUIRE_FALSE(fc::hull_exact_force_closure(c.g));
    REQUIRE(origin_in_closed_hull(c.g));
    CHECK(ccd(c.g, CcdMethod::Gjk));
    CHECK(ccd(c.g, CcdMethod::Mpr));
  }
}

TEST_CASE("ccd on the degenerate families: where it differs from hull-exact", "[ccd][differential]") {
  // False FC: GJK only on boundary grasps (origin in the closed hull, not in
  // its interior); MPR also on grasps with all three contacts at one point (a
  // flat hull not holding the origin, where MPR's portal is degenerate: 3 of
  // 2,000 Repeated grasps at seed 103). Required exactly.
  // False NOT FC: allowed, rarely. libccd's GJK gives up ("no intersection")
  // on a few FC grasps of these families, not because of the iteration cap
  // (a cap of 1e5 changes nothing) but, as far as we can tell, in its
  // absolute-tolerance tests for degenerate simplices: measured 15 of 80,000
  // grasps (20,000 per family, seeds 101-104), MPR 0. Allowed: 1 in 500.
  const struct {
    fc::GraspFamily family;
    const char* name;
    std::uint64_t seed;
  } families[] = {{fc::GraspFamily::SharedLine, "shared-line", 101},
                  {fc::GraspFamily::ZeroTorque, "zero-torque", 102},
                  {fc::GraspFamily::Repeated, "repeated", 103},
                  {fc::GraspFamily::Concurrent, "concurrent", 104}};
  long grasps = 0, boundary_total = 0, gjk_on_boundary = 0, mpr_flat = 0, gjk_false_not = 0, mpr_false_not = 0;
  for (const auto& f : families) {
    fc::test::for_each_family_grasp(f.family, f.name, 1500, f.seed, [&](const Grasp& g) {
      ++grasps;
      const bool truth = fc::hull_exact_force_closure(g);
      const bool boundary = !truth && origin_in_closed_hull(g);
      boundary_total += boundary;
      const bool gjk = ccd(g, CcdMethod::Gjk), mpr = ccd(g, CcdMethod::Mpr);
      gjk_false_not += truth && !gjk;
      mpr_false_not += truth && !mpr;
      if (gjk && !truth) {
        REQUIRE(boundary);
        ++gjk_on_boundary;
      }
      if (mpr && !truth && !boundary) {
        REQUIRE(fc::test::co_punctual(g));
        ++mpr_flat;
      }
    });
  }
  INFO(boundary_total << " boundary grasps of " << grasps << "; GJK called " << gjk_on_boundary
                      << " of them FC; MPR " << mpr_flat << " false FC on flat hulls; false NOT FC: GJK "
                      << gjk_false_not << ", MPR " << mpr_false_not);
  CHECK(boundary_total > 100);
  CHECK(gjk_on_boundary > boundary_total / 4);  // measured: two thirds
  CHECK(mpr_flat <= 10);
  CHECK(gjk_false_not <= grasps / 500);
  CHECK(mpr_false_not <= grasps / 500);
}

TEST_CASE("ccd's cap ends MPR's endless loop on a triple contact (NOT FC)", "[ccd][regression]") {
  const Grasp g = triple_contact();
  REQUIRE_FALSE(fc::hull_exact_force_closure(g));
  const auto d = fc::to_cone_grasp<double>(g);
  const auto t0 = std::chrono::steady_clock::now();
  CHECK_FALSE(fc::ccd_force_closure(d, CcdMethod::Mpr));
  CHECK_FALSE(fc::ccd_force_closure(d, CcdMethod::Mpr, 10000));  // a larger cap ends the same way
  CHECK_FALSE(fc::ccd_force_closure(d, CcdMethod::Gjk));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CHECK(seconds < 5.0);  // without the cap this never returns
}
