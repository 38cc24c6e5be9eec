// BM (kernels/bm/bm.hpp): Graham's scan and the two-hull intersection test on
// hand-built dual points, hand-built grasps whose verdicts follow from
// geometry, the origin fallback, and every build against hull-exact on seeded
// generic, degenerate and circle grasps. The seed is printed on failure and
// FC_TEST_SEED overrides it.
#include <catch2/catch.hpp>

#include <array>
#include <initializer_list>
#include <utility>

#include "corpus/circle_sampler.hpp"
#include "corpus/grasp_families.hpp"
#include "kernels/bm/bm.hpp"
#include "kernels/evaluate.hpp"
#include "kernels/hull_exact.hpp"
#include "family_grasps.hpp"
#include "test_support.hpp"

using fc::Grasp;
using fc::Rational;
using fc::test::contact;
using fc::test::grasp;

namespace {

template <class NT>
struct Pts {
  std::array<fc::bm::Point<NT>, 6> p;
  int n = 0;
  Pts(std::initializer_list<std::pair<int, int>> xy) {
    for (auto [x, y] : xy) p[n++] = fc::bm::finite_point<NT>(NT(x), NT(y));
  }
  fc::bm::Hull<NT> hull() const { return fc::bm::graham_scan(p, n); }
};

template <class NT>
bool meet(const Pts<NT>& a, const Pts<NT>& b) {
  const auto ha = a.hull(), hb = b.hull();
  const bool ab = fc::bm::relative_interiors_meet(ha, hb);
  CHECK(fc::bm::relative_interiors_meet(hb, ha) == ab);  // symmetric
  return ab;
}

template <class NT>
bool is_vertex(const fc::bm::Hull<NT>& h, int i, int x, int y) {
  return fc::sign(NT(h[i].x - NT(x))) == 0 && fc::sign(NT(h[i].y - NT(y))) == 0;
}

void check_all_builds(const Grasp& g, bool expected) {
  CHECK(fc::hull_exact_force_closure(g) == expected);  // the reference agrees with the argument
  const fc::Verdict want = fc::verdict(expected);
  CHECK(fc::evaluate<fc::precision::Exact>(fc::BmKernel{}, g) == want);
  CHECK(fc::evaluate<fc::precision::Filtered>(fc::BmKernel{}, g) == want);
  CHECK(fc::evaluate<fc::precision::Mpfr<200>>(fc::BmKernel{}, g) == want);
  const fc::Verdict iv = fc::evaluate<fc::precision::Interval>(fc::BmKernel{}, g);
  CHECK((iv == want || iv == fc::Verdict::Undecided));
}

const Rational kMu(1120, 6351);

}  // namespace

TEMPLATE_TEST_CASE("Graham's scan: convex position, interior, collinear and repeated points", "[bm][hull]",
                   double, Rational) {
  using NT = TestType;
  SECTION("a square with its centre: four vertices, counterclockwise from the lowest-leftmost") {
    const auto h = Pts<NT>({{2, 2}, {1, 1}, {0, 2}, {2, 0}, {0, 0}}).hull();
    REQUIRE(h.count == 4);
    CHECK(is_vertex(h, 0, 0, 0));
    CHECK(is_vertex(h, 1, 2, 0));
    CHECK(is_vertex(h, 2, 2, 2));
    CHECK(is_vertex(h, 3, 0, 2));
  }
  SECTION("all collinear: the two extreme points") {
    const auto h = Pts<NT>({{2, 2}, {0, 0}, {3, 3}, {1, 1}, {2, 2}}).hull();
    REQUIRE(h.count == 2);
    CHECK(is_vertex(h, 0, 0, 0));
    CHECK(is_vertex(h, 1, 3, 3));
  }
  SECTION("one point, repeated") {
    CHECK(Pts<NT>({{1, 1}, {1, 1}, {1, 1}}).hull().count == 1);
    CHECK(Pts<NT>({{1, 1}, {1, 1}}).hull().count == 1);
    CHECK(Pts<NT>({{5, -2}}).hull().count == 1);
  }
  SECTION("a point and its repeat plus another: a segment") {
    CHECK(Pts<NT>({{1, 1}, {2, 0}, {1, 1}}).hull().count == 2);
    CHECK(Pts<NT>({{1, 1}, {2, 0}}).hull().count == 2);
  }
  SECTION("collinear points on the first and the last ray, a repeated pivot") {
    // (2,0) on the first ray from the pivot, (2,2) on the last one.
    const auto h = Pts<NT>({{4, 4}, {2, 0}, {0, 0}, {2, 2}, {4, 0}, {0, 0}}).hull();
    REQUIRE(h.count == 3);
    CHECK(is_vertex(h, 0, 0, 0));
    CHECK(is_vertex(h, 1, 4, 0));
    CHECK(is_vertex(h, 2, 4, 4));
  }
  SECTION("a point in the middle of an edge is dropped") {
    const auto h = Pts<NT>({{0, 0}, {2, 0}, {1, 0}, {1, 3}}).hull();
    REQUIRE(h.count == 3);
    for (int i = 0; i < 3; ++i) CHECK(fc::orient(h[i], h[(i + 1) % 3], h[(i + 2) % 3]) > 0);
  }
}

