// kernels/hull_exact, the exact reference: hand-built grasps and wrench sets
// whose verdicts follow from geometry (each derivation is in the comment
// beside it), exact invariances, and a seeded differential test against a
// brute-force oracle written here (every supporting plane through three
// input wrenches), which shares no code with CGAL's quickhull.
#include <catch2/catch.hpp>

#include <gmpxx.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <iostream>
#include <random>
#include <vector>

#include "corpus/circle_sampler.hpp"
#include "corpus/dyadic.hpp"
#include "corpus/grasp.hpp"
#include "kernels/cone_grasp.hpp"
#include "kernels/hull_exact.hpp"
#include "kernels/wrenches.hpp"
#include "hand_built_grasps.hpp"
#include "test_support.hpp"

using fc::Contact;
using fc::Grasp;
using fc::hull_exact_force_closure;
using fc::test::cone;
using fc::test::grasp;
using fc::test::normal;
using fc::test::q;
using W = fc::Wrench<mpq_class>;

namespace {

std::uint64_t test_seed() { return fc::test::seed(0x5eed0f4a11c0ffeeULL); }

std::array<W, 6> wrenches(const Grasp& g) {
  return fc::primitive_wrenches(fc::to_cone_grasp<mpq_class>(g));
}

// True when every coordinate takes both strict signs over the wrenches: the
// case then gets past hull_exact's coordinate-plane early exit and exercises
// the hull itself. Used to say which path a hand-built case tests.
bool passes_coordinate_precheck(const std::vector<W>& w) {
  for (int k = 0; k < 3; ++k) {
    bool pos = false, neg = false;
    for (const W& x : w) {
      const mpq_class& v = k == 0 ? x.fx : k == 1 ? x.fy : x.tau;
      pos = pos || sgn(v) > 0;
      neg = neg || sgn(v) < 0;
    }
    if (!pos || !neg) return false;
  }
  return true;
}

bool passes_coordinate_precheck(const Grasp& g) {
  const auto w = wrenches(g);
  return passes_coordinate_precheck(std::vector<W>(w.begin(), w.end()));
}

// ---- exact transformations of a grasp (all keep the verdict) -------------

// A contact's point and directions through a linear map of the plane.
using Map2 = std::function<void(mpq_class&, mpq_class&)>;

Contact map_contact(const Contact& c, const Map2& point_map, const Map2& dir_map) {
  Contact o = c;
  point_map(o.x, o.y);
  if (c.form == Contact::Form::Normal) {
    dir_map(o.nx, o.ny);
  } else {
    dir_map(o.lx, o.ly);
    dir_map(o.rx, o.ry);
  }
  return o;
}

Grasp map_grasp(const Grasp& g, const Map2& point_map, const Map2& dir_map) {
  Grasp o = g;
  for (auto& c : o.contacts) c = map_contact(c, point_map, dir_map);
  return o;
}

// Torques about the new origin are tau + t x f: an invertible linear map of
// wrench space, so the verdict is unchanged.
Grasp translated(const Grasp& g, const mpq_class& tx, const mpq_class& ty) {
  return map_grasp(g, [&](mpq_class& x, mpq_class& y) { x += tx; y += ty; },
                   [](mpq_class&, mpq_class&) {});
}

// Points scaled by s > 0: torques scale by s, forces do not: diag(1, 1, s).
Grasp points_scaled(const Grasp& g, const mpq_class& s) {
  return map_grasp(g, [&](mpq_class& x, mpq_class& y) { x *= s; y *= s; },
                   [](mpq_class&, mpq_class&) {});
}

// Directions scaled by s > 0: every wrench scales by s.
Grasp directions_scaled(const Grasp& g, const mpq_class& s) {
  return map_grasp(g, [](mpq_class&, mpq_class&) {},
                   [&](mpq_class& x, mpq_class& y) { x *= s; y *= s; });
}

// An exact rotation (c, s) with c^2 + s^2 = 1 of points and directions:
// forces rotate, torques (Rp) x (Rf) = p x f are unchanged. For a normal-form
// contact the edges n +- mu rot90(n) rotate with n, since R commutes with rot90.
Grasp rotated(const Grasp& g, const mpq_class& c, const mpq_class& s) {
  const Map2 r = [&](mpq_class& x, mpq_class& y) {
    mpq_class nx = c * x - s * y, ny = s * x + c * y;
    x = nx;
    y = ny;
  };
  return map_grasp(g, r, r);
}

// ---- the hand-built grasps -------------------------------------------------
// Those other kernel tests use too (circle_120, antipodal_plus_third,
// all_torques_positive, fig8_flat_face) are in tests/hand_built_grasps.hpp,
// with their derivations; these are hull_exact's own.

// Contacts on a 152 degree arc of circle_120's circle (radius 100), at 0,
// 73.7 and 151.9 degrees ((28, 96): 7-24-25; (-1500/17, 800/17): 8-15-17),
// inward normals, mu = 1/1000. The normals -p_i have angles 180, 253.7 and 331.9 degrees, all
// within 76 degrees of d = (-1, -4) (angle 256.0); the cones' half angle is
// atan(1/1000) < 0.06 degrees, so every force is within 76.1 < 90 degrees of
// d and f . d > 0 for all six wrenches: the functional (d, 0) is positive on
// all of them, NOT force closure. (Exactly: f . d = 100 +- 0.4, 412 +-
// 0.016, 100 +- 0.4.) No coordinate plane shows it: fx, fy (by friction at
// contact 0) and the torques +-10 all take both signs.
Grasp arc_152_small_mu() {
  return grasp(normal("100", "0", "-100", "0", "1/1000"),
               normal("28", "96", "-28", "-96", "1/1000"),
               normal("-1500/17", "800/17", "1500/17", "-800/17", "1/1000"));
}

// Two fingers at (-1, 0) and (1, 0) with normals (1, 1/2) and (-1, -1/2), and
// a third contact equal to the first. The edges of contact 1 are
// (1 + mu/2, 1/2 - mu) and (1 - mu/2, 1/2 + mu); contact 2's are their
// negatives. At mu = 1/2 the edge (5/4, 0) of contact 1 and (-5/4, 0) of
// contact 2 both lie exactly on the line joining the contacts (Nguyen's
// two-finger condition holds with equality).
//   mu = 1/2: torques about the origin are x fy - y fx = -fy at (-1, 0) and
//     fy at (1, 0): -1, 0, -1, 0 (all <= 0) and the two squeeze wrenches
//     (+-5/4, 0, 0) have the origin as midpoint: origin in the hull, on its
//     boundary (plane tau = 0 supports it). NOT force closure.
//   mu < 1/2 (499/1000): every torque is -fy resp. fy with fy of the sign
//     making it < 0: strictly one-signed. NOT force closure.
//   mu > 1/2 (501/1000): the right edges r, -r sum to (0, 0, +2(mu - 1/2)),
//     the left edges l, -l to (0, 0, -2(1/2 + mu)): both torque directions;
//     the forces r, l, -r, -l positively span the plane; so the cone is R^3:
//     force closure.
Grasp two_finger_squeeze(const char* mu) {
  return grasp(normal("-1", "0", "1", "1/2", mu), normal("1", "0", "-1", "-1/2", mu),
               normal("-1", "0", "1", "1/2", mu));
}

// Three cone edges whose lines of action pass through one point q = (0, 0),
// all other edges with torque > 0 about q. Contacts (100, 0), (0, 100),
// (-100, -100); edges towards q: (-1, 0), (0, -1), (1, 1) (zero torque, and
// they sum to zero, so the origin of wrench space is their centroid); other
// edges (-1, 1), (-1, -1), (1, 0) with torques 100, 100, 100 about q. All
// torques about q are >= 0 and the origin is in the hull: it lies on the
// facet tau_q = 0. NOT force closure (boundary).
// Flipping contact 0's second edge to (-1, -1) (torque -100) gives wrenches
// of both torque signs besides the plane-spanning zero-torque ones: the cone
// is R^3, force closure.
Grasp concurrent_edges_boundary() {
  return grasp(cone("100", "0", "-1", "0", "-1", "1"), cone("0", "100", "0", "-1", "-1", "-1"),
               cone("-100", "-100", "1", "1", "1", "0"));
}
Grasp concurrent_edges_fc() {
  return grasp(cone("100", "0", "-1", "0", "-1", "-1"), cone("0", "100", "0", "-1", "-1", "-1"),
               cone("-100", "-100", "1", "1", "1", "0"));
}

struct Case {
  const char* name;
  Grasp g;
  bool fc;
};

std::vector<Case> hand_cases() {
  return {
      {"circle 120, mu 1", fc::test::circle_120("1"), true},
      {"circle 120, mu 1/1000", fc::test::circle_120("1/1000"), true},
      {"arc 152, mu 1/1000", arc_152_small_mu(), false},
      {"two-finger squeeze, mu 1/2 (boundary)", two_finger_squeeze("1/2"), false},
      {"two-finger squeeze, mu 499/1000", two_finger_squeeze("499/1000"), false},
      {"two-finger squeeze, mu 501/1000", two_finger_squeeze("501/1000"), true},
      {"two-finger boundary, translated", translated(two_finger_squeeze("1/2"), q("0"), q("5")), false},
      {"antipodal plus third", fc::test::antipodal_plus_third(), true},
      {"concurrent edges, boundary", concurrent_edges_boundary(), false},
      {"concurrent edges, boundary, translated", translated(concurrent_edges_boundary(), q("7"), q("3")), false},
      {"concurrent edges, one edge flipped", concurrent_edges_fc(), true},
      {"all torques positive", fc::test::all_torques_positive(), false},
      {"Fig. 8 flat face", fc::test::fig8_flat_face("1/2"), false},
  };
}

// ---- the oracle ------------------------------------------------------------

mpq_class det3(const W& a, const W& b, const W& c) {
  return a.fx * (b.fy * c.tau - b.tau * c.fy) - a.fy * (b.fx * c.tau - b.tau * c.fx) +
         a.tau * (b.fx * c.fy - b.fy * c.fx);
}

W minus(const W& a, const W& b) { return {a.fx - b.fx, a.fy - b.fy, a.tau - b.tau}; }

// Origin strictly inside conv(w): the hull is full-dimensional and the origin
// is strictly on the hull's side of every supporting plane through three
// affinely independent input points. Every facet plane is such a plane, and
// an interior point is strictly inside every supporting halfspace, so this
// is exactly the definition. O(n^4), exact, no geometry library.
bool oracle_force_closure(const std::vector<W>& w) {
  const std::size_t n = w.size();
  bool full = false;
  for (std::size_t i = 0; i < n && !full; ++i)
    for (std::size_t j = i + 1; j < n && !full; ++j)
      for (std::size_t k = j + 1; k < n && !full; ++k)
        for (std::size_t l = k + 1; l < n && !full; ++l)
          full = sgn(det3(minus(w[j], w[i]), minus(w[k], w[i]), minus(w[l], w[i]))) != 0;
  if (!full) return false;
  const W zero{0, 0, 0};
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t k = j + 1; k < n; ++k) {
        const W a = minus(w[j], w[i]), b = minus(w[k], w[i]);
        int side = 0;
        bool supporting = true;
        for (std::size_t m = 0; m < n && supporting; ++m) {
          const int s = sgn(det3(a, b, minus(w[m], w[i])));
          if (s == 0) continue;
          if (side == 0) side = s;
          supporting = s == side;
        }
        if (!supporting || side == 0) continue;  // not a supporting plane, or i, j, k collinear
        if (sgn(det3(a, b, minus(zero, w[i]))) != side) return false;
      }
  return true;
}

}  // namespace

