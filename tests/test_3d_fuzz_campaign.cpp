// Spatial fuzz campaigns (fcstudy fuzz --dim 3): the same engine as the
// planar ones, so the same guarantees: the exact and filtered reduction
// builds never disagree with hull-exact 3D on any family; the interval build
// never contradicts it; double disagrees on `scaled`, whose products leave
// double's range; a campaign stopped after some batches and resumed, or
// split into shards and merged, gives byte for byte the files of one run;
// every saved finding is confirmed by the reference.
#include <filesystem>
#include <sstream>

#include "corpus/3d/grasps3_io.hpp"
#include "fuzz/3d/shrink3.hpp"
#include "fuzz/campaign.hpp"
#include "fuzz/campaign_dimension.hpp"
#include "fuzz/campaign_merge.hpp"
#include "fuzz/findings_file.hpp"
#include "kernels/3d/registry3.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using fc::CampaignConfig;
using fc::CampaignFiles;
using fc::Dimension;
using fc::test::slurp;

namespace {

const fc::PrecisionChoice kExact{fc::PrecisionChoice::Kind::Exact};

std::string without_times(const std::string& path) {
  std::istringstream in(slurp(path));
  std::string line, out;
  while (std::getline(in, line))
    if (line.find("seconds") == std::string::npos && line.find(" s of work") == std::string::npos) out += line + "\n";
  return out;
}

CampaignFiles files3(const std::string& dir) { return CampaignFiles::in(dir, "", Dimension::Spatial); }

// Double ns on scaled polyhedral grasps (about a tenth disagree) and on a
// family where double is right: several batches (1024 grasps each) a
// family. The reference is exact ns-hom, which is rational on polyhedral
// cones and much faster than hull-exact: what these tests check is the
// engine (the files a run writes), not who is right; the test on the
// shrunk findings below uses hull-exact.
CampaignConfig double_campaign3() {
  CampaignConfig c;
  c.dimension = Dimension::Spatial;
  c.kernel = "ns";
  c.reference = "ns-hom";
  c.precision = fc::PrecisionChoice{fc::PrecisionChoice::Kind::Double};
  c.families = {"scaled/polyhedral", "collinear/polyhedral"};
  c.n = 1100;  // two batches a family, the second one short
  c.seed = fc::test::seed(5);
  c.shrink_budget = 12;
  c.threads = 2;
  return c;
}

const char* const kFiles3[] = {"checkpoint", "disagreements.grasps3", "shrunk.grasps3", "summary.json",
                               "summary.txt"};

void require_same_campaign(const std::string& a, const std::string& b) {
  for (const char* f : kFiles3) {
    INFO(f);
    REQUIRE(fs::exists(fs::path(a) / f));
    REQUIRE(without_times((fs::path(a) / f).string()) == without_times((fs::path(b) / f).string()));
  }
}

struct Stop {};

}  // namespace

TEST_CASE("3D campaigns: exact and filtered ns never disagree with hull-exact 3D on any family; interval never "
          "contradicts it",
          "[3d][fuzz][campaign]") {
  fc::test::TempDir tmp("campaign3");
  const std::uint64_t seed = fc::test::seed(7);
  INFO("seed " << seed);
  for (const char* kernel : {"ns", "ns-hom"})
    for (const char* precision : {"filtered", "exact", "interval"}) {
      if (std::string(kernel) == "ns-hom" && std::string(precision) != "filtered") continue;  // time
      CampaignConfig c;
      c.dimension = Dimension::Spatial;
      c.kernel = kernel;
      std::string why;
      c.precision = *fc::parse_precision(precision, &why);
      c.families = fc::spatial_campaign_dimension().all_families();
      c.n = 40;
      c.seed = seed;
      c.shrink_budget = 0;
      const fc::CampaignRun run = fc::run_campaign(c, files3(tmp.sub(std::string(kernel) + precision)));
      REQUIRE(run.state.complete());
      for (std::size_t f = 0; f < c.families.size(); ++f) {
        INFO(kernel << " " << precision << " " << c.families[f]);
        const fc::FamilyTally& t = run.state.families[f];
        CHECK(t.disagreements == 0);
        CHECK(t.tested == c.n);
        CHECK(t.exact_force_closure + t.reference_undecided <= t.tested);
        if (std::string(precision) != "interval") CHECK(t.undecided == 0);
      }
      // The never-force-closure families by construction: the reference says so.
      for (std::size_t f = 0; f < c.families.size(); ++f)
        if (c.families[f] == "collinear" || c.families[f] == "tangent" || c.families[f] == "empty")
          CHECK(run.state.families[f].exact_force_closure == 0);
      if (std::string(precision) == "filtered") CHECK(run.state.total().filter.evaluations == 9 * c.n);
    }
}

