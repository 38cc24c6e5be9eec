// Zhu and Wang's Q distance with a regular-tetrahedron ruler (paper
// Sec. 4.1.6; X. Zhu, J. Wang, "Synthesis of force-closure grasps on 3-D
// objects based on the Q distance", IEEE TRA 19(4), 2003), as two linear
// programs solved in double by GLPK's simplex.
//
// The method. A = the convex hull of the primitive wrenches w_1..w_n; the
// ruler Q = a regular tetrahedron centred at the origin, vertices
// q_1..q_4 = (1,1,1), (1,-1,-1), (-1,1,-1), (-1,-1,1) (the paper uses a
// regular tetrahedron "to achieve maximum computation speed"). The Q
// distance is a signed distance of the origin from A in the gauge of Q,
// made of two subfunctions:
//
//   Q+ = min s >= 0 such that sQ meets A. Zero iff the origin is in A
//        (equilibrium). LP: variables lambda_i >= 0, nu_j >= 0,
//        sum_i lambda_i w_i = sum_j nu_j q_j, sum_i lambda_i = 1,
//        minimise s = sum_j nu_j (nu_j = s * the weight of vertex j). Always
//        feasible, because the q_j positively span R^3.
//   Q- = max s >= 0 such that sQ is contained in A, i.e. every vertex s*q_j
//        is a convex combination of the wrenches. LP: variables
//        lambda_ij >= 0 and s >= 0, sum_i lambda_ij w_i = s q_j and
//        sum_i lambda_ij = 1 for j = 1..4, maximise s. Infeasible iff the
//        origin is not in A.
//
// As the method does, Q+ runs first and "eliminates the case of equilibrium
// and non-equilibrium" (paper Sec. 4.2): Q+ > 0 means the origin is outside A
// and the grasp is not force closure; otherwise Q- decides: force closure iff
// Q- > 0, the largest tetrahedron about the origin inside A has positive size.
//
// Tolerance. Both values scale with the wrenches, so both are compared with
// tolerance * W, W = the largest |coordinate| of any wrench after the
// power-of-two scaling of ZwOptions::scaling (every point of A has max-norm
// <= W, so Q- <= W; W is in [1, 2) with the default scaling):
// non-equilibrium iff Q+ > tolerance * W, force closure iff
// Q- > tolerance * W. Default tolerance 1e-12, chosen from measurements
// (20,000 grasps of each fc::GraspFamily, 100,000 circle grasps, default
// scaling): on the exact boundary grasps GLPK returned |Q+|/W and |Q-|/W
// below 3e-15, while the smallest Q-/W of a force-closure grasp was 2.7e-6
// (zero-torque family), 4.6e-6 (generic) and 3.1e-6 (circle). A grasp whose
// Q- is within tolerance * W of zero is called not force closure, as the
// boundary itself is (docs/input.md). tolerance = 0 leaves the boundary to
// GLPK's rounding.
//
// What it cannot distinguish: nothing in exact arithmetic (a flat hull has
// Q- = 0, because no tetrahedron of positive size fits in it, whether or not
// its plane contains the origin; the Q+ LP separates the Fig. 8 flat faces,
// whose plane misses the origin). In double, grasps within the tolerance of
// the boundary are called not force closure.
//
// Number types: double only (GLPK's simplex works in double); the wrenches
// are computed in double from the ConeGrasp<double>. A plain function, not a
// templated function object.
//
// Threads: as kernels/liu/liu.hpp: each call uses GLPK problem objects owned
// by the calling thread (thread_local), or those of a ZwWorkspace the caller
// passes; GLPK's environment is thread-local and is freed at thread exit when
// no other GLPK object of the thread is alive. Do not call glp_free_env()
// yourself in a thread that still holds a ZwWorkspace.
//
// Cost (100,000 circle grasps, thread CPU time on a loaded 2-core machine):
// about 17 us a test (Q+, then Q- on the 41% that are in equilibrium);
// Q- alone 24 us; a fresh glp_prob per call 22 us; the presolver 29 us.
#pragma once

#include <cstddef>
#include <memory>

