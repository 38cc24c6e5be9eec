// GJK's binary intersection query in wrench space R^6, van den Bergen's
// separating-axis variant (paper Sec. 4.1.3 and Sec. 6, Table V; G. van den
// Bergen, "A fast and robust GJK implementation for collision detection of
// convex objects", J. Graphics Tools 4(2), 1999), asked the force-closure
// question of a spatial three-contact grasp: is the origin in the convex hull
// of its primitive wrenches (f, p x f), the circular cones linearized by
// inscribed pyramids (kernels/3d/wrenches6.hpp)?
//
// Method, as the planar kernels/gjk/gjk.hpp, in dimension 6. The hull is A,
// the other object the point {0}, so the Minkowski difference is A and its
// support point in a direction u is the wrench maximising u.w. From v = w_0
// and an empty simplex W:
//
//     repeat
//       w := s_A(-v)                       (the wrench minimising v.w)
//       if v.w > 0 then return NOT FC      (v is a separating axis)
//       v := a point of conv(W + {w}) nearer the origin than v, and
//       W := its support subset            (the distance subalgorithm)
//     until |W| = 7 or v = 0               (origin enclosed: "FC")
//
// The distance subalgorithm is NOT Johnson's (127 subsets of seven slots):
// it is Wolfe's active-set least-squares method, kernels/3d/gjk6_simplex.hpp
// says why and how. It returns the nearest point of the hull of the subset
// it keeps, which is all GJK's correctness and termination need.
//
// What it cannot distinguish (the paper says so of GJK). The early-out is
// the strict test v.w > 0, so an origin ON the hull's boundary (on a facet,
// or inside a hull of lower dimension, e.g. collinear contacts, whose
// wrenches all lie in a hyperplane) is never separated: the iteration runs
// until v = 0 and reports FC, where the force-closure meaning (docs/input.md,
// "3D grasps") says NOT FC. GJK answers "origin in the CLOSED hull".
// tests/test_3d_gjk6.cpp builds such a grasp and checks that it says FC.
// A FullSimplex stop is the one verdict that certifies an interior origin
// (seven affinely independent wrenches with positive barycentric
// coordinates of the origin), up to rounding.
//
// Double only (the paper's setting), with van den Bergen's termination test
// |v|^2 <= eps_tol * max{|y|^2 : y in W}, eps_tol = tolerance_ulps * 2^-52
// (100 by default, as the planar kernel), relative to the largest simplex
// point, i.e. to the torques where they dominate. Stops that exist only for
// rounded arithmetic: "stalled" (|v| did not decrease, the support point is
// already in W, or the subalgorithm found it affinely dependent on W or
// dropped it at once) and the iteration cap. Both answer NOT FC: no
// separating axis was found, but neither was an enclosure.
//
// Cost (thread CPU time, 10,000 generic sphere grasps of 48 wrenches, a
// loaded 2-core machine): about 2 us a test once the wrenches are computed,
// where the planar GJK takes 180-250 ns a circle grasp; computing the
// wrenches (primitive_wrenches6: rationals to double, 48 sines and cosines,
// allocation) costs 4 to 12 us more. Thread safe: no shared state.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "corpus/3d/grasp3.hpp"
#include "kernels/3d/wrenches6.hpp"

namespace fc {

// Exact GJK visits each support subset at most once; rounding can make it
// wander. A guard only: runs took at most 22 iterations (7 on average) on
// 4,000 generic sphere grasps (mu 1120/6351 and 1).
inline constexpr int kGjk6MaxIterations = 256;
inline constexpr double kGjk6ToleranceUlps = 100.0;

enum class Gjk6Stop : std::uint8_t {
  SeparatingAxis,  // v.w > 0: NOT FC
  FullSimplex,     // seven wrenches enclose the origin: FC
  ZeroVector,      // |v|^2 <= eps_tol max|y|^2: FC (possibly a boundary origin)
  Stalled,         // rounding only: no progress; NOT FC
  IterationCap,    // rounding only: max_iterations reached; NOT FC
};

struct Gjk6Outcome {
  bool force_closure = false;
  Gjk6Stop stop = Gjk6Stop::IterationCap;
  int iterations = 0;
};

struct Gjk6Options {
  int max_iterations = kGjk6MaxIterations;
  double tolerance_ulps = kGjk6ToleranceUlps;
};

// Is the origin in the (closed, see above) hull of the n >= 1 wrenches?
Gjk6Outcome gjk6_intersect(const Wrench6d* w, std::size_t n, const Gjk6Options& options = {});
inline Gjk6Outcome gjk6_intersect(const std::vector<Wrench6d>& w, const Gjk6Options& options = {}) {
  return gjk6_intersect(w.data(), w.size(), options);
}

// The kernel: the grasp's primitive wrenches, every circular cone linearized
// by its inscribed pyramid of `facets` edges.
bool gjk6_force_closure(const Grasp3& g, int facets = kDefaultPyramidFacets);

}  // namespace fc
