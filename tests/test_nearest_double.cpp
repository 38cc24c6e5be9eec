// nearest_double: how every corpus number enters a double build. Expected
// values come from IEEE arithmetic on exactly representable operands or from
// the definition (no double is nearer), never from the code under test.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "corpus/dyadic.hpp"
#include "predicates/number_types.hpp"
#include "test_support.hpp"

using fc::nearest_double;
using fc::Rational;

namespace {
// |d - q| <= |n - q| for both neighbours n of d: d is a nearest double.
bool is_nearest(double d, const Rational& q) {
  const Rational err = abs(Rational(d) - q);
  for (double n : {std::nextafter(d, -INFINITY), std::nextafter(d, INFINITY)})
    if (std::isfinite(n) && abs(Rational(n) - q) < err) return false;
  return true;
}
}  // namespace

TEST_CASE("nearest_double rounds to nearest, ties to even", "[nearest_double]") {
  CHECK(nearest_double(Rational(1, 10)) == 0.1);
  CHECK(nearest_double(Rational(1120, 6351)) == 1120.0 / 6351.0);
  CHECK(nearest_double(Rational(-3, 4)) == -0.75);
  CHECK(nearest_double(1 + fc::power_of_two(-53)) == 1.0);                       // tie, to even
  CHECK(nearest_double(1 + 3 * fc::power_of_two(-53)) == 1.0 + 0x1p-51);         // tie, to even (up)
  CHECK(nearest_double(1 + fc::power_of_two(-53) + fc::power_of_two(-200)) == 1.0 + 0x1p-52);  // just above the tie
}

TEST_CASE("nearest_double rounds subnormals once and overflows to infinity", "[nearest_double]") {
  const double tiny = std::numeric_limits<double>::denorm_min();
  CHECK(nearest_double(fc::power_of_two(-1074)) == tiny);
  CHECK(nearest_double(fc::power_of_two(-1075)) == 0.0);                   // tie between 0 and tiny: even is 0
  CHECK(nearest_double(fc::power_of_two(-1075) + fc::power_of_two(-1200)) == tiny);
  CHECK(nearest_double(3 * fc::power_of_two(-1076)) == tiny);
  CHECK(nearest_double(3 * fc::power_of_two(-1075)) == 2 * tiny);          // tie between 1 and 2 ulps: even
  CHECK(nearest_double(fc::power_of_two(1024)) == INFINITY);
  CHECK(nearest_double(fc::power_of_two(1024) - fc::power_of_two(970)) == INFINITY);   // tie with DBL_MAX: to even
  // Above that tie it overflows too; below it, DBL_MAX = 2^1024 - 2^971.
  CHECK(nearest_double(fc::power_of_two(1024) - fc::power_of_two(969)) == INFINITY);
  CHECK(nearest_double(fc::power_of_two(1024) - fc::power_of_two(970) - fc::power_of_two(900)) == std::numeric_limits<double>::max());
  CHECK(nearest_double(-fc::power_of_two(1100)) == -INFINITY);
}

TEST_CASE("nearest_double is a nearest double on random rationals", "[nearest_double]") {
  const auto seed = fc::test::seed(20261212);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  std::mt19937_64 rng(seed);
  for (int i = 0; i < 20000; ++i) {
    mpz_class num = static_cast<long>(rng() >> 1), den = static_cast<unsigned long>(rng() | 1);
    num *= mpz_class(static_cast<unsigned long>(rng() >> (i % 64)));  // numerators wider than 53 bits
    Rational q(num, den);
    q.canonicalize();
    const int shift = static_cast<int>(rng() % 2300) - 1150;  // across the whole double range
    q *= fc::power_of_two(shift);
    const double d = nearest_double(q);
    if (std::isinf(d)) continue;
    INFO("q = " << q);
    REQUIRE(is_nearest(d, q));
  }
}
