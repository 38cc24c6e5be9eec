// Exact ns against the independent exact reference hull_exact3d on the
// polyhedral form of every 3D corpus family (2250 grasps each, 20,250 in all),
// and every other build of ns and ns-hom against exact ns: see
// tests/test_3d_differential_support.hpp for what is asserted. One TEST_CASE
// a family, so that CTest runs them in parallel.
#include <catch2/catch.hpp>

#include <cstdint>

#include "test_3d_differential_support.hpp"
#include "test_support.hpp"

namespace {

constexpr std::uint64_t kGrasps = 2250;
// With every cone polyhedral the reference is an exact LP over finitely many
// wrenches (its PolyhedralLp step), which always decides: a `?` here would
// itself be a bug.
constexpr double kNeverUndecided = 0.0;

void run(const char* family, double max_undecided = kNeverUndecided) {
  fc::test3::check_differential(std::string(family) + "/polyhedral", fc::test::seed(0x3dd1ff), kGrasps,
                                max_undecided);
}

}  // namespace

TEST_CASE("3d differential: generic/polyhedral, exact ns vs hull-exact and every build", "[3d][differential]") {
  run("generic");
}

TEST_CASE("3d differential: collinear/polyhedral, exact ns vs hull-exact and every build", "[3d][differential]") {
  run("collinear");
}

TEST_CASE("3d differential: tangent/polyhedral, exact ns vs hull-exact and every build", "[3d][differential]") {
  run("tangent");
}

TEST_CASE("3d differential: empty/polyhedral, exact ns vs hull-exact and every build", "[3d][differential]") {
  run("empty");
}

TEST_CASE("3d differential: axis-in-plane/polyhedral, exact ns vs hull-exact and every build", "[3d][differential]") {
  run("axis-in-plane");
}

TEST_CASE("3d differential: box/polyhedral, exact ns vs hull-exact and every build", "[3d][differential]") {
  run("box");
}

TEST_CASE("3d differential: antipodal/polyhedral, exact ns vs hull-exact and every build", "[3d][differential]") {
  run("antipodal");
}

TEST_CASE("3d differential: near/polyhedral, exact ns vs hull-exact and every build", "[3d][differential]") {
  run("near");
}

TEST_CASE("3d differential: scaled/polyhedral, exact ns vs hull-exact and every build", "[3d][differential]") {
  run("scaled");
}

