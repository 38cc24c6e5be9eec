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
    const int n = a.n_ + b.n_;
    // The product has n or n - 1 limbs; its top limb may only be written
    // when it fits (one spare limb of room below).
    if (n - 1 > K) throw Uncertain();
    // Only the limbs the product can reach are cleared: K + 1 of them cost
    // more than the product itself on short operands.
    Limb out[K + 1];
    for (int i = 0, top = std::min(n, K + 1); i < top; ++i) out[i] = 0;
    for (int i = 0; i < a.n_; ++i) {
      unsigned __int128 carry = 0;
      const unsigned __int128 ai = a.limb_[i];
      for (int j = 0; j < b.n_; ++j) {
        carry += ai * b.limb_[j] + out[i + j];
        out[i + j] = static_cast<Limb>(carry);
        carry >>= 64;
      }
      if (i + b.n_ <= K) {
        out[i + b.n_] = static_cast<Limb>(carry);
      } else if (carry != 0) {
        throw Uncertain();
      }
    }
    int used = std::min(n, K + 1);
    while (used > 0 && out[used - 1] == 0) --used;
    if (used > K) throw Uncertain();
    for (int i = 0; i < used; ++i) r.limb_[i] = out[i];
    r.n_ = used;
    r.neg_ = a.neg_ != b.neg_;
    return r;
  }
  friend bool operator==(const FixedInt& a, const FixedInt& b) {
    return a.neg_ == b.neg_ && compare_magnitude(a, b) == 0;
  }

 private:
  // a + (+-|b|), with b taken as negative iff b_negative.
  static FixedInt add(const FixedInt& a, const FixedInt& b, bool b_negative) {
    if (b.n_ == 0) return a;
    if (a.n_ == 0) {
      FixedInt r = b;
      r.neg_ = b_negative;
      return r;
    }
    FixedInt r;
    if (a.neg_ == b_negative) {  // magnitudes add
      const FixedInt& big = a.n_ >= b.n_ ? a : b;
      const FixedInt& small = a.n_ >= b.n_ ? b : a;
      Limb carry = 0;
      for (int i = 0; i < big.n_; ++i) {
        const Limb x = big.limb_[i], y = i < small.n_ ? small.limb_[i] : 0;
        const Limb s = x + y;
        const Limb c1 = s < x;
        r.limb_[i] = s + carry;
        carry = c1 | (r.limb_[i] < s);
      }
      r.n_ = big.n_;
      if (carry) {
        if (r.n_ == K) throw Uncertain();
        r.limb_[r.n_++] = 1;
      }
      r.neg_ = a.neg_;
      return r;
    }
    // Magnitudes subtract: the larger minus the smaller, with its sign.
    const int c = compare_magnitude(a, b);
    if (c == 0) return r;
    const FixedInt& big = c > 0 ? a : b;
    const FixedInt& small = c > 0 ? b : a;
    Limb borrow = 0;
    for (int i = 0; i < big.n_; ++i) {
      const Limb x = big.limb_[i], y = i < small.n_ ? small.limb_[i] : 0;
      const Limb d = x - y;
      const Limb b1 = x < y;
      r.limb_[i] = d - borrow;
      borrow = b1 | (d < borrow);
    }
    r.n_ = big.n_;
    r.trim();
    r.neg_ = c > 0 ? a.neg_ : b_negative;
    return r;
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
