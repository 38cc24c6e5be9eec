// The filtered policy's stages for NS-hom: the static filter never certifies
// a wrong sign (on every corpus family, and on inputs one ulp from
// cancellation, where its bounds are tight), every stage can be made to
// decide, and the stats say which one did. The exact reference is GMP on the
// integer-scaled grasp and, independently, hull-exact.
#include <cmath>
#include <random>

#include "corpus/circle_sampler.hpp"
#include "corpus/degenerate_corpus.hpp"
#include "corpus/dyadic.hpp"
#include "family_grasps.hpp"
#include "kernels/evaluate.hpp"
#include "kernels/hull_exact.hpp"
#include "kernels/ns/ns.hpp"
#include "test_support.hpp"

namespace {

using fc::FilterStage;
using fc::FilterStats;
using fc::Grasp;
using fc::NsHomogeneousKernel;
using fc::Verdict;

Verdict gmp_ns_hom(const Grasp& g) { return fc::verdict(NsHomogeneousKernel{}(fc::to_integer_cone_grasp(g))); }

Verdict filtered(const Grasp& g, FilterStats* stats = nullptr) {
  return fc::evaluate<fc::precision::Filtered>(NsHomogeneousKernel{}, g, stats);
}

// The one stage that decided a single evaluation.
FilterStage decided_stage(const Grasp& g) {
  FilterStats stats;
  filtered(g, &stats);
  int stage = -1, deciders = 0;
  for (int s = 0; s < fc::kFilterStages; ++s)
    if (stats.decided[s] != 0) {
      stage = s;
      deciders += static_cast<int>(stats.decided[s]);
    }
  REQUIRE(deciders == 1);
  return static_cast<FilterStage>(stage);
}

// A double as the exact rational it is.
mpq_class exactly(double d) { return mpq_class(d); }

void print_shares(const char* family, const FilterStats& s) {
  std::string line = std::string(family) + ":";
  for (int k = 0; k < fc::kFilterStages; ++k)
    line += std::string(" ") + fc::filter_stage_name(static_cast<FilterStage>(k)) + " " +
            std::to_string(s.decided[k]);
  WARN(line);
}

}  // namespace

TEST_CASE("filtered ns-hom equals exact on every corpus family, whichever stage decides", "[static-filter]") {
  const auto seed = fc::test::seed(12);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  for (const fc::FamilyInfo& f : fc::corpus_families()) {
    FilterStats stats;
    for (std::uint64_t i = 0; i < 1500; ++i) {
      const Grasp g = fc::corpus_grasp(fc::FamilySpec{f.family, 0}, seed, i);
      INFO(f.name << " grasp " << i);
      const Verdict exact = gmp_ns_hom(g);
      REQUIRE(filtered(g, &stats) == exact);
      if (i % 10 == 0) REQUIRE(fc::hull_exact_force_closure(g) == (exact == Verdict::ForceClosure));
    }
    print_shares(f.name.c_str(), stats);
    CHECK(stats.evaluations == 1500);
  }
}

TEST_CASE("filtered ns-hom equals exact on the test families", "[static-filter]") {
  using F = fc::GraspFamily;
  const std::pair<F, const char*> families[] = {{F::Generic, "generic"},       {F::SharedLine, "shared line"},
                                                {F::ZeroTorque, "zero torque"}, {F::Repeated, "repeated"},
                                                {F::Concurrent, "concurrent"},  {F::AtInfinity, "at infinity"},
                                                {F::OnBoundary, "on boundary"}};
  for (const auto& [family, name] : families)
    fc::test::for_each_family_grasp(family, name, 600, 3, [](const Grasp& g) { REQUIRE(filtered(g) == gmp_ns_hom(g)); });
}

