// The batch force-closure test (kernels/batch/) against the one-grasp path
// (Classifier::classify, i.e. evaluate<Policy>) on every corpus: the corpus
// families, the grasp families (rational and binary inputs), the test data
// and the regression files, each also rounded to doubles so that the lanes
// (not only the one-grasp fallback) see them. Both entries: exact grasps and
// the structure of arrays of doubles; block tails and M = 0; and the filter
// stages the batch counts, which must be the one-grasp path's counts.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "corpus/degenerate_corpus.hpp"
#include "corpus/grasp_families.hpp"
#include "corpus/grasps_io.hpp"
#include "kernels/batch/force_closure_batch.hpp"
#include "kernels/batch/ns_lanes.hpp"
#include "kernels/registry.hpp"
#include "test_support.hpp"

namespace {

using Kind = fc::PrecisionChoice::Kind;

fc::PrecisionChoice precision(Kind k, int bits = 0) {
  fc::PrecisionChoice p{k};
  p.bits = bits;
  return p;
}

// g with every number of a normal-form contact rounded to the nearest double.
fc::Grasp rounded(const fc::Grasp& g) {
  fc::Grasp r = g;
  if (g.many) return r;
  for (fc::Contact& c : r.contacts) {
    if (c.form != fc::Contact::Form::Normal) continue;
    for (mpq_class* q : {&c.x, &c.y, &c.nx, &c.ny, &c.mu}) {
      const double d = fc::nearest_double(*q);
      if (!std::isfinite(d)) return g;  // beyond double's range: no such lane
      *q = mpq_class(d);
    }
    // Rounding may not make a normal zero or mu <= 0 (a non-zero rational
    // far below 2^-1074 would): such a grasp is not a grasp, leave it out.
    if ((c.nx == 0 && c.ny == 0) || c.mu <= 0) return g;
  }
  return r;
}

std::vector<fc::Grasp> every_corpus(std::uint64_t seed) {
  std::vector<fc::Grasp> out;
  for (const fc::FamilyInfo& f : fc::corpus_families())
    for (std::uint64_t i = 0; i < 300; ++i) out.push_back(fc::corpus_grasp(fc::FamilySpec{f.family, 0}, seed, i));
  for (int binary = 0; binary < 2; ++binary) {
    fc::GraspGenerator gen(seed, binary == 1);
    for (int fam = 0; fam <= static_cast<int>(fc::GraspFamily::OnBoundary); ++fam)
      for (int i = 0; i < 100; ++i) out.push_back(gen.next(static_cast<fc::GraspFamily>(fam)));
  }
  std::vector<std::string> files = {std::string(FC_TEST_DATA_DIR) + "/grasps_io_sample.grasps"};
  for (const auto& e : std::filesystem::directory_iterator(FC_REGRESSION_DIR))
    if (e.path().extension() == ".grasps") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  for (const std::string& f : files) {
    const fc::ReadResult r = fc::read_grasps_file(f);
    INFO(f);
    REQUIRE(!r.grasps.empty());  // the sample has one bad line on purpose: its good ones are used
    for (const fc::GraspLine& l : r.grasps)
      if (!l.grasp.many) out.push_back(l.grasp);
  }
  const std::size_t exact = out.size();
  for (std::size_t i = 0; i < exact; ++i) out.push_back(rounded(out[i]));
  return out;
}

// The one-grasp verdicts and counters.
std::vector<fc::Verdict> one_at_a_time(const std::vector<fc::Grasp>& grasps, const std::string& kernel,
                                       const fc::PrecisionChoice& p, fc::ClassifyStats& stats) {
  fc::Classifier c(kernel, p);
  std::vector<fc::Verdict> out;
  for (const fc::Grasp& g : grasps) out.push_back(c.classify(g));
  stats = c.stats();
  return out;
}

void check_same_stats(const fc::ClassifyStats& a, const fc::ClassifyStats& b) {
  CHECK(a.grasps == b.grasps);
  CHECK(a.force_closure == b.force_closure);
  CHECK(a.undecided == b.undecided);
  CHECK(a.filter.evaluations == b.filter.evaluations);
  CHECK(a.filter.fallbacks == b.filter.fallbacks);
  for (int s = 0; s < fc::kFilterStages; ++s) CHECK(a.filter.decided[s] == b.filter.decided[s]);
}

// Runs the batch's lanes with one variant while in scope; the widest again after.
struct LaneTarget {
  explicit LaneTarget(const std::string& target) {
    fc::force_batch_lanes_target(target);
    REQUIRE(fc::batch_lanes_target() == target);
  }
  ~LaneTarget() { fc::force_batch_lanes_target(""); }
  LaneTarget(const LaneTarget&) = delete;
  LaneTarget& operator=(const LaneTarget&) = delete;
};

// The grasps that are exactly doubles, as a structure of arrays.
fc::GraspBatchStorage doubles_of(const std::vector<fc::Grasp>& grasps, std::vector<fc::Grasp>* kept) {
  fc::GraspBatchStorage s;
  for (const fc::Grasp& g : grasps)
    if (fc::exactly_doubles(g)) {
      s.push_back(g);
      kept->push_back(g);
    }
  return s;
}

}  // namespace

