// The static stage of the 3D test (kernels/3d/static_filter_grasp3.hpp,
// predicates/3d/static_filter3_double.hpp): every case it certifies holds in
// exact arithmetic (checked against the plane normal, crossing term and edge
// heights recomputed here in rationals from the grasp), its verdicts and the
// filtered policy's equal hull-exact's on every 3D family, it refuses what
// lies outside its contract, and it decides the generic grasps that have a
// cone missing the contact plane.
#include <catch2/catch.hpp>
#include <gmpxx.h>

#include <cmath>
#include <cstdint>
#include <iostream>
#include <optional>
#include <random>
#include <vector>

#include "corpus/3d/degenerate_corpus3.hpp"
#include "kernels/3d/evaluate3.hpp"
#include "kernels/3d/hull_exact3d.hpp"
#include "kernels/3d/ns3.hpp"
#include "kernels/3d/pair_pruning.hpp"  // ThirdConeCrossesPlane, a kernel that is not a reduction
#include "kernels/3d/static_filter_grasp3.hpp"
#include "test_support.hpp"

using fc::Contact3;
using fc::Grasp3;
using fc::Reduction3Case;
using fc::Vec3Q;

namespace {

Vec3Q sub(const Vec3Q& a, const Vec3Q& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
mpq_class dot(const Vec3Q& a, const Vec3Q& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3Q cross(const Vec3Q& a, const Vec3Q& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// +1: the cone crosses the plane of normal m; -1: it misses it (D < 0, or
// every edge strictly on one side); 0: it touches it (D = 0, an edge in P,
// one edge only). In rationals, from the grasp alone.
int exact_crossing(const Contact3& c, const Vec3Q& m) {
  if (c.form == Contact3::Form::Circular) {
    const mpq_class mu2 = c.mu * c.mu, nm = dot(c.n, m);
    return sgn(mpq_class(mu2 * dot(c.n, c.n) * dot(m, m) - (1 + mu2) * nm * nm));
  }
  if (c.edges.size() == 1) return 0;
  int above = 0, below = 0;
  for (const Vec3Q& e : c.edges) {
    const int s = sgn(dot(e, m));
    above += s > 0;
    below += s < 0;
  }
  if (above > 0 && below > 0) return 1;
  return above + below == static_cast<int>(c.edges.size()) ? -1 : 0;
}

struct Tally {
  std::uint64_t certified = 0, uncertain = 0;
};

// Checks that the case the static stage certifies holds exactly.
void check_certified_case(const Grasp3& g, Tally& tally) {
  const std::optional<Reduction3Case> kase = fc::static_reduction3(fc::to_grasp3_view<fc::SemiStaticDouble>(g));
  if (!kase) {
    ++tally.uncertain;
    return;
  }
  ++tally.certified;
  const Vec3Q m = cross(sub(g.contacts[1].p, g.contacts[0].p), sub(g.contacts[2].p, g.contacts[0].p));
  const bool collinear = sgn(m[0]) == 0 && sgn(m[1]) == 0 && sgn(m[2]) == 0;
  REQUIRE_FALSE(collinear);  // the stage certifies no zero, so never collinearity
  int crossing = 0, missing = 0, frictionless = 0;
  for (const Contact3& c : g.contacts) {
    const int s = exact_crossing(c, m);
    crossing += s > 0;
    missing += s < 0;
    frictionless += c.form == Contact3::Form::Polyhedral && c.edges.size() == 1;
  }
  switch (*kase) {
    case Reduction3Case::Planar: CHECK(crossing == 3); break;
    case Reduction3Case::ConeMissesPlane: CHECK(missing > 0); break;
    case Reduction3Case::ConeTouchesPlane: CHECK(frictionless > 0); break;
    default: FAIL("the static stage named a case it never certifies");
  }
}

// A rational of 62 random bits times 2^e (more bits than a double holds, so
// the view rounds it), sign random.
mpq_class random_number(std::mt19937_64& rng, int e) {
  const std::int64_t num = static_cast<std::int64_t>(rng() >> 2) - (std::int64_t(1) << 61);
  mpq_class x{mpz_class(static_cast<long>(num))};
  if (e >= 61) mpq_mul_2exp(x.get_mpq_t(), x.get_mpq_t(), static_cast<mp_bitcnt_t>(e - 61));
  else mpq_div_2exp(x.get_mpq_t(), x.get_mpq_t(), static_cast<mp_bitcnt_t>(61 - e));
  return x;
}

Vec3Q random_vector(std::mt19937_64& rng, int e) {
  return {random_number(rng, e), random_number(rng, e - static_cast<int>(rng() % 4)), random_number(rng, e)};
}

// Random grasps at random magnitudes, mu in [0, 2.5) (some beyond the
// contract), each form drawn per contact.
Grasp3 random_grasp(std::mt19937_64& rng) {
  Grasp3 g;
  const int pe = static_cast<int>(rng() % 600) - 300;
  for (Contact3& c : g.contacts) {
    c.p = random_vector(rng, pe);
    const int ne = static_cast<int>(rng() % 600) - 300;
    if (rng() % 3 != 0) {
      c.form = Contact3::Form::Circular;
      c.n = random_vector(rng, ne);
      c.mu = abs(random_number(rng, 0)) * mpq_class(5, 4);
    } else {
      c.form = Contact3::Form::Polyhedral;
      const int k = 1 + static_cast<int>(rng() % 5);
      for (int j = 0; j < k; ++j) c.edges.push_back(random_vector(rng, ne + static_cast<int>(rng() % 8)));
    }
  }
  return g;
}

mpq_class pow2(int e) {
  mpq_class x(1);
  if (e >= 0) mpq_mul_2exp(x.get_mpq_t(), x.get_mpq_t(), static_cast<mp_bitcnt_t>(e));
  else mpq_div_2exp(x.get_mpq_t(), x.get_mpq_t(), static_cast<mp_bitcnt_t>(-e));
  return x;
}

// Positions times 2^ep, normals and edges times 2^en: the same verdict.
Grasp3 scaled(Grasp3 g, int ep, int en) {
  for (Contact3& c : g.contacts) {
    for (mpq_class& x : c.p) x *= pow2(ep);
    for (mpq_class& x : c.n) x *= pow2(en);
    for (Vec3Q& e : c.edges)
      for (mpq_class& x : e) x *= pow2(en);
  }
  return g;
}

}  // namespace

TEST_CASE("3D static stage: every certified case holds exactly on random grasps", "[3d]") {
  const std::uint64_t seed = fc::test::seed(20261216);
  std::cout << "3D static stage random grasps: seed " << seed << " (FC_TEST_SEED overrides)\n";
  std::mt19937_64 rng(seed);
  Tally tally;
  for (int i = 0; i < 20000; ++i) check_certified_case(random_grasp(rng), tally);
  CHECK(tally.certified > 10000);  // random grasps are mostly far from every bound
}

TEST_CASE("3D static stage: every certified case holds exactly at the bounds", "[3d]") {
  const std::uint64_t seed = fc::test::seed(7);
  std::cout << "3D static stage near-degenerate grasps: seed " << seed << " (FC_TEST_SEED overrides)\n";
  Tally tally;
  // One number moved by one ulp, or by 2^-K for K around the bounds' own
  // relative sizes (2^-29 .. 2^-44 of unit-size values) and beyond.
  for (const char* family : {"near", "near:20", "near:30", "near:40", "near:44", "near:48", "near:52", "tangent",
                             "empty", "collinear", "axis-in-plane"})
    for (std::uint64_t i = 0; i < 400; ++i) check_certified_case(fc::family_grasp3(family, seed, i), tally);
  CHECK(tally.uncertain > 0);  // the families do reach the bounds

  // A 2x2 determinant one ulp from cancelling: m = (2^-52, 0, 0), exactly
  // not collinear but within the plane-normal bound, so not certified.
  const mpq_class one(1), eps = pow2(-52);
  Grasp3 g;
  const Vec3Q n{one, one, one};
  g.contacts[0] = Contact3::circular({0, 0, 0}, n, mpq_class(1, 2));
  g.contacts[1] = Contact3::circular({0, one + eps, one}, n, mpq_class(1, 2));
  g.contacts[2] = Contact3::circular({0, one, one}, n, mpq_class(1, 2));
  CHECK_FALSE(fc::static_reduction3(fc::to_grasp3_view<fc::SemiStaticDouble>(g)).has_value());
  const fc::Verdict truth = fc::hull_exact3d(g);
  CHECK(fc::evaluate3<fc::precision::Filtered>(fc::Ns3HomogeneousKernel(), g) == truth);
  CHECK(fc::evaluate3<fc::precision::Filtered>(fc::Ns3Kernel(), g) == truth);

  // A cone exactly tangent to the plane z = 0 (D = 0: n = (0, 1, 1), mu = 1,
  // m along z), then mu moved by 2^-52 either way: D = +-O(2^-51), within
  // the crossing bound: never certified (the two other cones have their
  // axes in the plane and cross it, so nothing else decides).
  for (int side : {-1, 0, 1}) {
    Grasp3 t;
    const mpq_class mu = one + side * eps;
    t.contacts[0] = Contact3::circular({0, 0, 0}, {0, one, one}, mu);
    t.contacts[1] = Contact3::circular({one, 0, 0}, {-one, one, 0}, mpq_class(1, 2));
    t.contacts[2] = Contact3::circular({0, one, 0}, {one, -one, 0}, mpq_class(1, 2));
    CHECK_FALSE(fc::static_reduction3(fc::to_grasp3_view<fc::SemiStaticDouble>(t)).has_value());
    check_certified_case(t, tally);
  }
}

TEST_CASE("3D static stage: verdicts equal hull-exact on every family", "[3d]") {
  const std::uint64_t seed = fc::test::seed(11);
  std::cout << "3D static stage families: seed " << seed << " (FC_TEST_SEED overrides)\n";
  std::uint64_t compared = 0, static_decided = 0;
  for (const fc::FamilyInfo3& f : fc::families3())
    for (const fc::ConeChoice form : {fc::ConeChoice::Circular, fc::ConeChoice::Polyhedral}) {
      fc::FamilySpec3 spec;
      spec.family = f.family;
      spec.cones = form;
      for (std::uint64_t i = 0; i < 40; ++i) {
        const Grasp3 g = fc::corpus_grasp3(spec, seed, i);
        const fc::Verdict truth = fc::hull_exact3d(g);
        if (truth == fc::Verdict::Undecided) continue;
        INFO(spec.name() << " grasp " << i);
        ++compared;
        if (const std::optional<bool> v = fc::static_reduction3_verdict(fc::to_grasp3_view<fc::SemiStaticDouble>(g))) {
          ++static_decided;
          CHECK(fc::verdict(*v) == truth);
        }
        fc::FilterStats stats;
        CHECK(fc::evaluate3<fc::precision::Filtered>(fc::Ns3HomogeneousKernel(), g, &stats) == truth);
        CHECK(fc::evaluate3<fc::precision::Filtered>(fc::Ns3Kernel(), g, &stats) == truth);
      }
    }
  CHECK(compared > 500);
  CHECK(static_decided > 0);
}

TEST_CASE("3D static stage: out-of-range inputs are rescaled or refused", "[3d]") {
  const std::uint64_t seed = fc::test::seed(3);
  std::cout << "3D static stage scaled grasps: seed " << seed << " (FC_TEST_SEED overrides)\n";
  int rescaled = 0;
  for (std::uint64_t i = 0; i < 200; ++i) {
    const Grasp3 g = fc::sphere_grasp3(seed, i);
    const std::optional<bool> unit = fc::static_reduction3_verdict(fc::to_grasp3_view<fc::SemiStaticDouble>(g));
    // 2^+-700: products overflow or underflow double, the powers of two
    // bring every group back to unit size: the same answer.
    for (const auto& [ep, en] : {std::pair<int, int>{700, -700}, {-700, 700}, {700, 700}, {-700, -700}}) {
      const std::optional<bool> v =
          fc::static_reduction3_verdict(fc::to_grasp3_view<fc::SemiStaticDouble>(scaled(g, ep, en)));
      CHECK(v == unit);
      rescaled += v.has_value();
    }
    // Beyond double (inf) or below 2^-900 (subnormal or tiny groups): refused.
    for (const auto& [ep, en] : {std::pair<int, int>{1100, 0}, {0, 1100}, {-1060, 0}, {0, -1060}, {-950, 0}}) {
      CHECK_FALSE(fc::static_reduction3(fc::to_grasp3_view<fc::SemiStaticDouble>(scaled(g, ep, en))).has_value());
      const Grasp3 s = scaled(g, ep, en);
      CHECK(fc::evaluate3<fc::precision::Filtered>(fc::Ns3HomogeneousKernel(), s) ==
            fc::evaluate3<fc::precision::Exact>(fc::Ns3HomogeneousKernel(), g));
    }
  }
  CHECK(rescaled > 400);
  // mu beyond the contract's 2 is refused even on a generic grasp.
  Grasp3 g = fc::sphere_grasp3(seed, 0);
  for (Contact3& c : g.contacts) c.mu = 3;
  CHECK_FALSE(fc::static_reduction3(fc::to_grasp3_view<fc::SemiStaticDouble>(g)).has_value());
}

TEST_CASE("3D static stage decides the generic grasps the reduction settles", "[3d]") {
  const std::uint64_t seed = fc::test::seed(1);
  std::cout << "3D static stage share: seed " << seed << " (FC_TEST_SEED overrides)\n";
  // The stage leaves the planar test to the next stage, so what it can
  // decide are the grasps with a cone that does not cross the contact plane
  // (counted here in rationals): at least 90% of those on generic grasps
  // (all of them but those within a bound), and no other.
  constexpr std::uint64_t n = 3000;
  fc::FilterStats hom, plain;
  std::uint64_t agree = 0, not_planar = 0;
  for (std::uint64_t i = 0; i < n; ++i) {
    const Grasp3 g = fc::sphere_grasp3(seed, i);
    const Vec3Q m = cross(sub(g.contacts[1].p, g.contacts[0].p), sub(g.contacts[2].p, g.contacts[0].p));
    bool every_cone_crosses = true;
    for (const Contact3& c : g.contacts) every_cone_crosses &= exact_crossing(c, m) > 0;
    not_planar += !every_cone_crosses;
    const fc::Verdict a = fc::evaluate3<fc::precision::Filtered>(fc::Ns3HomogeneousKernel(), g, &hom);
    const fc::Verdict b = fc::evaluate3<fc::precision::Filtered>(fc::Ns3Kernel(), g, &plain);
    agree += a == b;
  }
  CHECK(agree == n);
  const std::uint64_t decided = hom.decided_by(fc::FilterStage::Static);
  std::cout << "  static stage decided " << decided << " of " << n << " (" << not_planar
            << " not planar in rationals)\n";
  CHECK(not_planar > n / 2);  // 10-degree cones mostly miss the plane
  CHECK(decided * 10 >= not_planar * 9);
  CHECK(decided <= not_planar);
  CHECK(plain.decided_by(fc::FilterStage::Static) == decided);
  // A kernel that is not a reduction gets no static stage.
  fc::FilterStats other;
  for (std::uint64_t i = 0; i < 50; ++i)
    (void)fc::evaluate3<fc::precision::Filtered>(fc::ThirdConeCrossesPlane(), fc::sphere_grasp3(seed, i), &other);
  CHECK(other.decided_by(fc::FilterStage::Static) == 0);
}