#include "kernels/cone_grasp.hpp"
#include "kernels/wrench_scaling.hpp"
#include "kernels/wrenches.hpp"

namespace fc {

struct ZwOptions {
  // Relative tolerance on Q+ and Q- (see above). Must be >= 0.
  double tolerance = 1e-12;
  // Run the Q+ LP first, as the method does. Without it Q- decides alone
  // (its infeasibility then stands for non-equilibrium).
  bool run_q_plus = true;
  // How the wrenches are scaled before the LPs, always by powers of two
  // (exact; a change of units, which keeps the sign of the Q distance).
  // The ruler has a fixed size and GLPK's tolerances are absolute, so without
  // scaling the verdict depends on the units:
  //   None         the wrenches as given (Q+, Q- in the input's units). The
  //                tests' ruler cases fail when scaled by 2^30;
  //   Uniform      one power of two bringing the largest |coordinate| into
  //                [1, 2): invariant under uniform scaling, but not under a
  //                change of length unit. Measured on circle grasps with
  //                points and normals scaled by 2^k (torque/force ratio about
  //                100 * 2^k): no error for -15 <= k <= 9, errors and stalled
  //                simplex runs outside;
  //   ForceTorque  (default) one power of two for the forces (largest |fx|,
  //                |fy|) and one for the torques: the LPs see bit-identical
  //                numbers for every power-of-two choice of force and length
  //                units, and the ruler is a regular tetrahedron in these
  //                normalised coordinates.
  // Q+, Q- and scale are reported in the scaled coordinates.
  using Scaling = WrenchScaling;  // kernels/wrench_scaling.hpp
  Scaling scaling = Scaling::ForceTorque;
  bool presolve = false;    // GLPK's LP presolver before each simplex
  bool warm_start = false;  // start from the previous call's basis (std basis if unusable)
  // glp_smcp::it_lim for each simplex run. The Q- LP (16 rows, 4n + 1
  // columns) takes a few dozen iterations; on badly scaled wrenches GLPK's
  // simplex can stall (we saw it loop for minutes), and the cap turns that
  // into a library error (GLP_EITLIM) instead of a hang.
  int iteration_limit = 1000;
};

struct ZwResult {
  bool force_closure = false;
  bool equilibrium = false;    // the origin is in A (Q+ within the tolerance of 0, or Q- feasible)
  bool library_error = false;  // GLPK failed, or a wrench is not finite; force_closure false
  bool q_minus_run = false;    // the Q- LP was solved (not skipped after Q+ > 0)
  // In the scaled coordinates (ZwOptions::Scaling):
  double q_plus = 0.0;   // Q+ (0 when not run)
  double q_minus = 0.0;  // Q- (0 when not run or infeasible)
  double scale = 0.0;    // W, the largest |coordinate| of a scaled wrench
  int glpk_return = 0;   // glp_simplex's code of the last LP solved
  int glpk_status = 0;   // glp_get_status of the last LP solved
};

// The GLPK problem objects of one thread (see kernels/liu/liu.hpp, LiuWorkspace).
class ZwWorkspace {
 public:
  ZwWorkspace();
  ~ZwWorkspace();
  ZwWorkspace(const ZwWorkspace&) = delete;
  ZwWorkspace& operator=(const ZwWorkspace&) = delete;
  struct Impl;

 private:
  friend ZwResult zw_q_distance(const Wrench<double>*, std::size_t, const ZwOptions&, ZwWorkspace&);
  std::unique_ptr<Impl> impl_;
};

// The registry's entry point: the six primitive wrenches of g (torques about
// (0, 0)), Q+ then Q-, default options.
bool zw_force_closure(const ConeGrasp<double>& g);

// With options and both distances; the thread's own workspace.
ZwResult zw_q_distance(const ConeGrasp<double>& g, const ZwOptions& options = {});

// Wrench level, any number n >= 1 of wrenches.
ZwResult zw_q_distance(const Wrench<double>* w, std::size_t n, const ZwOptions& options = {});
ZwResult zw_q_distance(const Wrench<double>* w, std::size_t n, const ZwOptions& options, ZwWorkspace& workspace);

}  // namespace fc
