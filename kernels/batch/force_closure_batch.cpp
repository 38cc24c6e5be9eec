#include "kernels/batch/force_closure_batch.hpp"

#include <CGAL/FPU.h>

#include <atomic>
#include <cstdint>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "kernels/batch/ns_lanes.hpp"
#include "kernels/ns/ns.hpp"

namespace fc {

namespace {


template <class Lanes, bool Static>
FC_LANES_INLINE void lane_blocks(const GraspBatch& b, Verdict* out) {
  for (std::size_t begin = 0; begin < b.size; begin += batch::kLaneBlock)
    batch::ns_lane_block<Lanes, Static>(b, begin, std::min(batch::kLaneBlock, b.size - begin), out + begin);
}

// The three lane builds the batch runs.
enum class LaneModel { HomogeneousDouble, HomogeneousStatic, FlaggedDouble };

FC_LANES_INLINE void lane_model_blocks(LaneModel model, const GraspBatch& b, Verdict* out) {
  switch (model) {
    case LaneModel::HomogeneousDouble: return lane_blocks<batch::HomogeneousLanes, false>(b, out);
    case LaneModel::HomogeneousStatic: return lane_blocks<batch::HomogeneousLanes, true>(b, out);
    case LaneModel::FlaggedDouble: return lane_blocks<batch::FlaggedLanes, false>(b, out);
  }
}

// One variant a vector width, each its own function so that a test can run
// every one the machine has; the widest the machine supports runs unless a
// test forces another (force_batch_lanes_target). The build never assumes
// the machine it runs on: the run-time check picks.
#if defined(__GNUC__) && defined(__x86_64__)
#define FC_LANES_X86 1
__attribute__((target("avx512f"))) void lanes_avx512(LaneModel model, const GraspBatch& b, Verdict* out) {
  lane_model_blocks(model, b, out);
}
__attribute__((target("avx2"))) void lanes_avx2(LaneModel model, const GraspBatch& b, Verdict* out) {
  lane_model_blocks(model, b, out);
}
#endif
void lanes_baseline(LaneModel model, const GraspBatch& b, Verdict* out) { lane_model_blocks(model, b, out); }

// Widest first; index in kLaneTargets.
constexpr const char* kLaneTargets[] = {"avx512", "avx2", "baseline"};
constexpr int kBaselineTarget = 2;

bool lane_target_supported(int t) {
#if defined(FC_LANES_X86)
  __builtin_cpu_init();
  if (t == 0) return __builtin_cpu_supports("avx512f");
  if (t == 1) return __builtin_cpu_supports("avx2");
#endif
  return t == kBaselineTarget;
}

int widest_lane_target() {
  static const int widest = [] {
    int t = 0;
    while (!lane_target_supported(t)) ++t;
    return t;
  }();
  return widest;
}

std::atomic<int> forced_lane_target{-1};

int lane_target() {
  const int forced = forced_lane_target.load(std::memory_order_relaxed);
  return forced >= 0 ? forced : widest_lane_target();
}

// Without AVX2 the lanes lose: the SSE2 build of a block is about three
// times slower than the one-grasp path (measured), so unless a test forces
// the baseline variant, such a machine runs one grasp at a time.
bool lanes_pay() { return forced_lane_target.load(std::memory_order_relaxed) >= 0 || widest_lane_target() != kBaselineTarget; }

void run_lane_model(LaneModel model, const GraspBatch& b, Verdict* out) {
  switch (lane_target()) {
#if defined(FC_LANES_X86)
    case 0: return lanes_avx512(model, b, out);
    case 1: return lanes_avx2(model, b, out);
#endif
    default: return lanes_baseline(model, b, out);
  }
}

// Lane i as the cone grasp the one-grasp build makes of its exact grasp:
// from_rational<NT> of a double is that double (a point interval), and the
// edges are the same operations (kernels/cone_grasp.hpp).
template <class NT>
ConeGrasp<NT> lane_cone_grasp(const GraspBatch& b, std::size_t i) {
  ConeGrasp<NT> g;
  for (int c = 0; c < 3; ++c) {
    ConeContact<NT>& o = g.c[c];
    o.x = NT(b.x[c][i]);
    o.y = NT(b.y[c][i]);
    const NT nx(b.nx[c][i]), ny(b.ny[c][i]), mu(b.mu[c][i]);
    o.lx = nx - mu * ny;
    o.ly = ny + mu * nx;
    o.rx = nx + mu * ny;
    o.ry = ny - mu * nx;
  }
  return g;
}

// The rules of docs/input.md on every lane: first one pass without branches
// (the compiler vectorises it), then, only if it failed, the search for the
// first lane at fault.
bool lane_ok(const GraspBatch& b, std::size_t i, int c, const char** problem) {
  const double v[5] = {b.x[c][i], b.y[c][i], b.nx[c][i], b.ny[c][i], b.mu[c][i]};
  for (double d : v)
    if (!std::isfinite(d)) return *problem = "a value that is not finite", false;
  if (v[2] == 0 && v[3] == 0) return *problem = "zero normal", false;
  if (!(v[4] > 0)) return *problem = "mu must be > 0", false;
  return true;
}

void check_lanes(const GraspBatch& b) {
  // Truth values as 64-bit integers, one a lane: the vectoriser takes these
  // (a chain of bools it does not, and the scalar loop costs as much as the
  // lanes themselves).
  std::int64_t bad = 0;
  for (int c = 0; c < 3; ++c) {
    const double *X = b.x[c], *Y = b.y[c], *NX = b.nx[c], *NY = b.ny[c], *MU = b.mu[c];
    for (std::size_t i = 0; i < b.size; ++i) {
      // v - v is 0 exactly when v is finite.
      const double finite = (X[i] - X[i]) + (Y[i] - Y[i]) + (NX[i] - NX[i]) + (NY[i] - NY[i]) + (MU[i] - MU[i]);
      bad |= std::int64_t{!(finite == 0.0)} | (std::int64_t{NX[i] == 0.0} & std::int64_t{NY[i] == 0.0}) |
             std::int64_t{!(MU[i] > 0.0)};
    }
  }
  const bool ok = bad == 0;
  if (ok) return;
  const char* problem = nullptr;
  for (std::size_t i = 0; i < b.size; ++i)
    for (int c = 0; c < 3; ++c)
      if (!lane_ok(b, i, c, &problem))
        throw std::invalid_argument("lane " + std::to_string(i) + ", contact " + std::to_string(c + 1) + ": " +
                                    problem);
}

// The lanes of b into out; originals[i], if given, is lane i's exact grasp
// (else it is made from the lane when the one-grasp path needs it).
void run_lanes(const GraspBatch& b, const Grasp* const* originals, Verdict* out, Classifier& one,
               ClassifyStats& own) {
  using Kind = PrecisionChoice::Kind;
  const std::string& name = one.kernel().name;
  const Kind kind = one.precision().kind;
  Grasp scratch;
  auto grasp_of = [&](std::size_t i) -> const Grasp& {
    if (originals) return *originals[i];
    lane_grasp(b, i, scratch);
    return scratch;
  };
  auto count = [&own](Verdict v) {
    ++own.grasps;
    own.force_closure += v == Verdict::ForceClosure;
    own.undecided += v == Verdict::Undecided;
  };

  const bool hom = name == "ns-hom", paper = name == "ns";
  if ((hom || paper) && kind == Kind::Interval) {
    // evaluate<Interval>, one rounding-mode guard for the whole batch.
    CGAL::Protect_FPU_rounding<true> upward;
    for (std::size_t i = 0; i < b.size; ++i) {
      const ConeGrasp<Interval> g = lane_cone_grasp<Interval>(b, i);
      try {
        out[i] = verdict(hom ? NsHomogeneousKernel{}(g) : NsKernel{}(g));
      } catch (const Uncertain&) {
        out[i] = Verdict::Undecided;
      }
      count(out[i]);
    }
    return;
  }
  if (paper && kind == Kind::Filtered) {
    // The filtered policy of a kernel with divisions starts with the bounded
    // stage on the double input (kernels/evaluate.hpp): tried here on the
    // lane's doubles, which from_rational<BoundedDouble> gives exactly; the
    // lanes it cannot decide take the whole one-grasp path, which tries that
    // stage again and counts what then decides.
    for (std::size_t i = 0; i < b.size; ++i) {
      try {
        out[i] = verdict(NsKernel{}(lane_cone_grasp<BoundedDouble>(b, i)));
        ++own.filter.evaluations;
        own.filter.count(FilterStage::Bounded);
        count(out[i]);
      } catch (const Uncertain&) {
        out[i] = one.classify(grasp_of(i));
      }
    }
    return;
  }
  const bool lanes =
      lanes_pay() && ((hom && (kind == Kind::Double || kind == Kind::Filtered)) || (paper && kind == Kind::Double));
  if (!lanes) {
    for (std::size_t i = 0; i < b.size; ++i) out[i] = one.classify(grasp_of(i));
    return;
  }

  run_lane_model(paper                ? LaneModel::FlaggedDouble
                 : kind == Kind::Double ? LaneModel::HomogeneousDouble
                                        : LaneModel::HomogeneousStatic,
                 b, out);

  std::uint64_t decided = 0, force_closure = 0;
  for (std::size_t i = 0; i < b.size; ++i) {
    decided += out[i] != batch::kFallback;
    force_closure += out[i] == Verdict::ForceClosure;
  }
  own.grasps += decided;
  own.force_closure += force_closure;
  if (kind == Kind::Filtered) {
    own.filter.evaluations += decided;
    own.filter.decided[static_cast<int>(FilterStage::Static)] += decided;
  }
  if (decided == b.size) return;
  for (std::size_t i = 0; i < b.size; ++i) {
    if (out[i] != batch::kFallback) continue;
    if (kind == Kind::Double) {
      // The one-grasp double build, on the lane's own doubles.
      const ConeGrasp<double> g = lane_cone_grasp<double>(b, i);
      out[i] = verdict(paper ? NsKernel{}(g) : NsHomogeneousKernel{}(g));
      count(out[i]);
    } else {
      out[i] = one.classify(grasp_of(i));  // the filtered one-grasp path: its stages, counted
    }
  }
}

}  // namespace

void add_classify_stats(ClassifyStats& a, const ClassifyStats& b) {
  a.grasps += b.grasps;
  a.force_closure += b.force_closure;
  a.undecided += b.undecided;
  a.filter.evaluations += b.filter.evaluations;
  a.filter.fallbacks += b.filter.fallbacks;
  for (int s = 0; s < kFilterStages; ++s) a.filter.decided[s] += b.filter.decided[s];
  a.library_precision_errors += b.library_precision_errors;
}

void force_closure(const GraspBatch& batch, Span<Verdict> verdicts, std::string_view kernel,
                   const PrecisionChoice& precision, ClassifyStats* stats) {
  if (verdicts.size != batch.size)
    throw std::invalid_argument("batch of " + std::to_string(batch.size) + " grasps but room for " +
                                std::to_string(verdicts.size) + " verdicts");
  Classifier one(kernel, precision);
  check_lanes(batch);
  ClassifyStats own;
  run_lanes(batch, nullptr, verdicts.data, one, own);
  if (stats) {
    add_classify_stats(*stats, own);
    add_classify_stats(*stats, one.stats());
  }
}

void force_closure(Span<const Grasp> grasps, Span<Verdict> verdicts, std::string_view kernel,
                   const PrecisionChoice& precision, ClassifyStats* stats) {
  std::vector<const Grasp*> pointers(grasps.size);
  for (std::size_t i = 0; i < grasps.size; ++i) pointers[i] = &grasps[i];
  force_closure(Span<const Grasp* const>(pointers.data(), pointers.size()), verdicts, kernel, precision, stats);
}

void force_closure(Span<const Grasp* const> grasps, Span<Verdict> verdicts, std::string_view kernel,
                   const PrecisionChoice& precision, ClassifyStats* stats) {
  if (verdicts.size != grasps.size)
    throw std::invalid_argument(std::to_string(grasps.size) + " grasps but room for " +
                                std::to_string(verdicts.size) + " verdicts");
  Classifier one(kernel, precision);
  GraspBatchStorage storage;
  storage.reserve(grasps.size);
  std::vector<const Grasp*> originals;
  std::vector<std::size_t> index;
  for (std::size_t i = 0; i < grasps.size; ++i) {
    if (exactly_doubles(*grasps[i])) {
      storage.push_back(*grasps[i]);
      originals.push_back(grasps[i]);
      index.push_back(i);
    } else {
      verdicts[i] = one.classify(*grasps[i]);
    }
  }
  std::vector<Verdict> lane_verdicts(index.size());
  ClassifyStats own;
  run_lanes(storage.view(), originals.data(), lane_verdicts.data(), one, own);
  for (std::size_t j = 0; j < index.size(); ++j) verdicts[index[j]] = lane_verdicts[j];
  if (stats) {
    add_classify_stats(*stats, own);
    add_classify_stats(*stats, one.stats());
  }
}

bool has_batch_lanes(std::string_view kernel) { return kernel == "ns-hom" || kernel == "ns"; }

const char* batch_lanes_target() { return lanes_pay() ? kLaneTargets[lane_target()] : "none (one grasp at a time)"; }

std::vector<std::string> batch_lanes_targets() {
  std::vector<std::string> out;
  for (int t = 0; t <= kBaselineTarget; ++t)
    if (lane_target_supported(t)) out.emplace_back(kLaneTargets[t]);
  return out;
}

void force_batch_lanes_target(std::string_view target) {
  if (target.empty()) {
    forced_lane_target.store(-1);
    return;
  }
  for (int t = 0; t <= kBaselineTarget; ++t) {
    if (target != kLaneTargets[t]) continue;
    if (!lane_target_supported(t))
      throw std::invalid_argument("this machine cannot run the " + std::string(target) + " lanes");
    forced_lane_target.store(t);
    return;
  }
  throw std::invalid_argument("no lane variant named " + std::string(target));
}

}  // namespace fc
