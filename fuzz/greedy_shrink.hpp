// The greedy, bounded search both shrinkers run (planar fuzz/shrink.hpp,
// spatial fuzz/3d/shrink3.hpp), written once over the grasp type: first the
// whole-grasp moves, then number by number the simpler values of
// simpler_numbers.hpp, each candidate kept only if the reader accepts it, it
// has fewer bits than the best so far, and it still disagrees; repeated
// until a round improves nothing or the budget is spent.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include "fuzz/simpler_numbers.hpp"

namespace fc {

template <class G>
struct ShrinkResultOf {
  G grasp;                  // the simplest disagreeing grasp found (the input itself if none)
  bool simplified = false;  // it has fewer bits than the input
  int evaluations = 0;      // calls of still_disagrees
};

// Ops gives, for the grasp type G:
//   std::size_t size(const G&)               its bits, as its line holds them;
//   std::optional<G> read_back(const G&)     the grasp as the reader reads its line
//                                            back, nullopt if the reader refuses it;
//   std::vector<G> moves(const G&)           whole-grasp moves, simplest first;
//   std::vector<mpq_class*> slots(G&)        each number its line holds, once, in
//                                            an order that values alone do not change.
template <class G, class Ops>
ShrinkResultOf<G> greedy_shrink(const G& g, const std::function<bool(const G&)>& still_disagrees, int budget,
                                const Ops& ops) {
  ShrinkResultOf<G> r{g, false, 0};
  std::size_t size = ops.size(g);
  auto try_candidate = [&](const G& candidate) {
    if (r.evaluations >= budget) return false;
    if (ops.size(candidate) >= size) return false;  // cheap, before the reader
    std::optional<G> read = ops.read_back(candidate);
    if (!read) return false;
    const std::size_t s = ops.size(*read);
    if (s >= size) return false;
    ++r.evaluations;
    if (!still_disagrees(*read)) return false;
    r.grasp = std::move(*read);
    size = s;
    return true;
  };
  for (bool improved = true; improved && r.evaluations < budget;) {
    improved = false;
    for (const G& m : ops.moves(r.grasp)) improved |= try_candidate(m);
    const std::size_t slots = ops.slots(r.grasp).size();
    for (std::size_t k = 0; k < slots && r.evaluations < budget; ++k) {
      const mpq_class current = *ops.slots(r.grasp)[k];
      for (const mpq_class& v : simpler_values(current)) {
        G candidate = r.grasp;
        *ops.slots(candidate)[k] = v;
        if (try_candidate(candidate)) {
          improved = true;
          break;
        }
        if (r.evaluations >= budget) break;
      }
    }
  }
  r.simplified = size < ops.size(g);
  return r;
}

}  // namespace fc