TEST_CASE("the static filter is right one ulp from cancellation", "[static-filter]") {
  // Contact 1's torque about contact 0 at the origin is dx ly - dy lx with
  // the two products one ulp apart (dy the double next to dx ly / lx), or
  // exactly equal: the static bound must refuse or get the sign right. The
  // grasps are exact doubles, so the only error is the filter's arithmetic.
  const auto seed = fc::test::seed(5);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int static_decided = 0, trials = 4000;
  for (int t = 0; t < trials; ++t) {
    const double dx = unit(rng), lx = unit(rng), ly = unit(rng);
    double dy = dx * ly / lx;
    const int step = static_cast<int>(rng() % 5) - 2;  // -2 .. 2 ulps away
    for (int k = 0; k < std::abs(step); ++k) dy = std::nextafter(dy, step > 0 ? 2.0 : -2.0);
    if (!std::isfinite(dy) || std::fabs(dy) > 1e6) continue;
    const double rx = unit(rng), ry = unit(rng);
    Grasp g;
    g.contacts[0] = fc::Contact::with_cone(0, 0, exactly(unit(rng)), exactly(unit(rng)), exactly(unit(rng)),
                                           exactly(unit(rng)));
    g.contacts[1] = fc::Contact::with_cone(exactly(dx), exactly(dy), exactly(lx), exactly(ly), exactly(rx), exactly(ry));
    g.contacts[2] = fc::Contact::with_cone(exactly(unit(rng)), exactly(unit(rng)), exactly(unit(rng)),
                                           exactly(unit(rng)), exactly(unit(rng)), exactly(unit(rng)));
    INFO("trial " << t);
    REQUIRE(filtered(g) == gmp_ns_hom(g));
    static_decided += decided_stage(g) == FilterStage::Static;
  }
  // Nearly every such torque is far below the static bound: the next
  // stages decide, and they must agree too.
  CHECK(static_decided < trials / 2);
}

TEST_CASE("the static orientation bound is right on nearly collinear dual points", "[static-filter]") {
  // Three unit-size homogeneous points with c on the line ab up to rounding:
  // det is then a few ulps of its magnitude, inside kOrient, and whenever
  // the filter does answer (points moved off the line by a little more) its
  // sign must be the exact one.
  const auto seed = fc::test::seed(8);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);  // keeps c within the contract's |x| < 4
  int answered = 0;
  for (int t = 0; t < 20000; ++t) {
    fc::StaticFilterPoint a{unit(rng), unit(rng), std::fabs(unit(rng)) * 8};
    fc::StaticFilterPoint b{unit(rng), unit(rng), std::fabs(unit(rng)) * 8};
    const double s = std::ldexp(unit(rng), -1 - static_cast<int>(rng() % 48));  // how far off the line
    const double lambda = unit(rng) / 2;  // c = a + lambda (b - a) + (s, 0, 0)
    fc::StaticFilterPoint c{a.x.value() + lambda * (b.x.value() - a.x.value()) + s,
                            a.y.value() + lambda * (b.y.value() - a.y.value()),
                            a.w.value() + lambda * (b.w.value() - a.w.value())};
    auto q = [](const fc::StaticFilterDouble& v) { return exactly(v.value()); };
    const mpq_class det = q(a.w) * (q(b.x) * q(c.y) - q(b.y) * q(c.x)) - q(b.w) * (q(a.x) * q(c.y) - q(a.y) * q(c.x)) +
                          q(c.w) * (q(a.x) * q(b.y) - q(a.y) * q(b.x));
    try {
      const int sg = fc::orient(a, b, c);
      ++answered;
      REQUIRE(sg == sgn(det));
    } catch (const fc::Uncertain&) {
      CHECK(abs(det) <= mpq_class(std::ldexp(1.0, -30)));  // refusals only near the bound
    }
  }
  CHECK(answered > 5000);
}

