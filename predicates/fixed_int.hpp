// FixedInt<K>: an exact integer of at most 64K bits on the stack, sign and
// magnitude (K 64-bit limbs, the used ones counted), for the exact stage of
// the division-free kernels before GMP: no allocation, and every operation
// costs what its operands' lengths cost, like mpz, without mpz's malloc and
// call overhead (the exact build of NS-hom on circle grasps spent its time
// there).
//
// Why it is always exact: the caller chooses K from the bit lengths of the
// integer inputs and the degree of the kernel's predicates
// (kernels/fixed_width_grasp.hpp proves the bound), so no result outgrows
// it. Should that analysis ever be wrong, an operation whose result does not
// fit throws fc::Uncertain instead of wrapping, and the exact stage falls
// through to GMP: an overflow can cost time, never a sign.
#pragma once

#include <algorithm>
#include <cstdint>

#include "predicates/sign.hpp"

namespace fc {

template <int K>
class FixedInt {
  static_assert(K >= 1 && K <= 64, "FixedInt holds 1 to 64 limbs");

 public:
  static constexpr int kLimbs = K;
  using Limb = std::uint64_t;

  FixedInt() = default;
  FixedInt(long v) {  // NOLINT: implicit on purpose (NT(0), small constants)
    if (v != 0) {
      neg_ = v < 0;
      limb_[0] = neg_ ? Limb(0) - static_cast<Limb>(v) : static_cast<Limb>(v);
      n_ = 1;
    }
  }
  FixedInt(int v) : FixedInt(static_cast<long>(v)) {}  // NOLINT

  // From a magnitude of `count` limbs, least significant first.
  static FixedInt from_limbs(const Limb* limbs, int count, bool negative) {
    if (count > K) throw Uncertain();
    FixedInt r;
    for (int i = 0; i < count; ++i) r.limb_[i] = limbs[i];
    r.n_ = count < 0 ? 0 : count;
    r.trim();
    r.neg_ = negative && r.n_ > 0;
    return r;
  }

  int sign() const { return n_ == 0 ? 0 : neg_ ? -1 : 1; }
  int limbs() const { return n_; }
  Limb limb(int i) const { return limb_[i]; }
  // Bits of the magnitude: |x| < 2^bit_length().
  int bit_length() const { return n_ == 0 ? 0 : 64 * n_ - __builtin_clzll(limb_[n_ - 1]); }
  // |a| vs |b|: -1, 0, +1.
  static int compare_magnitude(const FixedInt& a, const FixedInt& b) {
    if (a.n_ != b.n_) return a.n_ < b.n_ ? -1 : 1;
    for (int i = a.n_ - 1; i >= 0; --i)
      if (a.limb_[i] != b.limb_[i]) return a.limb_[i] < b.limb_[i] ? -1 : 1;
    return 0;
  }

  friend FixedInt operator-(FixedInt a) {
    a.neg_ = !a.neg_ && a.n_ > 0;
    return a;
  }
  friend FixedInt operator+(const FixedInt& a, const FixedInt& b) { return add(a, b, b.neg_); }
  friend FixedInt operator-(const FixedInt& a, const FixedInt& b) { return add(a, b, !b.neg_ && b.n_ > 0); }
  friend FixedInt operator*(const FixedInt& a, const FixedInt& b) {
    FixedInt r;
    if (a.n_ == 0 || b.n_ == 0) return r;
    // The shorter operand drives the rows, the longer one the unrolled
    // inner loop (one fixed-length row per length: NS-hom's products are of
    // a few limbs, where a loop of unknown length costs more than its
    // multiplies).
    const FixedInt& x = a.n_ >= b.n_ ? a : b;
    const FixedInt& y = a.n_ >= b.n_ ? b : a;
    const int n = a.n_ + b.n_;
    // The product has n or n - 1 limbs.
    if (n - 1 > K) throw Uncertain();
    if (n <= K) {
      // Room for every limb: the rows accumulate straight into the result.
      mul_rows(x.n_, r.limb_, x.limb_, y.limb_, y.n_);
      r.n_ = r.limb_[n - 1] != 0 ? n : n - 1;
    } else {
      // n = K + 1: the top limb must come out zero.
      Limb out[K + 1];
      mul_rows(x.n_, out, x.limb_, y.limb_, y.n_);
      if (out[K] != 0) throw Uncertain();
      for (int i = 0; i < K; ++i) r.limb_[i] = out[i];
      r.n_ = K;
    }
    r.neg_ = a.neg_ != b.neg_;
    return r;
  }
  friend bool operator==(const FixedInt& a, const FixedInt& b) {
    return a.neg_ == b.neg_ && compare_magnitude(a, b) == 0;
  }

