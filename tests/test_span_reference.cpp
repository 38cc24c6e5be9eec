// kernels/span/positive_span3.hpp, the fast reference of the planar fuzz
// campaigns: its exact build against hull-exact (an independent exact
// reference: a CGAL hull, no determinant test) on every planar corpus
// family and the grasp generator's families, its filtered build against
// its exact one, its interval build never contradicting, and hand-built
// grasps whose verdicts are derived by hand below.
#include <catch2/catch.hpp>

#include <cstdint>
#include <vector>

#include "corpus/degenerate_corpus.hpp"
#include "family_grasps.hpp"
#include "hand_built_grasps.hpp"
#include "kernels/evaluate.hpp"
#include "kernels/hull_exact.hpp"
#include "kernels/registry.hpp"
#include "kernels/span/positive_span3.hpp"
#include "kernels/static_filter_grasp.hpp"
#include "test_support.hpp"

using fc::Grasp;
using fc::SpanKernel;
using fc::SpanOutcome;
using fc::Verdict;

namespace {

SpanOutcome outcome_of(const Grasp& g) {
  return fc::positive_span_outcome(fc::primitive_wrenches(fc::to_cone_grasp<fc::Rational>(g)));
}

// Every build of span on g: exact (fixed-width and GMP paths) against
// hull-exact, filtered against exact, interval never the other verdict.
void check_span_builds(const Grasp& g, fc::FilterStats* filtered_stats = nullptr) {
  const bool reference = fc::hull_exact_force_closure(g);
  const bool gmp_rational = SpanKernel{}(fc::to_cone_grasp<fc::Rational>(g));
  REQUIRE(gmp_rational == reference);
  REQUIRE(fc::evaluate<fc::precision::Exact>(SpanKernel{}, g) == fc::verdict(reference));
  REQUIRE(fc::evaluate<fc::precision::Filtered>(SpanKernel{}, g, filtered_stats) == fc::verdict(reference));
  const Verdict interval = fc::evaluate<fc::precision::Interval>(SpanKernel{}, g);
  REQUIRE((interval == Verdict::Undecided || interval == fc::verdict(reference)));
}

}  // namespace

TEST_CASE("span: hand-built force closure and not", "[span]") {
  // Derived in tests/hand_built_grasps.hpp: force closure for every mu > 0.
  for (const char* mu : {"1", "1/1000", "7/3"}) {
    INFO("circle_120 mu " << mu);
    CHECK(SpanKernel{}(fc::to_cone_grasp<fc::Rational>(fc::test::circle_120(mu))));
    check_span_builds(fc::test::circle_120(mu));
  }
  // Not force closure, each by a one-sided functional (derivations there).
  for (const Grasp& g : {fc::test::all_push_right(), fc::test::push_right_spread(), fc::test::all_forces_up(),
                         fc::test::all_torques_positive()}) {
    CHECK(outcome_of(g) == SpanOutcome::OneSidedPair);
    check_span_builds(g);
  }
}

TEST_CASE("span: rank 2, every wrench in one plane through the origin", "[span]") {
  // All contacts at one point p: every wrench is (f, p x f), in the plane
  // tau = p x f (linear in f): rank 2 however the forces spread.
  for (const Grasp& g : {fc::test::copunctual_flat(), fc::test::copunctual_at_origin()}) {
    CHECK(outcome_of(g) == SpanOutcome::RankDeficient);
    check_span_builds(g);
  }
  // Contacts on the x axis, normals (0, 1): fy > 0 for every wrench, so a
  // pair is one-sided (the functional fy), not a rank defect.
  CHECK(outcome_of(fc::test::fig8_flat_face("1/2")) == SpanOutcome::OneSidedPair);
  check_span_builds(fc::test::fig8_flat_face("1/2"));
}

TEST_CASE("span: repeated contacts and frictionless contacts", "[span]") {
  using fc::test::normal;
  // Two fingers, one contact given twice: (-1, 0) pushing +x and (1, 0)
  // pushing -x, mu = 1/2. Wrenches (fx, fy, x fy - y fx): (1, 1/2, -1/2),
  // (1, -1/2, 1/2) and (-1, -1/2, -1/2), (-1, 1/2, 1/2). Sums of two:
  // w1 + w2 = (2, 0, 0), w3 + w4 = (-2, 0, 0), w1 + w4 = (0, 1, 0),
  // w2 + w3 = (0, -1, 0), w1 + w3 = (0, 0, -1), w2 + w4 = (0, 0, 1): the
  // cone holds all six axis directions, so it is R^3: force closure.
  const Grasp two_fingers = fc::test::grasp(normal("-1", "0", "1", "0", "1/2"), normal("-1", "0", "1", "0", "1/2"),
                                            normal("1", "0", "-1", "0", "1/2"));
  CHECK(SpanKernel{}(fc::to_cone_grasp<fc::Rational>(two_fingers)));
  check_span_builds(two_fingers);
  // The same without friction: forces +-x on the x axis, all torques 0:
  // rank 1.
  const Grasp frictionless = fc::test::grasp(normal("-1", "0", "1", "0", "0"), normal("-1", "0", "1", "0", "0"),
                                             normal("1", "0", "-1", "0", "0"));
  CHECK(outcome_of(frictionless) == SpanOutcome::RankDeficient);
  check_span_builds(frictionless);
  // Frictionless on the circle: every normal through the centre, torques
  // about it 0: rank 2 (three directions in the plane tau = 0).
  CHECK(outcome_of(fc::test::circle_120("0")) == SpanOutcome::RankDeficient);
  check_span_builds(fc::test::circle_120("0"));
}

