// A floating-point number of exactly Bits bits of significand, on MPFR, with
// every operation rounded to nearest at that precision. It exists because the
// precision sweep needs precisions below 53 bits, and CGAL::Gmpfr keeps at
// least 53 in its operators. Bits == 0 means "the precision set at run time"
// for this thread (fc::MpfrNumber<0>::set_precision), which is how the command
// line's --precision mpfr:BITS reaches a template instantiated once.
//
// The exponent range is MPFR's default (about 2^±2^62), so unlike double this
// type does not overflow on the scaled corpora: only its precision is limited.
#pragma once

#include <mpfr.h>

#include <gmpxx.h>

#include <stdexcept>
#include <utility>

namespace fc {

template <int Bits>
class MpfrNumber {
 public:
  static mpfr_prec_t precision() {
    if constexpr (Bits > 0) {
      return Bits;
    } else {
      return dynamic_precision();
    }
  }
  // Only meaningful for MpfrNumber<0>; applies to values created afterwards.
  static void set_precision(mpfr_prec_t bits) {
    // 2 bits at least, as the command line says (MPFR 4 itself allows 1).
    if (bits < 2 || bits > 100000) throw std::invalid_argument("mpfr precision out of range");
    dynamic_precision() = bits;
  }

  MpfrNumber() { mpfr_init2(x_, precision()); mpfr_set_zero(x_, 1); }
  MpfrNumber(int v) { mpfr_init2(x_, precision()); mpfr_set_si(x_, v, MPFR_RNDN); }  // NOLINT
  explicit MpfrNumber(double v) { mpfr_init2(x_, precision()); mpfr_set_d(x_, v, MPFR_RNDN); }
  // Rounds an exact rational to nearest at this precision: how a corpus
  // number enters an MPFR build.
  explicit MpfrNumber(const mpq_class& q) { mpfr_init2(x_, precision()); mpfr_set_q(x_, q.get_mpq_t(), MPFR_RNDN); }
  MpfrNumber(const MpfrNumber& o) { mpfr_init2(x_, mpfr_get_prec(o.x_)); mpfr_set(x_, o.x_, MPFR_RNDN); }
  MpfrNumber(MpfrNumber&& o) noexcept { mpfr_init2(x_, MPFR_PREC_MIN); mpfr_swap(x_, o.x_); }
  MpfrNumber& operator=(const MpfrNumber& o) {
    if (this != &o) { mpfr_set_prec(x_, mpfr_get_prec(o.x_)); mpfr_set(x_, o.x_, MPFR_RNDN); }
    return *this;
  }
  MpfrNumber& operator=(MpfrNumber&& o) noexcept { mpfr_swap(x_, o.x_); return *this; }
  ~MpfrNumber() { mpfr_clear(x_); }

  mpfr_srcptr get() const { return x_; }
  double to_double() const { return mpfr_get_d(x_, MPFR_RNDN); }

  friend MpfrNumber operator+(const MpfrNumber& a, const MpfrNumber& b) { return apply(mpfr_add, a, b); }
  friend MpfrNumber operator-(const MpfrNumber& a, const MpfrNumber& b) { return apply(mpfr_sub, a, b); }
  friend MpfrNumber operator*(const MpfrNumber& a, const MpfrNumber& b) { return apply(mpfr_mul, a, b); }
  friend MpfrNumber operator/(const MpfrNumber& a, const MpfrNumber& b) { return apply(mpfr_div, a, b); }
  friend MpfrNumber operator-(const MpfrNumber& a) {
    MpfrNumber r;
    mpfr_neg(r.x_, a.x_, MPFR_RNDN);
    return r;
  }
  // Rounded to nearest at this precision, like every other operation: the
  // 3D kernels take the square root of a circular cone's slice discriminant.
  friend MpfrNumber sqrt(const MpfrNumber& a) {
    MpfrNumber r;
    mpfr_sqrt(r.x_, a.x_, MPFR_RNDN);
    return r;
  }
  MpfrNumber& operator+=(const MpfrNumber& b) { mpfr_add(x_, x_, b.x_, MPFR_RNDN); return *this; }
  MpfrNumber& operator-=(const MpfrNumber& b) { mpfr_sub(x_, x_, b.x_, MPFR_RNDN); return *this; }
  MpfrNumber& operator*=(const MpfrNumber& b) { mpfr_mul(x_, x_, b.x_, MPFR_RNDN); return *this; }

 private:
  static mpfr_prec_t& dynamic_precision() {
    thread_local mpfr_prec_t bits = 53;
    return bits;
  }
  template <class Op>
  static MpfrNumber apply(Op op, const MpfrNumber& a, const MpfrNumber& b) {
    MpfrNumber r;  // created at precision(): the result is rounded to Bits
    op(r.x_, a.x_, b.x_, MPFR_RNDN);
    return r;
  }
  mpfr_t x_;
};

template <int Bits>
int sign(const MpfrNumber<Bits>& x) {
  // A NaN (0/0 in a kernel that divides) has no sign: refuse to guess.
  if (mpfr_nan_p(x.get())) throw std::domain_error("NaN in an MPFR kernel");
  return mpfr_sgn(x.get());
}

}  // namespace fc
