// The three 6D peers (kernels/3d/gjk6, zc6, zw6) side by side: spatial grasps
// built by hand whose verdicts are derived beside each case (every peer must
// give it), the three against each other on seeded generic grasps (contacts
// on a sphere of radius 100, inward normals, 16-sided pyramids), thread
// safety, and a hidden timing case ("[.bench]") for the cost per test.
//
// Two tools carry the derivations:
//  - A linear functional (a, b) on wrenches pairs with (f, p x f) as
//    a.f + b.(p x f) = f.g(p), g(p) = a + b x p. The wrenches positively span
//    R^6 iff no nonzero (a, b) has f.g(p_i) <= 0 for every edge f of every
//    contact i. A pyramid's wrenches are finitely many, so "no such (a, b)"
//    is exactly force closure.
//  - The inscribed pyramid of a circular cone (axis n, friction mu, 16 edges
//    n/|n| + mu (cos t a + sin t b)) contains the circular cone of friction
//    mu cos(pi/16) (the 16-gon's inradius) and lies in the cone of friction mu.
#include <catch2/catch.hpp>

#include <gmpxx.h>

#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <thread>
#include <vector>

#include "corpus/3d/grasp3.hpp"
#include "kernels/3d/gjk6.hpp"
#include "kernels/3d/wrenches6.hpp"
#include "kernels/3d/zc6.hpp"
#include "kernels/3d/zw6.hpp"
#include "test_support.hpp"

using fc::Contact3;
using fc::Grasp3;
using fc::Vec3Q;
using fc::test::q;

namespace {

Vec3Q v3(const char* x, const char* y, const char* z) { return {q(x), q(y), q(z)}; }
Vec3Q neg(const Vec3Q& v) { return {-v[0], -v[1], -v[2]}; }

Grasp3 grasp3(Contact3 a, Contact3 b, Contact3 c) {
  Grasp3 g;
  g.contacts = {std::move(a), std::move(b), std::move(c)};
  return g;
}

// Three points of the equator z = 0 of the sphere of radius 100 about the
// origin, at 0 and +-120.04 degrees (rational points of the circle: 451^2 +
// 780^2 = 901^2). The origin is strictly inside their triangle: with the
// positive weights c = (451/901, 1/2, 1/2), c1 p1 + c2 p2 + c3 p3 = 0.
const Vec3Q kP1 = v3("100", "0", "0");
const Vec3Q kP2 = v3("-45100/901", "78000/901", "0");
const Vec3Q kP3 = v3("-45100/901", "-78000/901", "0");

// Every contact of the equator with inward normal -p and friction mu.
Grasp3 equator(const mpq_class& mu) {
  return grasp3(Contact3::circular(kP1, neg(kP1), mu), Contact3::circular(kP2, neg(kP2), mu),
                Contact3::circular(kP3, neg(kP3), mu));
}

struct Verdicts {
  bool gjk, zc, zw;
};

Verdicts peers(const Grasp3& g) {
  return {fc::gjk6_force_closure(g), fc::zc6_force_closure(g), fc::zw6_force_closure(g)};
}

// Contacts at random points of the sphere of radius 100 (a normal vector
// normalised in double, then read exactly), inward normals -p.
std::vector<Grasp3> sphere_grasps(std::uint64_t seed, int n, const mpq_class& mu) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  std::vector<Grasp3> out;
  out.reserve(n);
  for (int i = 0; i < n; ++i) {
    Grasp3 g;
    for (Contact3& c : g.contacts) {
      double x = normal(rng), y = normal(rng), z = normal(rng);
      const double r = std::sqrt(x * x + y * y + z * z) / 100.0;
      const Vec3Q p{mpq_class(x / r), mpq_class(y / r), mpq_class(z / r)};
      c = Contact3::circular(p, neg(p), mu);
    }
    out.push_back(std::move(g));
  }
  return out;
}

double thread_cpu_ns() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e9 * static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec);
}

}  // namespace

