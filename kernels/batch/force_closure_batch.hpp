// The batch force-closure test: one verdict a lane of a GraspBatch (or a
// grasp of a span), each the verdict the one-grasp path (evaluate<Policy>,
// the Classifier of kernels/registry.hpp) gives the same grasp under the same
// kernel and precision, for every kernel and precision the catalogue offers.
//
// Where it is faster: ns-hom in double and filtered, and ns in double, run
// the vectorised lanes of kernels/batch/ns_lanes.hpp (AVX-512, AVX2 or plain
// SSE2, chosen at run time); the lanes they cannot decide on the generic
// path, and every other kernel and precision, run one grasp at a time. The
// filtered batch counts a lane it decides as decided by the static stage,
// as the one-grasp filtered path would; a lane it hands on is counted by
// that path.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "corpus/grasp.hpp"
#include "kernels/batch/grasp_batch.hpp"
#include "kernels/evaluate.hpp"
#include "kernels/registry.hpp"

namespace fc {

// verdicts.size must be batch.size. Throws std::invalid_argument for an
// unknown kernel, a precision it does not run in, a size mismatch, or a lane
// that is not a grasp (a value not finite, a zero normal, mu <= 0: the
// rules of docs/input.md). `stats`, if given, is added to (grasps,
// force_closure, undecided, and the filter stages).
void force_closure(const GraspBatch& batch, Span<Verdict> verdicts, std::string_view kernel,
                   const PrecisionChoice& precision, ClassifyStats* stats = nullptr);

// The same for exact grasps: those that are exactly doubles (exactly_doubles())
// go through the batch, the others (and N-contact grasps, for a kernel that
// takes them) one at a time. A three-contact kernel given an N-contact grasp
// throws std::invalid_argument, as Classifier::classify does.
void force_closure(Span<const Grasp> grasps, Span<Verdict> verdicts, std::string_view kernel,
                   const PrecisionChoice& precision, ClassifyStats* stats = nullptr);
// The same for grasps held elsewhere (the lines of a parsed chunk).
void force_closure(Span<const Grasp* const> grasps, Span<Verdict> verdicts, std::string_view kernel,
                   const PrecisionChoice& precision, ClassifyStats* stats = nullptr);

// The kernels whose batch is faster than their one-grasp loop in some
// precision (ns-hom: double, filtered; ns: double).
bool has_batch_lanes(std::string_view kernel);

// Which variant of the lanes runs: "avx512", "avx2" or "baseline" (plain
// SSE2 on x86-64, the compiler's default elsewhere); the widest this machine
// supports unless force_batch_lanes_target() chose another. On a machine
// with only the baseline, which is slower than one grasp at a time, no lanes
// run unless forced: "none (one grasp at a time)".
const char* batch_lanes_target();
// The variants this machine can run, widest first ("baseline" always).
std::vector<std::string> batch_lanes_targets();
// For tests and measurements: run the named variant from now on ("": the
// widest again). Throws std::invalid_argument for an unknown name or one
// this machine cannot run. Not for use while batches run on other threads.
void force_batch_lanes_target(std::string_view target);

// Adds b's counters to a (every filter stage included).
void add_classify_stats(ClassifyStats& a, const ClassifyStats& b);

}  // namespace fc