TEST_CASE("3D campaign: double ns disagrees on the scaled family, and every finding is confirmed",
          "[3d][fuzz][campaign]") {
  fc::test::TempDir tmp("campaign3");
  CampaignConfig c = double_campaign3();
  c.reference = "hull-exact";
  c.families = {"scaled"};
  c.n = 150;
  INFO("seed " << c.seed);
  const fc::CampaignRun run = fc::run_campaign(c, files3(tmp.sub("d")));
  // Positions times 2^e and directions times 2^f with e, f up to +-700: the
  // reduction's products reach 2^+-2000, beyond double's range.
  CHECK(run.state.total().disagreements > 0);
  fc::Classifier3 reference("hull-exact", kExact);
  fc::Classifier3 build("ns", c.precision);
  std::size_t lines = 0;
  for (const char* file : {"disagreements.grasps3", "shrunk.grasps3"}) {
    const fc::ReadResult3 r = fc::read_grasps3_file(tmp.sub(std::string("d/") + file));
    if (std::string(file) == "shrunk.grasps3" && run.state.total().shrunk == 0) continue;
    REQUIRE(r.ok());
    for (const fc::Grasp3Line& l : r.grasps) {
      REQUIRE(l.grasp.expected);
      CHECK((reference.classify(l.grasp) == fc::Verdict::ForceClosure) == *l.grasp.expected);
      CHECK(build.classify(l.grasp) != fc::verdict(*l.grasp.expected));
      ++lines;
    }
  }
  CHECK(lines == run.state.total().disagreements + run.state.total().shrunk);
}

TEST_CASE("3D campaign: stopped after any batch and resumed, it equals one uninterrupted run",
          "[3d][fuzz][campaign]") {
  fc::test::TempDir tmp("campaign3");
  const CampaignConfig c = double_campaign3();
  INFO("seed " << c.seed);
  const fc::CampaignRun whole = fc::run_campaign(c, files3(tmp.sub("whole")));
  REQUIRE(whole.state.complete());
  REQUIRE(whole.state.total().disagreements > 0);
  REQUIRE(whole.state.total().shrunk > 0);
  const std::uint64_t found = fc::read_findings(tmp.sub("whole/disagreements.grasps3"), [](std::string_view l) {
                                return fc::parse_grasp3_line(l).has_value();
                              }).size();
  REQUIRE(found == whole.state.total().disagreements);
  CHECK(slurp(tmp.sub("whole/checkpoint")).find("dimension 3\n") != std::string::npos);

  for (int stop_after : {1, 3}) {
    const std::string dir = tmp.sub("stopped" + std::to_string(stop_after));
    int batches = 0;
    CampaignConfig one_thread = c;
    one_thread.threads = 1;
    REQUIRE_THROWS_AS(fc::run_campaign(one_thread, files3(dir),
                                       [&](const fc::CampaignProgress&) {
                                         if (++batches == stop_after) throw Stop{};
                                       }),
                      Stop);
    const fc::CampaignRun resumed = fc::run_campaign(c, files3(dir));
    CHECK(resumed.resumed);
    require_same_campaign(tmp.sub("whole"), dir);
  }

  // Shards, given in any order, merge into the same files.
  std::vector<std::string> dirs;
  for (std::uint64_t i = 0; i < 3; ++i) {
    CampaignConfig s = c;
    s.shard = fc::Shard{i, 3};
    dirs.push_back(tmp.sub("shard" + std::to_string(i)));
    fc::run_campaign(s, files3(dirs.back()));
  }
  fc::merge_campaigns({dirs[1], dirs[2], dirs[0]}, CampaignFiles::in(tmp.sub("merged")));
  require_same_campaign(tmp.sub("whole"), tmp.sub("merged"));

  // A planar campaign in the same directory is another campaign.
  CampaignConfig planar = c;
  planar.dimension = Dimension::Planar;
  planar.families = {"collinear"};
  CHECK_THROWS_WITH(fc::run_campaign(planar, CampaignFiles::in(tmp.sub("whole"))),
                    Catch::Contains("dimension 2 != 3"));
}

TEST_CASE("3D campaign: every shrunk finding still disagrees and is no larger than what it came from",
          "[3d][fuzz][shrink]") {
  fc::test::TempDir tmp("campaign3");
  CampaignConfig c = double_campaign3();
  c.reference = "hull-exact";
  c.families = {"scaled/circular", "scaled/polyhedral"};
  c.n = 60;
  c.shrink_budget = 30;
  INFO("seed " << c.seed);
  const fc::CampaignRun run = fc::run_campaign(c, files3(tmp.sub("s")));
  REQUIRE(run.state.total().shrunk > 0);
  const auto is_line = [](std::string_view l) { return fc::parse_grasp3_line(l).has_value(); };
  const std::vector<fc::FindingLine> found = fc::read_findings(tmp.sub("s/disagreements.grasps3"), is_line);
  const std::vector<fc::FindingLine> shrunk = fc::read_findings(tmp.sub("s/shrunk.grasps3"), is_line);
  REQUIRE(shrunk.size() == run.state.total().shrunk);
  fc::Classifier3 reference("hull-exact", kExact);
  fc::Classifier3 build("ns", c.precision);
  for (const fc::FindingLine& s : shrunk) {
    INFO(s.text);
    const fc::FindingLine* origin = nullptr;
    for (const fc::FindingLine& f : found)
      if (f.tag.family == s.tag.family && f.tag.index == s.tag.index) origin = &f;
    REQUIRE(origin);
    const fc::Grasp3 small = *fc::parse_grasp3_line(s.text);
    const fc::Grasp3 big = *fc::parse_grasp3_line(origin->text);
    const fc::Verdict exact = reference.classify(small);
    REQUIRE(exact != fc::Verdict::Undecided);
    CHECK(exact == fc::verdict(*small.expected));
    CHECK(build.classify(small) != exact);
    CHECK(build.classify(small) == s.tag.got);
    CHECK(fc::grasp3_size_bits(small) < fc::grasp3_size_bits(big));
    CHECK(s.tag.extra == "bits=" + std::to_string(fc::grasp3_size_bits(big)) + "->" +
                             std::to_string(fc::grasp3_size_bits(small)));
  }
}
