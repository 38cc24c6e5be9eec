// The committed 3D regression corpus (corpus/regression/*.grasps3): every
// spatial grasp a campaign or a harness found and kept, with its exact
// verdict, through every 3D build that claims exact verdicts, the reference
// included. Each file names the build that got it wrong.
#include <algorithm>
#include <filesystem>

#include "corpus/3d/grasps3_io.hpp"
#include "corpus/rational_text.hpp"
#include "kernels/3d/hull_exact3d.hpp"
#include "kernels/3d/positive_span6.hpp"
#include "kernels/3d/registry3.hpp"
#include "test_support.hpp"

TEST_CASE("every 3D regression grasp gets its exact verdict from every exact-capable 3D build", "[3d][regression]") {
  using Kind = fc::PrecisionChoice::Kind;
  struct Build {
    const char* kernel;
    Kind precision;
  };
  const Build builds[] = {{"hull-exact", Kind::Exact}, {"ns", Kind::Exact},       {"ns", Kind::Filtered},
                          {"ns", Kind::Interval},      {"ns-hom", Kind::Exact},   {"ns-hom", Kind::Filtered},
                          {"ns-hom", Kind::Interval}};
  const std::vector<std::string> files = fc::test::regression_files(".grasps3");
  REQUIRE(!files.empty());
  for (const std::string& file : files) {
    const fc::ReadResult3 r = fc::read_grasps3_file(file);
    INFO(file);
    REQUIRE(r.ok());
    for (const fc::Grasp3Line& l : r.grasps) {
      REQUIRE(l.grasp.expected);
      for (const Build& b : builds) {
        fc::Classifier3 c(b.kernel, fc::PrecisionChoice{b.precision});
        const fc::Verdict v = c.classify(l.grasp);
        INFO("line " << l.line_number << ", " << b.kernel << " precision " << static_cast<int>(b.precision));
        if (b.precision == Kind::Interval && v == fc::Verdict::Undecided) continue;
        CHECK(v == fc::verdict(*l.grasp.expected));
      }
    }
  }
}

TEST_CASE("the pricing finding is force closure by an explicit strictly positive combination", "[3d][regression]") {
  // The certificate, from an independent rational simplex: weights lambda_i
  // >= 1 with sum lambda_i w_i = 0 over the 15 wrenches (f, p x f) in file
  // order; with rank 6 that is positive spanning of R^6 by definition (the
  // cone is then a subspace of dimension 6).
  const fc::ReadResult3 r = fc::read_grasps3_file(std::string(FC_REGRESSION_DIR) + "/hull-exact-exact.grasps3");
  REQUIRE(r.ok());
  REQUIRE(r.grasps.size() == 1);
  const std::vector<fc::Wrench6Q> w = fc::polyhedral_wrenches6(r.grasps[0].grasp);
  REQUIRE(w.size() == 15);
  const char* lambda_text[15] = {"339839213388/13757323735", "1", "1", "1", "544319995337/13757323735", "1",
                                 "1911998389497/5502929494", "5733243191644/2751464747", "1923004248485/5502929494",
                                 "1", "1", "1", "1", "2", "1"};
  fc::Wrench6Q sum;
  for (std::size_t i = 0; i < 15; ++i) {
    const auto lambda = fc::parse_rational(lambda_text[i]);
    REQUIRE(lambda);
    CHECK(*lambda >= 1);
    for (int k = 0; k < 6; ++k) sum[k] += *lambda * w[i][k];
  }
  for (int k = 0; k < 6; ++k) CHECK(sum[k] == 0);
  CHECK(fc::exact_rank6(w) == 6);
  // And the reference now agrees.
  CHECK(fc::zero_is_strictly_positive_combination(w));
  CHECK(fc::hull_exact3d(r.grasps[0].grasp) == fc::Verdict::ForceClosure);
}
