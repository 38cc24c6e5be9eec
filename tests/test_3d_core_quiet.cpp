// Regression: the exact 3D build must do no I/O. CORE::Expr's double filter
// appends "possible zero divisor!" to a file `Core_Diagnostics` in the
// working directory whenever a divisor's estimate underflows (and exits the
// process if it cannot open it). The grasps below made the exact `ns` write
// it (found by the 3D verdict fuzzer and the differential tests) before its
// planar stage under CORE became division-free.
#include <filesystem>
#include <string>

#include "corpus/3d/grasps3_io.hpp"
#include "kernels/3d/evaluate3.hpp"
#include "kernels/3d/hull_exact3d.hpp"
#include "kernels/3d/ns3.hpp"
#include "test_support.hpp"

namespace {

fc::Grasp3 line3(const char* text) {
  std::string why;
  const auto g = fc::parse_grasp3_line(text, &why);
  INFO(why);
  REQUIRE(g.has_value());
  return *g;
}

}  // namespace

TEST_CASE("exact 3D ns writes no CORE diagnostics file on underflowing divisors", "[3d][core]") {
  namespace fs = std::filesystem;
  const fs::path here = fs::current_path();
  const fc::test::TempDir dir("core_quiet");
  const fs::path scratch = dir.path;
  fs::current_path(scratch);
  const char* lines[] = {
      // mu^2 underflows double (the fuzzer's reproducers): not force closure, all normals +z
      "0 0 1 0 0 1  0 0 0 0 0 1  0 1 0 0 0 1  1e-165",
      "0 0 1e98 0 0 1  0 0 0 0 0 1  0 1 0 0 0 1  1e-60",
      // near/circular index 88 and scaled/circular index 876 of the differential tests
      "5 -4 -2 0 0 1  0x1.4000000000001p+2 -2 -1 0 -2 0  6 -3 5 0 0 -2  0x1p-1",
      "-0x1.cp-229 -0x1.2p-228 -0x1p-228 0x1.8p-182 0x1p-183 -0x1.8p-181  0x1p-231 0x1.cp-229 -0x1p-1305 "
      "0x1.8p-182 0x1p-183 -0x1.8p-181  -0x1.2p-228 -0x1.ap-228 -0x1.4p-228 0x1.8p-182 0x1p-183 -0x1.8p-181  0x1p-1",
  };
  for (const char* text : lines) {
    INFO(text);
    const fc::Grasp3 g = line3(text);
    const fc::Verdict ns = fc::evaluate3<fc::precision::Exact>(fc::Ns3Kernel{}, g);
    const fc::Verdict hom = fc::evaluate3<fc::precision::Exact>(fc::Ns3HomogeneousKernel{}, g);
    CHECK(ns == hom);
    const fc::Verdict ref = fc::hull_exact3d(g);
    if (ref != fc::Verdict::Undecided) CHECK(ns == ref);
  }
  const bool wrote = fs::exists(scratch / "Core_Diagnostics");
  fs::current_path(here);
  CHECK_FALSE(wrote);
}
