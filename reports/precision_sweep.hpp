// The precision sweep (`fcstudy sweep`): one kernel under MPFR at
// each precision of a range, against the exact verdict, on corpus families.
// Its question is how the error rate depends on the number of bits, which
// has an answer only where the degeneracy has a size: near:K moves every
// grasp by exactly the relative amount 2^-K off an exact degeneracy, so
// enough bits resolve it. On an exact degeneracy (collinear, infinity,
// boundary, copunctual) there is no size to resolve: any perturbation can
// flip the verdict, and more bits only make the perturbation smaller, so the
// curve need not fall at all. The writers say which of the two the data
// show, family by family, instead of assuming it.
//
// The exact reference (hull-exact) is computed once a grasp and reused for
// every precision. Counts are sums of per-grasp facts, so they do not depend
// on the thread count; times do.
#pragma once

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "corpus/degenerate_corpus.hpp"
#include "corpus/grasp.hpp"
#include "support/svg.hpp"

namespace fc {

struct SweepConfig {
  std::string kernel = "ns";  // a kernel with mpfr:BITS (KernelInfo::any_mpfr)
  int bits_lo = 8, bits_hi = 113, bits_step = 1;
  std::vector<FamilySpec> families;
  std::uint64_t n = 2000;  // grasps a family: indices 0 .. n-1 of corpus_grasp
  std::uint64_t seed = 1;
  int threads = 0;  // 0: every hardware thread
};

// Empty if the config can run, else one line saying what is wrong (unknown
// kernel, a kernel without an MPFR build, bits outside 2..100000 or lo > hi,
// step < 1, no family, n = 0).
std::string sweep_config_error(const SweepConfig& c);

// The precisions swept: lo, lo + step, ... below hi, then hi itself (so the
// top of the range is always measured, whatever the step).
std::vector<int> sweep_bits(const SweepConfig& c);

// The least number of significant bits that represents every input number
// of the grasp exactly (the numbers a build rounds: points, normals, mu, or
// cone edges), 0 if they are all zero; -1 if some number is not a binary
// fraction (1/3, mu = 1120/6351), which no precision represents.
int binary_significand_bits(const Grasp& g);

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

// Called from one thread only, with the number of grasps done so far.
using SweepProgress = std::function<void(std::uint64_t done, std::uint64_t total)>;

// Throws std::invalid_argument with sweep_config_error's message.
SweepResult run_precision_sweep(const SweepConfig& c, const SweepProgress& progress = {});

// The sweep of any set of grasps: grasp_at(i) for i < count, called from
// several threads at once (it must be safe to), each index once.
SweepFamilyResult sweep_grasps(const std::string& name, std::uint64_t count,
                               const std::function<Grasp(std::uint64_t)>& grasp_at, const std::string& kernel,
                               const std::vector<int>& bits, int threads,
                               const std::function<void(std::uint64_t done)>& progress = {});

// The upper half of the swept precisions: the least swept bits that is at
// least (lo + hi + 1) / 2; 0 for an empty list.
int upper_half_from(const std::vector<int>& bits);

// What a family's curve does over the range, from its error counts.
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

// A summary table per family, the error rate table (rows = bits, columns =
// families), and generated text saying, from the data, what each curve does.
void write_sweep_markdown(std::ostream& out, const SweepResult& r);

// Columns: kernel,family,bits,grasps,exact_force_closure,errors,error_rate,
// false_force_closure,missed_force_closure,no_verdict,exact_inputs,
// errors_exact_inputs,kernel_us_per_grasp
void write_sweep_csv(std::ostream& out, const SweepResult& r);

// {"sweep": {...}, "families": [{..., "curve": {...}, "points": [...]}]}
void write_sweep_json(std::ostream& out, const SweepResult& r);

// Error rate (log scale, with a separate row for zero) against bits, one
// polyline per family, legend.
Svg sweep_figure(const SweepResult& r);

// Writes sweep.md, sweep.csv, sweep.json, sweep.svg into `dir` (created if
// needed); returns the paths. Throws std::runtime_error on an I/O error.
std::vector<std::string> write_sweep_outputs(const SweepResult& r, const std::string& dir);

}  // namespace fc
