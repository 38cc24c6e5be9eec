// The paper's Table VI: every triple of one object's contacts tested with
// and without pair pruning (kernels/3d/pair_pruning.hpp), in double and in
// the filtered policy (whose verdicts are exact). With pruning, the pairs are
// tested first (their time counts); a triple is considered only if its three
// pairs were kept, and tested (ns) only if its third cone crosses the
// contact plane. The funnel: pairs -> kept pairs -> candidate triples (all
// three pairs kept) -> tested triples -> force-closure triples.
//
// The filtered pruned force-closure count must equal the unpruned one (the
// safety proof in pair_pruning.hpp); run_table6 throws std::logic_error if
// it does not.
#pragma once

#include <gmpxx.h>

#include <cstdint>
#include <functional>
#include <string>

#include "reports/3d/object3.hpp"

namespace fc {

struct Table6Options {
  int threads = 0;  // 0: all hardware threads
  int passes = 1;   // each time is the best of this many passes
};

// One precision's pruned run.
struct PrunedRun {
  std::uint64_t kept_pairs = 0, candidate_triples = 0, tested_triples = 0, force_closure = 0;
  std::uint64_t fallbacks = 0;  // exact reruns (filtered only): pairs and triples
  double time_s = 0;
};

struct UnprunedRun {
  std::uint64_t force_closure = 0, fallbacks = 0;
  double time_s = 0;
};

struct Table6Row {
  std::string object;
  std::uint64_t contacts = 0, pairs = 0, triples = 0;
  PrunedRun pruned_filtered, pruned_double;
  UnprunedRun unpruned_filtered, unpruned_double;

  double pair_rejection() const { return pairs ? 1.0 - double(pruned_filtered.kept_pairs) / double(pairs) : 0; }
  double exec_reduction() const {
    return pruned_filtered.tested_triples ? double(triples) / double(pruned_filtered.tested_triples) : 0;
  }
};

// stage: "pruned filtered", "unpruned double", ...; done / total triples.
using Table6Progress = std::function<void(const std::string& stage, std::uint64_t done, std::uint64_t total)>;

Table6Row run_table6(const Object3Input& object, const mpq_class& mu, const Table6Options& options = {},
                     const Table6Progress& progress = {});

}  // namespace fc
