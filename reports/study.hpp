// The study of the paper's Sec. 4.2 (Tables I-IV): for each test object and
// friction coefficient, every kernel that runs in double is timed on every
// triple of sampled contacts and its verdicts are compared with the exact
// reference's (hull_exact_force_closure on the exact grasp).
//
// run_study() is the counting core: it does no I/O of its own except the
// verdict cache files it is told to use (StudyOptions::cache_dir), and it
// talks to its caller only through StudyCallbacks. Writers of tables, data
// files and figures are separate (reports/study_output.hpp,
// reports/figures.hpp).
//
// How each number is obtained:
//  * contacts: sample_contacts(object, n, seed, mu), exact rationals;
//  * timing: the n contacts are converted once to ConeContact<double>
//    (to_cone_contact<double>: each input number rounded to nearest, cone
//    edges computed in double as a double build would); each ConeGrasp<double>
//    is assembled from three of them inside the timed loop (a copy), and each
//    kernel's double_fn runs on all triples i < j < k in a parallel loop over
//    i (dynamic schedule), storing its verdicts. time_s is the wall time of
//    that loop with all threads (the best of several passes when one pass is
//    shorter than min_timing_s, so small runs are not all noise); pct_of_ns = 100 * time / time of NS;
//  * exact verdicts: hull-exact at precision exact on the exact grasp, the
//    triples (i, j, *) in one call of the batch API (fc::force_closure of
//    kernels/batch/force_closure_batch.hpp), in parallel, cached on disk
//    (reports/verdict_cache.hpp); the split's rounded grasps likewise;
//  * errors: triples where a kernel's verdict differs from the exact one;
//    each is split by the exact verdict of the ROUNDED grasp (every number of
//    the exact grasp rounded to the nearest double, then taken exactly): if
//    that already differs from the truth the error is "input rounding" (no
//    double build could have got it right), else "arithmetic".
#pragma once

#include <gmpxx.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "corpus/grasp.hpp"
#include "kernels/registry.hpp"

namespace fc {

// A kernel as the study runs it: a name and its double instantiation.
struct StudyKernel {
  std::string name;
  DoubleKernelFn fn = nullptr;
};

// The paper's columns, in its order: ns, bm, llc, gjk, liu, zc, zw.
const std::vector<std::string>& paper_kernel_order();

// The catalogue's kernels that run in double (KernelInfo::double_fn), the
// paper's seven first in its order when present, then the others in
// catalogue order. With `names` non-empty, just those (in the same order;
// matched case-insensitively); throws std::invalid_argument naming the known
// ones for an unknown name or a kernel without a double build.
std::vector<StudyKernel> study_kernels(const std::vector<std::string>& names = {});

// One contact set of the study: what sample_contacts gave for an object.
// Tests may build their own (any contacts; `object` names it in the cache).
struct ContactSet {
  std::string object;
  mpq_class mu;
  std::uint64_t seed = 0;
  std::vector<Contact> contacts;
};

struct StudyOptions {
  std::vector<std::string> objects;  // as find_test_object accepts; empty = all nine
  std::vector<mpq_class> mus = {mpq_class(1120, 6351), mpq_class(3, 4)};
  int n = 200;
  std::uint64_t seed = 1;
  std::vector<StudyKernel> kernels;      // empty = study_kernels()
  std::vector<ContactSet> contact_sets;  // non-empty: used instead of objects x mus
  int threads = 0;                       // 0 = all hardware threads
  std::string cache_dir;                 // "" = no verdict cache
  int timing_passes = 1;                 // time_s is the best of at least this many passes,
  double min_timing_s = 0.05;            // and of more (at most 50) until the passes took this long
  bool split_errors = true;              // compute input rounding / arithmetic
  std::size_t wrong_examples = 4;        // wrong triples kept per kernel and case
  bool keep_exact_verdicts = true;       // CaseResult::exact_verdicts (one byte a triple)
};

struct StudyProgress {
  std::size_t case_index = 0, case_count = 0;  // 0-based case
  std::string object, mu;
  std::string stage;  // "exact", "kernel NAME", "split"
  std::uint64_t done = 0, total = 0;
};

struct StudyCallbacks {
  // Called from one thread at a time, often (throttle in the callback).
  std::function<void(const StudyProgress&)> progress;
  // One line of news: a cache file refused and rebuilt, a case finished.
  std::function<void(const std::string&)> log;
};

struct KernelCaseResult {
  std::string kernel;
  double time_s = 0;
  std::uint64_t force_closure = 0;  // triples it calls force closure
  std::uint64_t errors = 0;
  std::uint64_t errors_input_rounding = 0;
  std::uint64_t errors_arithmetic = 0;
  std::uint64_t false_force_closure = 0;   // says force closure, truth says not
  std::uint64_t missed_force_closure = 0;  // says not, truth says force closure
  std::vector<std::uint64_t> wrong_examples;  // triple indices, ascending
};

struct CaseResult {
  std::string object;
  mpq_class mu;
  std::uint64_t seed = 0;
  int n = 0;
  std::vector<Contact> contacts;
  std::uint64_t contact_checksum = 0;
  std::uint64_t triples = 0;
  std::uint64_t exact_force_closure = 0;
  bool cache_hit = false;
  double exact_time_s = 0;  // 0 when the verdicts came from the cache
  // The exact verdict (0/1) of every triple in triple_index order, if
  // StudyOptions::keep_exact_verdicts.
  std::vector<std::uint8_t> exact_verdicts;
  std::vector<KernelCaseResult> kernels;  // in StudyResult::kernel_names order

  const KernelCaseResult* kernel(std::string_view name) const;
  std::string mu_text() const { return mu.get_str(); }
};

struct StudyCounters {
  std::uint64_t exact_evaluations = 0;    // hull_exact calls on exact triples
  std::uint64_t rounded_evaluations = 0;  // hull_exact calls on rounded triples
  std::uint64_t cache_hits = 0;
  std::uint64_t cache_misses = 0;    // no file
  std::uint64_t cache_rebuilds = 0;  // a file was refused (corrupt, wrong key)
  std::uint64_t cache_writes = 0;
};

struct StudyResult {
  std::vector<std::string> kernel_names;
  std::vector<CaseResult> cases;  // objects x mus, object-major
  StudyCounters counters;
  int threads = 1;
  int n = 0;
  std::uint64_t seed = 0;
  double wall_s = 0;
  std::vector<std::string> cache_messages;  // as passed to log

  const CaseResult* find_case(std::string_view object, const mpq_class& mu) const;
  std::vector<mpq_class> mus() const;         // in order of first appearance
  std::vector<std::string> objects() const;   // likewise
};

// Throws std::invalid_argument for an unknown object, n < 3, mu <= 0, an
// empty kernel list or a kernel without a function. A cache file that cannot
// be written is reported through callbacks.log and the study goes on.
StudyResult run_study(const StudyOptions& options, const StudyCallbacks& callbacks = {});

// The contact sets run_study would use for `options`.
std::vector<ContactSet> study_contact_sets(const StudyOptions& options);

}  // namespace fc
