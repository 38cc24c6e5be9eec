#include "reports/sweep_labels.hpp"

#include <cstdio>

#include "reports/sweep_curve.hpp"

namespace fc {

bool is_exact_degeneracy(const std::optional<FamilySpec>& f) {
  if (!f) return false;
  switch (f->family) {
    case CorpusFamily::Infinity:
    case CorpusFamily::Collinear:
    case CorpusFamily::Copunctual:
    case CorpusFamily::Boundary: return true;
    default: return false;
  }
}

int near_exponent(const std::optional<FamilySpec>& f) {
  return f && f->family == CorpusFamily::Near ? f->near_exponent : 0;
}

std::string family_description(const std::optional<FamilySpec>& f) {
  if (!f) return "grasps given by the caller";
  if (is_exact_degeneracy(f)) return "an exact degeneracy";
  switch (f->family) {
    case CorpusFamily::Near:
      return f->near_exponent > 0
                 ? "every grasp moved by exactly 2^-" + std::to_string(f->near_exponent) +
                       " (relative) off an exact degeneracy"
                 : "moves of one ulp or of 2^-k, k from 8 to 52, off an exact degeneracy: mixed sizes";
    case CorpusFamily::Scaled: return "other families scaled by powers of two, 2^-700 to 2^700";
    case CorpusFamily::Generic: return "the control: no planted degeneracy";
    default: return "";
  }
}

std::string rate_text(std::uint64_t errors, std::uint64_t grasps) {
  if (errors == 0) return "0";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g%% (%llu)", 100.0 * static_cast<double>(errors) / static_cast<double>(grasps),
                static_cast<unsigned long long>(errors));
  return buf;
}

std::string range_text(const SweepResult& r) {
  std::string s = std::to_string(r.config.bits_lo) + ".." + std::to_string(r.config.bits_hi);
  if (r.config.bits_step != 1) s += " step " + std::to_string(r.config.bits_step);
  return s;
}

std::string curve_label(const SweepFamilyResult& f) {
  const CurveSummary c = summarize_curve(f);
  auto pct = [&](std::uint64_t e) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", 100.0 * static_cast<double>(e) / static_cast<double>(f.grasps));
    return std::string(buf);
  };
  switch (c.kind) {
    case CurveSummary::Kind::ZeroThroughout: return "0 throughout";
    case CurveSummary::Kind::Flat: return "flat at " + pct(f.points.front().errors) + "%";
    case CurveSummary::Kind::ReachesZero: return "0 from " + std::to_string(c.zero_from_bits) + " bits";
    case CurveSummary::Kind::NeverZero: {
      const std::string band = pct(c.upper_min_errors) + "-" + pct(c.upper_max_errors) + "%";
      return f.points.front().errors <= c.upper_max_errors ? "never 0, level " + band
                                     : "never 0, falls to " + band + " by " + std::to_string(c.level_from_bits) + " bits";
    }
  }
  return "?";
}

}  // namespace fc
