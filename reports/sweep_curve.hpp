// What a family's error curve does over the swept precisions, from its
// error counts alone: the facts the sweep's writers state and draw.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "reports/sweep_result.hpp"

namespace fc {

// The upper half of the swept precisions: the least swept bits that is at
// least (lo + hi + 1) / 2; 0 for an empty list.
int upper_half_from(const std::vector<int>& bits);

struct CurveSummary {
  enum class Kind {
    ZeroThroughout,  // no error at any precision
    Flat,            // the same nonzero count at every precision
    ReachesZero,     // zero from zero_from_bits up to the top of the range
    NeverZero,       // still erring at the top of the range
  };
  Kind kind = Kind::ZeroThroughout;
  int zero_from_bits = -1;  // ReachesZero: the least bits from which every count is zero
  int rises = 0;            // steps at which the count goes up (0: monotone)
  // The upper half of the range (upper_half_from): least and most errors,
  // and the least bits from which no count is above that band's top (the
  // lowest precision if the curve never is: a level curve).
  int upper_from_bits = 0;
  std::uint64_t upper_min_errors = 0, upper_max_errors = 0;
  int level_from_bits = 0;
};
CurveSummary summarize_curve(const SweepFamilyResult& f);
std::string curve_kind_name(CurveSummary::Kind k);  // "zero-throughout", "flat", ...

}  // namespace fc
