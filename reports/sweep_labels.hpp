// Words and numbers the sweep's text, tables and figure legend share, so
// that each says a family, a rate or a curve the same way.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "corpus/degenerate_corpus.hpp"
#include "reports/sweep_result.hpp"

namespace fc {

// Collinear, infinity, boundary, copunctual: a degeneracy with no size.
bool is_exact_degeneracy(const std::optional<FamilySpec>& f);
// K of near:K; 0 for any other family (and for near with mixed sizes).
int near_exponent(const std::optional<FamilySpec>& f);
// What the family's grasps are, in a few words.
std::string family_description(const std::optional<FamilySpec>& f);
// "0", "0.05% (1)", "12.3% (247)".
std::string rate_text(std::uint64_t errors, std::uint64_t grasps);
// "8..113", "8..24 step 8".
std::string range_text(const SweepResult& r);
// The short form of a curve, for the summary table and the legend.
std::string curve_label(const SweepFamilyResult& f);

}  // namespace fc
