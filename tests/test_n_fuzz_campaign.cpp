// N-contact fuzz campaigns (fcstudy fuzz --dim n): the engine of the planar
// and spatial campaigns on `n` lines, so the same guarantees: exact and
// filtered ns-n never disagree with hull-exact over all the wrenches on any
// N-contact family, interval ns-n never contradicts it; a campaign stopped
// after a batch and resumed, or split into shards and merged in any order,
// writes byte for byte the files of one run; every saved finding is
// confirmed by the reference, and every shrunk one still disagrees and is
// smaller. The planar and spatial checkpoints keep their exact text.
#include <filesystem>
#include <sstream>

#include "corpus/grasps_io.hpp"
#include "fuzz/campaign.hpp"
#include "fuzz/campaign_dimension.hpp"
#include "fuzz/campaign_merge.hpp"
#include "fuzz/findings_file.hpp"
#include "fuzz/n/shrink_n.hpp"
#include "kernels/n/registry_n.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using fc::CampaignConfig;
using fc::CampaignFiles;
using fc::Dimension;
using fc::test::slurp;

namespace {

const fc::PrecisionChoice kExact{fc::PrecisionChoice::Kind::Exact};
const fc::PrecisionChoice kDouble{fc::PrecisionChoice::Kind::Double};

std::string without_times(const std::string& path) {
  std::istringstream in(slurp(path));
  std::string line, out;
  while (std::getline(in, line))
    if (line.find("seconds") == std::string::npos && line.find(" s of work") == std::string::npos) out += line + "\n";
  return out;
}

CampaignFiles files_n(const std::string& dir) { return CampaignFiles::in(dir, "", Dimension::Contacts); }

bool is_n_line(std::string_view l) { return fc::n_contact_campaign_dimension().is_grasp_line(l); }

fc::NGrasp n_of(const std::string& text) {
  const std::optional<fc::Grasp> g = fc::parse_grasp_line(text);
  REQUIRE(g);
  REQUIRE(g->many);
  return *g->many;
}

fc::Verdict run_n(const char* kernel, const fc::PrecisionChoice& p, const fc::NGrasp& g) {
  fc::ClassifyStats stats;
  return fc::bind_n_kernel(kernel, p)(g, stats);
}

// Double ns-n on n-scaled (its products leave double's range: about a
// third disagree) and on the control, where double is right: several
// batches (1024 grasps each) a family, few contacts. The reference is exact
// ns-n, much faster than hull-exact: what these tests check is the engine
// (the files a run writes), not who is right; the tests on the findings
// below use hull-exact.
CampaignConfig double_campaign_n() {
  CampaignConfig c;
  c.dimension = Dimension::Contacts;
  c.kernel = "ns-n";
  c.reference = "ns-n";
  c.precision = kDouble;
  c.families = {"n-scaled", "n-generic"};
  c.options.min_contacts = 3;
  c.options.max_contacts = 6;
  c.n = 1100;  // two batches a family, the second one short
  c.seed = fc::test::seed(5);
  c.shrink_budget = 12;
  c.threads = 2;
  return c;
}

const char* const kFilesN[] = {"checkpoint", "disagreements.grasps", "shrunk.grasps", "summary.json", "summary.txt"};

void require_same_campaign(const std::string& a, const std::string& b) {
  for (const char* f : kFilesN) {
    INFO(f);
    REQUIRE(fs::exists(fs::path(a) / f));
    REQUIRE(without_times((fs::path(a) / f).string()) == without_times((fs::path(b) / f).string()));
  }
}

struct Stop {};

}  // namespace

