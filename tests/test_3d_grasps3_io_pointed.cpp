// corpus/3d/pointed_cone: the exact "edges inside an open half-space" test
// the .grasps3 reader applies to polyhedral cones, against an independent
// exact reference (Caratheodory: the origin is in the convex hull of the
// edges iff it is a strictly positive convex combination of at most four
// affinely independent ones), on hand-made cases and on seeded random edge
// sets of small integers, where opposite, coplanar and positively spanning
// subsets are frequent.
#include <catch2/catch.hpp>
#include <gmpxx.h>

#include <array>
#include <ctime>
#include <cstdint>
#include <functional>
#include <optional>
#include <iostream>
#include <random>
#include <vector>

#include "corpus/3d/pointed_cone.hpp"
#include "test_support.hpp"

using fc::Vec3Q;

namespace {

// Whether the square-or-not system A lambda = b (rows: 3 coordinates and
// the sum) has exactly one solution, all of it > 0. Gaussian elimination in
// rationals.
bool unique_positive_solution(std::vector<std::vector<mpq_class>> a) {
  const std::size_t rows = a.size(), cols = a[0].size() - 1;
  std::size_t r = 0;
  std::vector<std::size_t> pivot_col;
  for (std::size_t c = 0; c < cols && r < rows; ++c) {
    std::size_t p = r;
    while (p < rows && sgn(a[p][c]) == 0) ++p;
    if (p == rows) return false;  // a free variable: not unique
    std::swap(a[p], a[r]);
    for (std::size_t i = 0; i < rows; ++i) {
      if (i == r || sgn(a[i][c]) == 0) continue;
      const mpq_class f = a[i][c] / a[r][c];
      for (std::size_t j = c; j <= cols; ++j) a[i][j] -= f * a[r][j];
    }
    pivot_col.push_back(c);
    ++r;
  }
  if (r < cols) return false;
  for (std::size_t i = r; i < rows; ++i)
    if (sgn(a[i][cols]) != 0) return false;  // inconsistent
  for (std::size_t i = 0; i < r; ++i)
    if (sgn(mpq_class(a[i][cols] / a[i][pivot_col[i]])) <= 0) return false;
  return true;
}

bool origin_in_hull_reference(const std::vector<Vec3Q>& e) {
  const std::size_t k = e.size();
  std::vector<std::size_t> pick;
  // Every subset of size 1 to 4, by recursion on the next index.
  std::function<bool(std::size_t)> rec = [&](std::size_t from) -> bool {
    if (!pick.empty()) {
      std::vector<std::vector<mpq_class>> a(4, std::vector<mpq_class>(pick.size() + 1));
      for (std::size_t j = 0; j < pick.size(); ++j) {
        for (int i = 0; i < 3; ++i) a[i][j] = e[pick[j]][i];
        a[3][j] = 1;
      }
      a[3][pick.size()] = 1;
      if (unique_positive_solution(a)) return true;
    }
    if (pick.size() == 4) return false;
    for (std::size_t i = from; i < k; ++i) {
      pick.push_back(i);
      if (rec(i + 1)) return true;
      pick.pop_back();
    }
    return false;
  };
  return rec(0);
}

Vec3Q v(long x, long y, long z) { return {mpq_class(x), mpq_class(y), mpq_class(z)}; }

void check_certificate(const std::vector<Vec3Q>& e, const Vec3Q& d) {
  for (const Vec3Q& x : e) REQUIRE(sgn(mpq_class(d[0] * x[0] + d[1] * x[1] + d[2] * x[2])) > 0);
}

}  // namespace

