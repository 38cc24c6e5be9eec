// A plain linear-programming force-closure test for spatial grasps, in
// double: the 6D wrenches positively span R^6 iff (a) their rank is 6 and
// (b) 0 is a strictly positive combination of them (the theorem and its
// proof: kernels/3d/positive_span6.hpp). Here
//   (a) by Eigen's FullPivLU rank of the 6 x n wrench matrix, with the
//       relative pivot threshold Lp6Options::rank_tolerance (a pivot counts
//       when |pivot| > rank_tolerance * |largest pivot|); GLPK plays no part
//       in it;
//   (b) by GLPK's primal simplex on the feasibility problem lambda_j >= 1,
//       W lambda = 0 (zero objective: GLP_OPT means feasible, GLP_NOFEAS
//       not), with GLPK's default (absolute) tolerances.
// Wrenches: kernels/3d/wrenches6.hpp's primitive_wrenches6, torques about the
// coordinate origin, circular cones linearized by the inscribed pyramid of
// `facets` edges, then scaled by exact powers of two (kernels/
// wrench_scaling.hpp: by default one unit for the forces and one for the
// torques, so that the verdict does not depend on a power-of-two choice of
// force and length units), both for (a) and (b).
//
// Threads: as kernels/zw/zw.hpp: a GLPK problem object owned by the calling
// thread (thread_local, kernels/glpk_thread_workspace.hpp), or the one of an
// Lp6Workspace the caller passes.
#pragma once

#include <memory>
#include <vector>

#include "corpus/3d/grasp3.hpp"
#include "kernels/3d/wrenches6.hpp"
#include "kernels/wrench_scaling.hpp"

namespace fc {

struct Lp6Options {
  WrenchScaling scaling = WrenchScaling::ForceTorque;
  // Relative pivot threshold of the rank test (a) (see above). Must be > 0.
  double rank_tolerance = 1e-10;
  bool presolve = false;
  bool warm_start = false;  // start from the previous call's basis
  // glp_smcp::it_lim: a cap that turns a stalled simplex into a library
  // error instead of a hang (6 rows: a few dozen iterations normally).
  int iteration_limit = 1000;
};

struct Lp6Result {
  bool force_closure = false;
  int rank = 0;                // (a), in the scaled coordinates
  bool lp_run = false;         // (b) was asked (rank 6)
  bool library_error = false;  // GLPK failed, or a wrench is not finite; force_closure false
  int glpk_return = 0;         // glp_simplex's code
  int glpk_status = 0;         // glp_get_status after a successful glp_simplex
};

class Lp6Workspace {
 public:
  Lp6Workspace();
  ~Lp6Workspace();
  Lp6Workspace(const Lp6Workspace&) = delete;
  Lp6Workspace& operator=(const Lp6Workspace&) = delete;
  struct Impl;

 private:
  friend Lp6Result lp6_force_closure(const std::vector<Wrench6d>&, const Lp6Options&, Lp6Workspace&);
  std::unique_ptr<Impl> impl_;
};

// Wrench level, the thread's own workspace or the caller's.
Lp6Result lp6_force_closure(const std::vector<Wrench6d>& w, const Lp6Options& options = {});
Lp6Result lp6_force_closure(const std::vector<Wrench6d>& w, const Lp6Options& options, Lp6Workspace& workspace);

// The grasp as a double build sees it (every input rounded to nearest).
Lp6Result lp6_force_closure(const Grasp3& g, int facets = kDefaultPyramidFacets, const Lp6Options& options = {});

}  // namespace fc
