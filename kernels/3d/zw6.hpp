// Zhu and Wang's Q distance in wrench space R^6 with a regular-simplex ruler
// (paper Sec. 4.1.6 and Sec. 6, Table V; X. Zhu, J. Wang, "Synthesis of
// force-closure grasps on 3-D objects based on the Q distance", IEEE TRA
// 19(4), 2003), as two linear programs solved in double by GLPK's simplex,
// on the primitive wrenches of a spatial three-contact grasp, the circular
// cones linearized by inscribed pyramids (kernels/3d/wrenches6.hpp).
//
// The method is the planar kernel's (kernels/zw/zw.hpp), in dimension 6.
// A = the convex hull of the wrenches w_1..w_n; the ruler Q = the regular
// 6-simplex centred at the origin with vertices q_1..q_7 of unit length
// (the 6D counterpart of the planar kernel's regular tetrahedron, the
// fewest vertices a ruler with the origin inside can have, which is why the
// paper chose a simplex). A regular 6-simplex has no rational coordinates in
// R^6 (7 is not a square), so the ruler is the double rounding of
// e_1..e_6, ((1 - sqrt 7)/6)(1, ..., 1), centred and normalised; it still
// holds the origin well inside, which is all the verdict needs.
//
//   Q+ = min s >= 0 such that sQ meets A; zero iff the origin is in A. LP:
//        lambda_i >= 0, nu_j >= 0, sum_i lambda_i w_i = sum_j nu_j q_j,
//        sum_i lambda_i = 1, minimise sum_j nu_j (7 rows, n + 7 columns).
//   Q- = max s >= 0 such that sQ is in A: every s q_j a convex combination
//        of the wrenches. LP: lambda_ij >= 0, s >= 0, sum_i lambda_ij w_i =
//        s q_j, sum_i lambda_ij = 1 (j = 1..7), maximise s (49 rows,
//        7n + 1 columns). Infeasible iff the origin is not in A.
// Q+ runs first and settles non-equilibrium (Q+ > tolerance * W: NOT FC);
// otherwise FC iff Q- > tolerance * W, W the largest |coordinate| of a
// scaled wrench. The defaults are the planar kernel's: tolerance 1e-12,
// force and torque scaled separately by powers of two (exact; a change of
// units), so GLPK sees numbers of the same size whatever the units.
//
// What it cannot distinguish: nothing in exact arithmetic (a flat hull has
// Q- = 0 whether or not its hyperplane holds the origin). In double, grasps
// within the tolerance of the boundary are called NOT FC.
//
// Shared with the planar kernel: the GLPK problem objects and triplet
// buffers (kernels/glpk_problem.hpp), the simplex call
// (kernels/lp_support.hpp), the per-thread workspace
// (kernels/glpk_thread_workspace.hpp) and the WrenchScaling choices
// (kernels/wrench_scaling.hpp); the scaling itself is written once more in
// zw6.cpp, for 6-vectors (the planar one is tied to (fx, fy, tau)).
//
// Threads: each call uses GLPK problem objects owned by the calling thread
// (thread_local), or those of a Zw6Workspace the caller passes.
#pragma once

#include <cstddef>
#include <memory>

#include "corpus/3d/grasp3.hpp"
#include "kernels/3d/wrenches6.hpp"
#include "kernels/wrench_scaling.hpp"

namespace fc {

struct Zw6Options {
  double tolerance = 1e-12;  // relative tolerance on Q+ and Q-, >= 0
  bool run_q_plus = true;    // Q+ first, as the method does
  WrenchScaling scaling = WrenchScaling::ForceTorque;
  bool presolve = false;
  bool warm_start = false;
  // glp_smcp::it_lim for each simplex run: the Q- LP (49 rows) takes a few
  // hundred iterations; the cap turns a stall into a library error.
  int iteration_limit = 20000;
};

struct Zw6Result {
  bool force_closure = false;
  bool equilibrium = false;    // the origin is in A
  bool library_error = false;  // GLPK failed, or a wrench is not finite
  bool q_minus_run = false;
  double q_plus = 0.0;   // in the scaled coordinates
  double q_minus = 0.0;  // 0 when not run or infeasible
  double scale = 0.0;    // W
  int glpk_return = 0;   // glp_simplex's code of the last LP solved
  int glpk_status = 0;   // glp_get_status of the last LP solved
};

class Zw6Workspace {
 public:
  Zw6Workspace();
  ~Zw6Workspace();
  Zw6Workspace(const Zw6Workspace&) = delete;
  Zw6Workspace& operator=(const Zw6Workspace&) = delete;
  struct Impl;

 private:
  friend Zw6Result zw6_q_distance(const Wrench6d*, std::size_t, const Zw6Options&, Zw6Workspace&);
  std::unique_ptr<Impl> impl_;
};

// The ruler's vertex j (0 <= j < 7), for tests.
const double* zw6_ruler_vertex(int j);

Zw6Result zw6_q_distance(const Wrench6d* w, std::size_t n, const Zw6Options& options = {});
Zw6Result zw6_q_distance(const Wrench6d* w, std::size_t n, const Zw6Options& options, Zw6Workspace& workspace);

// The kernel: Q+ then Q-, default options.
bool zw6_force_closure(const Grasp3& g, int facets = kDefaultPyramidFacets);

}  // namespace fc
