// Exact ns against the independent exact reference hull_exact3d on the
// circular form of every 3D corpus family (1,000 grasps each, 9,000 in all),
// and every other build of ns and ns-hom against exact ns: see
// tests/test_3d_differential_support.hpp for what is asserted. One TEST_CASE
// a family, so that CTest runs them in parallel.
#include <catch2/catch.hpp>

#include <cstdint>

#include "test_3d_differential_support.hpp"
#include "test_support.hpp"

namespace {

constexpr std::uint64_t kGrasps = 1000;
// The reference leaves `?` only where its rational pyramid sandwich (up to
// 128 edges) cannot close: grasps on, or within the last pyramid's gap of,
// the force-closure boundary with a curved cone where it matters. Generic,
// collinear, tangent, empty and antipodal grasps are (nearly) never there;
// box and axis-in-plane build boundary grasps on purpose, and near and
// scaled start from them: measured 0.1-1.1% of those (seeds 0x3dd1ff, 1,
// 777), so 5% is a bound with room, not a tuned figure.
constexpr double kFewUndecided = 0.05;

void run(const char* family, double max_undecided = kFewUndecided) {
  fc::test3::check_differential(std::string(family) + "/circular", fc::test::seed(0x3dd1ff), kGrasps,
                                max_undecided);
}

}  // namespace

TEST_CASE("3d differential: generic/circular, exact ns vs hull-exact and every build", "[3d][differential]") {
  run("generic");
}

TEST_CASE("3d differential: collinear/circular, exact ns vs hull-exact and every build", "[3d][differential]") {
  run("collinear");
}

TEST_CASE("3d differential: tangent/circular, exact ns vs hull-exact and every build", "[3d][differential]") {
  run("tangent");
}

TEST_CASE("3d differential: empty/circular, exact ns vs hull-exact and every build", "[3d][differential]") {
  run("empty");
}

TEST_CASE("3d differential: axis-in-plane/circular, exact ns vs hull-exact and every build", "[3d][differential]") {
  run("axis-in-plane");
}

TEST_CASE("3d differential: box/circular, exact ns vs hull-exact and every build", "[3d][differential]") {
  run("box");
}

TEST_CASE("3d differential: antipodal/circular, exact ns vs hull-exact and every build", "[3d][differential]") {
  run("antipodal");
}

TEST_CASE("3d differential: near/circular, exact ns vs hull-exact and every build", "[3d][differential]") {
  run("near");
}

TEST_CASE("3d differential: scaled/circular, exact ns vs hull-exact and every build", "[3d][differential]") {
  run("scaled");
}

