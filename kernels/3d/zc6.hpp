// Zheng and Chew's numerical ray shooting in wrench space R^6 (paper
// Sec. 4.1.5 and Sec. 6, Table V; Y. Zheng and C.-M. Chew, "A numerical
// solution to the ray-shooting problem and its applications in robotic
// grasping", ICRA 2009; "Distance between a point and a convex cone in
// n-dimensional space: computation and applications", IEEE T-RO 25(6),
// 2009), on the primitive wrenches of a spatial three-contact grasp, the
// circular cones linearized by inscribed pyramids (kernels/3d/wrenches6.hpp).
//
// The formulation is the planar kernel's (kernels/zc/zc.hpp, which gives the
// reasoning at length), in dimension 6:
//   P = the centroid c of the wrenches; the ray is q(t) = c + t (O - c), so
//   O is t = 1 and the exit point X is t* = max{t : q(t) in H}, H the hull of
//   the wrenches; FC iff t* > 1.
//   Newton's method on f(t) = dist(q(t), H) from the right, a cutting-plane
//   method: Gilbert's distance iteration (GJK's distance form, with the 6D
//   subalgorithm of kernels/3d/gjk6_simplex.hpp) gives the approximate
//   closest point x_k of H and the normal n_k = q_k - x_k; the next iterate
//   is where the ray meets the supporting plane {y : n_k.y = max_i n_k.w_i}.
//   Every such plane supports H whatever the accuracy of x_k, so t_k >= t*.
//   Stops:  t_k <= 1 -> NOT FC (a supporting plane at or before O);
//           dist(q_k, H) <= epsilon |q_k - P| -> FC (then t_k > 1);
//           the cut does not move q_k, or its normal does not face the ray
//           (rounding only) -> FC, again with t_k > 1.
//   Gilbert's iteration stops at relative duality gap epsilon:
//   |v|^2 - v.w <= epsilon |v|^2.
//   Before shooting, H must be full-dimensional (else O is never interior).
//   The planar kernel compares the largest |det| of wrench triples with the
//   spread; over 48 wrenches in R^6 that is C(48, 6) = 12 million 6x6
//   determinants, so instead: the scatter matrix M = sum_i (w_i - c)(w_i - c)^T
//   is factored by Cholesky with diagonal pivoting, in units where the
//   largest force and torque deviations are about 1 (powers of two), and H
//   is full-dimensional iff the sixth pivot (n times the mean-square width
//   of the wrenches in the thinnest direction left) exceeds
//   kZc6RankTolerance * trace(M). A flat hull leaves that pivot at the
//   rounding floor (~1e-15 trace M, or 0); on 2,000 generic sphere grasps
//   for each radius 1, 100, 1e4 and mu 1/100, 1120/6351, 1 the smallest
//   was 2.7e-8 trace M (without the units, 1e-13 at radius 1e4). If c = O
//   exactly, FC iff H is full-dimensional.
//
// What it cannot distinguish (the planar kernel's notes apply): X is found
// only to relative accuracy ~epsilon, so an origin outside H or on its
// boundary, but within that band of the boundary along the ray, is reported
// FC; errors are one-sided (false FC), the iterates coming from outside. A
// boundary grasp is answered NOT FC when an iterate lands on the exit
// facet's plane (t_k = 1 up to rounding) or when H is flat (rank test; e.g.
// collinear contacts, whose wrenches lie in a hyperplane).
//
// Double only (square roots and tolerances: meaningless exactly). No shared
// state: thread safe.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "corpus/3d/grasp3.hpp"
#include "kernels/3d/wrenches6.hpp"

namespace fc {

// The planar kernel's default; tests/test_3d_zc6.cpp measures where larger
// values begin to err on generic 6D grasps.
inline constexpr double kZc6DefaultEpsilon = 1e-6;
inline constexpr int kZc6MaxDistanceComputations = 64;
// A guard: a whole ray shoot took at most 66 support steps over all its
// Gilbert runs on 4,000 generic sphere grasps (mu 1120/6351 and 1).
inline constexpr int kZc6MaxGilbertIterations = 256;
inline constexpr double kZc6RankTolerance = 1e-12;

enum class Zc6Stop : std::uint8_t {
  ReachedBoundary,     // q_k within epsilon of H with t_k > 1: FC
  PassedOrigin,        // a cutting plane at t <= 1: NOT FC
  NotFullDimensional,  // rank test failed: NOT FC
  CentroidIsOrigin,    // c = O and H full-dimensional: FC
  RoundingFloor,       // the cut did not move q_k, or its normal does not face
                       // the ray: q_k is on H as far as double can tell: FC
  IterationCap,        // kZc6MaxDistanceComputations reached: NOT FC
};

struct Zc6Result {
  bool force_closure = false;
  Zc6Stop stop = Zc6Stop::IterationCap;
  int distance_computations = 0;  // Gilbert runs (Newton steps)
  int gilbert_iterations = 0;     // support-point evaluations over all runs
  double exit_parameter = 0.0;    // last t_k: |PX| / |PO| as far as computed
};

// The ray shooting on n >= 1 wrenches.
Zc6Result zc6_ray_shoot(const Wrench6d* w, std::size_t n, double epsilon = kZc6DefaultEpsilon);
inline Zc6Result zc6_ray_shoot(const std::vector<Wrench6d>& w, double epsilon = kZc6DefaultEpsilon) {
  return zc6_ray_shoot(w.data(), w.size(), epsilon);
}

// The kernel: the grasp's primitive wrenches, every circular cone linearized
// by its inscribed pyramid of `facets` edges.
bool zc6_force_closure(const Grasp3& g, int facets = kDefaultPyramidFacets, double epsilon = kZc6DefaultEpsilon);

}  // namespace fc
