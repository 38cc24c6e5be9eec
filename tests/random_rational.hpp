// The random inputs of the number-type tests (bounded_double, semi_static):
// rationals with small numerators and denominators moved by a power of two,
// so that one trial's inputs share a magnitude chosen by the test.
#pragma once

#include <gmpxx.h>

#include <random>

#include "predicates/number_types.hpp"

namespace fc::test {

// A rational n/d with |n| <= 10^6 and 1 <= d <= 999, times 2^scale: exactly,
// and canonical. Draws two numbers from rng.
inline Rational random_scaled_rational(std::mt19937_64& rng, int scale) {
  Rational q(static_cast<long>(rng() % 2000001) - 1000000, static_cast<long>(rng() % 999 + 1));
  q.canonicalize();
  if (scale >= 0) mpz_mul_2exp(q.get_num_mpz_t(), q.get_num_mpz_t(), scale);
  else mpz_mul_2exp(q.get_den_mpz_t(), q.get_den_mpz_t(), -scale);
  q.canonicalize();
  return q;
}

}  // namespace fc::test
