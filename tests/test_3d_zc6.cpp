// kernels/3d/zc6, Zheng and Chew's ray shooting in R^6: the stops on wrench
// sets whose hull is known (cross-polytopes, flat or shifted), with the exit
// parameter t* = |PX|/|PO| derived by hand; and the one-sidedness of its
// errors when epsilon is too large (only false FC), measured against zw6 on
// seeded generic grasps. Verdicts on hand-built grasps are in
// tests/test_3d_gjk6_peers.cpp.
#include <catch2/catch.hpp>

#include <gmpxx.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <vector>

#include "corpus/3d/grasp3.hpp"
#include "kernels/3d/wrenches6.hpp"
#include "kernels/3d/zc6.hpp"
#include "kernels/3d/zw6.hpp"
#include "test_support.hpp"

using fc::Wrench6d;
using fc::Zc6Stop;

namespace {

// c + (+-e_k) for k < dims: the cross-polytope {x : |x - c|_1 <= 1} of
// dimension `dims` about c.
std::vector<Wrench6d> cross_polytope(const Wrench6d& c, int dims = 6) {
  std::vector<Wrench6d> w;
  for (int k = 0; k < dims; ++k) {
    w.push_back(c + Wrench6d::Unit(k));
    w.push_back(c - Wrench6d::Unit(k));
  }
  return w;
}

Wrench6d point(double a, double b) {
  Wrench6d c = Wrench6d::Zero();
  c[0] = a;
  c[1] = b;
  return c;
}

}  // namespace

// The centred cross-polytope holds the L1 ball, origin inside, and its
// centroid is the origin exactly: FC by the CentroidIsOrigin stop. Without
// the last coordinate's pair it is flat (five dimensions): NOT FC by the rank
// test, although the origin is in its relative interior.
TEST_CASE("zc6: centred and flat cross-polytopes", "[3d][zc6]") {
  const fc::Zc6Result full = fc::zc6_ray_shoot(cross_polytope(Wrench6d::Zero()));
  CHECK(full.force_closure);
  CHECK(full.stop == Zc6Stop::CentroidIsOrigin);
  const fc::Zc6Result flat = fc::zc6_ray_shoot(cross_polytope(Wrench6d::Zero(), 5));
  CHECK_FALSE(flat.force_closure);
  CHECK(flat.stop == Zc6Stop::NotFullDimensional);
}

// Shifted by c: P = c, the ray c - t c leaves the hull where |t c|_1 = 1,
// t* = 1/|c|_1. c = (1/4, 1/4): t* = 2, FC; c = (1/2, 3/4): t* = 4/5, NOT FC.
// The iterates approach t* from above, so the last one is >= t* (up to
// rounding) and, for the FC case, within epsilon of it.
TEST_CASE("zc6: the exit parameter of a shifted cross-polytope", "[3d][zc6]") {
  const fc::Zc6Result in = fc::zc6_ray_shoot(cross_polytope(point(0.25, 0.25)));
  CHECK(in.force_closure);
  CHECK(in.stop == Zc6Stop::ReachedBoundary);
  CHECK(in.exit_parameter >= 2.0 * (1 - 1e-12));
  CHECK(in.exit_parameter == Approx(2.0).epsilon(1e-5));
  const fc::Zc6Result out = fc::zc6_ray_shoot(cross_polytope(point(0.5, 0.75)));
  CHECK_FALSE(out.force_closure);
  CHECK(out.stop == Zc6Stop::PassedOrigin);
  CHECK(out.exit_parameter <= 1.0);
}

// ZC's iterates come from outside the hull, so a too large epsilon can only
// stop early on the outside: every error is a false FC. On generic grasps
// with mu = 1, seeded (FC_TEST_SEED overrides), against zw6: at the default
// no disagreement; at 1e-1 and 3e-1 any disagreement must be ZC = FC,
// ZW = NOT FC.
TEST_CASE("zc6: errors of a large epsilon are false FC only", "[3d][zc6]") {
  const std::uint64_t seed = fc::test::seed(31);
  INFO("seed " << seed);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  const mpq_class mu(1);
  int counts[3] = {0, 0, 0}, wrong_way = 0;
  const double eps[3] = {fc::kZc6DefaultEpsilon, 1e-1, 3e-1};
  for (int i = 0; i < 500; ++i) {
    fc::Grasp3 g;
    for (fc::Contact3& c : g.contacts) {
      double x = normal(rng), y = normal(rng), z = normal(rng);
      const double r = std::sqrt(x * x + y * y + z * z) / 100.0;
      const fc::Vec3Q p{mpq_class(x / r), mpq_class(y / r), mpq_class(z / r)};
      c = fc::Contact3::circular(p, {-p[0], -p[1], -p[2]}, mu);
    }
    const std::vector<Wrench6d> w = fc::primitive_wrenches6(g);
    const bool zw = fc::zw6_q_distance(w.data(), w.size()).force_closure;
    for (int k = 0; k < 3; ++k) {
      const bool zc = fc::zc6_ray_shoot(w, eps[k]).force_closure;
      if (zc != zw) {
        ++counts[k];
        wrong_way += !zc;
      }
    }
  }
  std::printf("zc6 vs zw6, seed %llu, 500 grasps, mu = 1: disagreements %d (eps 1e-6), %d (1e-1), %d (3e-1)\n",
              static_cast<unsigned long long>(seed), counts[0], counts[1], counts[2]);
  CHECK(counts[0] == 0);
  CHECK(wrong_way == 0);
}
