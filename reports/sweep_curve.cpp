#include "reports/sweep_curve.hpp"

#include <algorithm>

namespace fc {

int upper_half_from(const std::vector<int>& bits) {
  if (bits.empty()) return 0;
  const int threshold = bits.front() + (bits.back() - bits.front() + 1) / 2;
  for (int b : bits)
    if (b >= threshold) return b;
  return bits.back();
}

CurveSummary summarize_curve(const SweepFamilyResult& f) {
  CurveSummary c;
  if (f.points.empty()) return c;
  const std::size_t m = f.points.size();
  bool all_equal = true, all_zero = true;
  for (std::size_t k = 0; k < m; ++k) {
    all_equal = all_equal && f.points[k].errors == f.points[0].errors;
    all_zero = all_zero && f.points[k].errors == 0;
    if (k > 0 && f.points[k].errors > f.points[k - 1].errors) ++c.rises;
  }
  std::vector<int> bits;
  for (const SweepPoint& p : f.points) bits.push_back(p.bits);
  c.upper_from_bits = upper_half_from(bits);
  bool first_upper = true;
  for (const SweepPoint& p : f.points) {
    if (p.bits < c.upper_from_bits) continue;
    if (first_upper) c.upper_min_errors = c.upper_max_errors = p.errors;
    first_upper = false;
    c.upper_min_errors = std::min(c.upper_min_errors, p.errors);
    c.upper_max_errors = std::max(c.upper_max_errors, p.errors);
  }
  std::size_t level = m;
  while (level > 0 && f.points[level - 1].errors <= c.upper_max_errors) --level;
  c.level_from_bits = f.points[level].bits;
  if (all_zero) {
    c.kind = CurveSummary::Kind::ZeroThroughout;
  } else if (all_equal) {
    c.kind = CurveSummary::Kind::Flat;
  } else if (f.points.back().errors == 0) {
    c.kind = CurveSummary::Kind::ReachesZero;
    std::size_t k = m - 1;
    while (k > 0 && f.points[k - 1].errors == 0) --k;
    c.zero_from_bits = f.points[k].bits;
  } else {
    c.kind = CurveSummary::Kind::NeverZero;
  }
  return c;
}

std::string curve_kind_name(CurveSummary::Kind k) {
  switch (k) {
    case CurveSummary::Kind::ZeroThroughout: return "zero-throughout";
    case CurveSummary::Kind::Flat: return "flat";
    case CurveSummary::Kind::ReachesZero: return "reaches-zero";
    case CurveSummary::Kind::NeverZero: return "never-zero";
  }
  return "?";
}

}  // namespace fc
