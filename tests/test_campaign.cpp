// The fuzz campaign runner: a campaign stopped anywhere and resumed, or split
// into shards and merged, gives exactly the files of one uninterrupted run;
// a directory of another campaign or a damaged one is refused; the builds
// that must never disagree with the exact reference do not.
#include <filesystem>
#include <fstream>
#include <sstream>

#include "corpus/grasps_io.hpp"
#include "fuzz/campaign.hpp"
#include "fuzz/campaign_dimension.hpp"
#include "fuzz/campaign_merge.hpp"
#include "fuzz/findings_file.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using fc::CampaignConfig;
using fc::CampaignFiles;
using fc::test::slurp;

namespace {

// A file without its lines that hold times (which differ between runs).
std::string without_times(const std::string& path) {
  std::istringstream in(slurp(path));
  std::string line, out;
  while (std::getline(in, line))
    if (line.find("seconds") == std::string::npos && line.find(" s of work") == std::string::npos) out += line + "\n";
  return out;
}

CampaignConfig double_campaign() {
  CampaignConfig c;
  c.kernel = "ns-hom";
  c.precision = fc::PrecisionChoice{fc::PrecisionChoice::Kind::Double};
  std::string why;
  c.families = *fc::planar_campaign_dimension().parse_families("copunctual,scaled,generic", &why);
  c.n = 2500;  // three batches a family, the last one short
  c.seed = 3;
  c.shrink_budget = 60;
  c.threads = 2;
  return c;
}

const char* const kFiles[] = {"checkpoint", "disagreements.grasps", "shrunk.grasps", "summary.json", "summary.txt"};

void require_same_campaign(const std::string& a, const std::string& b) {
  for (const char* f : kFiles) {
    INFO(f);
    REQUIRE(without_times((fs::path(a) / f).string()) == without_times((fs::path(b) / f).string()));
  }
}

struct Stop {};  // thrown from the progress callback: a kill between a batch's findings and its checkpoint

}  // namespace

TEST_CASE("a campaign stopped after any batch and resumed equals one uninterrupted run", "[fuzz][campaign]") {
  fc::test::TempDir tmp("campaign");
  const CampaignConfig c = double_campaign();
  const fc::CampaignRun whole = fc::run_campaign(c, CampaignFiles::in(tmp.sub("whole")));
  REQUIRE(whole.state.complete());
  REQUIRE(whole.state.total().disagreements > 0);  // else the comparison below shows little
  REQUIRE(fc::read_findings(tmp.sub("whole/disagreements.grasps")).size() == whole.state.total().disagreements);

  for (int stop_after : {1, 4, 8}) {
    const std::string dir = tmp.sub("stopped" + std::to_string(stop_after));
    int batches = 0;
    CampaignConfig one_thread = c;
    one_thread.threads = 1;  // the thread count is no part of the campaign
    REQUIRE_THROWS_AS(fc::run_campaign(one_thread, CampaignFiles::in(dir),
                                       [&](const fc::CampaignProgress&) {
                                         if (++batches == stop_after) throw Stop{};
                                       }),
                      Stop);
    const fc::CampaignRun resumed = fc::run_campaign(c, CampaignFiles::in(dir));
    CHECK(resumed.resumed);
    require_same_campaign(tmp.sub("whole"), dir);
  }
}

TEST_CASE("shards merged give exactly the files of one run", "[fuzz][campaign]") {
  fc::test::TempDir tmp("campaign");
  const CampaignConfig c = double_campaign();
  fc::run_campaign(c, CampaignFiles::in(tmp.sub("whole")));
  std::vector<std::string> dirs;
  for (std::uint64_t i = 0; i < 3; ++i) {
    CampaignConfig s = c;
    s.shard = fc::Shard{i, 3};
    dirs.push_back(tmp.sub("shard" + std::to_string(i)));
    fc::run_campaign(s, CampaignFiles::in(dirs.back()));
  }
  // Given in any order.
  fc::merge_campaigns({dirs[2], dirs[0], dirs[1]}, CampaignFiles::in(tmp.sub("merged")));
  require_same_campaign(tmp.sub("whole"), tmp.sub("merged"));

  CHECK_THROWS_WITH(fc::merge_campaigns({dirs[0], dirs[1]}, CampaignFiles::in(tmp.sub("m2"))),
                    Catch::Contains("shard 2/3 is missing"));
  CHECK_THROWS_WITH(fc::merge_campaigns({dirs[0], dirs[1], dirs[1]}, CampaignFiles::in(tmp.sub("m3"))),
                    Catch::Contains("given twice"));
  CampaignConfig other = c;
  other.seed = 4;
  other.shard = fc::Shard{2, 3};
  fc::run_campaign(other, CampaignFiles::in(tmp.sub("other")));
  CHECK_THROWS_WITH(fc::merge_campaigns({dirs[0], dirs[1], tmp.sub("other")}, CampaignFiles::in(tmp.sub("m4"))),
                    Catch::Contains("seed 4 != 3"));
}

TEST_CASE("shard ranges partition the indices", "[fuzz][campaign]") {
  for (std::uint64_t n : {1ULL, 7ULL, 1000ULL, 1ULL << 40})
    for (std::uint64_t count : {1ULL, 3ULL, 8ULL}) {
      std::uint64_t next = 0;
      for (std::uint64_t i = 0; i < count; ++i) {
        const auto [lo, hi] = fc::shard_range(n, fc::Shard{i, count});
        REQUIRE(lo == next);
        REQUIRE(hi >= lo);
        next = hi;
      }
      REQUIRE(next == n);
    }
  std::string why;
  CHECK(fc::parse_shard("2/5", &why)->index == 2);
  for (const char* bad : {"5/5", "1/0", "x/2", "1/", "-1/3", "1/2/3"}) CHECK_FALSE(fc::parse_shard(bad, &why));
}

