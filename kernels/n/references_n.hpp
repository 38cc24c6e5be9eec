// The references and peers of ns-n on N-contact grasps, all on the same
// primitive wrenches (kernels/n/n_cone_grasp.hpp, torques about the
// coordinate origin, one wrench for a frictionless contact):
//   hull-exact  the exact 3D hull of every wrench (kernels/hull_exact.hpp,
//               the wrench-level reference: full dimension checked exactly
//               first, so a flat hull is not force closure); the truth the
//               tests compare ns-n with;
//   qhull       GraspIt!'s check (kernels/qhull.hpp) on all the wrenches;
//   lp          GLPK: rank 3 (Eigen, relative threshold) and a strictly
//               positive combination sum lambda_i w_i = 0, lambda_i >= 1;
//               together exactly "the wrenches positively span R^3".
// qhull and lp run in double only.
#pragma once

#include "corpus/n/n_grasp.hpp"
#include "kernels/n/n_cone_grasp.hpp"
#include "kernels/qhull.hpp"

namespace fc {

bool hull_exact_n_force_closure(const NGrasp& g);

QhullResult qhull_n_force_closure(const NConeGrasp<double>& g);

struct LpNResult {
  bool force_closure = false;
  int rank = 0;                // of the scaled wrench matrix
  bool library_error = false;  // GLPK failed or a wrench is not finite
};
// Rank tolerance relative to the largest pivot (Eigen FullPivLU threshold).
LpNResult lp_n_force_closure(const NConeGrasp<double>& g, double rank_tolerance = 1e-10);

}  // namespace fc
