// kernels/3d/gjk6: the distance subalgorithm (Wolfe's minor cycles) on
// points whose nearest points are worked out by hand; GJK's stops on wrench
// sets with obvious answers; and the blind spot the paper names (Sec. 4.1.3):
// a boundary grasp, NOT FC by construction, that GJK calls FC, with the run
// it takes derived step by step. Verdicts on grasps are in
// tests/test_3d_gjk6_peers.cpp.
#include <catch2/catch.hpp>

#include <gmpxx.h>

#include <array>
#include <vector>

#include "corpus/3d/grasp3.hpp"
#include "kernels/3d/gjk6.hpp"
#include "kernels/3d/gjk6_simplex.hpp"
#include "kernels/3d/wrenches6.hpp"
#include "kernels/3d/zw6.hpp"
#include "test_support.hpp"

using fc::Contact3;
using fc::Gjk6Simplex;
using fc::Gjk6Stop;
using fc::Grasp3;
using fc::Vec3Q;
using fc::Wrench6d;
using fc::test::q;
using AddResult = Gjk6Simplex::AddResult;

namespace {

using P6 = std::array<double, 6>;

P6 pt(double a, double b, double c = 0, double d = 0, double e = 0, double f = 0) { return {a, b, c, d, e, f}; }

Wrench6d wrench(const P6& p) {
  Wrench6d w;
  for (int i = 0; i < 6; ++i) w[i] = p[i];
  return w;
}

Vec3Q v3(const char* x, const char* y, const char* z) { return {q(x), q(y), q(z)}; }

}  // namespace

// In the plane of the first two coordinates: W = [(1,-1), (1,1)], nearest
// point (1, 0). Adding (-1, 0): the three points span the plane, the
// origin's affine coordinates are (1/4, 1/4, 1/2), all positive: v = 0, the
// triangle kept. Adding (0, 3) instead: affine coordinates (3/2, -3/2, 1);
// Wolfe moves from (1/2, 1/2, 0) towards them by theta = (1/2)/(1/2 + 3/2) =
// 1/4, to (3/4, 0, 1/4), drops (1, 1), and takes the nearest point of the
// segment [(1,-1), (0,3)], (1,-1) + (5/17)(-1, 4) = (12/17, 3/17), which is
// the nearest point of the whole triangle (|v|^2 = 9/17 < 1, the other edge).
TEST_CASE("gjk6: the distance subalgorithm's nearest points", "[3d][gjk6]") {
  double v[6];
  {
    Gjk6Simplex s;
    REQUIRE(s.add(pt(1, -1).data(), 0, v) == AddResult::Moved);
    REQUIRE(s.add(pt(1, 1).data(), 1, v) == AddResult::Moved);
    CHECK(s.size() == 2);
    CHECK(v[0] == Approx(1.0));
    CHECK(v[1] == Approx(0.0).margin(1e-15));
    REQUIRE(s.add(pt(-1, 0).data(), 2, v) == AddResult::Moved);
    CHECK(s.size() == 3);
    for (double x : v) CHECK(x == Approx(0.0).margin(1e-15));
  }
  {
    Gjk6Simplex s;
    REQUIRE(s.add(pt(1, -1).data(), 0, v) == AddResult::Moved);
    REQUIRE(s.add(pt(1, 1).data(), 1, v) == AddResult::Moved);
    REQUIRE(s.add(pt(0, 3).data(), 2, v) == AddResult::Moved);
    CHECK(s.size() == 2);
    CHECK(s.holds_id(0));
    CHECK_FALSE(s.holds_id(1));
    CHECK(s.holds_id(2));
    CHECK(v[0] == Approx(12.0 / 17));
    CHECK(v[1] == Approx(3.0 / 17));
    for (int i = 2; i < 6; ++i) CHECK(v[i] == 0.0);
  }
  {
    // A point GJK would never offer (v.y = 3 > |v|^2 = 1): its affine
    // coordinate -1/2 is negative at once, and the simplex is left as it was.
    Gjk6Simplex s;
    REQUIRE(s.add(pt(1, -1).data(), 0, v) == AddResult::Moved);
    REQUIRE(s.add(pt(1, 1).data(), 1, v) == AddResult::Moved);
    CHECK(s.add(pt(3, 0).data(), 2, v) == AddResult::NoProgress);
    CHECK(s.size() == 2);
    // A point of the affine hull: dependent.
    CHECK(s.add(pt(1, 5).data(), 3, v) == AddResult::Dependent);
    CHECK(s.size() == 2);
  }
}

