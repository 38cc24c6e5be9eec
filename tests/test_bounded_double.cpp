// BoundedDouble must enclose the exact result of the same computation on the
// exact inputs; its sign must be right or refuse. Checked against mpq_class
// evaluation of the same expressions.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "predicates/number_types.hpp"
#include "random_rational.hpp"
#include "test_support.hpp"

using fc::BoundedDouble;
using fc::Rational;

namespace {
bool encloses(const BoundedDouble& b, const Rational& exact) {
  if (!std::isfinite(b.value()) || !std::isfinite(b.radius())) return true;  // no claim made
  return abs(Rational(b.value()) - exact) <= Rational(b.radius());
}
}  // namespace

TEST_CASE("BoundedDouble encloses exact results of random polynomial programs", "[bounded_double]") {
  const auto seed = fc::test::seed(7);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  std::mt19937_64 rng(seed);
  long decided = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::vector<Rational> ex;
    std::vector<BoundedDouble> bd;
    const int scale = static_cast<int>(rng() % 1200) - 600;  // into underflow and overflow
    for (int i = 0; i < 6; ++i) {
      const Rational q = fc::test::random_scaled_rational(rng, scale);
      ex.push_back(q);
      bd.push_back(fc::from_rational<BoundedDouble>(q));
      REQUIRE(encloses(bd.back(), q));
    }
    for (int step = 0; step < 12; ++step) {
      const std::size_t a = rng() % ex.size(), b = rng() % ex.size();
      switch (rng() % 4) {
        case 0: ex.push_back(ex[a] + ex[b]); bd.push_back(bd[a] + bd[b]); break;
        case 1: ex.push_back(ex[a] - ex[b]); bd.push_back(bd[a] - bd[b]); break;
        case 2: ex.push_back(ex[a] * ex[b]); bd.push_back(bd[a] * bd[b]); break;
        default:
          if (sgn(ex[b]) == 0) continue;
          try {
            bd.push_back(bd[a] / bd[b]);
          } catch (const fc::Uncertain&) {
            continue;
          }
          ex.push_back(ex[a] / ex[b]);
      }
      INFO("trial " << trial << " step " << step);
      REQUIRE(encloses(bd.back(), ex.back()));
      int s = 0;
      try {
        s = fc::sign(bd.back());
      } catch (const fc::Uncertain&) {
        continue;  // refusing is always allowed
      }
      ++decided;
      REQUIRE(s == sgn(ex.back()));
    }
  }
  CHECK(decided > 10000);  // the filter decides most signs: it is not vacuous
}

TEST_CASE("BoundedDouble signs: exact zero, straddling, overflow", "[bounded_double]") {
  CHECK(fc::sign(BoundedDouble(0.0)) == 0);
  CHECK(fc::sign(BoundedDouble(2.0) * BoundedDouble(-3.0)) == -1);
  const BoundedDouble third = fc::from_rational<BoundedDouble>(Rational(1, 3));
  // 3 * (1/3) - 1 is exactly 0 but not so in doubles: the filter must refuse.
  CHECK_THROWS_AS(fc::sign(BoundedDouble(3.0) * third - BoundedDouble(1.0)), fc::Uncertain);
  const BoundedDouble big(0x1p1000);
  CHECK_THROWS_AS(fc::sign(big * big - big), fc::Uncertain);  // inf - big
  const BoundedDouble small(0x1p-600);
  CHECK_THROWS_AS(fc::sign(small * small), fc::Uncertain);    // underflows to 0 with a radius
}
