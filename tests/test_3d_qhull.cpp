// kernels/3d/qhull6, GraspIt's 6D wrench-space test: hand-built grasps
// (verdicts derived in tests/test_3d_hull_exact_cases.hpp), qhull errors as
// not force closure, huge wrenches, threads, and a seeded differential test
// against the exact reference hull-exact.
#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>
#include <random>
#include <thread>

#include "kernels/3d/hull_exact3d.hpp"
#include "kernels/3d/qhull6.hpp"
#include "test_3d_hull_exact_cases.hpp"
#include "test_support.hpp"

using fc::Grasp3;
using fc::Verdict;
using namespace fc::test3;

TEST_CASE("3d qhull: hand-built grasps", "[3d]") {
  for (const char* opts : {fc::kQhullGraspItOptions, fc::kQhullJoggleOptions}) {
    INFO(opts);
    const fc::QhullResult r = fc::qhull6_force_closure(fc::primitive_wrenches6(equator_polyhedral(1)), opts);
    CHECK(r.force_closure);
    CHECK_FALSE(r.precision_error);
    const Grasp3 squeeze =
        squeeze_grasp({v("1", "-1", "0"), v("-1", "-1", "0"), v("0", "-1", "1"), v("0", "-1", "-1")});
    CHECK(fc::qhull6_force_closure(squeeze, fc::kDefaultPyramidFacets, opts).force_closure);
    // The boundary grasp: the origin exactly on a facet (the one-sided third
    // cone: all wrenches of the squeeze lie in the hyperplane tau_x = 0).
    // GraspIt's options happen to compute offsets >= 0 there; a joggled
    // hull (QJ) may put the origin on either side, so only GraspIt's
    // options are asserted (a sign of a rounded zero, not a property).
    const Grasp3 boundary =
        squeeze_grasp({v("1", "-1", "0"), v("-1", "-1", "0"), v("0", "-1", "1"), v("0", "-1", "0")});
    if (opts == fc::kQhullGraspItOptions)
      CHECK_FALSE(fc::qhull6_force_closure(boundary, fc::kDefaultPyramidFacets, opts).force_closure);
    Grasp3 inside = boundary;
    inside.contacts[2].edges[3] = v("0", "-1", "-1/3");
    CHECK(fc::qhull6_force_closure(inside, fc::kDefaultPyramidFacets, opts).force_closure);
    CHECK(fc::qhull6_force_closure(equator_grasp("1"), fc::kDefaultPyramidFacets, opts).force_closure);
    CHECK_FALSE(fc::qhull6_force_closure(latitude_grasp("1/2"), fc::kDefaultPyramidFacets, opts).force_closure);
  }
  // Flat inputs (rank 2, rank 5): qhull cannot build a 6D hull and returns an
  // error, which counts as not force closure, as in GraspIt (without QJ).
  for (const Grasp3& flat : {equator_polyhedral(0), squeeze_grasp({v("0", "-1", "0")})}) {
    const fc::QhullResult r = fc::qhull6_force_closure(flat);
    CHECK_FALSE(r.force_closure);
    CHECK(r.precision_error);
  }
  std::vector<fc::Wrench6d> w = fc::primitive_wrenches6(equator_polyhedral(1));
  w[0][0] = INFINITY;
  const fc::QhullResult inf = fc::qhull6_force_closure(w);
  CHECK(inf.precision_error);
  CHECK_FALSE(inf.force_closure);
  CHECK(fc::qhull6_force_closure(std::vector<fc::Wrench6d>{}).precision_error);
}

TEST_CASE("3d qhull: wrenches far from unit size", "[3d]") {
  // Every wrench times 2^k: the same hull up to an exact power of two. Far
  // outside [2^-150, 2^150] it is rescaled before qhull (whose 6x6
  // determinants would overflow or underflow); the verdict is unchanged.
  for (int k : {-600, -300, 0, 200, 600}) {
    INFO("2^" << k);
    for (bool expected : {true, false}) {
      const Grasp3 g = expected ? equator_polyhedral(q("1/10")) : latitude_grasp("1/2");
      std::vector<fc::Wrench6d> w = fc::primitive_wrenches6(g);
      for (fc::Wrench6d& x : w) x *= std::ldexp(1.0, k);
      CHECK(fc::qhull6_force_closure(w).force_closure == expected);
    }
  }
}