// e_1..e_6 and -(1,...,1): the origin is their barycentre (weights 1/7), in
// the interior of the 6-simplex they span; it is on no proper face, so GJK
// can only stop with all seven. Without -(1,...,1) the functional
// -(1,...,1) is -1 on every point: separated.
TEST_CASE("gjk6: a 6-simplex about the origin, and one beside it", "[3d][gjk6]") {
  std::vector<Wrench6d> w;
  for (int i = 0; i < 6; ++i) w.push_back(wrench(P6{}) + Wrench6d::Unit(i));
  const fc::Gjk6Outcome beside = fc::gjk6_intersect(w);
  CHECK_FALSE(beside.force_closure);
  CHECK(beside.stop == Gjk6Stop::SeparatingAxis);
  w.push_back(-Wrench6d::Ones());
  const fc::Gjk6Outcome about = fc::gjk6_intersect(w);
  CHECK(about.force_closure);
  CHECK(about.stop == Gjk6Stop::FullSimplex);
  // The iteration cap is honoured (and answers NOT FC).
  fc::Gjk6Options one;
  one.max_iterations = 1;
  const fc::Gjk6Outcome capped = fc::gjk6_intersect(w, one);
  CHECK_FALSE(capped.force_closure);
  CHECK(capped.stop == Gjk6Stop::IterationCap);
}

// The blind spot. Contacts A at (-1,0,0) with edges (1,0,0), (1,0,1); B at
// (1,0,0) with edges (-1,0,0), (-1/2, 1/2, 1/2), (-1/2, -1/2, 1/2),
// (-1/2, 0, -1/2); C at (0,1,0), circular, normal (0,-1,0), mu = 1/2.
// NOT FC: the contact plane is z = 0, and the functional
// (a, b) = ((0, 0, -1/2), (1/2, -1/2, 0)) has g(p) = a + b x p = psi(p) e_z
// on that plane with psi(x, y) = (x + y - 1)/2: psi(A) = -1, psi(B) =
// psi(C) = 0, so it pairs to -f_z <= 0 with A's edges and 0 with all
// others: every wrench is in a closed half-space.
// The origin is in the closed hull: A's (1,0,0) and B's (-1,0,0) have
// wrenches +-e_1 (zero torque: the forces act along the x-axis), exact in
// double. GJK: v = w_0 = e_1; the wrench minimising v.w = f_x is B's
// (-1,0,0) alone (B's others and all of C's have f_x >= -1/2, A's +1), so
// W = {-e_1}, v = -e_1; next the minimiser of -f_x is A's first edge, e_1
// (tied with A's second; GJK takes the first of tied wrenches), and the segment [-e_1, e_1] holds the origin: v = 0 exactly at
// iteration 2, "FC". ZW, which sees boundaries, says NOT FC.
TEST_CASE("gjk6: the boundary is invisible to GJK", "[3d][gjk6]") {
  Grasp3 g;
  g.contacts = {
      Contact3::polyhedral(v3("-1", "0", "0"), {v3("1", "0", "0"), v3("1", "0", "1")}),
      Contact3::polyhedral(v3("1", "0", "0"), {v3("-1", "0", "0"), v3("-1/2", "1/2", "1/2"), v3("-1/2", "-1/2", "1/2"),
                                               v3("-1/2", "0", "-1/2")}),
      Contact3::circular(v3("0", "1", "0"), v3("0", "-1", "0"), q("1/2")),
  };
  const std::vector<Wrench6d> w = fc::primitive_wrenches6(g);
  REQUIRE(w.size() == 2 + 4 + 16);
  REQUIRE(w[0] == Wrench6d::Unit(0));
  REQUIRE(w[2] == -Wrench6d::Unit(0));
  const fc::Gjk6Outcome out = fc::gjk6_intersect(w);
  CHECK(out.force_closure);  // the truth is NOT FC
  CHECK(out.stop == Gjk6Stop::ZeroVector);
  CHECK(out.iterations == 2);
  CHECK(fc::gjk6_force_closure(g));
  CHECK_FALSE(fc::zw6_force_closure(g));
}
