#include "kernels/liu/liu.hpp"

#include <glpk.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "kernels/glpk_problem.hpp"
#include "kernels/glpk_thread_workspace.hpp"
#include "kernels/lp_support.hpp"
#include "predicates/sign.hpp"

namespace fc {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

struct LiuWorkspace::Impl {
  GlpkProblem dual, primal;
  std::vector<Wrench<double>> scaled;
  GlpkTriplets matrix;
};

LiuWorkspace::LiuWorkspace() : impl_(new Impl) {}
LiuWorkspace::~LiuWorkspace() = default;

namespace {

// Dual form: columns x1..x3 free, rows i = 1..n: (w_i - P).x <= 1, maximise d.x.
void build_dual(GlpkProblem& lp, std::size_t n) {
  lp.recreate(n);
  glp_set_obj_dir(lp.p, GLP_MAX);
  glp_add_rows(lp.p, static_cast<int>(n));
  glp_add_cols(lp.p, 3);
  for (int j = 1; j <= 3; ++j) glp_set_col_bnds(lp.p, j, GLP_FR, 0.0, 0.0);
  for (int i = 1; i <= static_cast<int>(n); ++i) glp_set_row_bnds(lp.p, i, GLP_UP, 0.0, 1.0);
}

// Primal form: columns lambda_1..lambda_n >= 0 and t free; rows k = 1..3:
// sum_i lambda_i w_ik + t P_k = P_k, row 4: sum_i lambda_i = 1; maximise t.
void build_primal(GlpkProblem& lp, std::size_t n) {
  lp.recreate(n);
  glp_set_obj_dir(lp.p, GLP_MAX);
  glp_add_rows(lp.p, 4);
  glp_add_cols(lp.p, static_cast<int>(n) + 1);
  for (int j = 1; j <= static_cast<int>(n); ++j) glp_set_col_bnds(lp.p, j, GLP_LO, 0.0, 0.0);
  glp_set_col_bnds(lp.p, static_cast<int>(n) + 1, GLP_FR, 0.0, 0.0);
  glp_set_obj_coef(lp.p, static_cast<int>(n) + 1, 1.0);
  glp_set_row_bnds(lp.p, 4, GLP_FX, 1.0, 1.0);
}


}  // namespace

LiuResult liu_ray_shoot(const Wrench<double>* w, std::size_t n, const LiuOptions& o, LiuWorkspace& workspace) {
  LiuResult r;
  if (n == 0) {
    r.library_error = true;
    return r;
  }
  LiuWorkspace::Impl& ws = *workspace.impl_;
  // Exact power-of-two units (LiuOptions::scaling): t* is invariant under any
  // invertible linear map of wrench space, so only GLPK's view changes.
  switch (scale_wrenches(w, n, o.scaling, ws.scaled)) {
    case WrenchCheck::NotFinite:
      r.library_error = true;
      return r;
    case WrenchCheck::AllZero:  // the hull is the origin, no interior
      return r;
    case WrenchCheck::Ok:
      break;
  }
  const Wrench<double>* v = ws.scaled.data();

  // Liu's interior point: the centroid of the primitive wrenches.
  double P[3] = {0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < n; ++i) {
    P[0] += v[i].fx;
    P[1] += v[i].fy;
    P[2] += v[i].tau;
  }
  for (double& c : P) c /= static_cast<double>(n);

  const int N = static_cast<int>(n);
  GlpkTriplets& matrix = ws.matrix;
  matrix.clear();

  glp_prob* p = nullptr;
  if (o.form == LiuForm::Dual) {
    if (ws.dual.n != n) build_dual(ws.dual, n);
    p = ws.dual.p;
    for (int i = 1; i <= N; ++i) {
      const Wrench<double>& wi = v[i - 1];
      matrix.put(i, 1, wi.fx - P[0]);
      matrix.put(i, 2, wi.fy - P[1]);
      matrix.put(i, 3, wi.tau - P[2]);
    }
    for (int k = 0; k < 3; ++k) glp_set_obj_coef(p, k + 1, -P[k]);  // d = O - P
  } else {
    if (ws.primal.n != n) build_primal(ws.primal, n);
    p = ws.primal.p;
    for (int i = 1; i <= N; ++i) {
      const Wrench<double>& wi = v[i - 1];
      matrix.put(1, i, wi.fx);
      matrix.put(2, i, wi.fy);
      matrix.put(3, i, wi.tau);
      matrix.put(4, i, 1.0);
    }
    for (int k = 0; k < 3; ++k) {
      matrix.put(k + 1, N + 1, P[k]);
      glp_set_row_bnds(p, k + 1, GLP_FX, P[k], P[k]);
    }
  }
  matrix.load_into(p);

  r.glpk_return = run_simplex(p, o.presolve, o.warm_start, o.iteration_limit);
  const bool dual = o.form == LiuForm::Dual;
  if (r.glpk_return == 0) {
    r.glpk_status = glp_get_status(p);
  } else if (o.presolve && r.glpk_return == GLP_ENODFS) {
    // The presolver proved the dual of our LP infeasible; our LP is feasible
    // by construction (x = 0, resp. t = 0 with lambda = 1/n), so it is unbounded.
    r.glpk_status = GLP_UNBND;
  } else {
    r.library_error = true;
    return r;
  }

  if (r.glpk_status == GLP_UNBND && !(dual && o.unbounded_as_optimal)) {
    r.unbounded = true;
    r.t = dual ? 0.0 : kInf;  // dual: the ray leaves the hull at P; primal: it never leaves
  } else if (r.glpk_status == GLP_OPT || r.glpk_status == GLP_UNBND) {
    if (dual) {
      r.unbounded = r.glpk_status == GLP_UNBND;
      const double z = glp_get_obj_val(p);
      r.t = sign(z) > 0 ? 1.0 / z : kInf;  // z* = 0: no facet ahead (P = O)
    } else {
      r.t = glp_get_obj_val(p);
    }
  } else {
    r.library_error = true;
    return r;
  }
  r.force_closure = sign(r.t - (1.0 + o.margin)) > 0;
  return r;
}


LiuResult liu_ray_shoot(const Wrench<double>* w, std::size_t n, const LiuOptions& options) {
  thread_local GlpkThreadWorkspace<LiuWorkspace> workspace;
  return liu_ray_shoot(w, n, options, workspace.get());
}

LiuResult liu_ray_shoot(const ConeGrasp<double>& g, const LiuOptions& options) {
  const std::array<Wrench<double>, 6> w = primitive_wrenches(g);
  return liu_ray_shoot(w.data(), w.size(), options);
}

bool liu_force_closure(const ConeGrasp<double>& g) { return liu_ray_shoot(g).force_closure; }

}  // namespace fc
