// std::mt19937_64, output for output, with its state built lazily. The
// corpus generators seed one engine per grasp (a grasp is a pure function of
// its seed and index) and draw a few dozen numbers from it; the standard
// engine builds all 312 words of its seeded state and then regenerates all
// 312 before its first output, ten times the work of those draws, and the
// largest single cost of generating a grasp. Here output k of the first
// round needs only the seeded words up to k + 157, made when first needed,
// and word k is regenerated when output k is drawn. The regeneration is the
// standard's recurrence (C++17 [rand.eng.mers]) applied word by word in the
// same order, which is how the standard defines it, so every output is the
// standard engine's (tests/test_corpus_stability.cpp checks it against
// std::mt19937_64 past its second regeneration).
#pragma once

#include <cstddef>
#include <cstdint>

namespace fc {

class SeededTwister {
 public:
  using result_type = std::uint64_t;
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return ~result_type{0}; }

  explicit SeededTwister(result_type seed) {
    x_[0] = seed;
    seeded_ = 1;
  }

  result_type operator()() {
    if (next_ == kN) next_ = 0;  // a new round: every word is seeded by now
    const std::size_t k = next_++;
    // Word k's recurrence reads words k + 1 and k + m (mod n) of the state
    // before this round's regeneration of them, seeded ones in round one.
    seed_through(k + kM < kN ? k + kM : kN - 1);
    const std::size_t k1 = k + 1 == kN ? 0 : k + 1;
    const std::size_t km = k + kM < kN ? k + kM : k + kM - kN;
    const result_type y = (x_[k] & kUpper) | (x_[k1] & kLower);
    x_[k] = x_[km] ^ (y >> 1) ^ ((y & 1) ? kA : 0);
    result_type z = x_[k];
    z ^= (z >> 29) & 0x5555555555555555ULL;
    z ^= (z << 17) & 0x71d67fffeda60000ULL;
    z ^= (z << 37) & 0xfff7eee000000000ULL;
    z ^= z >> 43;
    return z;
  }

 private:
  static constexpr std::size_t kN = 312, kM = 156;
  static constexpr result_type kA = 0xb5026f5aa96619e9ULL;
  static constexpr result_type kLower = (result_type{1} << 31) - 1, kUpper = ~kLower;

  // The seeding recurrence x_i = f (x_{i-1} xor (x_{i-1} >> 62)) + i, up to word `last`.
  void seed_through(std::size_t last) {
    for (; seeded_ <= last; ++seeded_)
      x_[seeded_] = 6364136223846793005ULL * (x_[seeded_ - 1] ^ (x_[seeded_ - 1] >> 62)) + seeded_;
  }

  result_type x_[kN];
  std::size_t seeded_ = 0;  // words x_[0, seeded_) hold the seeding recurrence (or later rounds)
  std::size_t next_ = 0;    // the word the next output regenerates
};

}  // namespace fc
