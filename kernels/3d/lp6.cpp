#include "kernels/3d/lp6.hpp"

#include <glpk.h>

#include <Eigen/LU>

#include <algorithm>
#include <cmath>

#include "kernels/glpk_problem.hpp"
#include "kernels/glpk_thread_workspace.hpp"
#include "kernels/lp_support.hpp"
#include "predicates/sign.hpp"

namespace fc {

struct Lp6Workspace::Impl {
  GlpkProblem lp;
  GlpkTriplets matrix;
  Eigen::Matrix<double, 6, Eigen::Dynamic> scaled;
};

Lp6Workspace::Lp6Workspace() : impl_(new Impl) {}
Lp6Workspace::~Lp6Workspace() = default;

namespace {

// Columns lambda_1..lambda_n >= 1, rows k = 1..6: sum_j w_kj lambda_j = 0,
// no objective. Only the coefficients change between calls of one size.
void build_feasibility(GlpkProblem& lp, std::size_t n) {
  lp.recreate(n);
  const int N = static_cast<int>(n);
  glp_set_obj_dir(lp.p, GLP_MIN);
  glp_add_rows(lp.p, 6);
  glp_add_cols(lp.p, N);
  for (int j = 1; j <= N; ++j) glp_set_col_bnds(lp.p, j, GLP_LO, 1.0, 0.0);
  for (int k = 1; k <= 6; ++k) glp_set_row_bnds(lp.p, k, GLP_FX, 0.0, 0.0);
}

}  // namespace

Lp6Result lp6_force_closure(const std::vector<Wrench6d>& w, const Lp6Options& o, Lp6Workspace& workspace) {
  Lp6Result r;
  Lp6Workspace::Impl& ws = *workspace.impl_;
  const std::size_t n = w.size();
  double F = 0.0, T = 0.0;  // the largest |force| and |torque| coordinates
  for (const Wrench6d& x : w) {
    if (!x.allFinite()) {
      r.library_error = true;
      return r;
    }
    F = std::max(F, x.head<3>().cwiseAbs().maxCoeff());
    T = std::max(T, x.tail<3>().cwiseAbs().maxCoeff());
  }
  if (n == 0 || (sign(F) == 0 && sign(T) == 0)) return r;  // rank 0: spans nothing
  const WrenchUnits u = wrench_units(F, T, o.scaling);
  ws.scaled.resize(6, static_cast<Eigen::Index>(n));
  for (std::size_t j = 0; j < n; ++j) {
    ws.scaled.col(static_cast<Eigen::Index>(j)).head<3>() = u.force * w[j].head<3>();
    ws.scaled.col(static_cast<Eigen::Index>(j)).tail<3>() = u.torque * w[j].tail<3>();
  }

  Eigen::FullPivLU<Eigen::Matrix<double, 6, Eigen::Dynamic>> lu(ws.scaled);
  lu.setThreshold(o.rank_tolerance);
  r.rank = static_cast<int>(lu.rank());
  if (r.rank < 6) return r;

  if (ws.lp.n != n) build_feasibility(ws.lp, n);
  ws.matrix.clear();
  for (std::size_t j = 0; j < n; ++j)
    for (int k = 0; k < 6; ++k) {
      const double a = ws.scaled(k, static_cast<Eigen::Index>(j));
      if (sign(a) != 0) ws.matrix.put(k + 1, static_cast<int>(j) + 1, a);
    }
  ws.matrix.load_into(ws.lp.p);
  r.lp_run = true;
  r.glpk_return = run_simplex(ws.lp.p, o.presolve, o.warm_start, o.iteration_limit);
  if (r.glpk_return == GLP_ENOPFS && o.presolve) {
    r.glpk_status = GLP_NOFEAS;  // the presolver proved it infeasible
    return r;
  }
  if (r.glpk_return != 0) {
    r.library_error = true;
    return r;
  }
  r.glpk_status = glp_get_status(ws.lp.p);
  if (r.glpk_status == GLP_OPT) {
    r.force_closure = true;
  } else if (r.glpk_status != GLP_NOFEAS) {  // a zero objective is never unbounded
    r.library_error = true;
  }
  return r;
}

Lp6Result lp6_force_closure(const std::vector<Wrench6d>& w, const Lp6Options& options) {
  thread_local GlpkThreadWorkspace<Lp6Workspace> workspace;
  return lp6_force_closure(w, options, workspace.get());
}

Lp6Result lp6_force_closure(const Grasp3& g, int facets, const Lp6Options& options) {
  return lp6_force_closure(primitive_wrenches6(g, facets), options);
}

}  // namespace fc
