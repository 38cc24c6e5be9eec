// The no-throw protocol of the static stage (predicates/sign.hpp,
// predicates/static_filter_double.hpp): NS-hom runs to its end on
// FlaggingStaticDouble whatever the signs, and the run is discarded when a
// sign was flagged. Checked here: certified_run discards flagged and thrown
// runs (and a stale flag never poisons the next run); the stage never
// certifies a verdict that differs from hull-exact (an independent exact
// reference) on every planar corpus family and on grasps built so that
// torques and orientations sit at the static bounds; a flagged run is never
// counted as decided by the static stage; and on nearly collinear dual
// points a certified orientation has the exact sign.
#include <cmath>
#include <random>

#include "corpus/degenerate_corpus.hpp"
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

// The static stage alone, as the filtered policy runs it.
std::optional<bool> static_stage(const Grasp& g) {
  return fc::PlanarGrasps::static_stage(NsHomogeneousKernel{}, fc::to_cone_grasp<fc::SemiStaticDouble>(g));
}

// The flagging kernel's raw run on the unit-size grasp: its answer and
// whether it flagged a sign (what certified_run would discard).
struct RawRun {
  bool converted = false, flagged = false, answer = false;
};
RawRun raw_static_run(const Grasp& g) {
  RawRun r;
  fc::ConeGrasp<fc::FlaggingStaticDouble> unit;
  r.converted = fc::to_static_filter_grasp(fc::to_cone_grasp<fc::SemiStaticDouble>(g), unit);
  if (!r.converted) return r;
  fc::clear_uncertain_sign();
  r.answer = NsHomogeneousKernel{}(unit);
  r.flagged = fc::uncertain_sign_seen();
  return r;
}

mpq_class exactly(double d) { return mpq_class(d); }

fc::Contact cone_of(double x, double y, double lx, double ly, double rx, double ry) {
  return fc::Contact::with_cone(exactly(x), exactly(y), exactly(lx), exactly(ly), exactly(rx), exactly(ry));
}

// Checks one grasp: a certified static verdict is hull-exact's, a flagged
// run is never counted as decided by the static stage, an unflagged one is.
struct Tally {
  int certified = 0, flagged = 0, flagged_wrong = 0;
};
void check_grasp(const Grasp& g, Tally& t) {
  const bool exact = fc::hull_exact_force_closure(g);
  const std::optional<bool> fc_static = static_stage(g);
  if (fc_static) {
    ++t.certified;
    REQUIRE(*fc_static == exact);
  }
  const RawRun raw = raw_static_run(g);
  REQUIRE(raw.converted == (fc_static || raw.flagged));
  REQUIRE(fc_static.has_value() == (raw.converted && !raw.flagged));
  FilterStats stats;
  REQUIRE(fc::evaluate<fc::precision::Filtered>(NsHomogeneousKernel{}, g, &stats) == fc::verdict(exact));
  const auto decided_static = stats.decided_by(FilterStage::Static);
  if (raw.flagged) {
    ++t.flagged;
    t.flagged_wrong += raw.answer != exact;
    REQUIRE(decided_static == 0);
  } else if (raw.converted) {
    REQUIRE(decided_static == 1);
  }
}

}  // namespace

TEST_CASE("certified_run discards a flagged or thrown run, and a stale flag does not leak", "[static-filter][no-throw]") {
  const Grasp unused;
  auto flags = [](const Grasp&) {
    fc::flag_uncertain_sign();
    return true;
  };
  auto throws = [](const Grasp&) -> bool { throw fc::Uncertain(); };
  auto clean = [](const Grasp&) { return true; };
  CHECK_FALSE(fc::certified_run(flags, unused).has_value());
  CHECK_FALSE(fc::certified_run(throws, unused).has_value());
  fc::flag_uncertain_sign();  // left over from some earlier run
  const std::optional<bool> r = fc::certified_run(clean, unused);
  REQUIRE(r.has_value());
  CHECK(*r);
}

TEST_CASE("the no-throw static stage agrees with hull-exact on every planar corpus family", "[static-filter][no-throw]") {
  const auto seed = fc::test::seed(31);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  int certified = 0, flagged = 0, flagged_wrong = 0;
  for (const fc::FamilyInfo& f : fc::corpus_families()) {
    Tally t;
    for (std::uint64_t i = 0; i < 250; ++i) {
      INFO(f.name << " grasp " << i);
      check_grasp(fc::corpus_grasp(fc::FamilySpec{f.family, 0}, seed, i), t);
    }
    WARN(f.name << ": static certified " << t.certified << ", flagged " << t.flagged << " (raw answer wrong on "
                << t.flagged_wrong << ")");
    certified += t.certified;
    flagged += t.flagged;
    flagged_wrong += t.flagged_wrong;
  }
  // Neither side of the protocol is vacuous: the stage certifies most generic
  // grasps and flags degenerate ones (some of whose raw answers are wrong,
  // which is why a flagged run must be discarded).
  CHECK(certified > 500);
  CHECK(flagged > 200);
  CHECK(flagged_wrong > 0);
}

