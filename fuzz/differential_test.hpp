// One grasp through the build under test and the exact reference, written
// once over the grasp type for both dimensions (fuzz/planar_dimension.cpp,
// fuzz/3d/spatial_dimension.cpp): the verdicts, and for a disagreement its
// line with the exact verdict, the rounding cause of a double build's error,
// and the shrunk grasp.
#pragma once

#include <utility>

#include "fuzz/campaign_dimension.hpp"

namespace fc {

// Build and Reference classify a G (Classifier, Classifier3) and are used
// by one thread. Ops gives, for G:
//   std::string line(const G&)                      its line (expected set), no newline
//   std::size_t size_bits(const G&)
//   bool input_rounding(const G&, bool exact)       for double builds
//   ShrinkResultOf<G> shrink(const G&, still, budget)
// The grasp is copied only for a disagreement (a copy of an exact grasp is
// dozens of allocations, more than a filtered verdict costs).
template <class G, class Build, class Reference, class Ops>
GraspOutcome differential_test(const G& tested, Build& build, Reference& reference, bool double_build,
                               int shrink_budget, const Ops& ops) {
  GraspOutcome o;
  o.got = build.classify(tested);
  o.exact = reference.classify(tested);
  o.filter = build.stats().filter;
  if (o.exact == Verdict::Undecided || !disagrees(o.got, o.exact == Verdict::ForceClosure)) return o;
  const bool exact = o.exact == Verdict::ForceClosure;
  G g = tested;
  g.expected = exact;
  if (double_build) o.input_rounding = ops.input_rounding(g, exact);
  o.line = ops.line(g);
  o.bits = ops.size_bits(g);
  if (shrink_budget > 0) {
    // A candidate the reference cannot decide is no disagreement.
    auto still = [&](const G& candidate) {
      const Verdict r = reference.classify(candidate);
      return r != Verdict::Undecided && disagrees(build.classify(candidate), r == Verdict::ForceClosure);
    };
    auto r = ops.shrink(g, still, shrink_budget);
    if (r.simplified) {
      r.grasp.expected = reference.classify(r.grasp) == Verdict::ForceClosure;
      o.shrunk_got = build.classify(r.grasp);
      o.shrunk_line = ops.line(r.grasp);
      o.shrunk_bits = ops.size_bits(r.grasp);
    }
  }
  return o;
}

}  // namespace fc