TEST_CASE("batch verdicts are the one-grasp verdicts on every corpus, ns and ns-hom, every policy", "[batch]") {
  const std::uint64_t seed = fc::test::seed(20261216);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  const std::vector<fc::Grasp> grasps = every_corpus(seed);
  std::vector<fc::Grasp> lanes;
  const fc::GraspBatchStorage soa = doubles_of(grasps, &lanes);
  REQUIRE(lanes.size() > grasps.size() / 2);  // the rounded half at least

  const fc::PrecisionChoice policies[] = {precision(Kind::Double), precision(Kind::Interval),
                                          precision(Kind::Filtered), precision(Kind::Exact),
                                          precision(Kind::Mpfr, 80)};
  for (const char* kernel : {"ns-hom", "ns"})
    for (const fc::PrecisionChoice& p : policies) {
      fc::ClassifyStats want_stats, soa_want_stats;
      const std::vector<fc::Verdict> want = one_at_a_time(grasps, kernel, p, want_stats);
      const std::vector<fc::Verdict> soa_want = one_at_a_time(lanes, kernel, p, soa_want_stats);
      for (const std::string& target : fc::batch_lanes_targets()) {
        INFO(kernel << " " << p.name() << ", lanes " << target);
        LaneTarget forced(target);
        fc::ClassifyStats got_stats, soa_stats;
        std::vector<fc::Verdict> got(grasps.size());
        fc::force_closure(fc::Span<const fc::Grasp>(grasps), fc::Span<fc::Verdict>(got), kernel, p, &got_stats);
        std::size_t differ = 0;
        for (std::size_t i = 0; i < grasps.size(); ++i) differ += got[i] != want[i];
        CHECK(differ == 0);
        check_same_stats(got_stats, want_stats);

        // The doubles entry, on the grasps that are doubles.
        std::vector<fc::Verdict> soa_got(lanes.size());
        fc::force_closure(soa.view(), fc::Span<fc::Verdict>(soa_got), kernel, p, &soa_stats);
        differ = 0;
        for (std::size_t i = 0; i < lanes.size(); ++i) differ += soa_got[i] != soa_want[i];
        CHECK(differ == 0);
        check_same_stats(soa_stats, soa_want_stats);
        if (p.kind == Kind::Filtered && std::string(kernel) == "ns-hom") {
          // Both halves ran: lanes the batch decided, and lanes it handed on
          // to the later stages (degenerate and scaled grasps).
          CHECK(soa_stats.filter.decided_by(fc::FilterStage::Static) > lanes.size() / 4);
          CHECK(soa_stats.filter.decided_by(fc::FilterStage::Static) < lanes.size());
        }
      }
    }
}

