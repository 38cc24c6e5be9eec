// The committed regression corpus (corpus/regression/*.grasps): every grasp
// a campaign or a harness found and kept, with its exact verdict, through
// every build that claims exact verdicts. Each file names the build that got
// it wrong; how many of its grasps that build still gets wrong is printed,
// not asserted (a double build may legitimately change its rounding).
#include <algorithm>
#include <filesystem>

#include "corpus/grasps_io.hpp"
#include "kernels/registry.hpp"
#include "test_support.hpp"

TEST_CASE("every regression grasp gets its exact verdict from every exact-capable build", "[regression]") {
  using Kind = fc::PrecisionChoice::Kind;
  // The builds that must be right on every input: the exact and filtered
  // builds of the kernels whose exact arithmetic is the exact verdict
  // (LLC and GJK are not: their methods err in exact arithmetic too, see
  // `fcstudy kernels`), the interval builds wherever they decide, and the
  // reference itself.
  struct Build {
    const char* kernel;
    Kind precision;
  };
  const Build builds[] = {{"hull-exact", Kind::Exact}, {"ns", Kind::Exact},        {"ns", Kind::Filtered},
                          {"ns", Kind::Interval},      {"ns-hom", Kind::Exact},    {"ns-hom", Kind::Filtered},
                          {"ns-hom", Kind::Interval},  {"bm", Kind::Exact},        {"bm", Kind::Filtered},
                          {"bm", Kind::Interval}};
  const std::vector<std::string> files = fc::test::regression_files(".grasps");
  REQUIRE(files.size() >= 10);
  std::size_t grasps = 0;
  for (const std::string& file : files) {
    const fc::ReadResult r = fc::read_grasps_file(file);
    INFO(file);
    REQUIRE(r.ok());
    // The build the file is named after ("ns-hom-double.grasps"), if it is one.
    const std::string stem = std::filesystem::path(file).stem().string();
    const std::size_t dash = stem.rfind('-');
    std::optional<fc::Classifier> named;
    std::string why;
    if (dash != std::string::npos && fc::find_kernel(stem.substr(0, dash)))
      if (const auto p = fc::parse_precision(stem.substr(dash + 1), &why)) named.emplace(stem.substr(0, dash), *p);
    std::size_t still_wrong = 0;
    for (const fc::GraspLine& l : r.grasps) {
      REQUIRE(l.grasp.expected);
      ++grasps;
      for (const Build& b : builds) {
        fc::Classifier c(b.kernel, fc::PrecisionChoice{b.precision});
        const fc::Verdict v = c.classify(l.grasp);
        INFO("line " << l.line_number << ", " << b.kernel << " " << c.precision().name());
        if (b.precision == Kind::Interval && v == fc::Verdict::Undecided) continue;
        CHECK(v == fc::verdict(*l.grasp.expected));
      }
      if (named) still_wrong += named->classify(l.grasp) != fc::verdict(*l.grasp.expected);
    }
    if (named)
      WARN(stem << ": the build still disagrees on " << still_wrong << " of " << r.grasps.size() << " grasps");
  }
  CHECK(grasps >= 150);
}
