// SmallInt: an exact integer in one signed 128-bit machine word, for the
// exact stage of NS-hom on grasps whose integer scaling is small (every
// corpus family but the near and circle ones has integers of a few dozen
// bits). It does what FixedInt<2> would, with the processor's own
// add-with-carry and 64x64->128 multiply instead of limb loops: an exact
// decision at a few times the cost of the double build, which is what makes
// an exact fallback cheap enough to take on every degenerate grasp.
//
// Why it is exact: the caller admits a grasp only when the bound of
// kernels/fixed_width_grasp.hpp (every NS-hom intermediate below
// 2^(2p + 4e + 8)) is below 2^127. Should that ever be wrong, every
// operation checks for overflow and throws fc::Uncertain instead of
// wrapping, so the next exact stage decides: an overflow costs time, never
// a sign.
#pragma once

#include "predicates/sign.hpp"

namespace fc {

class SmallInt {
 public:
  using Word = __int128;

  SmallInt() = default;
  SmallInt(long v) : v_(v) {}  // NOLINT: implicit on purpose (NT(0), small constants)
  SmallInt(int v) : v_(v) {}   // NOLINT
  static SmallInt of(Word v) {
    SmallInt r;
    r.v_ = v;
    return r;
  }
  Word value() const { return v_; }
  // Bits of the magnitude: |x| < 2^bit_length() (the most negative word is
  // never formed: every operation refuses it).
  int bit_length() const {
    const unsigned __int128 m = v_ < 0 ? -static_cast<unsigned __int128>(v_) : static_cast<unsigned __int128>(v_);
    const auto hi = static_cast<unsigned long long>(m >> 64), lo = static_cast<unsigned long long>(m);
    return hi != 0 ? 128 - __builtin_clzll(hi) : lo != 0 ? 64 - __builtin_clzll(lo) : 0;
  }

  friend SmallInt operator+(SmallInt a, SmallInt b) {
    SmallInt r;
    if (__builtin_add_overflow(a.v_, b.v_, &r.v_) || r.v_ == kMin) throw Uncertain();
    return r;
  }
  friend SmallInt operator-(SmallInt a, SmallInt b) {
    SmallInt r;
    if (__builtin_sub_overflow(a.v_, b.v_, &r.v_) || r.v_ == kMin) throw Uncertain();
    return r;
  }
  friend SmallInt operator-(SmallInt a) { return of(-a.v_); }  // kMin is never held
  friend SmallInt operator*(SmallInt a, SmallInt b) {
    SmallInt r;
    // Factors of one signed 64-bit word each (nearly every product NS-hom
    // forms on small grasps) cannot overflow: one multiply instruction,
    // without the long overflow-checked sequence of the general case.
    if (fits_long(a.v_) && fits_long(b.v_)) return of(static_cast<Word>(static_cast<long>(a.v_)) * static_cast<long>(b.v_));
    if (__builtin_mul_overflow(a.v_, b.v_, &r.v_) || r.v_ == kMin) throw Uncertain();
    return r;
  }
  friend bool operator==(SmallInt a, SmallInt b) { return a.v_ == b.v_; }

 private:
  static bool fits_long(Word v) { return static_cast<Word>(static_cast<long>(v)) == v; }
  static constexpr Word kMin = static_cast<Word>(static_cast<unsigned __int128>(1) << 127);
  Word v_ = 0;
};

inline int sign(const SmallInt& x) { return (x.value() > 0) - (x.value() < 0); }

}  // namespace fc
