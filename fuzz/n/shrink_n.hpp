// Shrinking an N-contact disagreement: given a grasp of `n` line on which a
// build and the exact reference disagree, look for a simpler one on which
// they still do, with the greedy search of fuzz/greedy_shrink.hpp (as the
// planar fuzz/shrink.hpp and spatial fuzz/3d/shrink3.hpp do).
//
// The size of a grasp is the total bit length of the numbers its `n` line
// holds (x, y, nx, ny, mu of every contact), so a contact dropped makes it
// smaller. The whole-grasp moves first keep the exact verdict: every normal
// to coprime integers, all positions times one positive rational to coprime
// integers, a translation putting one of the first contacts at the origin.
// Then the moves that change the grasp and need the reference to say it
// still disagrees: contacts dropped, in halves, quarters, eighths and (for
// a grasp of at most kSingleDropContacts contacts) one at a time, never down
// to no contact; and number by number the simpler values. A candidate counts
// only if the `.grasps` reader accepts its `n` line (no zero normal, mu >= 0)
// and it is read back from that line.
#pragma once

#include <cstddef>
#include <functional>

#include "corpus/n/n_grasp.hpp"
#include "fuzz/greedy_shrink.hpp"

namespace fc {

// Grasps of at most this many contacts also try dropping each contact alone
// (a larger one first halves itself: one drop an evaluation is too dear).
inline constexpr std::size_t kSingleDropContacts = 16;

// The total bit length of every numerator and denominator the grasp's line holds.
std::size_t n_grasp_size_bits(const NGrasp& g);

using ShrinkResultN = ShrinkResultOf<NGrasp>;

// still_disagrees(candidate) must be true iff the build under test and the
// reference disagree on it; it is called at most `budget` times. g itself
// is assumed to disagree.
ShrinkResultN shrink_n_grasp(const NGrasp& g, const std::function<bool(const NGrasp&)>& still_disagrees,
                             int budget = 400);

}  // namespace fc