TEST_CASE("each filter stage can be made to decide, and the stats name it", "[static-filter]") {
  using fc::test::cone;
  using fc::test::grasp;
  SECTION("static: a generic circle grasp") {
    const auto grasps = fc::circle_grasps(20, 1, mpq_class(100), mpq_class(1120, 6351));
    for (const Grasp& g : grasps) CHECK(decided_stage(g) == FilterStage::Static);
  }
  SECTION("below the static range: positions near 2^-950, small integers") {
    // Below the static filter's range (a group's largest number must be at
    // least 2^-900, so that scaling cannot magnify an underflow). On numbers
    // of a few bits the exact small-integer stage comes next: powers of two
    // cost it nothing (contact 1's right edge has an exactly zero torque).
    Grasp g = grasp(cone("0", "0", "1", "1", "1", "-1"), cone("1", "1/2", "-1", "1", "-1", "-1/2"),
                    cone("-1", "1/4", "3/4", "1", "1/2", "-1"));
    for (fc::Contact& c : g.contacts) {
      c.x *= fc::power_of_two(-950);
      c.y *= fc::power_of_two(-950);
    }
    CHECK(decided_stage(g) == FilterStage::ExactFixed);
    CHECK(filtered(g) == gmp_ns_hom(g));
  }
  SECTION("semi-static: circle grasps with positions near 2^-943") {
    // The static filter refuses the range (above); the circle's rationals
    // have odd parts of some 65 bits, which the small-integer stage
    // refuses; the grasps are generic, and the semi-static stage, which
    // rescales normal doubles to unit size, decides them.
    int semi_static = 0;
    for (Grasp g : fc::circle_grasps(20, 3, mpq_class(100), mpq_class(1120, 6351))) {
      for (fc::Contact& c : g.contacts) {
        c.x *= fc::power_of_two(-950);
        c.y *= fc::power_of_two(-950);
      }
      REQUIRE_FALSE(fc::small_integer_force_closure(NsHomogeneousKernel{}, g, 127));
      semi_static += decided_stage(g) == FilterStage::SemiStatic;
      CHECK(filtered(g) == gmp_ns_hom(g));
    }
    CHECK(semi_static == 20);
  }
  SECTION("bounded: a torque of 2^-50 from exact inputs near 1") {
    // dx ly - dy lx = 1 - (1 + 2^-50): the semi-static bound, 2^-47 of the
    // magnitudes, cannot see it; BoundedDouble, a few ulps of the
    // computed results, can.
    // Contact 2's x is -(1 + 2^-70): an odd part of 71 bits, which the
    // small-integer stage refuses, so that the inexact stages are tried.
    const Grasp g = grasp(cone("0", "0", "1", "1/4", "-1/4", "1"),
                          cone("1", "1125899906842625/1125899906842624", "1", "1", "-1", "-1/2"),
                          cone("-1180591620717411303425/1180591620717411303424", "1/4", "3/4", "1", "1/2", "-1"));
    CHECK(decided_stage(g) == FilterStage::Bounded);
    CHECK(filtered(g) == gmp_ns_hom(g));
  }
  SECTION("exact, fixed width: a zero torque") {
    // Contact 1 at (1, 1) with an edge along (1, 1): a dual point at infinity.
    const Grasp g = grasp(cone("0", "0", "1", "1/4", "-1/4", "1"), cone("1", "1", "1", "1", "-1", "1/3"),
                          cone("-1", "1/4", "3/4", "1", "1/2", "-1"));
    CHECK(decided_stage(g) == FilterStage::ExactFixed);
    CHECK(filtered(g) == gmp_ns_hom(g));
  }
  SECTION("exact, GMP: the same zero torque with positions times 2^1100 + 1") {
    // Past the fixed width's generic bound (p + 3e + 8 > 1024 bits); a power
    // of two alone would cost the small-integer stage nothing.
    Grasp g = grasp(cone("0", "0", "1", "1/4", "-1/4", "1"), cone("1", "1", "1", "1", "-1", "1/3"),
                    cone("-1", "1/4", "3/4", "1", "1/2", "-1"));
    const mpq_class big((mpz_class(1) << 1100) + 1);
    for (fc::Contact& c : g.contacts) {
      c.x *= big;
      c.y *= big;
    }
    CHECK(decided_stage(g) == FilterStage::ExactGmp);
    CHECK(filtered(g) == gmp_ns_hom(g));
  }
}
