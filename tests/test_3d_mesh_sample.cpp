// sample_contacts: area weights equal to hand-derived integers, every
// contact on its face with the exact inward normal, the same contacts for
// the same seed (and the engine whose output the standard fixes), and face
// frequencies that follow the areas.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <random>

#include "corpus/3d/closed_mesh3.hpp"
#include "corpus/rational_text.hpp"
#include "corpus/3d/surface_sampler3.hpp"
#include "test_support.hpp"

using fc::test::q;

namespace {

fc::Vec3Q v3(const char* x, const char* y, const char* z) { return {q(x), q(y), q(z)}; }

// The box [0, a] x [0, b] x [0, c] as twelve outward triangles.
fc::TriangleMesh3 box(const char* a, const char* b, const char* c) {
  fc::PolygonSoup3 s;
  for (int i = 0; i < 8; ++i) s.points.push_back(v3(i & 1 ? a : "0", i & 2 ? b : "0", i & 4 ? c : "0"));
  s.polygons = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  return fc::closed_mesh("box", s);
}

mpq_class dot(const fc::Vec3Q& a, const fc::Vec3Q& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

}  // namespace

TEST_CASE("mesh sampling: std::mt19937_64 is the engine the standard specifies", "[3d][mesh]") {
  // [rand.predef]: the 10000th output of a default-constructed mt19937_64.
  std::mt19937_64 e;
  e.discard(9999);
  CHECK(e() == 9981545732273789042ull);
}

TEST_CASE("mesh sampling: area weights are the hand-derived integers", "[3d][mesh]") {
  // Right triangles with legs (1,1), (2,2), (1,2), (1,3), (1,1) at 45 deg:
  // |cross| = 1, 4, 2, 3, sqrt(2); the largest, 4, weighs 2^40.
  fc::TriangleMesh3 m;
  m.vertices = {v3("0", "0", "0"), v3("1", "0", "0"), v3("0", "1", "0"), v3("2", "0", "0"),
                v3("0", "2", "0"), v3("0", "3", "0"), v3("0", "0", "1"), v3("1", "1", "0")};
  m.triangles = {{0, 1, 2}, {0, 3, 4}, {0, 1, 4}, {0, 1, 5}, {0, 7, 6}};
  const auto w = fc::area_weights(m);
  REQUIRE(w.size() == 5);
  CHECK(w[0] == (1ull << 38));
  CHECK(w[1] == (1ull << 40));
  CHECK(w[2] == (1ull << 39));
  CHECK(w[3] == 3 * (1ull << 38));
  // floor(2^38 sqrt 2): the integer whose square is at most 2^77 < (w+1)^2.
  const mpz_class w4 = mpz_class(std::to_string(w[4]));
  CHECK(w4 * w4 <= mpz_class(1) << 77);
  CHECK((w4 + 1) * (w4 + 1) > mpz_class(1) << 77);
}

TEST_CASE("mesh sampling: contacts lie on their face, normals exact and inward", "[3d][mesh]") {
  const std::uint64_t seed = fc::test::seed(20240611);
  INFO("seed " << seed);
  const fc::TriangleMesh3 m = box("1/10", "3", "7/3");
  const fc::Vec3Q centre = v3("1/20", "3/2", "7/6");
  const auto contacts = fc::sample_contacts(m, 500, seed);
  REQUIRE(contacts.size() == 500);
  for (const fc::SurfaceContact3& c : contacts) {
    const auto& t = m.triangles[c.face];
    const fc::Vec3Q &a = m.vertices[t[0]], &b = m.vertices[t[1]], &d = m.vertices[t[2]];
    // On the face's plane: (p - a) . n = 0 with n normal to the face.
    const fc::Vec3Q pa = {c.p[0] - a[0], c.p[1] - a[1], c.p[2] - a[2]};
    CHECK(dot(pa, c.n) == 0);
    // The normal is perpendicular to two edges, and points into the box.
    CHECK(dot({b[0] - a[0], b[1] - a[1], b[2] - a[2]}, c.n) == 0);
    CHECK(dot({d[0] - a[0], d[1] - a[1], d[2] - a[2]}, c.n) == 0);
    CHECK(dot({centre[0] - c.p[0], centre[1] - c.p[1], centre[2] - c.p[2]}, c.n) > 0);
    // Inside the box's closure (on its surface).
    CHECK((c.p[0] >= 0 && c.p[0] <= q("1/10") && c.p[1] >= 0 && c.p[1] <= 3 && c.p[2] >= 0 && c.p[2] <= q("7/3")));
  }
}

TEST_CASE("mesh sampling: same seed same contacts, prefixes, other seeds differ", "[3d][mesh]") {
  const fc::TriangleMesh3 m = box("1", "2", "3");
  const auto a = fc::sample_contacts(m, 40, 7), b = fc::sample_contacts(m, 40, 7), c = fc::sample_contacts(m, 10, 7);
  const auto d = fc::sample_contacts(m, 40, 8);
  bool same = true, prefix = true, differs = false;
  for (std::size_t i = 0; i < 40; ++i) {
    same &= a[i].p == b[i].p && a[i].n == b[i].n && a[i].face == b[i].face;
    if (i < 10) prefix &= a[i].p == c[i].p && a[i].n == c[i].n;
    differs |= a[i].p != d[i].p;
  }
  CHECK(same);
  CHECK(prefix);
  CHECK(differs);
  // A regression value, stored once: a machine where it differs does not
  // sample as every other does (the guarantee the .contacts3 files rest on).
  CHECK(fc::format_rational(a[0].p[0]) + " " + fc::format_rational(a[0].p[1]) + " " +
            fc::format_rational(a[0].p[2]) == "0x1.0b967d3cp-1 2 0x1.b85185dep+0");
}

TEST_CASE("mesh sampling: faces are chosen in proportion to their area", "[3d][mesh]") {
  const std::uint64_t seed = fc::test::seed(5);
  INFO("seed " << seed);
  // Box 1 x 1 x 4: the four long sides have area 4 each, the two ends 1: a
  // contact is on an end with probability 2/18.
  const fc::TriangleMesh3 m = box("1", "1", "4");
  const int n = 20000;
  int ends = 0;
  for (const auto& c : fc::sample_contacts(m, n, seed)) ends += c.n[0] == 0 && c.n[1] == 0;
  const double p = 2.0 / 18.0, sigma = std::sqrt(n * p * (1 - p));
  CHECK(std::abs(ends - n * p) < 5 * sigma);
}