TEST_CASE("hull_exact: hand-built grasps have their derived verdicts", "[hull_exact]") {
  for (const Case& c : hand_cases()) {
    INFO(c.name);
    CHECK(hull_exact_force_closure(c.g) == c.fc);
    // The same through the cone-form and wrench-level entry points.
    CHECK(hull_exact_force_closure(fc::to_cone_grasp<mpq_class>(c.g)) == c.fc);
    CHECK(hull_exact_force_closure(wrenches(c.g)) == c.fc);
  }
}

TEST_CASE("hull_exact: the boundary cases reach the hull, not the early exit", "[hull_exact]") {
  // Documents coverage: these are decided by convex_hull_3 and the facet
  // tests, since every coordinate of their wrenches takes both signs.
  CHECK(passes_coordinate_precheck(translated(two_finger_squeeze("1/2"), q("0"), q("5"))));
  CHECK(passes_coordinate_precheck(translated(concurrent_edges_boundary(), q("7"), q("3"))));
  CHECK(passes_coordinate_precheck(arc_152_small_mu()));
  CHECK(passes_coordinate_precheck(fc::test::circle_120("1/1000")));
  // ... while these untranslated ones are caught by it (torques one-signed).
  CHECK_FALSE(passes_coordinate_precheck(two_finger_squeeze("1/2")));
  CHECK_FALSE(passes_coordinate_precheck(concurrent_edges_boundary()));
  CHECK_FALSE(passes_coordinate_precheck(fc::test::all_torques_positive()));
}

