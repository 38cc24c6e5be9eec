// The paper's Table V: seeded random triples of one object's contacts
// (three distinct contacts each, no pruning) through ns in double, the 6D
// peers (gjk, zc, zw, qhull, lp; a circular cone becomes its inscribed
// pyramid of `facets` edges, computed once per contact like their wrenches)
// and ns in the filtered policy, whose verdicts are exact and are the truth
// of every triple. Beyond the paper:
//  * the truth is cross-checked against the independent hull-exact on a
//    seeded sample and on every triple where some method disagrees with it;
//    a contradiction is a bug (Table5Row::reference_contradictions, which
//    the command reports loudly and fails on);
//  * each method's errors are split by the exact verdict of what it was
//    given: for a peer, the exact grasp of its pyramids (positions rounded to
//    double, the double pyramid edges taken exactly): if that already differs
//    from the truth, the error is one of *linearization*; for ns in double,
//    the exact grasp of its rounded input (*input rounding*); otherwise the
//    error is *arithmetic*;
//  * a peer slower than `slow_us` a test (probed on the first triples) runs
//    on a prefix of the triples (a seeded random subsample, since the
//    triples are random), its total time extrapolated and marked.
// The exact verdicts are stored in the verdict cache (reports/verdict_cache)
// and, when a valid file is found, compared with the fresh filtered run.
#pragma once

#include <gmpxx.h>

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "reports/3d/object3.hpp"

namespace fc {

struct Table5Options {
  std::uint64_t triples = 10000000;
  std::uint64_t seed = 1;
  std::uint64_t crosscheck = 10000;     // seeded hull-exact sample
  std::uint64_t slow_subsample = 100000;
  std::uint64_t qhull_subsample = 500;  // qhull takes 10-100 ms a test
  double slow_us = 2.0;
  int facets = 16;
  int threads = 0;
  std::string cache_dir;  // "" = no cache
  std::size_t wrong_examples = 3;
};

using Triple3 = std::array<std::uint32_t, 3>;

struct Method5 {
  std::string name, precision;
  std::uint64_t run_on = 0;  // triples it ran on (a prefix)
  bool subsampled = false;
  double measured_s = 0;  // wall time on run_on triples
  double time_s = 0;      // for all triples (extrapolated if subsampled)
  std::uint64_t force_closure = 0, errors = 0, errors_given = 0, errors_arithmetic = 0;
  std::uint64_t false_force_closure = 0, missed_force_closure = 0;
  std::vector<Triple3> wrong;  // a few wrong triples (contact indices)
  std::vector<std::uint8_t> wrong_given;  // for each: was it a linearization / input-rounding error
};

struct Table5Row {
  std::string object;
  std::uint64_t contacts = 0, triples = 0, exact_force_closure = 0;
  bool cache_hit = false;
  std::uint64_t reference_checked = 0, reference_undecided = 0, reference_contradictions = 0;
  std::vector<Triple3> contradictions;  // the first few
  std::vector<Method5> methods;         // ns double, gjk, zc, zw, qhull, lp, ns filtered
  const Method5* method(const std::string& name, const std::string& precision) const;
};

using Table5Progress = std::function<void(const std::string& stage, std::uint64_t done, std::uint64_t total)>;
using Table5Log = std::function<void(const std::string& line)>;

// The seeded random triples (three distinct contacts each, sorted), the same
// on every machine for (n, count, seed).
std::vector<Triple3> random_triples(std::size_t n, std::uint64_t count, std::uint64_t seed);

Table5Row run_table5(const Object3Input& object, const mpq_class& mu, const Table5Options& options = {},
                     const Table5Progress& progress = {}, const Table5Log& log = {});

}  // namespace fc
