// What a precision sweep measured (reports/precision_sweep.hpp runs it): per
// family of grasps, per precision, the errors against the exact verdict and
// what they are made of.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "corpus/degenerate_corpus.hpp"

namespace fc {

struct SweepConfig {
  std::string kernel = "ns";  // a kernel with mpfr:BITS (KernelInfo::any_mpfr)
  int bits_lo = 8, bits_hi = 113, bits_step = 1;
  std::vector<FamilySpec> families;
  std::uint64_t n = 2000;  // grasps a family: indices 0 .. n-1 of corpus_grasp
  std::uint64_t seed = 1;
  int threads = 0;  // 0: every hardware thread
};

// One set of grasps (a family) at one precision.
struct SweepPoint {
  int bits = 0;
  std::uint64_t grasps = 0;
  std::uint64_t errors = 0;  // false + missed force closure + no verdict
  std::uint64_t false_force_closure = 0;   // the kernel says force closure, exact says not
  std::uint64_t missed_force_closure = 0;  // exact says force closure, the kernel says not
  std::uint64_t no_verdict = 0;            // the kernel stopped (a NaN sign) or was undecided
  // Grasps whose input numbers all have at most `bits` significant bits, so
  // the build saw them unrounded, and the errors among them: those come from
  // the kernel's own arithmetic, not from rounding the input.
  std::uint64_t exact_inputs = 0;
  std::uint64_t errors_exact_inputs = 0;
  double kernel_seconds = 0;  // summed over threads
  // The least grasp indices the kernel got wrong (at most kSweepWrongExamples),
  // to look at with `fcstudy corpus gen` and `fcstudy classify`.
  std::vector<std::uint64_t> wrong_examples;

  double error_rate() const { return grasps ? static_cast<double>(errors) / static_cast<double>(grasps) : 0; }
};

constexpr std::size_t kSweepWrongExamples = 8;

struct SweepFamilyResult {
  std::string name;                   // "near:16", or a caller's label
  std::optional<FamilySpec> family;   // set when the grasps are a corpus family
  std::uint64_t grasps = 0;
  std::uint64_t exact_force_closure = 0;
  std::uint64_t binary_input_grasps = 0;  // binary_significand_bits >= 0
  int max_significand_bits = 0;           // the largest of those (0 if none)
  // Grasps the kernel gets wrong at one precision or more of the upper half
  // of the range (upper_half_from): more of them than errors at any one
  // precision means the set of wrong grasps changes with the precision,
  // the mark of a verdict decided by the direction of the rounding.
  std::uint64_t upper_half_wrong_grasps = 0;
  double exact_seconds = 0;   // the reference, summed over threads
  double wall_seconds = 0;
  std::vector<SweepPoint> points;  // one per precision, in increasing bits
};

struct SweepResult {
  SweepConfig config;
  std::vector<int> bits;
  int threads = 1;  // as resolved
  double wall_seconds = 0;
  std::vector<SweepFamilyResult> families;
};

}  // namespace fc
