// What the fixed-width integer tests share: random GMP integers of a given
// bit length, and the conversions between FixedInt (predicates/fixed_int.hpp)
// and GMP that let a test compare FixedInt's arithmetic with GMP's. The
// conversion to GMP goes through decimal text, not through FixedInt's own
// limb import, so it does not share the code it checks.
#pragma once

#include <gmpxx.h>

#include <random>
#include <string>

#include "predicates/fixed_int.hpp"

namespace fc::test {

// A random integer of exactly `bits` bits (top bit set; 0 for 0 bits), random sign.
inline mpz_class random_integer(std::mt19937_64& rng, int bits) {
  if (bits == 0) return 0;
  mpz_class z = 1;
  for (int i = 1; i < bits; ++i) z = 2 * z + static_cast<int>(rng() & 1);
  return (rng() & 1) ? mpz_class(-z) : z;
}

template <int K>
mpz_class to_mpz(const FixedInt<K>& x) {
  mpz_class z = 0;
  for (int i = x.limbs() - 1; i >= 0; --i) {
    z <<= 64;
    z += mpz_class(std::to_string(x.limb(i)));
  }
  return x.sign() < 0 ? mpz_class(-z) : z;
}

template <int K>
FixedInt<K> from_mpz(const mpz_class& z) {
  return FixedInt<K>::from_limbs(mpz_limbs_read(z.get_mpz_t()), static_cast<int>(mpz_size(z.get_mpz_t())), sgn(z) < 0);
}

}  // namespace fc::test