TEST_CASE("N campaigns: exact and filtered ns-n never disagree with hull-exact on any N family; interval never "
          "contradicts it",
          "[n][fuzz][campaign]") {
  fc::test::TempDir tmp("campaign_n");
  const std::uint64_t seed = fc::test::seed(7);
  INFO("seed " << seed);
  for (const char* precision : {"exact", "filtered", "interval"}) {
    CampaignConfig c;
    c.dimension = Dimension::Contacts;
    c.kernel = "ns-n";
    std::string why;
    c.precision = *fc::parse_precision(precision, &why);
    c.families = fc::n_contact_campaign_dimension().all_families();
    c.options.min_contacts = 3;
    c.options.max_contacts = 16;
    c.n = 24;
    c.seed = seed;
    c.shrink_budget = 0;
    const fc::CampaignRun run = fc::run_campaign(c, files_n(tmp.sub(precision)));
    REQUIRE(run.state.complete());
    REQUIRE(c.families.size() == 6);
    for (std::size_t f = 0; f < c.families.size(); ++f) {
      INFO(precision << " " << c.families[f]);
      const fc::FamilyTally& t = run.state.families[f];
      CHECK(t.disagreements == 0);
      CHECK(t.tested == c.n);
      CHECK(t.reference_undecided == 0);
      if (std::string(precision) != "interval") CHECK(t.undecided == 0);
      // n-boundary is never force closure by construction: the reference says so.
      if (c.families[f] == "n-boundary") CHECK(t.exact_force_closure == 0);
      // Both verdicts occur on the control (half its grasps are in a half-plane).
      if (c.families[f] == "n-generic") CHECK((t.exact_force_closure > 0 && t.exact_force_closure < t.tested));
    }
    if (std::string(precision) == "filtered") CHECK(run.state.total().filter.evaluations == 6 * c.n);
  }
}

TEST_CASE("N campaign: double ns-n's disagreements on n-scaled, if any, are all confirmed by hull-exact",
          "[n][fuzz][campaign]") {
  fc::test::TempDir tmp("campaign_n");
  CampaignConfig c;
  c.dimension = Dimension::Contacts;
  c.kernel = "ns-n";
  c.precision = kDouble;
  c.families = {"n-scaled"};
  c.options.min_contacts = 3;
  c.options.max_contacts = 12;
  c.n = 60;
  c.seed = fc::test::seed(3);
  c.shrink_budget = 20;
  INFO("seed " << c.seed);
  const fc::CampaignRun run = fc::run_campaign(c, files_n(tmp.sub("d")));
  const fc::FamilyTally t = run.state.total();
  CHECK(t.tested == c.n);
  std::size_t lines = 0;
  for (const char* file : {"disagreements.grasps", "shrunk.grasps"})
    for (const fc::FindingLine& l : fc::read_findings(tmp.sub(std::string("d/") + file), is_n_line)) {
      INFO(l.text);
      const fc::NGrasp g = n_of(l.text);
      REQUIRE(g.expected);
      CHECK((run_n("hull-exact", kExact, g) == fc::Verdict::ForceClosure) == *g.expected);
      CHECK(run_n("ns-n", kDouble, g) != fc::verdict(*g.expected));
      CHECK(run_n("ns-n", kDouble, g) == l.tag.got);
      ++lines;
    }
  CHECK(lines == t.disagreements + t.shrunk);
  WARN("double ns-n on n-scaled: " << t.disagreements << " of " << t.tested << " disagree");
}

