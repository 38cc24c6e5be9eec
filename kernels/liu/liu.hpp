// Liu's ray-shooting qualitative test (paper Sec. 4.1.4; Y.-H. Liu,
// "Qualitative test and force optimization of 3-D frictional form-closure
// grasps using linear programming", IEEE TRA 15(1), 1999), in double through
// GLPK's simplex.
//
// The method. Take a point P strictly inside the convex hull of the primitive
// wrenches w_1..w_n (Liu: their centroid), shoot the ray from P through the
// origin O and find by linear programming where it leaves the hull, the exit
// point X = P + t*(O - P). The grasp is force closure iff the origin comes
// before the boundary: |PO| < |PX|, i.e. t* > 1. Two equivalent LPs give t*:
//
//   LiuForm::Dual (the default; ray shooting turned into an LP by duality,
//     the route Liu's paper takes as we understand it): translate by -P and maximise z = d.x over
//     x in R^3 subject to (w_i - P).x <= 1 for every i, d = O - P = -P. The
//     optimal x is the dual of the facet the ray hits; t* = 1/z*. Three free
//     variables, n inequality rows; x = 0 is a feasible start, so the simplex
//     needs no phase 1. An unbounded LP means the ray leaves the hull at once
//     (t* = 0).
//   LiuForm::Primal (the exit point directly): maximise t subject to
//     P + t*(O - P) = sum_i lambda_i w_i, sum_i lambda_i = 1, lambda >= 0.
//     n + 1 variables, four equality rows; t = 0, lambda_i = 1/n is feasible.
//
// Verdict: force closure iff t* > 1 + margin (LiuOptions::margin, default
// 1e-9). t* is a ratio of two lengths along one ray, dimensionless and
// invariant under scaling of the wrenches, so the margin is relative. A t*
// within the margin of 1 (the origin on the hull's boundary, up to GLPK's
// arithmetic) counts as NOT force closure, as the boundary does by definition
// (docs/input.md); the price is that a force-closure grasp whose origin lies
// within a relative 1e-9 of the boundary is called not force closure. The
// value comes from measurements (20,000 grasps of each fc::GraspFamily,
// 100,000 circle grasps): on exact boundary grasps GLPK's |t* - 1| stayed
// below 3e-13, while the smallest t* - 1 of a force-closure grasp was
// 1.2e-5 (circle) and 2.6e-5 (generic). margin = 0 gives the bare strict
// test t* > 1 and leaves the boundary to GLPK's rounding.
//
// What it cannot distinguish (the paper's Sec. 4.2 and Fig. 8, and ref. [37],
// Zheng & Qian's enhanced ray shooting): Liu assumes a full-dimensional hull.
// When the hull is flat the centroid is only in its relative interior, and
// the method answers a question about the plane of the hull:
//   - the plane misses the origin (contacts on one flat face, equal normals:
//     Fig. 8): the ray leaves the plane at once, t* = 0 in exact arithmetic;
//     in double the six wrenches are exactly or almost coplanar and the LP
//     is degenerate (dual: unbounded; primal: t* = 0 or a tiny t* from the
//     rounding thickness). GLPK resolves both to "not force closure", the
//     correct verdict; an implementation that reads the objective of a
//     non-optimal (unbounded) dual LP as a number can call it force closure,
//     which is how we read the paper's errors on the hexagon and rectangle
//     (tests/test_liu.cpp, LiuOptions::unbounded_as_optimal reproduces it);
//   - the plane contains the origin (all three contacts at one point, so
//     rank 2): Liu shoots the ray inside the plane and reports force closure
//     whenever the origin is in the relative interior of the flat hull, which
//     is NOT force closure. No rank check is made, as in the original.
// Near the boundary (t* = 1) the verdict depends on GLPK's rounding and on
// the margin.
//
// Number types: double only. GLPK's simplex works in double; the wrenches
// and the centroid are computed in double from the ConeGrasp<double>. An
// interval or exact build would need an LP solver over that number type
// (GLPK's glp_exact takes double data), so the kernel is a plain function,
// not a templated function object.
//
// Threads: each call uses a GLPK problem object owned by the calling thread
// (thread_local, created on first use, deleted at thread exit), or the one
// in a LiuWorkspace the caller passes. GLPK keeps its environment in
// thread-local storage (Debian's libglpk is built reentrant), so calls from
// different threads are independent. At thread exit the implicit workspace
// also frees the thread's GLPK environment when no other GLPK object of that
// thread is alive (glp_mem_usage count 0), so short-lived threads do not
// leak it. Do not call glp_free_env() yourself in a thread that still holds
// a LiuWorkspace: it frees that workspace's problem objects under it.
//
// Cost (100,000 circle grasps, thread CPU time on a loaded 2-core machine):
// dual form about 4 us a test, primal 8 us (5 us from a warm start); a
// fresh glp_prob per call instead of the reused one costs 5.7 us; the
// presolver 8 us. NS (paper Sec. 3) takes 50 ns on the same grasps.
#pragma once

