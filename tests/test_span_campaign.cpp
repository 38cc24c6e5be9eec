// Campaigns against the fast reference (--reference span): span at
// precision filtered decides, hull-exact rechecks every disagreement and a
// seeded sample; the verdicts, hence every count, are those of the same
// campaign against hull-exact; the checkpoint of a default campaign has not
// changed shape.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "fuzz/campaign.hpp"
#include "fuzz/campaign_dimension.hpp"
#include "fuzz/findings_file.hpp"
#include "test_support.hpp"

using fc::CampaignConfig;
using fc::CampaignFiles;

namespace {

CampaignConfig double_campaign(const char* reference) {
  CampaignConfig c;
  c.kernel = "ns-hom";
  c.precision = fc::PrecisionChoice{fc::PrecisionChoice::Kind::Double};
  c.reference = reference;
  std::string why;
  c.families = *fc::planar_campaign_dimension().parse_families("copunctual,near,generic", &why);
  c.n = 1200;
  c.seed = 5;
  c.shrink_budget = 30;
  c.threads = 2;
  c.recheck_share = 20;
  return c;
}

}  // namespace

TEST_CASE("a campaign against span counts what one against hull-exact counts", "[fuzz][campaign][span]") {
  fc::test::TempDir tmp("span_campaign");
  const fc::CampaignRun fast = fc::run_campaign(double_campaign("span"), CampaignFiles::in(tmp.sub("span")));
  const fc::CampaignRun slow = fc::run_campaign(double_campaign("hull-exact"), CampaignFiles::in(tmp.sub("hull")));
  REQUIRE(slow.state.total().disagreements > 0);  // else the comparison shows little
  for (std::size_t f = 0; f < fast.state.families.size(); ++f) {
    const fc::FamilyTally& a = fast.state.families[f];
    const fc::FamilyTally& b = slow.state.families[f];
    INFO("family " << fast.state.config.families[f]);
    CHECK(a.tested == b.tested);
    CHECK(a.disagreements == b.disagreements);
    CHECK(a.false_force_closure == b.false_force_closure);
    CHECK(a.missed_force_closure == b.missed_force_closure);
    CHECK(a.exact_force_closure == b.exact_force_closure);
    CHECK(a.input_rounding == b.input_rounding);
    // Who decided: span alone, or hull-exact on every disagreement and on
    // the sample (about 1 in 20 here); span was never wrong.
    CHECK(a.span_decided + a.rechecks == a.tested);
    CHECK(a.rechecks >= a.disagreements);
    CHECK(a.rechecks > a.disagreements);
    CHECK(a.rechecks < a.disagreements + a.tested / 10);
    CHECK(a.recheck_wrong == 0);
    CHECK(b.span_decided == 0);
    CHECK(b.rechecks == 0);
  }
  // The finding lines are the same grasps with the same exact verdicts.
  CHECK(fc::read_findings(tmp.sub("span/disagreements.grasps")).size() ==
        fc::read_findings(tmp.sub("hull/disagreements.grasps")).size());

  // The checkpoint says which reference decided; it reads back as written.
  const std::string text = fc::format_state(fast.state);
  CHECK(text.find("recheck_share 20\n") != std::string::npos);
  CHECK(text.find(" span_decided ") != std::string::npos);
  CHECK(fc::format_state(fc::parse_state(text, "checkpoint")) == text);
  const std::string json = fc::test::slurp(tmp.sub("span/summary.json"));
  CHECK(json.find("\"recheck_span_wrong\"") != std::string::npos);
  CHECK(fc::test::slurp(tmp.sub("span/summary.txt")).find("rechecked by hull-exact") != std::string::npos);

  // A default campaign's checkpoint and summaries have none of it.
  const std::string plain = fc::format_state(slow.state);
  CHECK(plain.find("recheck") == std::string::npos);
  CHECK(plain.find("span_decided") == std::string::npos);
  CHECK(fc::test::slurp(tmp.sub("hull/summary.json")).find("recheck") == std::string::npos);

  // Another share is another campaign.
  CampaignConfig other = double_campaign("span");
  other.recheck_share = 7;
  CHECK_THROWS_WITH(fc::run_campaign(other, CampaignFiles::in(tmp.sub("span"))),
                    Catch::Contains("recheck_share 7 != 20"));
}

TEST_CASE("a resumed campaign against span equals an uninterrupted one", "[fuzz][campaign][span]") {
  fc::test::TempDir tmp("span_campaign");
  CampaignConfig c = double_campaign("span");
  c.families = {"near"};
  c.n = 3000;
  const fc::CampaignRun whole = fc::run_campaign(c, CampaignFiles::in(tmp.sub("whole")));
  struct Stop {};
  int batches = 0;
  REQUIRE_THROWS_AS(fc::run_campaign(c, CampaignFiles::in(tmp.sub("cut")),
                                     [&](const fc::CampaignProgress&) {
                                       if (++batches == 2) throw Stop{};
                                     }),
                    Stop);
  const fc::CampaignRun resumed = fc::run_campaign(c, CampaignFiles::in(tmp.sub("cut")));
  CHECK(resumed.resumed);
  const fc::FamilyTally& a = whole.state.families[0];
  const fc::FamilyTally& b = resumed.state.families[0];
  CHECK(a.span_decided == b.span_decided);
  CHECK(a.rechecks == b.rechecks);
  CHECK(a.disagreements == b.disagreements);
}