// Equator, mu = 1 and mu = 1/100. Suppose (a, b) is <= 0 on every wrench.
// The pyramid holds the circular cone of half-angle phi = atan(mu cos(pi/16))
// > 0 about n_i = -p_i/|p_i|, and f.g_i <= 0 on all of it means
// (p_i/|p_i|).g_i >= sin(phi) |g_i|, g_i = g(p_i). Now (p_i).g_i = p_i.a
// (p_i is orthogonal to b x p_i), and with the weights c above,
// sum_i c_i p_i.a = 0. So 0 = sum_i c_i p_i.g_i >= sin(phi) sum_i c_i |p_i||g_i|
// >= 0 forces every g_i = 0: a + b x p_i = 0 at three non-collinear points,
// hence b x (p_2 - p_1) = b x (p_3 - p_1) = 0, b = 0 and a = 0. No such
// functional: FC, for every mu > 0 (the margin shrinks with mu, the verdict
// does not). With mu = 1/100 the torques are ~1 against forces ~1, still well
// inside double's reach.
TEST_CASE("3d peers: three equator contacts 120 degrees apart are FC for mu = 1 and mu = 1/100", "[3d][gjk6][zc6][zw6]") {
  for (const char* mu : {"1", "1/100"}) {
    INFO("mu = " << mu);
    const Verdicts v = peers(equator(q(mu)));
    CHECK(v.gjk);
    CHECK(v.zc);
    CHECK(v.zw);
  }
}

// Contacts at 0, 59.5 and 120.5 degrees of the equator, mu = 1/100: with
// d = (33/65, 56/65, 0) (unit: 33^2 + 56^2 = 65^2, the direction of the
// middle contact), every pyramid edge f = n_i + mu t (n_i the unit inward
// normal, |t| <= 1, t orthogonal to n_i) has f.d <= n_i.d + mu, and
// n_1.d = -33/65, n_2.d = -1, n_3.d = -2047/4225 (p_3 = 100 (-33/65, 56/65, 0)),
// all below -0.48. So the functional (d, 0) is negative on every wrench: the
// origin is not even in the hull. NOT FC, and GJK must see it too.
TEST_CASE("3d peers: three contacts on a half equator with mu = 1/100 are not FC", "[3d][gjk6][zc6][zw6]") {
  const Vec3Q a = v3("100", "0", "0");
  const Vec3Q b = v3("660/13", "1120/13", "0");
  const Vec3Q c = v3("-660/13", "1120/13", "0");
  const mpq_class mu = q("1/100");
  const Grasp3 g = grasp3(Contact3::circular(a, neg(a), mu), Contact3::circular(b, neg(b), mu),
                          Contact3::circular(c, neg(c), mu));
  const Verdicts v = peers(g);
  CHECK_FALSE(v.gjk);
  CHECK_FALSE(v.zc);
  CHECK_FALSE(v.zw);
  CHECK(fc::gjk6_intersect(fc::primitive_wrenches6(g)).stop == fc::Gjk6Stop::SeparatingAxis);
}

// Collinear contacts on the x-axis: for p = (x, 0, 0), the torque's first
// coordinate e_x.(p x f) is 0, so every wrench lies in the hyperplane
// tau_x = 0 and cannot positively span R^6: NOT FC. (The hull is flat: ZC's
// rank test and ZW's Q- see it; GJK, which answers "in the closed hull",
// may not, kernels/3d/gjk6.hpp.)
TEST_CASE("3d peers: collinear contacts are not FC (zc6, zw6)", "[3d][zc6][zw6]") {
  const Grasp3 g = grasp3(Contact3::circular(v3("-100", "0", "0"), v3("1", "0", "0"), q("1")),
                          Contact3::circular(v3("0", "0", "0"), v3("0", "1", "0"), q("1")),
                          Contact3::circular(v3("100", "0", "0"), v3("-1", "0", "0"), q("1")));
  const std::vector<fc::Wrench6d> w = fc::primitive_wrenches6(g);
  for (const fc::Wrench6d& x : w) REQUIRE(x[3] == 0.0);  // tau_x = 0 exactly in double too
  CHECK_FALSE(fc::zc6_force_closure(g));
  CHECK(fc::zc6_ray_shoot(w).stop == fc::Zc6Stop::NotFullDimensional);
  CHECK_FALSE(fc::zw6_force_closure(g));
  INFO("gjk6 on the flat hull: " << fc::gjk6_force_closure(g));
  SUCCEED();
}

