// Exact rationals of machine integers, for the grasp generators
// (corpus/grasp_families.hpp): their numbers have a few bits each (a few
// dozen after the products that plant a degeneracy), and working on them in
// 64-bit integers instead of GMP rationals spares the hundred-odd heap
// allocations a grasp cost. Always in lowest terms with a positive
// denominator, as GMP's canonical rationals, so that converting one gives
// the very rational GMP arithmetic would have made. An operation whose exact
// result does not fit throws std::overflow_error: never a wrong number.
#pragma once

#include <gmpxx.h>

#include <cstdint>
#include <numeric>
#include <stdexcept>

namespace fc {

class SmallRational {
 public:
  SmallRational() = default;
  SmallRational(std::int64_t n) : n_(n) {}  // NOLINT: implicit, as for an integer
  // num / den, den != 0, reduced.
  static SmallRational ratio(__int128 num, __int128 den) {
    if (den < 0) num = -num, den = -den;
    const __int128 g = gcd(num < 0 ? -num : num, den);
    return SmallRational(fit(num / g), fit(den / g));
  }

  std::int64_t num() const { return n_; }
  std::int64_t den() const { return d_; }
  int sign() const { return (n_ > 0) - (n_ < 0); }

  friend SmallRational operator+(const SmallRational& a, const SmallRational& b) {
    return ratio(__int128{a.n_} * b.d_ + __int128{b.n_} * a.d_, __int128{a.d_} * b.d_);
  }
  friend SmallRational operator-(const SmallRational& a, const SmallRational& b) {
    return ratio(__int128{a.n_} * b.d_ - __int128{b.n_} * a.d_, __int128{a.d_} * b.d_);
  }
  friend SmallRational operator*(const SmallRational& a, const SmallRational& b) {
    return ratio(__int128{a.n_} * b.n_, __int128{a.d_} * b.d_);
  }
  SmallRational operator-() const { return SmallRational(-n_, d_); }
  friend bool operator==(const SmallRational& a, const SmallRational& b) { return a.n_ == b.n_ && a.d_ == b.d_; }

  // Writes the value into q (its storage reused).
  void to(mpq_class& q) const { mpq_set_si(q.get_mpq_t(), static_cast<long>(n_), static_cast<unsigned long>(d_)); }

 private:
  SmallRational(std::int64_t n, std::int64_t d) : n_(n), d_(d) {}
  static __int128 gcd(__int128 a, __int128 b) {  // a >= 0, b > 0
    while (a != 0) {
      const __int128 r = b % a;
      b = a;
      a = r;
    }
    return b;
  }
  static std::int64_t fit(__int128 v) {
    // Both ends held back by one, so that negating a fitted value still fits.
    if (v > INT64_MAX || v < -INT64_MAX) throw std::overflow_error("SmallRational: result beyond 63 bits");
    return static_cast<std::int64_t>(v);
  }

  std::int64_t n_ = 0, d_ = 1;
};

}  // namespace fc
