// An integer drawn uniformly below a bound from std::mt19937_64, the same on
// every machine: the standard fixes the engine's raw output, but not what
// std::uniform_int_distribution makes of it, so samplers whose files must
// not depend on the platform draw through this instead.
#pragma once

#include <cstdint>
#include <limits>
#include <random>

namespace fc {

// Uniform in [0, bound), bound >= 1: raw outputs in the top partial block of
// 2^64 (the last 2^64 mod bound values) are rejected, the rest taken modulo
// bound.
inline std::uint64_t uniform_below(std::mt19937_64& rng, std::uint64_t bound) {
  const std::uint64_t max = std::numeric_limits<std::uint64_t>::max();
  const std::uint64_t excess = (max % bound + 1) % bound;  // 2^64 mod bound
  for (;;) {
    const std::uint64_t x = rng();
    if (excess == 0 || x <= max - excess) return x % bound;
  }
}

}  // namespace fc