TEST_CASE("N campaign: stopped after a batch and resumed, or sharded and merged, it equals one run",
          "[n][fuzz][campaign]") {
  fc::test::TempDir tmp("campaign_n");
  const CampaignConfig c = double_campaign_n();
  INFO("seed " << c.seed);
  const fc::CampaignRun whole = fc::run_campaign(c, files_n(tmp.sub("whole")));
  REQUIRE(whole.state.complete());
  REQUIRE(whole.state.total().disagreements > 0);
  REQUIRE(whole.state.total().shrunk > 0);
  REQUIRE(fc::read_findings(tmp.sub("whole/disagreements.grasps"), is_n_line).size() ==
          whole.state.total().disagreements);
  const std::string checkpoint = slurp(tmp.sub("whole/checkpoint"));
  CHECK(checkpoint.find("\ndimension n\n") != std::string::npos);
  CHECK(checkpoint.find("\ncontacts 3,6\n") != std::string::npos);
  CHECK(fc::format_state(fc::parse_state(checkpoint, "checkpoint")).find("contacts 3,6") != std::string::npos);

  for (int stop_after : {1, 3}) {
    const std::string dir = tmp.sub("stopped" + std::to_string(stop_after));
    int batches = 0;
    CampaignConfig one_thread = c;
    one_thread.threads = 1;
    REQUIRE_THROWS_AS(fc::run_campaign(one_thread, files_n(dir),
                                       [&](const fc::CampaignProgress&) {
                                         if (++batches == stop_after) throw Stop{};
                                       }),
                      Stop);
    const fc::CampaignRun resumed = fc::run_campaign(c, files_n(dir));
    CHECK(resumed.resumed);
    require_same_campaign(tmp.sub("whole"), dir);
  }

  // Shards, given in any order, merge into the same files.
  std::vector<std::string> dirs;
  for (std::uint64_t i = 0; i < 3; ++i) {
    CampaignConfig s = c;
    s.shard = fc::Shard{i, 3};
    dirs.push_back(tmp.sub("shard" + std::to_string(i)));
    fc::run_campaign(s, files_n(dirs.back()));
  }
  fc::merge_campaigns({dirs[2], dirs[0], dirs[1]}, CampaignFiles::in(tmp.sub("merged")));
  require_same_campaign(tmp.sub("whole"), tmp.sub("merged"));
  fc::merge_campaigns({dirs[1], dirs[2], dirs[0]}, CampaignFiles::in(tmp.sub("merged2")));
  require_same_campaign(tmp.sub("whole"), tmp.sub("merged2"));

  // Another N range, or a planar campaign, in the same directory is another campaign.
  CampaignConfig wider = c;
  wider.options.max_contacts = 64;
  CHECK_THROWS_WITH(fc::run_campaign(wider, files_n(tmp.sub("whole"))), Catch::Contains("contacts 3,64 != 3,6"));
  CampaignConfig planar = c;
  planar.dimension = Dimension::Planar;
  planar.kernel = "ns";
  planar.reference = "hull-exact";
  planar.families = {"collinear"};
  planar.options = fc::CampaignOptions{};
  CHECK_THROWS_WITH(fc::run_campaign(planar, CampaignFiles::in(tmp.sub("whole"))),
                    Catch::Contains("dimension 2 != n"));
}

TEST_CASE("N campaign: every shrunk finding still disagrees with hull-exact and is smaller than its origin",
          "[n][fuzz][shrink]") {
  fc::test::TempDir tmp("campaign_n");
  CampaignConfig c = double_campaign_n();
  c.reference = "hull-exact";
  c.families = {"n-scaled"};
  c.options.max_contacts = 12;
  c.n = 40;
  c.shrink_budget = 40;
  INFO("seed " << c.seed);
  const fc::CampaignRun run = fc::run_campaign(c, files_n(tmp.sub("s")));
  REQUIRE(run.state.total().shrunk > 0);
  const std::vector<fc::FindingLine> found = fc::read_findings(tmp.sub("s/disagreements.grasps"), is_n_line);
  const std::vector<fc::FindingLine> shrunk = fc::read_findings(tmp.sub("s/shrunk.grasps"), is_n_line);
  REQUIRE(shrunk.size() == run.state.total().shrunk);
  for (const fc::FindingLine& s : shrunk) {
    INFO(s.text);
    const fc::FindingLine* origin = nullptr;
    for (const fc::FindingLine& f : found)
      if (f.tag.family == s.tag.family && f.tag.index == s.tag.index) origin = &f;
    REQUIRE(origin);
    const fc::NGrasp small = n_of(s.text), big = n_of(origin->text);
    const fc::Verdict exact = run_n("hull-exact", kExact, small);
    CHECK(exact == fc::verdict(*small.expected));
    CHECK(run_n("ns-n", kDouble, small) != exact);
    CHECK(run_n("ns-n", kDouble, small) == s.tag.got);
    CHECK(small.contacts.size() <= big.contacts.size());
    CHECK(fc::n_grasp_size_bits(small) < fc::n_grasp_size_bits(big));
    CHECK(s.tag.extra == "bits=" + std::to_string(fc::n_grasp_size_bits(big)) + "->" +
                             std::to_string(fc::n_grasp_size_bits(small)));
  }
}