TEST_CASE("hull_exact: wrench-level verdicts", "[hull_exact]") {
  const std::vector<W> octahedron{W{1, 0, 0}, W{-1, 0, 0}, W{0, 1, 0},
                                  W{0, -1, 0}, W{0, 0, 1}, W{0, 0, -1}};

  SECTION("the six +-unit axes: the origin is the octahedron's centre") {
    CHECK(hull_exact_force_closure(octahedron));
    std::array<W, 6> a;
    std::copy(octahedron.begin(), octahedron.end(), a.begin());
    CHECK(hull_exact_force_closure(a));
    CHECK(hull_exact_force_closure(octahedron.data(), octahedron.size()));
  }
  SECTION("drop any one axis: the origin is on the remaining square") {
    for (std::size_t drop = 0; drop < 6; ++drop) {
      std::vector<W> w;
      for (std::size_t i = 0; i < 6; ++i)
        if (i != drop) w.push_back(octahedron[i]);
      INFO("dropped " << drop);
      CHECK_FALSE(hull_exact_force_closure(w));
    }
  }
  SECTION("duplicates and an extra interior point change nothing") {
    std::vector<W> w = octahedron;
    w.push_back(W{1, 0, 0});
    w.push_back(W{0, 0, -1});
    w.push_back(W{q("1/10"), q("-1/10"), q("1/10")});
    CHECK(hull_exact_force_closure(w));
  }
  SECTION("origin exactly at the centroid of a facet") {
    // The triangle (2,-1,-1), (-1,2,-1), (-1,-1,2) lies in the plane x+y+z = 0
    // with centroid 0; the other points have x+y+z = 3, 2, 5 > 0, so the
    // plane supports the hull and the triangle is a facet containing 0.
    std::vector<W> w{W{2, -1, -1}, W{-1, 2, -1}, W{-1, -1, 2}, W{1, 1, 1}, W{3, -1, 0}, W{0, 0, 5}};
    REQUIRE(passes_coordinate_precheck(w));
    CHECK_FALSE(hull_exact_force_closure(w));
    // (1,1,1) -> (-1,-1,-1): points on both sides of that triangle now, the
    // origin (in the triangle's relative interior) is interior.
    w[3] = W{-1, -1, -1};
    CHECK(hull_exact_force_closure(w));
  }
  SECTION("origin a vertex of the hull") {
    // x+y+z = 2 on the three other points, 0 at the origin; det = -14 != 0.
    std::vector<W> w{W{0, 0, 0}, W{1, -1, 2}, W{-1, 2, 1}, W{2, 1, -1}};
    REQUIRE(passes_coordinate_precheck(w));
    CHECK_FALSE(hull_exact_force_closure(w));
  }
  SECTION("origin on an edge of a full tetrahedron") {
    // The mu = 1/2 squeeze's four distinct wrenches (5/4,0,0), (3/4,1,-1),
    // (-5/4,0,0), (-3/4,-1,-1) (a full tetrahedron: det of differences from
    // the third = -5), all with tau <= 0 and the origin the midpoint of the
    // first and third, mapped by (f, tau) -> (f, tau - 5 fx) (torques about
    // (0, 5)): an invertible linear map, so the origin stays on the edge
    // between the images of the first and third, now with every coordinate
    // of mixed sign.
    std::vector<W> w{W{q("5/4"), 0, q("-25/4")}, W{q("3/4"), 1, q("-19/4")},
                     W{q("-5/4"), 0, q("25/4")}, W{q("-3/4"), -1, q("11/4")}};
    REQUIRE(passes_coordinate_precheck(w));
    CHECK_FALSE(hull_exact_force_closure(w));
  }
  SECTION("four wrenches: a tetrahedron with the origin as centroid") {
    const mpq_class m = q("1/2");
    std::vector<W> w{W{1, m, -m}, W{1, -m, m}, W{-1, -m, -m}, W{-1, m, m}};
    CHECK(hull_exact_force_closure(w));
  }
  SECTION("coplanar wrenches through the origin") {
    // All in the plane x+y+z = 0 (origin in their relative interior): flat.
    std::vector<W> w{W{1, -1, 0}, W{-1, 1, 0}, W{0, 1, -1}, W{0, -1, 1}, W{1, 0, -1}, W{-1, 0, 1}};
    REQUIRE(passes_coordinate_precheck(w));
    CHECK_FALSE(hull_exact_force_closure(w));
  }
  SECTION("collinear wrenches through the origin") {
    std::vector<W> w{W{1, -2, 3}, W{-1, 2, -3}, W{2, -4, 6}, W{-3, 6, -9}, W{0, 0, 0}, W{1, -2, 3}};
    REQUIRE(passes_coordinate_precheck(w));
    CHECK_FALSE(hull_exact_force_closure(w));
  }
  SECTION("fewer than four wrenches never span R^3") {
    CHECK_FALSE(hull_exact_force_closure(octahedron.data(), 3));
    CHECK_FALSE(hull_exact_force_closure(octahedron.data(), 0));
  }
}

