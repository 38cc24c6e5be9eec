// kernels/3d/lp6, the plain GLPK peer: hand-built grasps (verdicts derived
// in tests/test_3d_hull_exact_cases.hpp), unit invariance, threads, and a
// seeded differential test against the exact reference hull-exact.
#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>
#include <random>
#include <thread>

#include "kernels/3d/hull_exact3d.hpp"
#include "kernels/3d/lp6.hpp"
#include "test_3d_hull_exact_cases.hpp"
#include "test_support.hpp"

using fc::Grasp3;
using fc::Verdict;
using namespace fc::test3;

TEST_CASE("3d lp: hand-built grasps", "[3d]") {
  CHECK(fc::lp6_force_closure(equator_polyhedral(1)).force_closure);
  CHECK(fc::lp6_force_closure(equator_polyhedral(q("1/1000"))).force_closure);
  const fc::Lp6Result flat = fc::lp6_force_closure(equator_polyhedral(0));
  CHECK_FALSE(flat.force_closure);
  CHECK(flat.rank == 2);
  CHECK_FALSE(flat.lp_run);

  const Grasp3 squeeze = squeeze_grasp({v("1", "-1", "0"), v("-1", "-1", "0"), v("0", "-1", "1"), v("0", "-1", "-1")});
  CHECK(fc::lp6_force_closure(squeeze).force_closure);
  const fc::Lp6Result no_tau_x = fc::lp6_force_closure(squeeze_grasp({v("0", "-1", "0")}));
  CHECK_FALSE(no_tau_x.force_closure);
  CHECK(no_tau_x.rank == 5);
  // The boundary grasp (one-sided third cone): rank 6, LP infeasible (the
  // third contact's lambda >= 1 on (0, -1, 1) leaves a tau_x of at least 1
  // that nothing cancels: far from GLPK's tolerances).
  const Grasp3 boundary = squeeze_grasp({v("1", "-1", "0"), v("-1", "-1", "0"), v("0", "-1", "1"), v("0", "-1", "0")});
  const fc::Lp6Result b = fc::lp6_force_closure(boundary);
  CHECK(b.rank == 6);
  CHECK(b.lp_run);
  CHECK_FALSE(b.library_error);
  CHECK_FALSE(b.force_closure);
  Grasp3 inside = boundary;
  inside.contacts[2].edges[3] = v("0", "-1", "-1/3");
  CHECK(fc::lp6_force_closure(inside).force_closure);

  // Circular: the equator grasp is force closure for every mu, and so is its
  // inscribed 16-pyramid (it contains the cone of friction mu cos(pi/16)).
  CHECK(fc::lp6_force_closure(equator_grasp("1")).force_closure);
  CHECK(fc::lp6_force_closure(equator_grasp("1/10"), 8).force_closure);
  CHECK_FALSE(fc::lp6_force_closure(latitude_grasp("1/2")).force_closure);
  CHECK(fc::lp6_force_closure(latitude_grasp("1")).force_closure);

  // Not finite: a library error, not force closure.
  std::vector<fc::Wrench6d> w = fc::primitive_wrenches6(equator_polyhedral(1));
  w[3][4] = std::nan("");
  const fc::Lp6Result nan = fc::lp6_force_closure(w);
  CHECK(nan.library_error);
  CHECK_FALSE(nan.force_closure);
}

TEST_CASE("3d lp: power-of-two units do not change the verdict", "[3d]") {
  // Positions times 2^k (a length unit) and edges times 2^j (a force unit):
  // the ForceTorque scaling hands GLPK bit-identical numbers.
  for (int k : {-40, 0, 30})
    for (int j : {-20, 0, 50}) {
      for (const Grasp3& g0 : {equator_polyhedral(q("1/1000")), squeeze_grasp({v("0", "-1", "0")})}) {
        Grasp3 g = g0;
        for (fc::Contact3& c : g.contacts) {
          for (mpq_class& x : c.p) x *= std::ldexp(1.0, k);
          for (fc::Vec3Q& e : c.edges)
            for (mpq_class& x : e) x *= std::ldexp(1.0, j);
        }
        CHECK(fc::lp6_force_closure(g).force_closure == fc::lp6_force_closure(g0).force_closure);
      }
    }
}

TEST_CASE("3d lp: thread safe", "[3d]") {
  std::mt19937_64 rng(fc::test::seed(7));
  std::vector<Grasp3> grasps;
  for (int i = 0; i < 40; ++i) grasps.push_back(random_grasp3(rng, i % 2 == 0, 6));
  std::vector<char> alone(grasps.size());
  for (std::size_t i = 0; i < grasps.size(); ++i) alone[i] = fc::lp6_force_closure(grasps[i]).force_closure;
  std::vector<char> a(grasps.size()), b(grasps.size());
  std::thread ta([&] {
    for (int r = 0; r < 5; ++r)
      for (std::size_t i = 0; i < grasps.size(); ++i) a[i] = fc::lp6_force_closure(grasps[i]).force_closure;
  });
  std::thread tb([&] {
    for (int r = 0; r < 5; ++r)
      for (std::size_t i = grasps.size(); i-- > 0;) b[i] = fc::lp6_force_closure(grasps[i]).force_closure;
  });
  ta.join();
  tb.join();
  CHECK(a == alone);
  CHECK(b == alone);
}

// Generic seeded grasps: lp agrees with hull-exact except where the exact
// verdict itself changes within a small band around g (near_boundary), the
// band of a circular cone including the linearization's: the inscribed
// 16-pyramid contains the cone of friction mu cos(pi/16) and is contained in
// the cone of friction mu, so where hull-exact agrees at both ends the
// pyramid's exact verdict is the same, and lp must return it.
TEST_CASE("3d lp: agrees with hull-exact on generic grasps", "[3d]") {
  const std::uint64_t seed = fc::test::seed(20240614);
  std::cout << "3d lp vs hull-exact, seed " << seed << "\n";
  std::mt19937_64 rng(seed);
  const mpq_class lo_poly(1 - 1e-6), hi(1 + 1e-6);
  const mpq_class lo_circ(std::cos(std::acos(-1.0) / 16) * (1 - 1e-6));
  int fc_count = 0, excused = 0, undecided = 0;
  const int count = 150;
  for (int i = 0; i < count; ++i) {
    const bool poly = i % 3 != 2;
    const Grasp3 g = random_grasp3(rng, poly, i % 3 == 0 ? 4 : 16);
    const Verdict truth = fc::hull_exact3d(g);
    if (truth == Verdict::Undecided) {
      ++undecided;
      continue;
    }
    fc_count += truth == Verdict::ForceClosure;
    const bool lp = fc::lp6_force_closure(g).force_closure;
    if (lp == (truth == Verdict::ForceClosure)) continue;
    const bool excuse = near_boundary(g, poly ? lo_poly : lo_circ, hi);
    excused += excuse;
    INFO("grasp " << i << " of seed " << seed << ", polyhedral " << poly);
    CHECK(excuse);
  }
  std::cout << "  " << count << " grasps, " << fc_count << " FC, " << excused << " excused disagreements, "
            << undecided << " undecided by hull-exact\n";
  CHECK(fc_count > count / 10);
  CHECK(fc_count < count * 9 / 10);
}
