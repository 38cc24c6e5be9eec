// kernels/3d/zw6, Zhu and Wang's Q distance in R^6 through GLPK: the ruler
// is a regular 6-simplex; Q+ and Q- on wrench sets where both are derived by
// hand from the ruler's facets and the L1 ball; the boundary (Q- = 0) called
// NOT FC; GLPK's inputs checked. Verdicts on hand-built grasps are in
// tests/test_3d_gjk6_peers.cpp.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "kernels/3d/wrenches6.hpp"
#include "kernels/3d/zw6.hpp"

using fc::Wrench6d;
using fc::Zw6Options;
using fc::Zw6Result;

namespace {

Wrench6d ruler(int j) { return Eigen::Map<const Wrench6d>(fc::zw6_ruler_vertex(j)); }

std::vector<Wrench6d> cross_polytope(const Wrench6d& c) {
  std::vector<Wrench6d> w;
  for (int k = 0; k < 6; ++k) {
    w.push_back(c + Wrench6d::Unit(k));
    w.push_back(c - Wrench6d::Unit(k));
  }
  return w;
}

Zw6Options unscaled() {
  Zw6Options o;
  o.scaling = fc::WrenchScaling::None;
  return o;
}

}  // namespace

// A regular simplex of circumradius 1 centred at the origin: |q_j| = 1,
// sum_j q_j = 0, hence 7 + 42 c = |sum q_j|^2 = 0 for the common inner
// product c = q_i.q_j = -1/6.
TEST_CASE("zw6: the ruler is a regular 6-simplex about the origin", "[3d][zw6]") {
  Wrench6d sum = Wrench6d::Zero();
  for (int i = 0; i < 7; ++i) {
    sum += ruler(i);
    for (int j = 0; j < 7; ++j) CHECK(ruler(i).dot(ruler(j)) == Approx(i == j ? 1.0 : -1.0 / 6).margin(1e-15));
  }
  CHECK(sum.norm() < 1e-15);
}

// The ruler Q = {x : -q_k.x <= 1/6 for all k} (each facet is 1/6, the
// inradius, from the origin, normal -q_k), so its gauge is
// max_k (-6 q_k.x). For a single wrench x, Q+ is that gauge:
//   x = 3 q_1:  -6 q_k.x = 3 (k != 1), -18 (k = 1): Q+ = 3;
//   x = -2 q_1: -6 q_k.x = -2 (k != 1), 12 (k = 1): Q+ = 12.
TEST_CASE("zw6: Q+ of a single wrench is the ruler's gauge", "[3d][zw6]") {
  const Wrench6d a = 3.0 * ruler(0), b = -2.0 * ruler(0);
  const Zw6Result ra = fc::zw6_q_distance(&a, 1, unscaled());
  const Zw6Result rb = fc::zw6_q_distance(&b, 1, unscaled());
  CHECK_FALSE(ra.library_error);
  CHECK_FALSE(ra.equilibrium);
  CHECK_FALSE(ra.force_closure);
  CHECK(ra.q_plus == Approx(3.0));
  CHECK(rb.q_plus == Approx(12.0));
  CHECK_FALSE(rb.q_minus_run);
}

// The cross-polytope B = {x : |x|_1 <= 1}: s q_j is in B iff s |q_j|_1 <= 1,
// so Q- = 1 / max_j |q_j|_1. The ruler's vertices are e_j - g (1,...,1)
// (j <= 6) and (a - g)(1,...,1), a = (1 - sqrt 7)/6, g = (1 + a)/7, all of
// length sqrt(6/7); a - g = -sqrt(7)/7, so the last has L1 norm
// 6 sqrt(7)/7 / sqrt(6/7) = sqrt 6, the others (1 + 4g)/sqrt(6/7) ~ 1.53:
// Q- = 1/sqrt 6. Shifted by c = (1/2, 1/2, 0, ...), |c|_1 = 1: the origin is
// on the boundary (Q+ = 0, Q- = 0): NOT FC. By c = (1/4, 0, ...): FC.
TEST_CASE("zw6: Q- of cross-polytopes, and the boundary", "[3d][zw6]") {
  const std::vector<Wrench6d> b = cross_polytope(Wrench6d::Zero());
  const Zw6Result r = fc::zw6_q_distance(b.data(), b.size());
  CHECK(r.equilibrium);
  CHECK(r.force_closure);
  CHECK(r.q_plus == Approx(0.0).margin(1e-12));
  CHECK(r.q_minus == Approx(1.0 / std::sqrt(6.0)));

  Wrench6d c = Wrench6d::Zero();
  c[0] = c[1] = 0.5;
  const std::vector<Wrench6d> edge = cross_polytope(c);
  const Zw6Result on = fc::zw6_q_distance(edge.data(), edge.size());
  CHECK_FALSE(on.library_error);
  CHECK(on.equilibrium);
  CHECK_FALSE(on.force_closure);
  CHECK(on.q_minus == Approx(0.0).margin(1e-12));

  c[1] = 0.0;
  c[0] = 0.25;
  const std::vector<Wrench6d> inside = cross_polytope(c);
  CHECK(fc::zw6_q_distance(inside.data(), inside.size()).force_closure);
  c[0] = 2.0;
  const std::vector<Wrench6d> outside = cross_polytope(c);
  const Zw6Result far = fc::zw6_q_distance(outside.data(), outside.size());
  CHECK_FALSE(far.equilibrium);
  CHECK(far.q_plus > 0.1);
}

// GLPK has no defined behaviour on inf or NaN: such wrenches are refused.
TEST_CASE("zw6: non-finite wrenches are a library error", "[3d][zw6]") {
  std::vector<Wrench6d> w = cross_polytope(Wrench6d::Zero());
  w[3][4] = std::numeric_limits<double>::quiet_NaN();
  const Zw6Result r = fc::zw6_q_distance(w.data(), w.size());
  CHECK(r.library_error);
  CHECK_FALSE(r.force_closure);
}
