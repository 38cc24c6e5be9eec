// append_grasp_line (the writer of float64 arrays) against write_grasp_line
// on the exact grasp of the same doubles (mpq_set_d, the GMP route): byte for
// byte the same line, on hand-picked doubles whose text is derived by hand and
// on seeded random bit patterns (every exponent: subnormals, integers beyond
// 2^63, the largest double), and the line reads back to the same values.
#include <catch2/catch.hpp>

#include <cfloat>
#include <cmath>
#include <cstring>
#include <random>
#include <sstream>

#include "corpus/grasps_io.hpp"
#include "test_support.hpp"

namespace {

fc::Grasp exact_grasp(const fc::DoubleContacts& k) {
  fc::Grasp g;
  for (int c = 0; c < 3; ++c) {
    mpq_class v[5];
    for (int j = 0; j < 5; ++j) mpq_set_d(v[j].get_mpq_t(), k[c][j]);
    g.contacts[c] = fc::Contact::with_normal(v[0], v[1], v[2], v[3], v[4]);
  }
  return g;
}

std::string old_line(const fc::DoubleContacts& k, std::optional<bool> expected) {
  fc::Grasp g = exact_grasp(k);
  g.expected = expected;
  std::ostringstream out;
  fc::write_grasp_line(out, g);
  return out.str();
}

std::string new_line(const fc::DoubleContacts& k, std::optional<bool> expected) {
  std::string out = "prefix ";  // appends, never overwrites
  fc::append_grasp_line(out, k, expected);
  REQUIRE(out.rfind("prefix ", 0) == 0);
  return out.substr(7);
}

double from_bits(std::uint64_t b) {
  double d;
  std::memcpy(&d, &b, sizeof d);
  return d;
}

}  // namespace

TEST_CASE("append_grasp_line: hand-derived texts", "[grasps_io]") {
  // 0.5 = 0x1p-1; 0.1 = 0x1.999999999999ap-4; 100 is an integer; -0.0 is 0;
  // 2^-1074 the least subnormal; 3 * 2^-1074 = 1.1b * 2^-1073 = 0x1.8p-1073.
  const double tiny = from_bits(1), three_tiny = from_bits(3);
  const fc::DoubleContacts k{{{0.5, 0.1, 100, -0.0, 0.25},
                              {tiny, three_tiny, -1.5, 1, 0.25},
                              {0x1p70, -3.0, 1, 0x1.0000000000001p0, 0.25}}};
  CHECK(new_line(k, std::nullopt) ==
        "0x1p-1 0x1.999999999999ap-4 100 0  0x1p-1074 0x1.8p-1073 -0x1.8p+0 1  1180591620717411303424 -3 1 "
        "0x1.0000000000001p+0  0x1p-2\n");
  fc::DoubleContacts mus = k;
  mus[2][4] = DBL_MAX;
  CHECK(new_line(mus, true).rfind("mus  0x1p-1 ", 0) == 0);
  CHECK(new_line(mus, false) == old_line(mus, false));
  CHECK(new_line(k, true) == old_line(k, true));
}

TEST_CASE("append_grasp_line: random doubles, byte-identical to the exact writer and read back", "[grasps_io]") {
  const std::uint64_t seed = fc::test::seed(20261216);
  INFO("seed " << seed << " (FC_TEST_SEED reruns it)");
  std::mt19937_64 rng(seed);
  auto any_double = [&] {
    switch (rng() % 4) {
      case 0: {  // any finite bit pattern (subnormals, huge integers)
        double d;
        do d = from_bits(rng()); while (!std::isfinite(d));
        return d;
      }
      case 1: return static_cast<double>(static_cast<std::int64_t>(rng()) >> (rng() % 64));  // integers
      case 2: return std::ldexp(static_cast<double>(rng() >> 11), -static_cast<int>(rng() % 80));  // short fractions
      default: return std::uniform_real_distribution<double>(-200, 200)(rng);
    }
  };
  for (int t = 0; t < 20000; ++t) {
    fc::DoubleContacts k;
    const bool shared = rng() % 2;
    for (int c = 0; c < 3; ++c)
      for (int j = 0; j < 5; ++j) k[c][j] = any_double();
    if (shared) k[1][4] = k[2][4] = k[0][4];
    const std::optional<bool> expected = rng() % 3 == 0 ? std::nullopt : std::optional<bool>(rng() % 2 == 1);
    const std::string line = new_line(k, expected);
    REQUIRE(line == old_line(k, expected));
    // Read back (mu or normals the reader refuses are still written: only
    // lines it accepts are compared number for number).
    if (std::optional<fc::Grasp> g = fc::parse_grasp_line(line.substr(0, line.size() - 1))) {
      const fc::Grasp want = exact_grasp(k);
      for (int c = 0; c < 3; ++c) {
        CHECK(g->contacts[c].x == want.contacts[c].x);
        CHECK(g->contacts[c].y == want.contacts[c].y);
        CHECK(g->contacts[c].nx == want.contacts[c].nx);
        CHECK(g->contacts[c].ny == want.contacts[c].ny);
        CHECK(g->contacts[c].mu == want.contacts[c].mu);
      }
      CHECK(g->expected == expected);
    }
  }
}