TEST_CASE("batch verdicts of the other kernels are their one-grasp verdicts", "[batch]") {
  const std::uint64_t seed = fc::test::seed(7);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  std::vector<fc::Grasp> grasps;
  for (const fc::FamilyInfo& f : fc::corpus_families())
    for (std::uint64_t i = 0; i < 6; ++i)
      grasps.push_back(rounded(fc::corpus_grasp(fc::FamilySpec{f.family, 0}, seed, i)));
  for (const fc::KernelInfo& k : fc::kernel_catalog())
    for (Kind kind : k.precisions) {
      const fc::PrecisionChoice p = precision(kind);
      INFO(k.name << " " << p.name());
      fc::ClassifyStats want_stats, got_stats;
      const std::vector<fc::Verdict> want = one_at_a_time(grasps, k.name, p, want_stats);
      std::vector<fc::Verdict> got(grasps.size());
      fc::force_closure(fc::Span<const fc::Grasp>(grasps), fc::Span<fc::Verdict>(got), k.name, p, &got_stats);
      CHECK(got == want);
      check_same_stats(got_stats, want_stats);
    }
}

TEST_CASE("batch: block tails, M = 0, and lanes the batch hands on", "[batch]") {
  const std::uint64_t seed = fc::test::seed(99);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  // Generic grasps on binary inputs, and every fifth one degenerate (zero
  // torque, shared lines: the lanes' generic path must hand them on).
  fc::GraspGenerator gen(seed, true);
  std::vector<fc::Grasp> all;
  for (int i = 0; i < 400; ++i)
    all.push_back(gen.next(i % 5 == 0 ? (i % 10 == 0 ? fc::GraspFamily::ZeroTorque : fc::GraspFamily::SharedLine)
                                      : fc::GraspFamily::Generic));
  const std::size_t block = fc::batch::kLaneBlock;
  for (std::size_t m : {std::size_t{0}, std::size_t{1}, std::size_t{3}, block - 1, block, block + 1,
                        2 * block + 7, std::size_t{333}}) {
    INFO("M = " << m);
    std::vector<fc::Grasp> grasps(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(m));
    std::vector<fc::Grasp> lanes;
    const fc::GraspBatchStorage soa = doubles_of(grasps, &lanes);
    REQUIRE(lanes.size() == m);
    for (Kind kind : {Kind::Double, Kind::Filtered})
      for (const char* kernel : {"ns-hom", "ns"}) {
        fc::ClassifyStats want_stats;
        const std::vector<fc::Verdict> want = one_at_a_time(grasps, kernel, precision(kind), want_stats);
        for (const std::string& target : fc::batch_lanes_targets()) {
          INFO(kernel << " " << precision(kind).name() << ", lanes " << target);
          LaneTarget forced(target);
          fc::ClassifyStats got_stats;
          std::vector<fc::Verdict> got(m, fc::Verdict::Undecided);
          fc::force_closure(soa.view(), fc::Span<fc::Verdict>(got), kernel, precision(kind), &got_stats);
          CHECK(got == want);
          check_same_stats(got_stats, want_stats);
        }
      }
  }
  // Three lanes with one mu array for all contacts (one mu a grasp).
  const double x[3][3] = {{0, 0, 1}, {1, 2, 0}, {0, 1, 1}}, y[3][3] = {{1, 0, 0}, {0, 0, 1}, {-1, 1, 0}};
  const double nx[3][3] = {{0, 1, -1}, {-1, -1, 0}, {1, 0, -1}}, ny[3][3] = {{-1, 0, 0}, {0, 0, -1}, {0, -1, 0}};
  const double mu[3] = {0.5, 0.25, 1.0};
  fc::GraspBatch b;
  b.size = 3;
  for (int c = 0; c < 3; ++c) {
    b.x[c] = x[c];
    b.y[c] = y[c];
    b.nx[c] = nx[c];
    b.ny[c] = ny[c];
    b.mu[c] = mu;
  }
  std::vector<fc::Grasp> lanes(3);
  for (std::size_t i = 0; i < 3; ++i) fc::lane_grasp(b, i, lanes[i]);
  for (const char* kernel : {"ns-hom", "ns", "hull-exact"}) {
    const fc::PrecisionChoice p = precision(std::string(kernel) == "hull-exact" ? Kind::Exact : Kind::Double);
    fc::ClassifyStats s;
    const std::vector<fc::Verdict> want = one_at_a_time(lanes, kernel, p, s);
    std::vector<fc::Verdict> got(3);
    fc::force_closure(b, fc::Span<fc::Verdict>(got), kernel, p);
    CHECK(got == want);
  }
}

