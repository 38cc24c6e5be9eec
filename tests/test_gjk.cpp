// kernels/gjk, van den Bergen's separating-axis GJK: obvious verdicts in
// every build; the blind spot the paper names (Sec. 4.1.3) shown on exact
// boundary grasps built by hand, which hull-exact calls NOT FC and GJK calls
// FC; a differential test of the exact build against an independent exact
// oracle of "origin in the CLOSED hull" (written here, Caratheodory over all
// subsets of at most four wrenches), which is what exact GJK computes; the
// double build against hull-exact on generic grasps; the scale sensitivity the
// paper blames for GJK's errors (Sec. 4.2); and the iteration cap.
#include <catch2/catch.hpp>

#include <gmpxx.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "corpus/circle_sampler.hpp"
#include "corpus/grasp.hpp"
#include "corpus/grasp_families.hpp"
#include "kernels/cone_grasp.hpp"
#include "kernels/evaluate.hpp"
#include "kernels/gjk/gjk.hpp"
#include "kernels/hull_exact.hpp"
#include "kernels/wrenches.hpp"
#include "family_grasps.hpp"
#include "hand_built_grasps.hpp"
#include "test_support.hpp"

using fc::Contact;
using fc::GjkKernel;
using fc::GjkStop;
using fc::Grasp;
using fc::Verdict;
namespace precision = fc::precision;

