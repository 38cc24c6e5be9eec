// Shrinking a spatial disagreement: given a 3D grasp on which a build and the
// exact reference disagree, look for a simpler one on which they still do, as
// fuzz/shrink.hpp does for planar grasps, and with its greedy search
// (fuzz/greedy_shrink.hpp).
//
// The size of a grasp is the total bit length of the numbers its `.grasps3`
// line holds: positions, normals and the one shared mu of a circular line;
// positions and every edge of a polyhedral line (all three contacts written
// with the same edge count K, a shorter cone padded by repeating its last
// edge, as the writer does). The whole-grasp moves first keep the exact
// verdict: each normal and edge to coprime integers, all positions times one
// positive rational to coprime integers, a translation putting a contact at
// the origin. Then moves that change the cone and need the reference to say
// the grasp still disagrees: a polyhedral edge dropped from every contact at
// once (K - 1 edges), or one contact's edge replaced by a copy of another of
// its edges; and number by number the simpler values. A candidate counts only
// if the `.grasps3` reader accepts its line (so no zero normal, mu <= 0 or
// edges that are not a pointed cone) and it is read back from that line.
#pragma once

#include <cstddef>
#include <functional>

#include "corpus/3d/grasp3.hpp"
#include "fuzz/greedy_shrink.hpp"

namespace fc {

// The total bit length of every numerator and denominator the grasp's line holds.
std::size_t grasp3_size_bits(const Grasp3& g);

using ShrinkResult3 = ShrinkResultOf<Grasp3>;

// still_disagrees(candidate) must be true iff the build under test and the
// reference disagree on it (a reference's `?` is no disagreement); it is
// called at most `budget` times. g itself is assumed to disagree.
ShrinkResult3 shrink_grasp3(const Grasp3& g, const std::function<bool(const Grasp3&)>& still_disagrees,
                            int budget = 400);

}  // namespace fc