TEST_CASE("span: exactly on the force-closure boundary", "[span]") {
  // The origin on a facet and on an edge of the wrench hull: some nonzero
  // functional is >= 0 on all six, zero on some: not force closure.
  for (const Grasp& g : {fc::test::facet_boundary(), fc::test::edge_boundary()}) {
    CHECK_FALSE(SpanKernel{}(fc::to_cone_grasp<fc::Rational>(g)));
    check_span_builds(g);
  }
}

TEST_CASE("span is catalogued, certified only", "[span][registry]") {
  const fc::KernelInfo* k = fc::find_kernel("span");
  REQUIRE(k);
  CHECK(k->double_fn == nullptr);
  CHECK_FALSE(fc::runs_in(*k, fc::PrecisionChoice::Kind::Double));
  fc::Classifier filtered("span", fc::PrecisionChoice{fc::PrecisionChoice::Kind::Filtered});
  CHECK(filtered.classify(fc::test::circle_120("1")) == Verdict::ForceClosure);
  CHECK(filtered.classify(fc::test::facet_boundary()) == Verdict::NotForceClosure);
}

TEST_CASE("span equals hull-exact on every planar corpus family", "[span][differential]") {
  const std::uint64_t seed = fc::test::seed(20261216);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  int grasps = 0;
  for (const fc::FamilyInfo& f : fc::corpus_families()) {
    std::string why;
    const auto spec = fc::parse_family(f.name, &why);
    REQUIRE(spec);
    fc::FilterStats stats;
    for (std::uint64_t i = 0; i < 1500; ++i, ++grasps) {
      INFO("family " << f.name << " index " << i);
      check_span_builds(fc::corpus_grasp(*spec, seed, i), &stats);
    }
    // The family's filter stages decide most grasps but for the planted
    // degeneracies; every grasp went through the policy once.
    CHECK(stats.evaluations == 1500);
    if (f.family == fc::CorpusFamily::Generic) CHECK(stats.fallbacks < 150);
  }
  CHECK(grasps >= 10000);
}

TEST_CASE("span equals hull-exact on the grasp generator's families", "[span][differential]") {
  using fc::GraspFamily;
  const std::pair<GraspFamily, const char*> families[] = {
      {GraspFamily::Generic, "generic"},       {GraspFamily::SharedLine, "shared-line"},
      {GraspFamily::ZeroTorque, "zero-torque"}, {GraspFamily::Repeated, "repeated"},
      {GraspFamily::Concurrent, "concurrent"}, {GraspFamily::AtInfinity, "at-infinity"},
      {GraspFamily::OnBoundary, "on-boundary"}};
  int grasps = 0;
  for (const auto& [family, name] : families)
    fc::test::for_each_family_grasp(family, name, 1500, 77, [&](const Grasp& g) {
      check_span_builds(g);
      ++grasps;
    });
  CHECK(grasps >= 10000);
}

TEST_CASE("span's static filter: a certified determinant sign is the exact one", "[span]") {
  // Every one of the 20 determinants of each grasp, in the static filter's
  // arithmetic (on the unit-size grasp) against the exact value on the
  // input (the scaling multiplies each determinant by a positive power of
  // two). The near family plants determinants of relative size 2^-8 to
  // 2^-52 and one ulp: where the bound is tight.
  const std::uint64_t seed = fc::test::seed(4242);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  std::string why;
  int certified = 0, uncertain = 0;
  for (const char* family : {"near", "generic", "boundary", "scaled"}) {
    const auto spec = fc::parse_family(family, &why);
    REQUIRE(spec);
    for (std::uint64_t i = 0; i < 500; ++i) {
      const Grasp g = fc::corpus_grasp(*spec, seed, i);
      fc::ConeGrasp<fc::StaticFilterDouble> unit;
      if (!fc::to_static_filter_grasp(fc::to_cone_grasp<fc::SemiStaticDouble>(g), unit)) continue;
      const auto fast = fc::primitive_wrenches(fc::span_static_grasp(unit));
      const auto exact = fc::primitive_wrenches(fc::to_cone_grasp<fc::Rational>(g));
      for (int a = 0; a < 6; ++a)
        for (int b = a + 1; b < 6; ++b)
          for (int c = b + 1; c < 6; ++c) {
            INFO(family << " index " << i << " triple " << a << b << c);
            const int want = fc::sign(fc::wrench_det(exact[a], exact[b], exact[c]));
            int got = 2;  // uncertain
            try {
              got = fc::sign(fc::wrench_det(fast[a], fast[b], fast[c]));
            } catch (const fc::Uncertain&) {
              ++uncertain;
              continue;
            }
            ++certified;
            CHECK(got == want);
          }
    }
  }
  CHECK(certified > 10000);
  CHECK(uncertain > 0);  // the planted degeneracies are not certified
}
