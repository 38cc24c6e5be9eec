// Whether a set of directions in R^3 lies in an open half-space: some d with
// d . e > 0 for every e. For the edges of a polyhedral friction cone this is
// "the cone is pointed" (and no edge is zero), which the `.grasps3` input
// contract requires (docs/input.md). By Gordan's theorem it is the same as
// "no nonnegative, nontrivial combination of the edges is zero", i.e. the
// origin is not in the convex hull of the edges.
//
// Decided exactly, in integers, with a certificate: the answer "pointed"
// comes with a direction d that has been checked against every edge. The
// search is Seidel's incremental idea specialised to this feasibility
// problem (see pointed_cone.cpp), O(K^3) dot products in the worst case and
// a few O(K) passes typically: K = 64 costs some 50 to 200 microseconds,
// where a Caratheodory enumeration would solve 635,376 four-subsets.
#pragma once

#include <optional>
#include <vector>

#include "corpus/3d/grasp3.hpp"

namespace fc {

// A direction d with d . e > 0 for every e in `directions`, exactly, or
// nullopt when there is none (a zero direction, two opposite ones, three
// positively spanning a plane, four around the origin, ...). An empty list
// gets (0, 0, 1). The d returned is an integer vector with coprime entries.
std::optional<Vec3Q> open_halfspace_direction(const std::vector<Vec3Q>& directions);

inline bool in_open_halfspace(const std::vector<Vec3Q>& directions) {
  return open_halfspace_direction(directions).has_value();
}

}  // namespace fc
