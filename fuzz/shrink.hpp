// Shrinking a disagreement: given a grasp on which a build and the exact
// reference disagree, look for a simpler grasp on which they still disagree,
// so a person can read the case (and a regression file stays small).
//
// Simpler means fewer bits: the size of a grasp is the total bit length of
// the numerators and denominators of its numbers. The search is greedy and
// bounded: whole-grasp moves that keep the exact verdict (translating a
// contact to the origin, scaling positions by a power of two, reducing each
// normal or cone edge to coprime integers), then, number by number, simpler
// values (0, ±1, the nearest integers, continued-fraction convergents,
// roundings to fewer significant bits), each accepted only if the grasp is
// one the .grasps reader accepts and still disagrees.
#pragma once

#include <cstddef>
#include <functional>

#include "corpus/grasp.hpp"
#include "fuzz/greedy_shrink.hpp"

namespace fc {

// The total bit length of every numerator and denominator of the grasp.
std::size_t grasp_size_bits(const Grasp& g);

// grasp: the simplest disagreeing grasp found (g itself if none);
// simplified: grasp_size_bits(grasp) < grasp_size_bits(g).
using ShrinkResult = ShrinkResultOf<Grasp>;

// still_disagrees(candidate) must return true iff the build under test and
// the reference disagree on the candidate. It is called at most `budget`
// times. g itself is assumed to disagree.
ShrinkResult shrink_grasp(const Grasp& g, const std::function<bool(const Grasp&)>& still_disagrees,
                          int budget = 400);

}  // namespace fc