TEMPLATE_TEST_CASE("relative interiors of two hulls: every pair of dimensions", "[bm][intersection]", double,
                   Rational) {
  using NT = TestType;
  using P = Pts<NT>;
  const P tri({{0, 0}, {6, 0}, {0, 6}});
  SECTION("point and polygon: strictly inside only") {
    CHECK(meet(P({{1, 1}}), tri));
    CHECK_FALSE(meet(P({{3, 0}}), tri));  // on an edge
    CHECK_FALSE(meet(P({{0, 0}}), tri));  // a vertex
    CHECK_FALSE(meet(P({{4, 4}}), tri));  // outside
  }
  SECTION("point with point or segment: never (everything on one line)") {
    CHECK_FALSE(meet(P({{1, 1}}), P({{1, 1}})));
    CHECK_FALSE(meet(P({{1, 1}}), P({{0, 0}, {2, 2}})));
    CHECK_FALSE(meet(P({{0, 0}, {2, 2}}), P({{0, 0}, {2, 2}})));  // equal segments
  }
  SECTION("two segments: a transversal crossing only") {
    CHECK(meet(P({{0, 0}, {4, 4}}), P({{0, 4}, {4, 0}})));
    CHECK_FALSE(meet(P({{0, 0}, {4, 4}}), P({{2, 2}, {4, 0}})));  // T: an end on the other
    CHECK_FALSE(meet(P({{0, 0}, {4, 0}}), P({{2, 0}, {6, 0}})));  // collinear overlap
    CHECK_FALSE(meet(P({{0, 0}, {4, 0}}), P({{0, 1}, {4, 1}})));  // parallel
    CHECK_FALSE(meet(P({{0, 0}, {1, 1}}), P({{0, 4}, {4, 0}})));  // short of the other
  }
  SECTION("segment and polygon: Fig. 5 of the paper, and the misses") {
    const P square({{0, 0}, {4, 0}, {4, 4}, {0, 4}});
    CHECK(meet(P({{1, 1}, {3, 2}}), square));    // (a) inside
    CHECK(meet(P({{-1, 2}, {5, 2}}), square));   // (b) both ends outside
    CHECK(meet(P({{3, 3}, {9, 3}}), square));    // (c) crosses an edge
    CHECK(meet(P({{3, 3}, {-9, -9}}), square));  // (d) through a vertex
    CHECK(meet(P({{9, 9}, {3, 3}}), square));    // (e) in through a vertex
    CHECK(meet(P({{0, 0}, {4, 4}}), square));    // a diagonal, vertex to vertex
    CHECK_FALSE(meet(P({{-2, 2}, {2, -2}}), square));  // (f) touches a vertex only
    CHECK_FALSE(meet(P({{1, 0}, {3, 0}}), square));    // along an edge
    CHECK_FALSE(meet(P({{-1, 0}, {5, 0}}), square));   // along an edge, beyond both ends
    CHECK_FALSE(meet(P({{4, 2}, {8, 2}}), square));    // an end on an edge
    CHECK_FALSE(meet(P({{5, 5}, {9, 1}}), square));    // outside
  }
  SECTION("two polygons") {
    CHECK(meet(tri, P({{1, 1}, {9, 1}, {1, 9}})));            // overlapping
    CHECK(meet(tri, P({{0, 0}, {6, 0}, {0, 6}})));            // identical: no edge enters the other
    CHECK(meet(tri, P({{0, 0}, {3, 0}, {0, 3}})));            // nested, sharing a corner and edges
    CHECK(meet(tri, P({{1, 1}, {2, 1}, {1, 2}})));            // strictly nested
    CHECK(meet(P({{1, 1}, {2, 1}, {1, 2}}), tri));            // the same, the other way round
    CHECK(meet(tri, P({{0, 4}, {6, 4}, {3, -2}})));           // star of David
    CHECK_FALSE(meet(tri, P({{6, 0}, {0, 6}, {6, 6}})));      // sharing an edge, outside
    CHECK_FALSE(meet(tri, P({{6, 0}, {9, 0}, {9, 3}})));      // sharing a vertex
    CHECK_FALSE(meet(tri, P({{7, 7}, {9, 7}, {9, 9}})));      // apart
    CHECK(meet(P({{0, 0}, {4, 0}, {4, 4}, {0, 4}, {2, 2}}), P({{0, 0}, {4, 0}, {4, 4}, {0, 4}})));  // equal squares
  }
}