namespace {

// --- The independent oracle: is the origin in the closed hull? ------------
// By Caratheodory it is iff it lies in the hull of an affinely independent
// subset of at most four wrenches; each subset's test below is exact and
// certifies containment, so the union of the tests is the closed-hull answer.
struct V3 {
  mpq_class x, y, z;
};
V3 cross(const V3& a, const V3& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
mpq_class dot(const V3& a, const V3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 minus(const V3& a, const V3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
mpq_class det(const V3& a, const V3& b, const V3& c) { return dot(a, cross(b, c)); }

bool origin_in_closed_hull(const Grasp& g) {
  const auto w = fc::primitive_wrenches(fc::to_cone_grasp<mpq_class>(g));
  std::array<V3, 6> p;
  for (int i = 0; i < 6; ++i) p[i] = {w[i].fx, w[i].fy, w[i].tau};
  for (int i = 0; i < 6; ++i) {
    if (sgn(dot(p[i], p[i])) == 0) return true;  // a zero wrench
    for (int j = i + 1; j < 6; ++j) {
      const V3 cij = cross(p[i], p[j]);  // segment: collinear with 0, 0 between
      if (sgn(dot(cij, cij)) == 0 && sgn(dot(p[i], p[j])) < 0) return true;
      for (int k = j + 1; k < 6; ++k) {
        // Triangle: 0 in its plane, barycentric coordinates n.(b x c) etc. >= 0.
        const V3 n = cross(minus(p[j], p[i]), minus(p[k], p[i]));
        if (sgn(dot(n, n)) != 0 && sgn(det(p[i], p[j], p[k])) == 0 && sgn(dot(n, cross(p[j], p[k]))) >= 0 &&
            sgn(dot(n, cross(p[k], p[i]))) >= 0 && sgn(dot(n, cross(p[i], p[j]))) >= 0)
          return true;
        for (int l = k + 1; l < 6; ++l) {
          // Tetrahedron: barycentric coordinates of 0 all of the volume's sign.
          const int s = sgn(det(minus(p[j], p[i]), minus(p[k], p[i]), minus(p[l], p[i])));
          if (s == 0) continue;
          if (sgn(det(p[j], p[k], p[l])) * s >= 0 && -sgn(det(p[i], p[k], p[l])) * s >= 0 &&
              sgn(det(p[i], p[j], p[l])) * s >= 0 && -sgn(det(p[i], p[j], p[k])) * s >= 0)
            return true;
        }
      }
    }
  }
  return false;
}

// Circle grasps with unit-length inward normals: forces ~1, torques ~r*mu
// (the paper's setting, "diameter of several hundred units, unit normals").
std::vector<Grasp> unit_normal_circle_grasps(std::size_t n, std::uint64_t seed, const mpq_class& r) {
  std::vector<Grasp> out = fc::circle_grasps(n, seed, r, mpq_class(1120, 6351));
  for (Grasp& g : out)
    for (Contact& c : g.contacts) {
      c.nx /= r;
      c.ny /= r;
    }
  return out;
}

template <class Kernel>
Verdict run_double(const Kernel& k, const Grasp& g) {
  return fc::evaluate<precision::Double>(k, g);
}

}  // namespace

TEST_CASE("GJK: clear force closure and clear non-force closure in every build", "[gjk]") {
  const GjkKernel k;
  const Grasp fc_grasp = fc::test::circle_120("1");
  const Grasp not_fc = fc::test::all_push_right();
  REQUIRE(fc::hull_exact_force_closure(fc_grasp));
  REQUIRE_FALSE(fc::hull_exact_force_closure(not_fc));

  CHECK(fc::evaluate<precision::Exact>(k, fc_grasp) == Verdict::ForceClosure);
  CHECK(fc::evaluate<precision::Double>(k, fc_grasp) == Verdict::ForceClosure);
  CHECK(fc::evaluate<precision::Filtered>(k, fc_grasp) == Verdict::ForceClosure);
  CHECK(fc::evaluate<precision::Interval>(k, fc_grasp) == Verdict::ForceClosure);
  CHECK(fc::evaluate<precision::Mpfr<100>>(k, fc_grasp) == Verdict::ForceClosure);

  CHECK(fc::evaluate<precision::Exact>(k, not_fc) == Verdict::NotForceClosure);
  CHECK(fc::evaluate<precision::Double>(k, not_fc) == Verdict::NotForceClosure);
  CHECK(fc::evaluate<precision::Filtered>(k, not_fc) == Verdict::NotForceClosure);
  CHECK(fc::evaluate<precision::Interval>(k, not_fc) == Verdict::NotForceClosure);
  CHECK(fc::evaluate<precision::Mpfr<100>>(k, not_fc) == Verdict::NotForceClosure);

  // The separating axis is found at once for the one-sided grasp: v = w_0 has
  // fx = 1 > 0 and all six wrenches share v.w > 0 (each has fx = 1 and
  // |fy| <= 1/2, and w_0 = (1, 1/2, tau_0) with tau_0 = 0).
  const fc::GjkOutcome o = fc::gjk_intersect(fc::to_cone_grasp<mpq_class>(not_fc));
  CHECK(o.stop == GjkStop::SeparatingAxis);
  CHECK(o.iterations == 1);
  const fc::GjkOutcome f = fc::gjk_intersect(fc::to_cone_grasp<mpq_class>(fc_grasp));
  CHECK(f.stop == GjkStop::FullSimplex);
}

TEST_CASE("GJK cannot tell boundary from interior: exact boundary grasps come out FC", "[gjk][boundary]") {
  const GjkKernel k;
  const struct {
    const char* name;
    Grasp g;
  } cases[] = {{"origin on a facet", fc::test::facet_boundary()},
               {"origin on an edge", fc::test::edge_boundary()},
               {"flat hull through the origin (co-punctual contacts)", fc::test::copunctual_flat()}};
  for (const auto& c : cases) {
    INFO(c.name);
    // The construction (tests/hand_built_grasps.hpp) is what hull-exact and
    // the oracle say.
    REQUIRE_FALSE(fc::hull_exact_force_closure(c.g));
    REQUIRE(origin_in_closed_hull(c.g));
    // GJK's strict early-out never separates a boundary origin: it runs until
    // v = 0 and reports FC, in exact arithmetic and (these inputs being small
    // integers and halves) in double and through the filter as well.
    const fc::GjkOutcome exact = fc::gjk_intersect(fc::to_cone_grasp<mpq_class>(c.g));
    CHECK(exact.force_closure);
    CHECK(exact.stop == GjkStop::ZeroVector);
    CHECK(fc::evaluate<precision::Exact>(k, c.g) == Verdict::ForceClosure);
    CHECK(fc::evaluate<precision::Filtered>(k, c.g) == Verdict::ForceClosure);
    CHECK(fc::evaluate<precision::Double>(k, c.g) == Verdict::ForceClosure);
    // An interval build may not decide v = 0, but it never says NOT FC here.
    CHECK(fc::evaluate<precision::Interval>(k, c.g) != Verdict::NotForceClosure);
  }
}

namespace {

struct FamilyTally {
  long grasps = 0, force_closure = 0, boundary = 0, interval_undecided = 0;
  fc::FilterStats filter;
};

void exact_gjk_is_closed_hull(fc::GraspFamily family, const char* name, int count, std::uint64_t default_seed,
                              FamilyTally& t) {
  const GjkKernel k;
  fc::test::for_each_family_grasp(family, name, count, default_seed, [&](const Grasp& g) {
    const bool interior = fc::hull_exact_force_closure(g);
    const bool closed = origin_in_closed_hull(g);
    REQUIRE((!interior || closed));  // the oracles agree with each other
    ++t.grasps;
    t.force_closure += interior;
    t.boundary += closed && !interior;
    const fc::GjkOutcome o = fc::gjk_intersect(fc::to_cone_grasp<mpq_class>(g));
    REQUIRE(o.force_closure == closed);
    // Exact GJK stops long before the cap: at most 56 support sets exist.
    REQUIRE(o.iterations <= 57);
    REQUIRE((o.stop == GjkStop::SeparatingAxis || o.stop == GjkStop::FullSimplex || o.stop == GjkStop::ZeroVector));
    // Filtered = exact GJK; interval never contradicts it.
    REQUIRE(fc::evaluate<precision::Filtered>(k, g, &t.filter) == fc::verdict(closed));
    const Verdict iv = fc::evaluate<precision::Interval>(k, g);
    if (iv == Verdict::Undecided)
      ++t.interval_undecided;
    else
      REQUIRE(iv == fc::verdict(closed));
  });
}

}  // namespace

TEST_CASE("exact GJK answers 'origin in the closed hull': generic grasps", "[gjk][differential]") {
  FamilyTally t;
  exact_gjk_is_closed_hull(fc::GraspFamily::Generic, "generic", 1500, 11, t);
  // No generic grasp is on the boundary, so there exact GJK is hull-exact.
  CHECK(t.boundary == 0);
  CHECK(t.force_closure > t.grasps / 10);
  CHECK(t.force_closure < t.grasps - t.grasps / 10);
  INFO("filter fallbacks " << t.filter.fallbacks << ", interval undecided " << t.interval_undecided);
  CHECK(t.filter.fallbacks < static_cast<std::uint64_t>(t.grasps / 100));
}

TEST_CASE("exact GJK answers 'origin in the closed hull': degenerate families", "[gjk][differential]") {
  const struct {
    fc::GraspFamily family;
    const char* name;
    std::uint64_t seed;
  } families[] = {{fc::GraspFamily::SharedLine, "shared-line", 12},
                  {fc::GraspFamily::ZeroTorque, "zero-torque", 13},
                  {fc::GraspFamily::Repeated, "repeated", 14},
                  {fc::GraspFamily::Concurrent, "concurrent", 15}};
  for (const auto& f : families) {
    FamilyTally t;
    exact_gjk_is_closed_hull(f.family, f.name, 1200, f.seed, t);
    INFO(f.name << ": " << t.boundary << " boundary grasps of " << t.grasps);
    // These families plant boundary grasps; on each one GJK said FC above,
    // while hull-exact says NOT FC (SharedLine plants them rarely: ~0.2%).
    if (f.family != fc::GraspFamily::SharedLine) CHECK(t.boundary > t.grasps / 100);
  }
}

TEST_CASE("double GJK agrees with hull-exact on generic grasps", "[gjk][differential]") {
  const GjkKernel k;
  // Allowed disagreements: none. Generic grasps are not near the boundary at
  // the scale where double GJK's tolerance (100 ulps of the largest point,
  // squared) could matter; measured, it never disagrees on 100,000 circle
  // grasps (radius 100, seed 1) nor on 20,000 generic-family grasps (seed 100).
  const auto seed = fc::test::seed(21);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  long disagreements = 0;
  for (const Grasp& g : fc::test::family_grasps(fc::GraspFamily::Generic, 4000, seed))
    disagreements += run_double(k, g) != fc::verdict(fc::hull_exact_force_closure(g));
  for (const Grasp& g : fc::circle_grasps(10000, seed, mpq_class(100), mpq_class(1120, 6351)))
    disagreements += run_double(k, g) != fc::verdict(fc::hull_exact_force_closure(g));
  CHECK(disagreements == 0);
}

TEST_CASE("double GJK is sensitive to scale: torques much larger than forces (paper Sec. 4.2)", "[gjk][scale]") {
  // Unit normals, so forces stay ~1 while torques grow ~ radius * mu. At the
  // paper's radius 100 (and at radius 1) our GJK makes no error on this
  // corpus; at radius 10^6 the hull is so flat (torques ~1.8e5 x the forces)
  // that Johnson's determinants lose the forces to cancellation, GJK stalls
  // or zeroes v wrongly, and a large share of verdicts is wrong.
  const GjkKernel k;
  const auto seed = fc::test::seed(31);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  auto errors = [&](const char* radius) {
    long e = 0;
    for (const Grasp& g : unit_normal_circle_grasps(2000, seed, mpq_class(radius)))
      e += run_double(k, g) != fc::verdict(fc::hull_exact_force_closure(g));
    return e;
  };
  const long small = errors("1"), paper = errors("100"), huge = errors("1000000");
  INFO("errors of 2000: radius 1: " << small << ", radius 100: " << paper << ", radius 1e6: " << huge);
  CHECK(small == 0);
  CHECK(paper == 0);
  CHECK(huge > 100);
}

TEST_CASE("GJK's verdict does not depend on the order of the contacts (exact)", "[gjk][invariance]") {
  const auto seed = fc::test::seed(41);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  fc::GraspGenerator gen(seed);
  const fc::GraspFamily families[] = {fc::GraspFamily::Generic, fc::GraspFamily::ZeroTorque,
                                      fc::GraspFamily::Concurrent};
  for (int i = 0; i < 300; ++i) {
    Grasp g = gen.next(families[i % 3]);
    const bool v = GjkKernel{}(fc::to_cone_grasp<mpq_class>(g));
    std::swap(g.contacts[0], g.contacts[2]);
    CHECK(GjkKernel{}(fc::to_cone_grasp<mpq_class>(g)) == v);
    std::swap(g.contacts[0], g.contacts[1]);
    CHECK(GjkKernel{}(fc::to_cone_grasp<mpq_class>(g)) == v);
  }
}

TEST_CASE("GJK at its iteration cap: NOT FC in rounded builds, undecided in certified ones", "[gjk]") {
  // The FC grasp needs more than one iteration (it ends on a full simplex),
  // so a cap of one stops it early.
  const Grasp g = fc::test::circle_120("1");
  GjkKernel capped;
  capped.options.max_iterations = 1;
  const fc::GjkOutcome o = fc::gjk_intersect(fc::to_cone_grasp<double>(g), capped.options);
  CHECK(o.stop == GjkStop::IterationCap);
  CHECK_FALSE(o.force_closure);
  CHECK(fc::evaluate<precision::Interval>(capped, g) == Verdict::Undecided);
  // The default cap is never reached on this grasp.
  CHECK(fc::gjk_intersect(fc::to_cone_grasp<double>(g)).stop == GjkStop::FullSimplex);
}