TEST_CASE("3d qhull: thread safe", "[3d]") {
  // Small hulls (6 edges a cone, 18 points): a 48-point 6D hull has
  // thousands of facets and takes tens of milliseconds.
  std::mt19937_64 rng(fc::test::seed(11));
  std::vector<Grasp3> grasps;
  for (int i = 0; i < 20; ++i) grasps.push_back(random_grasp3(rng, i % 2 == 0, 6));
  auto run = [&](std::size_t i) { return static_cast<char>(fc::qhull6_force_closure(grasps[i], 6).force_closure); };
  std::vector<char> alone(grasps.size());
  for (std::size_t i = 0; i < grasps.size(); ++i) alone[i] = run(i);
  std::vector<char> a(grasps.size()), b(grasps.size());
  std::thread ta([&] {
    for (int r = 0; r < 3; ++r)
      for (std::size_t i = 0; i < grasps.size(); ++i) a[i] = run(i);
  });
  std::thread tb([&] {
    for (int r = 0; r < 3; ++r)
      for (std::size_t i = grasps.size(); i-- > 0;) b[i] = run(i);
  });
  ta.join();
  tb.join();
  CHECK(a == alone);
  CHECK(b == alone);
}

// As the lp test (tests/test_3d_lp.cpp), with a wider band for qhull's
// absolute 1e-4 pre-merging radius (C-0.0001) on wrenches of size about 1,
// and two more expected kinds of disagreement:
//   qhull error  GraspIt's options fail on some 6D inputs (e.g. QH6271, a
//                wide merge due to a dupridge): not force closure, as GraspIt;
//   one-sided    a cone on one side of the contact plane puts the origin
//                EXACTLY on a facet of the hull (the other two contacts'
//                wrenches all lie in the hyperplane phi = 0 of the one-sided
//                argument, kernels/3d/hull_exact3d.cpp), so the facet's
//                offset is a rounded zero and qhull's answer its sign.
// Anything else fails the test.
TEST_CASE("3d qhull: agrees with hull-exact on generic grasps", "[3d]") {
  const std::uint64_t seed = fc::test::seed(20240615);
  std::cout << "3d qhull vs hull-exact, seed " << seed << "\n";
  std::mt19937_64 rng(seed);
  const mpq_class lo_poly(1 - 1e-3), hi(1 + 1e-3);
  const mpq_class lo_circ(std::cos(std::acos(-1.0) / 16) * (1 - 1e-3));
  int fc_count = 0, near = 0, undecided = 0, errors = 0, error_disagreements = 0, one_sided = 0;
  const int count = 120;
  for (int i = 0; i < count; ++i) {
    const bool poly = i % 3 != 2;
    const Grasp3 g = random_grasp3(rng, poly, i % 3 == 0 ? 4 : 16);
    const Verdict truth = fc::hull_exact3d(g);
    if (truth == Verdict::Undecided) {
      ++undecided;
      continue;
    }
    fc_count += truth == Verdict::ForceClosure;
    const fc::QhullResult r = fc::qhull6_force_closure(g);
    errors += r.precision_error;
    if (r.force_closure == (truth == Verdict::ForceClosure)) continue;
    if (r.precision_error) {
      ++error_disagreements;
      continue;
    }
    if (fc::one_sided_cone(g, 0) || fc::one_sided_cone(g, 1) || fc::one_sided_cone(g, 2)) {
      ++one_sided;
      continue;
    }
    const bool excuse = near_boundary(g, poly ? lo_poly : lo_circ, hi);
    near += excuse;
    INFO("grasp " << i << " of seed " << seed << ", polyhedral " << poly);
    CHECK(excuse);
  }
  std::cout << "  " << count << " grasps, " << fc_count << " FC; disagreements: " << error_disagreements
            << " qhull errors (of " << errors << " errors), " << one_sided << " one-sided, " << near
            << " near the boundary; " << undecided << " undecided by hull-exact\n";
  CHECK(errors < count / 10);
  CHECK(fc_count > count / 10);
  CHECK(fc_count < count * 9 / 10);
}
