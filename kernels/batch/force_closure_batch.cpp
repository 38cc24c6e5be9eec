#include "kernels/batch/force_closure_batch.hpp"

#include <CGAL/FPU.h>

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

// One clone a vector width, the widest the machine has chosen when the
// program starts (GCC's ifunc resolver): the build never assumes the
// machine it runs on.
#if defined(__GNUC__) && defined(__x86_64__)
#define FC_LANE_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define FC_LANE_CLONES
#endif

FC_LANE_CLONES void lanes_homogeneous_double(const GraspBatch& b, Verdict* out) {
  lane_blocks<batch::HomogeneousLanes, false>(b, out);
}
FC_LANE_CLONES void lanes_homogeneous_static(const GraspBatch& b, Verdict* out) {
  lane_blocks<batch::HomogeneousLanes, true>(b, out);
}
FC_LANE_CLONES void lanes_flagged_double(const GraspBatch& b, Verdict* out) {
  lane_blocks<batch::FlaggedLanes, false>(b, out);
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
  bool ok = true;
  for (int c = 0; c < 3; ++c) {
    const double *X = b.x[c], *Y = b.y[c], *NX = b.nx[c], *NY = b.ny[c], *MU = b.mu[c];
    bool all = true;
    for (std::size_t i = 0; i < b.size; ++i) {
      // v - v is 0 exactly when v is finite.
      const double finite = (X[i] - X[i]) + (Y[i] - Y[i]) + (NX[i] - NX[i]) + (NY[i] - NY[i]) + (MU[i] - MU[i]);
      all &= (finite == 0.0) & ((NX[i] != 0.0) | (NY[i] != 0.0)) & (MU[i] > 0.0);
    }
    ok &= all;
  }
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
  const bool lanes = (hom && (kind == Kind::Double || kind == Kind::Filtered)) || (paper && kind == Kind::Double);
  if (!lanes) {
    for (std::size_t i = 0; i < b.size; ++i) out[i] = one.classify(grasp_of(i));
    return;
  }

  if (paper) lanes_flagged_double(b, out);
  else if (kind == Kind::Double) lanes_homogeneous_double(b, out);
  else lanes_homogeneous_static(b, out);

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

const char* batch_lanes_target() {
#if defined(__GNUC__) && defined(__x86_64__)
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f")) return "avx512";
  if (__builtin_cpu_supports("avx2")) return "avx2";
#endif
  return "baseline";
}

}  // namespace fc