TEST_CASE("the no-throw static stage agrees with hull-exact on the test families", "[static-filter][no-throw]") {
  using F = fc::GraspFamily;
  const std::pair<F, const char*> families[] = {{F::Generic, "generic"},       {F::SharedLine, "shared line"},
                                                {F::ZeroTorque, "zero torque"}, {F::Repeated, "repeated"},
                                                {F::Concurrent, "concurrent"},  {F::AtInfinity, "at infinity"},
                                                {F::OnBoundary, "on boundary"}};
  Tally t;
  for (const auto& [family, name] : families)
    fc::test::for_each_family_grasp(family, name, 150, 4, [&t](const Grasp& g) { check_grasp(g, t); });
  CHECK(t.certified > 100);
  CHECK(t.flagged > 100);
}

TEST_CASE("the no-throw static stage is right where torques and orientations sit at its bounds",
          "[static-filter][no-throw]") {
  // Exact doubles, so the only errors are the filter's. Torque: contact 2
  // lies off the line through contact 0 along its own left edge by
  // delta = 2^-k, so that torque is about delta. Orientation: contact 1 is
  // contact 2 moved by eps = 2^-j with edges moved by eps too, so their dual
  // points nearly coincide and every orientation with both is about eps.
  // k and j sweep both sides of the bounds (kTorque = 2^-43, kOrient = 2^-33
  // on unit-size input; positions here are below 1).
  const auto seed = fc::test::seed(17);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Tally t;
  for (int trial = 0; trial < 1500; ++trial) {
    INFO("trial " << trial);
    const double ox = unit(rng) / 2, oy = unit(rng) / 2;
    const double l2x = unit(rng), l2y = unit(rng), r2x = unit(rng), r2y = unit(rng);
    const double s = unit(rng) / 2;
    const double delta = std::ldexp(unit(rng), -(36 + static_cast<int>(rng() % 18)));
    // p2 = o + s l2 + delta rot90(l2), rounded: the rounding error is part of
    // the exact grasp, not an error of the filter.
    const double p2x = ox + s * l2x - delta * l2y, p2y = oy + s * l2y + delta * l2x;
    const double eps = std::ldexp(1.0, -(22 + static_cast<int>(rng() % 24)));
    const double e1 = eps * unit(rng), e2 = eps * unit(rng), e3 = eps * unit(rng), e4 = eps * unit(rng);
    Grasp g;
    g.contacts[0] = cone_of(ox, oy, unit(rng), unit(rng), unit(rng), unit(rng));
    g.contacts[1] = cone_of(p2x + e1, p2y + e2, l2x + e3, l2y + e4, r2x - e3, r2y + e1);
    g.contacts[2] = cone_of(p2x, p2y, l2x, l2y, r2x, r2y);
    if (trial % 2) std::swap(g.contacts[1], g.contacts[2]);
    check_grasp(g, t);
  }
  WARN("at the bounds: certified " << t.certified << ", flagged " << t.flagged << " (raw answer wrong on "
                                   << t.flagged_wrong << ")");
  CHECK(t.certified > 100);
  CHECK(t.flagged > 100);
}

TEST_CASE("a flagging orientation has the exact sign whenever it does not flag", "[static-filter][no-throw]") {
  // As the throwing form's test of nearly collinear dual points: c on the
  // line ab moved off by s; an unflagged sign must be the exact one, and a
  // flagged one may only occur near the bound.
  const auto seed = fc::test::seed(9);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int certain = 0, flagged = 0;
  for (int t = 0; t < 20000; ++t) {
    const fc::FlaggingStaticPoint a{unit(rng), unit(rng), std::fabs(unit(rng)) * 8};
    const fc::FlaggingStaticPoint b{unit(rng), unit(rng), std::fabs(unit(rng)) * 8};
    const double s = std::ldexp(unit(rng), -1 - static_cast<int>(rng() % 48));
    const double lambda = unit(rng) / 2;
    const fc::FlaggingStaticPoint c{a.x.value() + lambda * (b.x.value() - a.x.value()) + s,
                                    a.y.value() + lambda * (b.y.value() - a.y.value()),
                                    a.w.value() + lambda * (b.w.value() - a.w.value())};
    auto q = [](const fc::FlaggingStaticDouble& v) { return exactly(v.value()); };
    const mpq_class det = q(a.w) * (q(b.x) * q(c.y) - q(b.y) * q(c.x)) - q(b.w) * (q(a.x) * q(c.y) - q(a.y) * q(c.x)) +
                          q(c.w) * (q(a.x) * q(b.y) - q(a.y) * q(b.x));
    fc::clear_uncertain_sign();
    const int sg = fc::orient(a, b, c);
    REQUIRE((sg == 1 || sg == -1));  // never 0: the kernel stays on its generic path
    if (fc::uncertain_sign_seen()) {
      ++flagged;
      CHECK(abs(det) <= mpq_class(std::ldexp(1.0, -30)));
    } else {
      ++certain;
      REQUIRE(sg == sgn(det));
    }
  }
  CHECK(certain > 5000);
  CHECK(flagged > 1000);
}