TEST_CASE("a campaign directory of another campaign, or a damaged one, is refused", "[fuzz][campaign]") {
  fc::test::TempDir tmp("campaign");
  CampaignConfig c = double_campaign();
  c.n = 1200;
  const std::string dir = tmp.sub("c");
  const fc::CampaignRun run = fc::run_campaign(c, CampaignFiles::in(dir));
  REQUIRE(run.state.total().disagreements > 1);

  CampaignConfig other = c;
  other.kernel = "bm";
  CHECK_THROWS_WITH(fc::run_campaign(other, CampaignFiles::in(dir)), Catch::Contains("kernel bm != ns-hom"));

  // A finding lost from the file is noticed, not silently recounted.
  std::istringstream in(slurp(dir + "/disagreements.grasps"));
  std::string line, kept;
  bool dropped = false;
  while (std::getline(in, line)) {
    if (!dropped && line.find("# found") != std::string::npos) {
      dropped = true;
      continue;
    }
    kept += line + "\n";
  }
  std::ofstream(dir + "/disagreements.grasps", std::ios::binary) << kept;
  CHECK_THROWS_WITH(fc::run_campaign(c, CampaignFiles::in(dir)), Catch::Contains("damaged"));

  // Findings with no checkpoint are another run's.
  fs::remove(dir + "/checkpoint");
  CHECK_THROWS_WITH(fc::run_campaign(c, CampaignFiles::in(dir)), Catch::Contains("choose an empty directory"));

  // A truncated checkpoint is refused with its reason.
  const std::string cut = tmp.sub("cut");
  fc::run_campaign(c, CampaignFiles::in(cut));
  const std::string text = slurp(cut + "/checkpoint");
  std::ofstream(cut + "/checkpoint", std::ios::binary) << text.substr(0, text.size() / 2);
  CHECK_THROWS_AS(fc::run_campaign(c, CampaignFiles::in(cut)), std::runtime_error);
}

TEST_CASE("filtered and exact NS builds never disagree with the exact reference on any family",
          "[fuzz][campaign]") {
  fc::test::TempDir tmp("campaign");
  for (const char* kernel : {"ns", "ns-hom"})
    for (const char* precision : {"filtered", "exact"}) {
      CampaignConfig c;
      c.kernel = kernel;
      std::string why;
      c.precision = *fc::parse_precision(precision, &why);
      c.families = fc::planar_campaign_dimension().all_families();
      c.n = 1500;
      c.seed = fc::test::seed(21);
      c.shrink_budget = 0;
      const fc::CampaignRun run = fc::run_campaign(c, CampaignFiles::in(tmp.sub(std::string(kernel) + precision)));
      for (std::size_t f = 0; f < c.families.size(); ++f) {
        INFO(kernel << " " << precision << " " << c.families[f]);
        CHECK(run.state.families[f].disagreements == 0);
        CHECK(run.state.families[f].tested == c.n);
      }
      if (std::string(precision) == "filtered") {  // the degenerate families do reach the exact stage
        CHECK(run.state.total().filter.fallbacks > 0);
        CHECK(run.state.families.back().filter.fallbacks * 50 < c.n);  // generic: rarely
        // scaled: the power-of-two renormalization keeps 2^+-700 inputs in the
        // filter; without it ns-hom's semi-static range check sent 98% to exact.
        for (std::size_t f = 0; f < c.families.size(); ++f)
          if (std::string(kernel) == "ns-hom" && c.families[f] == "scaled")
            CHECK(run.state.families[f].filter.fallbacks * 10 < c.n * 6);  // under 60%
      }
    }
}

TEST_CASE("double NS disagrees on the scaled family, where its products leave double's range", "[fuzz][campaign]") {
  fc::test::TempDir tmp("campaign");
  CampaignConfig c;
  c.kernel = "ns";
  c.precision = fc::PrecisionChoice{fc::PrecisionChoice::Kind::Double};
  std::string why;
  c.families = {"scaled"};
  c.n = 1000;
  c.shrink_budget = 100;
  const fc::CampaignRun run = fc::run_campaign(c, CampaignFiles::in(tmp.sub("d")));
  CHECK(run.state.total().disagreements > 0);
  // Every saved finding carries the exact verdict, which the reference confirms,
  // and the build's answer, which is the other one.
  fc::Classifier reference("hull-exact", fc::PrecisionChoice{fc::PrecisionChoice::Kind::Exact});
  fc::Classifier build("ns", c.precision);
  for (const char* file : {"disagreements.grasps", "shrunk.grasps"}) {
    const fc::ReadResult r = fc::read_grasps_file(tmp.sub(std::string("d/") + file));
    REQUIRE(r.ok());
    for (const fc::GraspLine& l : r.grasps) {
      REQUIRE(l.grasp.expected);
      CHECK((reference.classify(l.grasp) == fc::Verdict::ForceClosure) == *l.grasp.expected);
      CHECK(build.classify(l.grasp) != fc::verdict(*l.grasp.expected));
    }
  }
  CHECK(run.state.total().shrunk > 0);
}