TEST_CASE("batch refuses what is not a batch of grasps", "[batch]") {
  const double zero[1] = {0}, one[1] = {1}, inf[1] = {std::numeric_limits<double>::infinity()};
  fc::GraspBatch b;
  b.size = 1;
  for (int c = 0; c < 3; ++c) {
    b.x[c] = zero;
    b.y[c] = zero;
    b.nx[c] = one;
    b.ny[c] = zero;
    b.mu[c] = one;
  }
  std::vector<fc::Verdict> v(1), none;
  const fc::PrecisionChoice p = precision(Kind::Double);
  CHECK_NOTHROW(fc::force_closure(b, fc::Span<fc::Verdict>(v), "ns-hom", p));
  CHECK_THROWS_AS(fc::force_closure(b, fc::Span<fc::Verdict>(none), "ns-hom", p), std::invalid_argument);
  CHECK_THROWS_AS(fc::force_closure(b, fc::Span<fc::Verdict>(v), "no-such-kernel", p), std::invalid_argument);
  CHECK_THROWS_AS(fc::force_closure(b, fc::Span<fc::Verdict>(v), "liu", precision(Kind::Exact)),
                  std::invalid_argument);
  b.mu[1] = zero;
  CHECK_THROWS_AS(fc::force_closure(b, fc::Span<fc::Verdict>(v), "ns-hom", p), std::invalid_argument);
  b.mu[1] = one;
  b.nx[2] = zero;
  CHECK_THROWS_AS(fc::force_closure(b, fc::Span<fc::Verdict>(v), "ns-hom", p), std::invalid_argument);
  b.nx[2] = one;
  b.x[0] = inf;
  CHECK_THROWS_AS(fc::force_closure(b, fc::Span<fc::Verdict>(v), "ns-hom", p), std::invalid_argument);
  // A value is exactly a double, or the grasp is not a lane.
  double d = 0;
  CHECK(fc::exact_double(mpq_class(3, 4), d));
  CHECK(d == 0.75);
  CHECK_FALSE(fc::exact_double(mpq_class(1, 3), d));
  CHECK_FALSE(fc::exact_double(mpq_class(1, 10), d));
  mpq_class tiny(1);
  tiny /= mpq_class(mpz_class(1) << 1100);
  CHECK_FALSE(fc::exact_double(tiny, d));
  CHECK(std::string(fc::batch_lanes_target()).size() > 0);
}

TEST_CASE("batch lane variants: the machine's, the widest by default, and a forced one", "[batch]") {
  const std::vector<std::string> targets = fc::batch_lanes_targets();
  std::string all;
  for (const std::string& t : targets) all += t + " ";
  WARN("lane variants this machine runs: " << all);
  REQUIRE(!targets.empty());
  CHECK(targets.back() == "baseline");
  // Without AVX2 the unforced batch runs one grasp at a time (its SSE2 lanes
  // are slower than that); a forced baseline still runs the lanes.
  const std::string by_default = targets.front() == "baseline" ? "none (one grasp at a time)" : targets.front();
  CHECK(fc::batch_lanes_target() == by_default);
  for (const std::string& t : targets) {
    LaneTarget forced(t);
    CHECK(fc::batch_lanes_target() == t);
  }
  CHECK(fc::batch_lanes_target() == by_default);
  CHECK_THROWS_AS(fc::force_batch_lanes_target("sse9"), std::invalid_argument);
  for (const char* t : {"avx512", "avx2"})
    if (std::find(targets.begin(), targets.end(), t) == targets.end())
      CHECK_THROWS_AS(fc::force_batch_lanes_target(t), std::invalid_argument);
#if defined(__x86_64__)
  // x86-64 machines have had AVX2 for a decade: a list without it would mean
  // the run-time check, not the machine, is wrong (FC_LANES_NO_AVX2=1 skips
  // this on an older machine).
  if (!std::getenv("FC_LANES_NO_AVX2")) CHECK(targets.size() >= 2);
#endif
}
