#include "kernels/n/references_n.hpp"

#include <glpk.h>

#include <Eigen/LU>

#include <vector>

#include "kernels/glpk_problem.hpp"
#include "kernels/glpk_thread_workspace.hpp"
#include "kernels/hull_exact.hpp"
#include "kernels/lp_support.hpp"
#include "kernels/wrench_scaling.hpp"

namespace fc {

bool hull_exact_n_force_closure(const NGrasp& g) {
  return hull_exact_force_closure(n_primitive_wrenches(to_n_cone_grasp<mpq_class>(g)));
}

QhullResult qhull_n_force_closure(const NConeGrasp<double>& g) {
  const std::vector<Wrench<double>> w = n_primitive_wrenches(g);
  return qhull_force_closure(w.data(), w.size());
}

namespace {

struct LpNWorkspace {
  GlpkProblem lp;
  GlpkTriplets matrix;
  std::vector<Wrench<double>> scaled;
};

// Columns lambda_j >= 1, three rows sum_j w_kj lambda_j = 0, no objective:
// feasible iff some strictly positive combination of the wrenches is zero.
void build_feasibility(GlpkProblem& lp, std::size_t n) {
  lp.recreate(n);
  const int cols = static_cast<int>(n);
  glp_set_obj_dir(lp.p, GLP_MIN);
  glp_add_rows(lp.p, 3);
  glp_add_cols(lp.p, cols);
  for (int j = 1; j <= cols; ++j) glp_set_col_bnds(lp.p, j, GLP_LO, 1.0, 0.0);
  for (int k = 1; k <= 3; ++k) glp_set_row_bnds(lp.p, k, GLP_FX, 0.0, 0.0);
}

}  // namespace

LpNResult lp_n_force_closure(const NConeGrasp<double>& g, double rank_tolerance) {
  thread_local GlpkThreadWorkspace<LpNWorkspace> workspace;
  LpNWorkspace& ws = workspace.get();
  LpNResult r;
  const std::vector<Wrench<double>> w = n_primitive_wrenches(g);
  // A change of force and of length unit by powers of two: GLPK's
  // tolerances are absolute.
  const WrenchCheck check = scale_wrenches(w.data(), w.size(), WrenchScaling::ForceTorque, ws.scaled);
  if (check == WrenchCheck::NotFinite) {
    r.library_error = true;
    return r;
  }
  if (check == WrenchCheck::AllZero) return r;
  const std::size_t n = ws.scaled.size();
  Eigen::Matrix<double, 3, Eigen::Dynamic> m(3, static_cast<Eigen::Index>(n));
  for (std::size_t j = 0; j < n; ++j)
    m.col(static_cast<Eigen::Index>(j)) << ws.scaled[j].fx, ws.scaled[j].fy, ws.scaled[j].tau;
  Eigen::FullPivLU<Eigen::Matrix<double, 3, Eigen::Dynamic>> lu(m);
  lu.setThreshold(rank_tolerance);
  r.rank = static_cast<int>(lu.rank());
  if (r.rank < 3) return r;

  if (ws.lp.n != n) build_feasibility(ws.lp, n);
  ws.matrix.clear();
  for (std::size_t j = 0; j < n; ++j) {
    const double c[3] = {ws.scaled[j].fx, ws.scaled[j].fy, ws.scaled[j].tau};
    for (int k = 0; k < 3; ++k)
      if (sign(c[k]) != 0) ws.matrix.put(k + 1, static_cast<int>(j) + 1, c[k]);
  }
  ws.matrix.load_into(ws.lp.p);
  // Cap: a stalled simplex becomes a library error, not a hang.
  const int ret = run_simplex(ws.lp.p, false, false, 100000);
  if (ret != 0) {
    r.library_error = true;
    return r;
  }
  const int status = glp_get_status(ws.lp.p);
  if (status == GLP_OPT || status == GLP_FEAS) r.force_closure = true;
  else if (status != GLP_NOFEAS) r.library_error = true;
  return r;
}

}  // namespace fc