// A frictionless contact (one edge) at p_1 with frictional ones at p_2, p_3,
// all on the equator z = 0. Take g(p) = e_y x (p - p_2): the line p_2 p_3 is
// parallel to e_y, so g(p_2) = g(p_3) = 0, and g(p_1) = -x e_z with
// x = 100 + 45100/901 > 0. The functional pairs to 0 with every wrench of
// contacts 2 and 3, whatever their cones, and to -x f_z with the frictionless
// edge f (a cone on one side of the contact plane leaves every wrench in a
// closed half-space; the brief's "each cone needs forces on both sides").
//  - Edge (-1, 0, -1/2), below the plane: pairing x/2 > 0, so -g is <= 0 on
//    every wrench: NOT FC. The origin is even outside the hull: a convex
//    combination giving 0 pairs to 0 with -g, so it puts no weight on the
//    frictionless wrench; then f_2 + f_3 = 0 and (p_2 - p_3) x f_2 = 0, i.e.
//    f_2 parallel to e_y, which makes 30.04 degrees with contact 2's axis
//    (cos = 780/901) while its pyramid (mu = 1/2) stays within 26.57: so
//    f_2 = f_3 = 0, and a pointed cone's edges give 0 only with zero
//    weights. GJK must say NOT FC too.
//  - Edge (-1, 0, 0), in the plane: the pairing is 0 for every wrench, the
//    hull is flat: NOT FC, seen by ZC's rank test and by ZW.
TEST_CASE("3d peers: a frictionless contact makes the grasp not FC", "[3d][gjk6][zc6][zw6]") {
  const mpq_class half = q("1/2");
  {
    const Grasp3 g = grasp3(Contact3::polyhedral(kP1, {v3("-1", "0", "-1/2")}), Contact3::circular(kP2, neg(kP2), half),
                            Contact3::circular(kP3, neg(kP3), half));
    const Verdicts v = peers(g);
    CHECK_FALSE(v.gjk);
    CHECK_FALSE(v.zc);
    CHECK_FALSE(v.zw);
  }
  {
    const Grasp3 g = grasp3(Contact3::polyhedral(kP1, {v3("-1", "0", "0")}), Contact3::circular(kP2, neg(kP2), q("1")),
                            Contact3::circular(kP3, neg(kP3), q("1")));
    CHECK_FALSE(fc::zc6_force_closure(g));
    CHECK(fc::zc6_ray_shoot(fc::primitive_wrenches6(g)).stop == fc::Zc6Stop::NotFullDimensional);
    CHECK_FALSE(fc::zw6_force_closure(g));
    INFO("gjk6 on the flat hull: " << fc::gjk6_force_closure(g));
    SUCCEED();
  }
}

// The three peers on generic grasps: no grasp of these corpora is near the
// boundary at the peers' tolerances (1e-6 and 1e-12 relative), so all three
// must give one verdict, and both verdicts must occur.
TEST_CASE("3d peers: gjk6, zc6 and zw6 agree on generic sphere grasps", "[3d][gjk6][zc6][zw6]") {
  const std::uint64_t seed = fc::test::seed(20240611);
  for (const char* mu : {"1120/6351", "1"}) {
    const int n = 1000;
    INFO("seed " << seed << " (FC_TEST_SEED overrides), mu = " << mu);
    std::printf("3d peers cross-check: seed %llu, mu = %s, %d grasps\n", static_cast<unsigned long long>(seed), mu,
                n);
    int fc_count = 0, disagreements = 0;
    for (const Grasp3& g : sphere_grasps(seed, n, q(mu))) {
      const Verdicts v = peers(g);
      if (v.gjk != v.zc || v.zc != v.zw) ++disagreements;
      fc_count += v.zw;
    }
    CHECK(disagreements == 0);
    CHECK(fc_count > n / 100);
    CHECK(fc_count < n - n / 100);
  }
}