 private:
  // a + (+-|b|), with b taken as negative iff b_negative.
  // One named result returned on every path (so the compiler builds it in
  // the caller's slot: a copy of the whole object after byte-sized stores to
  // it stalled the loads, a fifth of NS-hom's time on circle grasps).
  static FixedInt add(const FixedInt& a, const FixedInt& b, bool b_negative) {
    FixedInt r;
    if (b.n_ == 0) {
      r.copy_limbs(a);
      r.neg_ = a.neg_;
    } else if (a.n_ == 0) {
      r.copy_limbs(b);
      r.neg_ = b_negative;
    } else if (a.neg_ == b_negative) {  // magnitudes add
      const FixedInt& big = a.n_ >= b.n_ ? a : b;
      const FixedInt& small = a.n_ >= b.n_ ? b : a;
      // The common limbs with carries, then the longer one's with the carry
      // alone (no per-limb test of which operand is longer).
      unsigned char carry = 0;
      int i = 0;
      for (; i < small.n_; ++i) {
        Limb s;
        carry = __builtin_add_overflow(big.limb_[i], small.limb_[i], &s) |
                __builtin_add_overflow(s, static_cast<Limb>(carry), &s);
        r.limb_[i] = s;
      }
      for (; i < big.n_; ++i) {
        const Limb s = big.limb_[i] + carry;
        carry = carry & (s == 0);
        r.limb_[i] = s;
      }
      int n = big.n_;
      if (carry) {
        if (n == K) throw Uncertain();
        r.limb_[n++] = 1;
      }
      r.n_ = n;
      r.neg_ = a.neg_;
    } else if (const int c = compare_magnitude(a, b); c != 0) {
      // Magnitudes subtract: the larger minus the smaller, with its sign.
      const FixedInt& big = c > 0 ? a : b;
      const FixedInt& small = c > 0 ? b : a;
      unsigned char borrow = 0;
      int i = 0;
      for (; i < small.n_; ++i) {
        Limb d;
        borrow = __builtin_sub_overflow(big.limb_[i], small.limb_[i], &d) |
                 __builtin_sub_overflow(d, static_cast<Limb>(borrow), &d);
        r.limb_[i] = d;
      }
      for (; i < big.n_; ++i) {
        const Limb x = big.limb_[i];
        r.limb_[i] = x - borrow;
        borrow = borrow & (x == 0);
      }
      int n = big.n_;
      while (n > 0 && r.limb_[n - 1] == 0) --n;
      r.n_ = n;
      r.neg_ = c > 0 ? a.neg_ : b_negative;
    }
    return r;
  }
  void copy_limbs(const FixedInt& x) {
    for (int i = 0; i < x.n_; ++i) limb_[i] = x.limb_[i];
    n_ = x.n_;
  }
  // out[0..len] = (first ? 0 : out[0..len)) + x[0..len) * m: one row of the
  // schoolbook product, out[len] written (not added to).
  template <bool first, int len>
  __attribute__((always_inline)) static void row_of(Limb* out, const Limb* x, Limb m) {
    unsigned __int128 carry = 0;
    for (int j = 0; j < len; ++j) {
      carry += static_cast<unsigned __int128>(m) * x[j] + (first ? Limb(0) : out[j]);
      out[j] = static_cast<Limb>(carry);
      carry >>= 64;
    }
    out[len] = static_cast<Limb>(carry);
  }
  // The whole product x[0..xn) * y[0..yn) into out[0..xn+yn), the row
  // length dispatched once (not once a row) to its unrolled loop.
  template <int len>
  static void rows_of(Limb* out, const Limb* x, const Limb* y, int yn) {
    row_of<true, len>(out, x, y[0]);
    for (int i = 1; i < yn; ++i) row_of<false, len>(out + i, x, y[i]);
  }
  template <int len = 1>
  static void mul_rows(int xn, Limb* out, const Limb* x, const Limb* y, int yn) {
    if constexpr (len < K) {
      if (xn != len) return mul_rows<len + 1>(xn, out, x, y, yn);
    }
    rows_of<len>(out, x, y, yn);
  }
  void trim() {
    while (n_ > 0 && limb_[n_ - 1] == 0) --n_;
  }

  Limb limb_[K];
  int n_ = 0;
  bool neg_ = false;
};

template <int K>
inline int sign(const FixedInt<K>& x) {
  return x.sign();
}

}  // namespace fc