TEST_CASE("hull_exact: verdicts are invariant under exact transformations", "[hull_exact]") {
  const std::array<std::array<int, 3>, 6> perms{
      {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  for (const Case& c : hand_cases()) {
    INFO(c.name);
    for (const auto& p : perms) {
      Grasp g = c.g;
      for (int i = 0; i < 3; ++i) g.contacts[i] = c.g.contacts[p[i]];
      CHECK(hull_exact_force_closure(g) == c.fc);
    }
    CHECK(hull_exact_force_closure(translated(c.g, q("37/3"), q("-11/7"))) == c.fc);
    CHECK(hull_exact_force_closure(translated(c.g, q("-123456789/1024"), q("500000000000000000000"))) == c.fc);
    CHECK(hull_exact_force_closure(points_scaled(c.g, fc::power_of_two(600))) == c.fc);
    CHECK(hull_exact_force_closure(points_scaled(c.g, fc::power_of_two(-600))) == c.fc);
    CHECK(hull_exact_force_closure(directions_scaled(c.g, fc::power_of_two(-600))) == c.fc);
    CHECK(hull_exact_force_closure(directions_scaled(c.g, q("7/3"))) == c.fc);
    CHECK(hull_exact_force_closure(rotated(c.g, q("0"), q("1"))) == c.fc);       // quarter turn
    CHECK(hull_exact_force_closure(rotated(c.g, q("3/5"), q("4/5"))) == c.fc);   // Pythagorean
    CHECK(hull_exact_force_closure(rotated(c.g, q("-20/29"), q("21/29"))) == c.fc);
  }
}

TEST_CASE("hull_exact agrees with the brute-force oracle on random wrench sets", "[hull_exact][random]") {
  const std::uint64_t seed = test_seed();
  INFO("seed " << seed << " (set FC_TEST_SEED to override)");
  std::mt19937_64 rng(seed);

  SECTION("small integer coordinates: many flat, boundary and duplicate cases") {
    std::uniform_int_distribution<int> coord(-2, 2), count(4, 8);
    int fc_count = 0, total = 3000;
    for (int t = 0; t < total; ++t) {
      std::vector<W> w(count(rng));
      for (W& x : w) x = W{coord(rng), coord(rng), coord(rng)};
      const bool expected = oracle_force_closure(w);
      fc_count += expected;
      INFO("case " << t);
      REQUIRE(hull_exact_force_closure(w) == expected);
    }
    // The sample must contain both verdicts to mean anything.
    CHECK(fc_count > 100);
    CHECK(fc_count < total - 100);
  }
  SECTION("random rational grasps, cone form") {
    std::uniform_int_distribution<int> num(-60, 60), den(1, 7);
    auto r = [&] { return mpq_class(num(rng), den(rng)); };
    int fc_count = 0, total = 1500;
    for (int t = 0; t < total; ++t) {
      Grasp g;
      for (Contact& c : g.contacts) c = Contact::with_cone(r(), r(), r(), r(), r(), r());
      for (Contact& c : g.contacts) {
        c.x.canonicalize(); c.y.canonicalize(); c.lx.canonicalize();
        c.ly.canonicalize(); c.rx.canonicalize(); c.ry.canonicalize();
      }
      const auto w = wrenches(g);
      const bool expected = oracle_force_closure(std::vector<W>(w.begin(), w.end()));
      fc_count += expected;
      INFO("case " << t);
      REQUIRE(hull_exact_force_closure(g) == expected);
    }
    CHECK(fc_count > 50);
    CHECK(fc_count < total - 50);
  }
}

// Not a test: prints the cost of one call on the benchmark's corpus (contacts
// on a circle of radius 100, mu = 1120/6351, exact rational points). Run with
// the tag: fc_tests "[.bench]".
TEST_CASE("hull_exact: time per call on generic circle grasps", "[.bench]") {
  const std::size_t n = 20000;
  const auto grasps = fc::circle_grasps(n, 2024, mpq_class(100), q("1120/6351"));
  std::vector<fc::ConeGrasp<mpq_class>> cones;
  cones.reserve(n);
  for (const Grasp& g : grasps) cones.push_back(fc::to_cone_grasp<mpq_class>(g));
  std::size_t fc_count = 0, reached_hull = 0;
  for (const auto& c : cones) {
    const auto w = fc::primitive_wrenches(c);
    reached_hull += passes_coordinate_precheck(std::vector<W>(w.begin(), w.end()));
  }
  // CPU time as well as wall time: on a loaded machine only the first means
  // anything.
  const std::clock_t c0 = std::clock();
  const auto t0 = std::chrono::steady_clock::now();
  for (const Grasp& g : grasps) fc_count += hull_exact_force_closure(g);
  const auto t1 = std::chrono::steady_clock::now();
  const std::clock_t c1 = std::clock();
  const double wall_ns = std::chrono::duration<double, std::nano>(t1 - t0).count() / n;
  const double cpu_ns = 1e9 * double(c1 - c0) / CLOCKS_PER_SEC / n;
  std::cout << "hull_exact: " << cpu_ns << " ns CPU (" << wall_ns << " ns wall) per grasp; " << n
            << " circle grasps, " << fc_count << " in force closure, " << reached_hull
            << " past the coordinate pre-check\n";
  CHECK(fc_count > 0);
}
