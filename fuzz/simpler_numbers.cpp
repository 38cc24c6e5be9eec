#include "fuzz/simpler_numbers.hpp"

#include <algorithm>

#include "corpus/dyadic.hpp"

namespace fc {

namespace {

std::size_t bits(const mpz_class& z) { return sgn(z) == 0 ? 1 : mpz_sizeinbase(z.get_mpz_t(), 2); }

mpz_class floor_of(const mpq_class& q) {
  mpz_class f;
  mpz_fdiv_q(f.get_mpz_t(), q.get_num_mpz_t(), q.get_den_mpz_t());
  return f;
}

}  // namespace

std::size_t bit_length(const mpq_class& q) { return bits(q.get_num()) + bits(q.get_den()); }

std::vector<mpq_class> simpler_values(const mpq_class& v) {
  std::vector<mpq_class> out = {mpq_class(0), mpq_class(1), mpq_class(-1)};
  if (sgn(v) != 0) {
    const mpz_class f = floor_of(v);
    out.emplace_back(f);
    out.emplace_back(f + 1);
    out.push_back(sgn(v) * power_of_two(floor_log2(v)));
    // Continued-fraction convergents p/q: the best approximations with small integers.
    mpz_class p0 = 1, q0 = 0, p1 = f, q1 = 1;
    mpq_class rest = v - f;
    for (int k = 0; k < 64 && sgn(rest) != 0; ++k) {
      const mpq_class inv = 1 / rest;
      const mpz_class a = floor_of(inv);
      rest = inv - a;
      const mpz_class p2 = a * p1 + p0, q2 = a * q1 + q0;
      mpq_class c(p2, q2);
      c.canonicalize();
      out.push_back(c);
      p0 = p1; q0 = q1; p1 = p2; q1 = q2;
    }
    // Roundings to 1, 2, ... significant bits.
    const long e = floor_log2(v);
    for (long k = 1; k <= 60; ++k) {
      const mpq_class scale = power_of_two(k - 1 - e);
      mpq_class r(floor_of(v * scale + mpq_class(1, 2)));
      r /= scale;
      out.push_back(r);
    }
  }
  const std::size_t limit = bit_length(v);
  out.erase(std::remove_if(out.begin(), out.end(), [&](const mpq_class& c) { return bit_length(c) >= limit; }),
            out.end());
  std::stable_sort(out.begin(), out.end(),
                   [](const mpq_class& a, const mpq_class& b) { return bit_length(a) < bit_length(b); });
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

void to_coprime_integers(const std::vector<mpq_class*>& v) {
  mpz_class l = 1, g = 0;
  for (mpq_class* q : v) {
    mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), q->get_den_mpz_t());
    mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), q->get_num_mpz_t());
  }
  if (sgn(g) == 0) return;
  for (mpq_class* q : v) {
    *q *= l;
    *q /= g;
  }
}

}  // namespace fc