TEST_CASE("N shrink: drops contacts down to what the predicate needs, never to none", "[n][fuzz][shrink]") {
  fc::NGrasp g;
  for (int i = 0; i < 40; ++i)
    g.contacts.push_back(fc::test::contact(mpq_class(1000 + i, 7), mpq_class(-3 * i, 11), mpq_class(5, 3),
                                           mpq_class(i + 1, 13), mpq_class(1, 3)));
  // "Disagrees" iff it keeps at least two contacts: the shrinker must get there.
  const auto still = [](const fc::NGrasp& c) { return c.contacts.size() >= 2; };
  const fc::ShrinkResultN r = fc::shrink_n_grasp(g, still, 400);
  CHECK(r.simplified);
  CHECK(r.grasp.contacts.size() == 2);
  CHECK(r.evaluations <= 400);
  CHECK(fc::n_grasp_size_bits(r.grasp) < fc::n_grasp_size_bits(g));
  // Nothing to drop when every contact is needed.
  const auto all = [&](const fc::NGrasp& c) { return c.contacts.size() == g.contacts.size(); };
  CHECK(fc::shrink_n_grasp(g, all, 50).grasp.contacts.size() == g.contacts.size());
}

TEST_CASE("N campaigns leave the planar and spatial checkpoints as they were", "[n][fuzz][campaign]") {
  CampaignConfig planar;
  planar.kernel = "ns";
  planar.precision = kDouble;
  planar.families = {"collinear"};
  planar.n = 10;
  const std::string planar_text = fc::format_state(fc::CampaignState::start(planar));
  CHECK(planar_text ==
        "fcstudy fuzz state v1\nkernel ns\nprecision double\nreference hull-exact\nzc_epsilon "
        "9.9999999999999995e-07\nseed 1\nn 10\nshard 0/1\nshrink_budget 400\nfamilies collinear\nfamily collinear "
        "cursor 0 tested 0 disagreements 0 false_force_closure 0 missed_force_closure 0 undecided 0 input_rounding 0 "
        "exact_force_closure 0 shrunk 0 filter_evaluations 0 filter_fallbacks 0\nseconds 0\nend\n");
  CampaignConfig spatial = planar;
  spatial.dimension = Dimension::Spatial;
  spatial.families = {"tangent/circular"};
  const std::string spatial_text = fc::format_state(fc::CampaignState::start(spatial));
  CHECK(spatial_text.find("fcstudy fuzz state v1\ndimension 3\nkernel ns\n") == 0);
  CHECK(spatial_text.find("\nfacets 16\nseed 1\n") != std::string::npos);
  CHECK(spatial_text.find("contacts") == std::string::npos);
  CHECK(fc::format_state(fc::parse_state(planar_text, "p")) == planar_text);
  CHECK(fc::format_state(fc::parse_state(spatial_text, "s")) == spatial_text);
  // A bad range in an N checkpoint is refused, naming the line.
  CampaignConfig n = planar;
  n.dimension = Dimension::Contacts;
  n.kernel = "ns-n";
  n.families = {"n-line"};
  std::string text = fc::format_state(fc::CampaignState::start(n));
  REQUIRE(text.find("\ncontacts 3,64\n") != std::string::npos);
  text.replace(text.find("contacts 3,64"), 13, "contacts 9,4");
  CHECK_THROWS_WITH(fc::parse_state(text, "cp"), Catch::Contains("cp:7: bad contacts '9,4'"));
}
