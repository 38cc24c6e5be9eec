// Exact powers of two and binary exponents of rationals, for the generators
// and the shrinker, which move and measure numbers by powers of two.
#pragma once

#include <gmpxx.h>

namespace fc {

// 2^e exactly, for any e.
inline mpq_class power_of_two(long e) {
  mpq_class q(1);
  if (e >= 0)
    mpz_mul_2exp(q.get_num_mpz_t(), q.get_num_mpz_t(), static_cast<mp_bitcnt_t>(e));
  else
    mpz_mul_2exp(q.get_den_mpz_t(), q.get_den_mpz_t(), static_cast<mp_bitcnt_t>(-e));
  return q;
}

// floor(log2 |v|) for v != 0, from the bit lengths of numerator and
// denominator and one exact comparison (the estimate is e or e + 1).
inline long floor_log2(const mpq_class& v) {
  const mpq_class a = abs(v);
  long e = static_cast<long>(mpz_sizeinbase(a.get_num_mpz_t(), 2)) -
           static_cast<long>(mpz_sizeinbase(a.get_den_mpz_t(), 2));
  if (a < power_of_two(e)) --e;
  return e;
}

}  // namespace fc
