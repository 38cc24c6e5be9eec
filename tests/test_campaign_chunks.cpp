// A planar campaign decides the build under test a chunk of grasps at a time
// through the batch API (kernels/batch/force_closure_batch.hpp); every count
// of its checkpoint and every finding must be those of the same campaign
// decided one grasp at a time by the thread's classifier (chunk 0), for
// double and filtered builds, whatever the chunk size.
#include <catch2/catch.hpp>

#include <string>

#include "fuzz/campaign.hpp"
#include "fuzz/campaign_dimension.hpp"
#include "test_support.hpp"

namespace {

fc::CampaignConfig chunked_campaign(const char* kernel, fc::PrecisionChoice::Kind precision, const char* reference,
                                    std::size_t chunk) {
  fc::CampaignConfig c;
  c.kernel = kernel;
  c.precision = fc::PrecisionChoice{precision};
  c.reference = reference;
  std::string why;
  c.families = *fc::planar_campaign_dimension().parse_families("all", &why);
  c.n = 260;
  c.seed = fc::test::seed(11);
  c.shrink_budget = 20;
  c.threads = 2;
  c.recheck_share = 25;
  c.chunk = chunk;
  return c;
}

// The checkpoint without its time: every count, every cursor.
std::string counts_of(const fc::CampaignState& s) {
  fc::CampaignState t = s;
  t.seconds = 0;
  return fc::format_state(t);
}

}  // namespace

TEST_CASE("a campaign decided in batches counts what one decided grasp by grasp", "[fuzz][campaign][batch]") {
  using Kind = fc::PrecisionChoice::Kind;
  INFO("seed " << fc::test::seed(11) << " (FC_TEST_SEED overrides)");
  struct Build {
    const char* kernel;
    Kind precision;
    const char* reference;
  };
  const Build builds[] = {{"ns-hom", Kind::Double, "span"},
                          {"ns-hom", Kind::Filtered, "span"},
                          {"ns", Kind::Double, "hull-exact"},
                          {"ns", Kind::Filtered, "span"}};
  for (const Build& b : builds) {
    INFO(b.kernel << " " << (b.precision == Kind::Double ? "double" : "filtered") << " against " << b.reference);
    fc::test::TempDir tmp("campaign_chunks");
    const fc::CampaignRun one = fc::run_campaign(chunked_campaign(b.kernel, b.precision, b.reference, 0),
                                                 fc::CampaignFiles::in(tmp.sub("one")));
    const fc::FamilyTally total = one.state.total();
    // Else the comparison shows little: double builds disagree on these
    // families, filtered ones run their filter and need exact stages.
    if (b.precision == Kind::Double) CHECK(total.disagreements > 0);
    if (b.precision == Kind::Filtered) {
      CHECK(total.filter.evaluations == total.tested);
      CHECK(total.filter.fallbacks > 0);
    }
    for (const std::size_t chunk : {std::size_t{1}, std::size_t{7}, std::size_t{64}, std::size_t{1024}}) {
      INFO("chunk " << chunk);
      const std::string dir = tmp.sub("chunk" + std::to_string(chunk));
      const fc::CampaignRun batched =
          fc::run_campaign(chunked_campaign(b.kernel, b.precision, b.reference, chunk), fc::CampaignFiles::in(dir));
      CHECK(counts_of(batched.state) == counts_of(one.state));
      CHECK(fc::test::slurp(dir + "/disagreements.grasps") == fc::test::slurp(tmp.sub("one/disagreements.grasps")));
      CHECK(fc::test::slurp(dir + "/shrunk.grasps") == fc::test::slurp(tmp.sub("one/shrunk.grasps")));
    }
  }
}