// The study runs the peers under OpenMP: two threads on one corpus give the
// verdicts of one thread (zw6 keeps GLPK objects per thread).
TEST_CASE("3d peers: the peers are thread safe", "[3d][gjk6][zc6][zw6]") {
  const std::uint64_t seed = fc::test::seed(7);
  INFO("seed " << seed);
  const std::vector<Grasp3> gs = sphere_grasps(seed, 200, q("1"));
  std::vector<Verdicts> serial;
  for (const Grasp3& g : gs) serial.push_back(peers(g));
  std::vector<Verdicts> a(gs.size()), b(gs.size());
  std::thread ta([&] {
    for (std::size_t i = 0; i < gs.size(); ++i) a[i] = peers(gs[i]);
  });
  std::thread tb([&] {
    for (std::size_t i = gs.size(); i-- > 0;) b[i] = peers(gs[i]);
  });
  ta.join();
  tb.join();
  int differ = 0;
  for (std::size_t i = 0; i < gs.size(); ++i) {
    for (const Verdicts* v : {&a[i], &b[i]})
      differ += v->gjk != serial[i].gjk || v->zc != serial[i].zc || v->zw != serial[i].zw;
  }
  CHECK(differ == 0);
}

// Not a test: the cost of one call of each peer (thread CPU time, so that a
// loaded machine counts less), on 10,000 generic grasps per friction
// coefficient, wrenches computed beforehand; and of computing the wrenches.
// Run with fc_tests "[.bench]".
TEST_CASE("3d peers: time per test on generic sphere grasps", "[.bench]") {
  const std::uint64_t seed = fc::test::seed(1);
  for (const char* mu : {"1120/6351", "1"}) {
    const std::vector<Grasp3> gs = sphere_grasps(seed, 10000, q(mu));
    std::vector<std::vector<fc::Wrench6d>> ws;
    double t0 = thread_cpu_ns();
    for (const Grasp3& g : gs) ws.push_back(fc::primitive_wrenches6(g));
    const double wrench_ns = (thread_cpu_ns() - t0) / static_cast<double>(gs.size());
    int fc_gjk = 0, fc_zc = 0, fc_zw = 0;
    // Best of three passes for the fast peers (the machine is shared).
    double gjk_ns = 1e300, zc_ns = 1e300;
    for (int pass = 0; pass < 3; ++pass) {
      fc_gjk = fc_zc = 0;
      t0 = thread_cpu_ns();
      for (const auto& w : ws) fc_gjk += fc::gjk6_intersect(w).force_closure;
      const double t1 = thread_cpu_ns();
      for (const auto& w : ws) fc_zc += fc::zc6_ray_shoot(w).force_closure;
      const double t2 = thread_cpu_ns();
      gjk_ns = std::min(gjk_ns, (t1 - t0) / static_cast<double>(ws.size()));
      zc_ns = std::min(zc_ns, (t2 - t1) / static_cast<double>(ws.size()));
    }
    t0 = thread_cpu_ns();
    for (const auto& w : ws) fc_zw += fc::zw6_q_distance(w.data(), w.size()).force_closure;
    const double zw_ns = (thread_cpu_ns() - t0) / static_cast<double>(ws.size());
    std::printf(
        "3d peers, mu = %s, seed %llu, %zu grasps (48 wrenches): wrenches6 %.0f ns, gjk6 %.0f ns (%d FC), "
        "zc6 %.0f ns (%d FC), zw6 %.0f ns (%d FC)\n",
        mu, static_cast<unsigned long long>(seed), gs.size(), wrench_ns, gjk_ns, fc_gjk, zc_ns, fc_zc, zw_ns, fc_zw);
  }
  SUCCEED();
}