TEST_CASE("BM hand-built grasps", "[bm][cases]") {
  SECTION("concurrent normals that positively span, with friction: force closure") {
    // Normals through the origin, 120 degrees apart: the normal forces
    // positively span the plane and each cone gives both torque signs.
    check_all_builds(grasp(contact(100, 0, -100, 0, kMu), contact(-50, 87, 50, -87, kMu),
                           contact(-50, -87, 50, 87, kMu)),
                     true);
  }
  SECTION("Fig. 8: one flat face, equal normals: not force closure") {
    // Every force has fy > 0: all wrenches in the half-space fy > 0.
    check_all_builds(grasp(contact(-5, 0, 0, 1, kMu), contact(1, 0, 0, 1, kMu), contact(7, 0, 0, 3, kMu)), false);
    const Rational m(3, 4);
    check_all_builds(grasp(contact(-5, 0, 0, 1, m), contact(2, 0, 0, 1, m), contact(2, 0, 0, 1, m)), false);
  }
  SECTION("Fig. 7b: all forces point left: not force closure") {
    const Rational m(3, 4);
    check_all_builds(grasp(contact(-8, 3, -1, 0, m), contact(8, 3, -1, 0, m), contact(0, 0, -1, 0, m)), false);
  }
  SECTION("a two-finger squeeze inside both cones, plus any third contact: force closure") {
    const Rational m(1, 2);
    check_all_builds(grasp(contact(0, 0, 1, 0, m), contact(10, 0, -1, 0, m), contact(5, 7, 0, -1, m)), true);
    check_all_builds(grasp(contact(0, 0, 1, 0, m), contact(10, 0, -1, 0, m), contact(0, 0, 1, 0, m)), true);
  }
  SECTION("a squeeze along both cones' edges: a boundary grasp decided by the reference") {
    const Rational m(1, 2);
    const Grasp g = grasp(contact(0, 0, 1, 0, m), contact(2, 1, -1, 0, m), contact(1, 5, 0, -1, m));
    check_all_builds(g, fc::hull_exact_force_closure(g));
  }
}

TEST_CASE("BM origin fallback: the centroid on a line of action", "[bm][origin]") {
  // Contact 0 at (-5,-5) with normal (1,0) and mu = 1 has its left edge
  // (1,1) pointing at the centroid (5/3, 5/3) of the three contacts, so that
  // wrench has zero torque about O_0; O_1 = O_0 + s(1,1) lies on the same
  // line. O_2 = O_0 + s(2,4) is off all six lines (checked below by the
  // kernel's own exact signs; the verdict comes from the reference).
  const Rational one(1);
  const Grasp g = grasp(contact(-5, -5, 1, 0, one), contact(10, 0, -1, 0, one), contact(0, 10, 0, -1, one));
  const auto cg = fc::to_cone_grasp<Rational>(g);
  const Rational cx = (cg.c[0].x + cg.c[1].x + cg.c[2].x) / 3, cy = (cg.c[0].y + cg.c[1].y + cg.c[2].y) / 3;
  REQUIRE(fc::sign(Rational((cg.c[0].x - cx) * cg.c[0].ly - (cg.c[0].y - cy) * cg.c[0].lx)) == 0);
  const auto w = fc::bm::wrenches_about_candidate_origin(cg);
  CHECK(w.origin == 2);
  for (int i = 0; i < 6; ++i) CHECK(w.s[i] != 0);
  check_all_builds(g, fc::hull_exact_force_closure(g));
  // The double build rounds the centroid, so it may or may not fall back; its
  // verdict must still be right (the grasp is far from the boundary).
  CHECK(fc::evaluate<fc::precision::Double>(fc::BmKernel{}, g) == fc::verdict(fc::hull_exact_force_closure(g)));
}