#include <cstddef>
#include <memory>

#include "kernels/cone_grasp.hpp"
#include "kernels/wrench_scaling.hpp"
#include "kernels/wrenches.hpp"

namespace fc {

enum class LiuForm { Dual, Primal };

struct LiuOptions {
  LiuForm form = LiuForm::Dual;
  // Force closure iff t* > 1 + margin (see above). Must be >= 0.
  double margin = 1e-9;
  // GLPK's LP presolver (GLP_ON) before the simplex. Off by default: on six
  // wrenches it only costs time, and a presolved infeasible/unbounded LP
  // comes back without a status.
  bool presolve = false;
  // Start each simplex from the previous call's optimal basis (falling back
  // to GLPK's standard basis when that basis is singular or invalid).
  bool warm_start = false;
  // glp_smcp::it_lim for each simplex run. Liu's LPs take a handful of
  // iterations; badly scaled data can make GLPK's simplex stall, and the cap
  // turns that into a library error (GLP_EITLIM) instead of a hang.
  int iteration_limit = 1000;
  // How the wrenches are scaled before the LP, always by powers of two (exact,
  // so nothing changes in exact arithmetic; t* is invariant under any
  // invertible linear map of wrench space). GLPK's tolerances are absolute,
  // so without scaling its verdicts depend on the units:
  //   None         the wrenches as given. GLPK misjudged the tetrahedron
  //                cases of the tests scaled by 2^-60 (t* = inf);
  //   Uniform      one power of two bringing the largest |coordinate| into
  //                [1, 2): exactly invariant under uniform power-of-two
  //                scaling, but not under a change of length unit, which
  //                scales forces and torques differently. Measured on circle
  //                grasps with points and normals scaled by 2^k (torque/force
  //                ratio about 100 * 2^k): no error for k <= 15, all the non
  //                force-closure grasps called force closure for k >= 20;
  //   ForceTorque  (default) one power of two for the forces (largest |fx|,
  //                |fy|) and one for the torques: a change of force unit and
  //                of length unit. The LP then sees bit-identical numbers for
  //                every power-of-two choice of units.
  using Scaling = WrenchScaling;  // kernels/wrench_scaling.hpp
  Scaling scaling = Scaling::ForceTorque;
  // Reproduce an implementation that ignores GLPK's status and reads the
  // objective of an unbounded dual LP as if it were optimal. For the study of
  // the paper's Fig. 8 errors only; never the default.
  bool unbounded_as_optimal = false;
};

struct LiuResult {
  bool force_closure = false;
  // GLPK did not finish (glp_simplex returned an error code even from the
  // standard basis, or the status is neither optimal nor unbounded), or a
  // wrench is not finite; force_closure is then false.
  bool library_error = false;
  bool unbounded = false;  // the LP was unbounded (dual form: t* = 0; primal: t* = inf)
  double t = 0.0;          // the exit parameter t* (+inf when the ray never leaves)
  int glpk_return = 0;     // glp_simplex's return code (0 = solved)
  int glpk_status = 0;     // glp_get_status (GLP_OPT, GLP_UNBND, ...)
};

// The per-thread state of the LP: a GLPK problem object of the right shape
// for each form. Create it and use it in one thread only (GLPK's allocator
// is per thread); it may be reused for any number of calls.
class LiuWorkspace {
 public:
  LiuWorkspace();
  ~LiuWorkspace();
  LiuWorkspace(const LiuWorkspace&) = delete;
  LiuWorkspace& operator=(const LiuWorkspace&) = delete;
  struct Impl;

 private:
  friend LiuResult liu_ray_shoot(const Wrench<double>*, std::size_t, const LiuOptions&, LiuWorkspace&);
  std::unique_ptr<Impl> impl_;
};

// The registry's entry point: the six primitive wrenches of g (torques about
// (0, 0)), the centroid, the dual LP, default options.
bool liu_force_closure(const ConeGrasp<double>& g);

// With options and the details of the LP; the thread's own workspace.
LiuResult liu_ray_shoot(const ConeGrasp<double>& g, const LiuOptions& options = {});

// Wrench level, any number n >= 1 of wrenches.
LiuResult liu_ray_shoot(const Wrench<double>* w, std::size_t n, const LiuOptions& options = {});
LiuResult liu_ray_shoot(const Wrench<double>* w, std::size_t n, const LiuOptions& options, LiuWorkspace& workspace);

}  // namespace fc
