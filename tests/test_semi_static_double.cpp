// SemiStaticDouble: within its safe input range, |value - exact| <= kGamma *
// magnitude for programs of +, -, * up to 32 operations deep; its sign is
// right or it refuses. Checked against mpq_class on the same programs.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "corpus/dyadic.hpp"
#include "kernels/evaluate.hpp"
#include "predicates/number_types.hpp"
#include "random_rational.hpp"
#include "test_support.hpp"

using fc::Rational;
using fc::SemiStaticDouble;

TEST_CASE("SemiStaticDouble bounds the error of random programs in its safe range", "[semi_static]") {
  const auto seed = fc::test::seed(17);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  std::mt19937_64 rng(seed);
  long decided = 0, checked = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::vector<Rational> ex;
    std::vector<SemiStaticDouble> sd;
    std::vector<int> depth;
    const int scale = static_cast<int>(rng() % 120) - 60;  // magnitudes 2^-70 .. 2^70
    for (int i = 0; i < 6; ++i) {
      const Rational q = fc::test::random_scaled_rational(rng, scale);
      ex.push_back(q);
      sd.push_back(fc::from_rational<SemiStaticDouble>(q));
      REQUIRE(SemiStaticDouble::in_safe_range(sd.back().magnitude()));
      depth.push_back(1);  // the input rounding
    }
    for (int step = 0; step < 10; ++step) {
      const std::size_t a = rng() % ex.size(), b = rng() % ex.size();
      const int d = std::max(depth[a], depth[b]) + 1;
      if (d > 32) continue;
      switch (rng() % 3) {
        case 0: ex.push_back(ex[a] + ex[b]); sd.push_back(sd[a] + sd[b]); break;
        case 1: ex.push_back(ex[a] - ex[b]); sd.push_back(sd[a] - sd[b]); break;
        default: ex.push_back(ex[a] * ex[b]); sd.push_back(sd[a] * sd[b]); break;
      }
      depth.push_back(d);
      const SemiStaticDouble& x = sd.back();
      INFO("trial " << trial << " step " << step);
      REQUIRE(abs(Rational(x.value()) - ex.back()) <= Rational(x.magnitude() * SemiStaticDouble::kGamma));
      ++checked;
      int s = 0;
      try {
        s = fc::sign(x);
      } catch (const fc::Uncertain&) {
        continue;
      }
      ++decided;
      REQUIRE(s == sgn(ex.back()));
    }
  }
  CHECK(decided > checked / 2);
}

TEST_CASE("SemiStaticDouble refuses cancellation and knows exact zeros", "[semi_static]") {
  const SemiStaticDouble third = fc::from_rational<SemiStaticDouble>(Rational(1, 3));
  CHECK_THROWS_AS(fc::sign(SemiStaticDouble(3.0) * third - SemiStaticDouble(1.0)), fc::Uncertain);
  CHECK(fc::sign(SemiStaticDouble(0.0) * third) == 0);  // magnitude 0: exactly zero
  CHECK(fc::sign(SemiStaticDouble(2.0) * SemiStaticDouble(-3.0)) == -1);
  CHECK_FALSE(SemiStaticDouble::in_safe_range(0x1p-200));
  CHECK_FALSE(SemiStaticDouble::in_safe_range(0x1p200));
  CHECK(SemiStaticDouble::in_safe_range(0.0));
}

// The filter's power-of-two renormalization (kernels/evaluate.hpp): exact on
// normal doubles, refused where it would hide a rounding.
TEST_CASE("rescale_to_unit_size scales positions together and each edge alone, exactly", "[semi_static]") {
  fc::Grasp g;
  for (int i = 0; i < 3; ++i)
    g.contacts[i] = fc::Contact::with_normal(mpq_class(3 + i) * fc::power_of_two(700), mpq_class(-1) * fc::power_of_two(690),
                                             mpq_class(1) * fc::power_of_two(-600 + 100 * i), mpq_class(0), mpq_class(1, 2));
  auto cg = fc::to_cone_grasp<fc::SemiStaticDouble>(g);
  const auto before = cg;
  CHECK_FALSE(fc::semi_static_range_ok(cg));
  REQUIRE(fc::rescale_to_unit_size(cg));
  CHECK(fc::semi_static_range_ok(cg));
  // Positions: one factor, 2^-702, which makes the largest, 5 * 2^700, 5/4.
  // Edges: each its own, bringing its larger component into [1, 2).
  for (int i = 0; i < 3; ++i) {
    CHECK(cg.c[i].x.value() == std::ldexp(before.c[i].x.value(), -702));
    CHECK(cg.c[i].y.value() == std::ldexp(before.c[i].y.value(), -702));
    CHECK(cg.c[i].x.magnitude() == std::ldexp(before.c[i].x.magnitude(), -702));
    const double largest = std::max(std::fabs(cg.c[i].lx.value()), std::fabs(cg.c[i].ly.value()));
    CHECK(largest >= 1.0);
    CHECK(largest < 2.0);
  }
  // An input that rounded to zero (magnitude: the least subnormal) is refused.
  fc::Grasp tiny = g;
  tiny.contacts[0].x = fc::power_of_two(-1100);
  auto ct = fc::to_cone_grasp<fc::SemiStaticDouble>(tiny);
  const auto ct_before = ct;
  CHECK_FALSE(fc::rescale_to_unit_size(ct));
  CHECK(ct.c[0].y.value() == ct_before.c[0].y.value());  // left unchanged
  // So is a subnormal one.
  tiny.contacts[0].x = fc::power_of_two(-1060);
  ct = fc::to_cone_grasp<fc::SemiStaticDouble>(tiny);
  CHECK_FALSE(fc::rescale_to_unit_size(ct));
  // And a normal one the scaling would push below the normal range: 2^-997
  // beside 3 * 2^778 would become 2^-1776, a zero that looks exact (found by
  // the verdict-agreement fuzzer).
  tiny.contacts[0].x = fc::power_of_two(-997);
  tiny.contacts[1].x = 3 * fc::power_of_two(778);
  ct = fc::to_cone_grasp<fc::SemiStaticDouble>(tiny);
  CHECK_FALSE(fc::rescale_to_unit_size(ct));
}
