// The committed N-contact regression corpus (corpus/regression/n/*.grasps):
// grasps a campaign found, with the exact verdict of an independent build
// (hull-exact, CGAL's exact hull) as their last token, through every
// N-contact build that claims exact verdicts; the interval build may answer
// `?` but never the other verdict.
#include <algorithm>
#include <filesystem>

#include "corpus/grasps_io.hpp"
#include "corpus/n/n_families.hpp"
#include "corpus/n/n_grasp.hpp"
#include "kernels/n/registry_n.hpp"
#include "test_support.hpp"

namespace {

std::vector<std::string> n_regression_files() {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(std::string(FC_REGRESSION_DIR) + "/n"))
    if (e.path().extension() == ".grasps") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

TEST_CASE("every N-contact regression grasp gets its exact verdict from every certified N-contact build", "[n][regression]") {
  using Kind = fc::PrecisionChoice::Kind;
  const std::vector<std::string> files = n_regression_files();
  REQUIRE(!files.empty());
  struct Build {
    const char* kernel;
    fc::PrecisionChoice precision;
  };
  const Build builds[] = {{"hull-exact", {Kind::Exact}},
                          {"ns-n", {Kind::Exact}},
                          {"ns-n", {Kind::Filtered}},
                          {"ns-n", {Kind::Interval}}};
  std::size_t grasps = 0;
  for (const std::string& file : files) {
    INFO(file);
    const fc::ReadResult r = fc::read_grasps_file(file);
    REQUIRE(r.ok());
    for (const fc::GraspLine& l : r.grasps) {
      INFO("line " << l.line_number);
      REQUIRE(l.grasp.many);
      REQUIRE(l.grasp.many->expected.has_value());
      const fc::Verdict want = fc::verdict(*l.grasp.many->expected);
      ++grasps;
      for (const Build& b : builds) {
        INFO(b.kernel << " " << b.precision.name());
        fc::ClassifyStats stats;
        const fc::Verdict got = fc::bind_n_kernel(b.kernel, b.precision)(*l.grasp.many, stats);
        if (b.precision.kind == Kind::Interval)
          CHECK((got == want || got == fc::Verdict::Undecided));
        else
          CHECK(got == want);
      }
    }
  }
  CHECK(grasps >= 2);
}

// Where the calipers bug showed: scaled grasps, whose products overflow and
// underflow in double, so that the interval build is often in doubt.
TEST_CASE("interval ns-n never contradicts the exact reference on scaled grasps", "[n][regression]") {
  const std::uint64_t seed = fc::test::seed(1);
  INFO("seed " << seed);
  const fc::NRunner interval = fc::bind_n_kernel("ns-n", {fc::PrecisionChoice::Kind::Interval});
  const fc::NRunner reference = fc::bind_n_kernel("hull-exact", {fc::PrecisionChoice::Kind::Exact});
  std::size_t decided = 0;
  for (std::uint64_t i = 0; i < 600; ++i) {
    const fc::NGrasp g = fc::n_family_grasp(fc::NFamily::Scaled, seed, i, 3, 16);
    fc::ClassifyStats stats;
    const fc::Verdict got = interval(g, stats);
    if (got == fc::Verdict::Undecided) continue;
    ++decided;
    INFO("grasp " << i);
    CHECK(got == reference(g, stats));
  }
  CHECK(decided > 0);
}