namespace {

struct Tally {
  long grasps = 0, force_closure = 0, interval_undecided = 0, mpfr_flips = 0, double_disagreements = 0;
  fc::FilterStats filter;
};

// Exact, filtered and (when decided) interval must equal the reference. BM
// divides, so a 200-bit build rounds inside its arithmetic and can lose an
// exact degeneracy: mpfr:200 is held to the reference only where asked
// (generic input), and counted elsewhere, as double is.
void check_builds(const Grasp& g, bool reference, Tally& t, bool strict_mpfr) {
  ++t.grasps;
  t.force_closure += reference;
  const fc::Verdict want = fc::verdict(reference);
  REQUIRE(fc::evaluate<fc::precision::Exact>(fc::BmKernel{}, g) == want);
  REQUIRE(fc::evaluate<fc::precision::Filtered>(fc::BmKernel{}, g, &t.filter) == want);
  const fc::Verdict iv = fc::evaluate<fc::precision::Interval>(fc::BmKernel{}, g);
  if (iv == fc::Verdict::Undecided) {
    ++t.interval_undecided;
  } else {
    REQUIRE(iv == want);
  }
  const bool m = fc::evaluate<fc::precision::Mpfr<200>>(fc::BmKernel{}, g) == want;
  if (strict_mpfr) REQUIRE(m);
  t.mpfr_flips += !m;
  t.double_disagreements += fc::evaluate<fc::precision::Double>(fc::BmKernel{}, g) != want;
}

Tally run_family(fc::GraspFamily family, const char* name, int count, std::uint64_t default_seed) {
  Tally t;
  fc::test::for_each_family_grasp(family, name, count, default_seed, [&](const Grasp& g) {
    check_builds(g, fc::hull_exact_force_closure(g), t, family == fc::GraspFamily::Generic);
  });
  INFO("family " << name);  // the per-grasp loop's INFO has ended here
  CHECK(t.force_closure > count / 50);  // both verdicts occur
  CHECK(t.force_closure < count - count / 50);
  return t;
}

}  // namespace

TEST_CASE("BM builds agree with hull-exact on generic grasps; double too", "[bm][differential]") {
  const Tally t = run_family(fc::GraspFamily::Generic, "generic", 8000, 11);
  // Generic grasps (2^-16 grid, random normals) are never within rounding of
  // the boundary in practice: none of 20,000 were. Allowed: 0.
  CHECK(t.double_disagreements == 0);
  // The filter exists to be rare on generic input.
  CHECK(t.filter.fallbacks < static_cast<std::uint64_t>(t.grasps / 100));
}

TEST_CASE("BM builds agree with hull-exact on the degenerate families", "[bm][differential]") {
  // Exact, filtered and interval (when decided) must be right. The double and
  // mpfr:200 builds decide exact degeneracies by rounded signs and are not
  // held to anything here; their counts are printed on failure only.
  const std::pair<fc::GraspFamily, const char*> families[] = {{fc::GraspFamily::SharedLine, "shared-line"},
                                                              {fc::GraspFamily::ZeroTorque, "zero-torque"},
                                                              {fc::GraspFamily::Repeated, "repeated"},
                                                              {fc::GraspFamily::Concurrent, "concurrent"}};
  std::uint64_t seed = 12;
  for (const auto& [family, name] : families) {
    const Tally t = run_family(family, name, 5000, seed++);
    INFO(name << ": double disagreements " << t.double_disagreements << ", mpfr:200 " << t.mpfr_flips
              << ", interval undecided " << t.interval_undecided << ", filter fallbacks " << t.filter.fallbacks
              << " of " << t.grasps);
    CHECK(t.grasps == 5000);
    // Exact degeneracies defeat any floating-point filter: fallbacks happen.
    CHECK(t.filter.fallbacks > 0);
  }
}

TEST_CASE("BM in double agrees with hull-exact on the generic circle corpus", "[bm][differential][circle]") {
  const auto seed = fc::test::seed(1);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  for (const Rational& mu : {Rational(1120, 6351), Rational(3, 4)}) {
    INFO("mu " << mu.get_str());
    const auto grasps = fc::circle_grasps(5000, seed, Rational(100), mu);
    long disagreements = 0, exact_disagreements = 0, force_closure = 0;
    for (const Grasp& g : grasps) {
      const bool reference = fc::hull_exact_force_closure(g);
      force_closure += reference;
      disagreements += fc::bm_force_closure(fc::to_cone_grasp<double>(g)) != reference;
      exact_disagreements += fc::bm_force_closure(fc::to_cone_grasp<Rational>(g)) != reference;
    }
    CHECK(exact_disagreements == 0);
    CHECK(disagreements == 0);  // allowed: 0 (none in 100,000 per mu)
    CHECK(force_closure > 500);
    CHECK(force_closure < 4500);
  }
}