TEST_CASE("hand-made edge sets: pointed or not, exactly", "[3d][grasps3_io][pointed]") {
  const std::vector<std::vector<Vec3Q>> pointed = {
      {v(0, 0, 1)},
      {v(1, 0, 0), v(0, 1, 0)},                        // a quarter plane
      {v(1, 0, 0), v(-1, 1, 0), v(-1, -1, 1)},         // wide, yet pointed
      {v(1, 0, 1), v(-1, 0, 1), v(0, 1, 1), v(0, -1, 1)},
      {v(1, 0, 0), v(2, 0, 0)},                        // repeated direction
      {v(1, 0, 0), v(-1, 1, 0), v(-1, -1, 1), v(1, 0, 0)},
      {v(3, 0, 1), v(-3, 0, 1)},                       // a plane's wedge through z
  };
  for (std::size_t i = 0; i < pointed.size(); ++i) {
    INFO(i);
    const auto d = fc::open_halfspace_direction(pointed[i]);
    REQUIRE(d);
    check_certificate(pointed[i], *d);
    CHECK_FALSE(origin_in_hull_reference(pointed[i]));
  }
  const std::vector<std::vector<Vec3Q>> not_pointed = {
      {v(0, 0, 0)},
      {v(1, 2, 3), v(0, 0, 0)},
      {v(1, 2, 3), v(-2, -4, -6)},                      // opposite
      {v(1, 0, 0), v(-1, 1, 0), v(-1, -1, 0)},          // positively spanning a plane
      {v(1, 0, 0), v(-1, 1, 0), v(0, 0, 1), v(-1, -1, 0)},  // (1,0,0) + ((-1,1,0) + (-1,-1,0))/2 = 0
      {v(1, 0, 0), v(0, 1, 0), v(0, 0, 1), v(-1, -1, -1)},  // around the origin
      {v(1, 0, 0), v(0, 1, 0), v(0, 0, 1), v(-1, -1, 0), v(5, 5, 5)},  // (1,0,0) + (0,1,0) + (-1,-1,0) = 0
      {v(1, 0, 0), v(0, 1, 0), v(-1, 0, 0)},            // a half-plane: not open
  };
  for (std::size_t i = 0; i < not_pointed.size(); ++i) {
    INFO(i);
    CHECK_FALSE(fc::open_halfspace_direction(not_pointed[i]));
    CHECK(origin_in_hull_reference(not_pointed[i]));
  }
}

TEST_CASE("random small-integer edge sets agree with the Caratheodory reference", "[3d][grasps3_io][pointed]") {
  const std::uint64_t seed = fc::test::seed(20240601);
  std::cout << "pointed-cone test seed " << seed << " (FC_TEST_SEED overrides)\n";
  std::mt19937_64 rng(seed);
  int yes = 0, no = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const int k = 1 + static_cast<int>(rng() % 7);
    const long range = trial % 2 ? 1 : 3;  // coordinates in [-range, range]
    std::vector<Vec3Q> e;
    for (int i = 0; i < k; ++i) {
      Vec3Q x;
      // Most sets in a half-space z >= 0 (or nearly), so both answers occur.
      for (int c = 0; c < 3; ++c) x[c] = static_cast<long>(rng() % (2 * range + 1)) - range;
      if (trial % 3 == 0 && sgn(x[2]) < 0) x[2] = -x[2];
      // A rational scale: directions, not lengths, decide.
      x[0] /= static_cast<long>(1 + rng() % 5);
      e.push_back(x);
    }
    INFO("trial " << trial);
    const bool reference = !origin_in_hull_reference(e);
    const auto d = fc::open_halfspace_direction(e);
    REQUIRE(d.has_value() == reference);
    if (d) {
      check_certificate(e, *d);
      ++yes;
    } else {
      ++no;
    }
  }
  // Both answers must be exercised for the agreement to mean anything.
  CHECK(yes > 300);
  CHECK(no > 300);
}

TEST_CASE("64 edges: decided quickly, both ways", "[3d][grasps3_io][pointed]") {
  // 64 edges on the upper half of a cone around z, one of them moved onto
  // the plane z = 0 and its opposite added: first pointed (barely: edges
  // down to z = 1/1000), then not.
  std::vector<Vec3Q> e;
  for (int i = 0; i < 64; ++i) {
    // Rational points of the unit circle (Pythagorean parametrisation).
    const mpq_class t(i - 32, 7);
    const mpq_class den = 1 + t * t;
    e.push_back({(1 - t * t) / den, 2 * t / den, mpq_class(1 + i % 5, 1000)});
  }
  const auto t0 = std::clock();
  std::optional<Vec3Q> d;
  for (int rep = 0; rep < 20; ++rep) d = fc::open_halfspace_direction(e);
  const auto t1 = std::clock();
  REQUIRE(d);
  check_certificate(e, *d);
  e[63] = {-e[10][0], -e[10][1], mpq_class(0)};
  e[62] = {e[10][0], e[10][1], mpq_class(0)};
  for (int rep = 0; rep < 20; ++rep) d = fc::open_halfspace_direction(e);
  const auto t2 = std::clock();
  CHECK_FALSE(d);
  std::cout << "open_halfspace_direction, 64 edges: "
            << 1e6 * static_cast<double>(t1 - t0) / CLOCKS_PER_SEC / 20 << " us pointed, "
            << 1e6 * static_cast<double>(t2 - t1) / CLOCKS_PER_SEC / 20 << " us not pointed (CPU time)\n";
}
