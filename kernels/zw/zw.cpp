#include "kernels/zw/zw.hpp"

#include <glpk.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "kernels/glpk_problem.hpp"
#include "kernels/glpk_thread_workspace.hpp"
#include "kernels/lp_support.hpp"
#include "predicates/sign.hpp"

namespace fc {

namespace {

// The ruler: a regular tetrahedron centred at the origin.
constexpr double kRuler[4][3] = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};

}  // namespace

struct ZwWorkspace::Impl {
  GlpkProblem q_plus, q_minus;
  std::vector<Wrench<double>> scaled;
  GlpkTriplets matrix;
};

ZwWorkspace::ZwWorkspace() : impl_(new Impl) {}
ZwWorkspace::~ZwWorkspace() = default;

namespace {

// Q+: columns lambda_1..lambda_n, nu_1..nu_4 (all >= 0); rows k = 1..3:
// sum_i lambda_i w_ik - sum_j nu_j q_jk = 0, row 4: sum_i lambda_i = 1;
// minimise sum_j nu_j. The ruler part of the matrix never changes.
void build_q_plus(GlpkProblem& lp, std::size_t n) {
  lp.recreate(n);
  const int N = static_cast<int>(n);
  glp_set_obj_dir(lp.p, GLP_MIN);
  glp_add_rows(lp.p, 4);
  glp_add_cols(lp.p, N + 4);
  for (int j = 1; j <= N + 4; ++j) glp_set_col_bnds(lp.p, j, GLP_LO, 0.0, 0.0);
  for (int j = 1; j <= 4; ++j) glp_set_obj_coef(lp.p, N + j, 1.0);
  for (int k = 1; k <= 3; ++k) glp_set_row_bnds(lp.p, k, GLP_FX, 0.0, 0.0);
  glp_set_row_bnds(lp.p, 4, GLP_FX, 1.0, 1.0);
}

// Q-: columns lambda_ij (column j*n + i, i = 1..n, j = 0..3) and s (column
// 4n + 1), all >= 0; rows 3j + k (k = 1..3): sum_i lambda_ij w_ik - s q_jk = 0,
// rows 12 + j + 1: sum_i lambda_ij = 1; maximise s.
void build_q_minus(GlpkProblem& lp, std::size_t n) {
  lp.recreate(n);
  const int N = static_cast<int>(n);
  glp_set_obj_dir(lp.p, GLP_MAX);
  glp_add_rows(lp.p, 16);
  glp_add_cols(lp.p, 4 * N + 1);
  for (int j = 1; j <= 4 * N + 1; ++j) glp_set_col_bnds(lp.p, j, GLP_LO, 0.0, 0.0);
  glp_set_obj_coef(lp.p, 4 * N + 1, 1.0);
  for (int r = 1; r <= 12; ++r) glp_set_row_bnds(lp.p, r, GLP_FX, 0.0, 0.0);
  for (int r = 13; r <= 16; ++r) glp_set_row_bnds(lp.p, r, GLP_FX, 1.0, 1.0);
}


}  // namespace

ZwResult zw_q_distance(const Wrench<double>* w, std::size_t n, const ZwOptions& o, ZwWorkspace& workspace) {
  ZwResult r;
  if (n == 0) {
    r.library_error = true;
    return r;
  }
  ZwWorkspace::Impl& ws = *workspace.impl_;
  // Exact power-of-two units (ZwOptions::scaling): a change of units, which
  // keeps the sign of the Q distance (force closure is invariant under
  // invertible linear maps).
  switch (scale_wrenches(w, n, o.scaling, ws.scaled)) {
    case WrenchCheck::NotFinite:
      r.library_error = true;
      return r;
    case WrenchCheck::AllZero:  // A is the origin, no interior
      r.equilibrium = true;
      return r;
    case WrenchCheck::Ok:
      break;
  }
  for (const Wrench<double>& x : ws.scaled)
    r.scale = std::max({r.scale, std::fabs(x.fx), std::fabs(x.fy), std::fabs(x.tau)});
  const Wrench<double>* v = ws.scaled.data();
  const double threshold = o.tolerance * r.scale;
  const int N = static_cast<int>(n);

  if (o.run_q_plus) {
    if (ws.q_plus.n != n) build_q_plus(ws.q_plus, n);
    glp_prob* p = ws.q_plus.p;
    ws.matrix.clear();
    for (int i = 1; i <= N; ++i) {
      const Wrench<double>& wi = v[i - 1];
      ws.matrix.put(1, i, wi.fx);
      ws.matrix.put(2, i, wi.fy);
      ws.matrix.put(3, i, wi.tau);
      ws.matrix.put(4, i, 1.0);
    }
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 3; ++k) ws.matrix.put(k + 1, N + j + 1, -kRuler[j][k]);
    ws.matrix.load_into(p);
    r.glpk_return = run_simplex(p, o.presolve, o.warm_start, o.iteration_limit);
    r.glpk_status = r.glpk_return == 0 ? glp_get_status(p) : 0;
    if (r.glpk_status != GLP_OPT) {  // feasible and bounded below by 0: anything else is GLPK's failure
      r.library_error = true;
      return r;
    }
    r.q_plus = glp_get_obj_val(p);
    if (sign(r.q_plus - threshold) > 0) return r;  // the origin is outside A: not even equilibrium
    r.equilibrium = true;
  }

  if (ws.q_minus.n != n) build_q_minus(ws.q_minus, n);
  glp_prob* p = ws.q_minus.p;
  ws.matrix.clear();
  for (int j = 0; j < 4; ++j) {
    for (int i = 1; i <= N; ++i) {
      const Wrench<double>& wi = v[i - 1];
      const int col = j * N + i;
      ws.matrix.put(3 * j + 1, col, wi.fx);
      ws.matrix.put(3 * j + 2, col, wi.fy);
      ws.matrix.put(3 * j + 3, col, wi.tau);
      ws.matrix.put(13 + j, col, 1.0);
    }
    for (int k = 0; k < 3; ++k) ws.matrix.put(3 * j + k + 1, 4 * N + 1, -kRuler[j][k]);
  }
  ws.matrix.load_into(p);
  r.q_minus_run = true;
  r.glpk_return = run_simplex(p, o.presolve, o.warm_start, o.iteration_limit);
  if (r.glpk_return == GLP_ENOPFS && o.presolve) {
    r.glpk_status = GLP_NOFEAS;  // the presolver proved it infeasible
  } else if (r.glpk_return != 0) {
    r.library_error = true;
    return r;
  } else {
    r.glpk_status = glp_get_status(p);
  }
  if (r.glpk_status == GLP_NOFEAS) {  // no s >= 0 works: the origin is outside A
    r.equilibrium = false;
    return r;
  }
  if (r.glpk_status != GLP_OPT) {  // bounded (A is bounded): anything else is GLPK's failure
    r.library_error = true;
    return r;
  }
  r.equilibrium = true;
  r.q_minus = glp_get_obj_val(p);
  r.force_closure = sign(r.q_minus - threshold) > 0;
  return r;
}


ZwResult zw_q_distance(const Wrench<double>* w, std::size_t n, const ZwOptions& options) {
  thread_local GlpkThreadWorkspace<ZwWorkspace> workspace;
  return zw_q_distance(w, n, options, workspace.get());
}

ZwResult zw_q_distance(const ConeGrasp<double>& g, const ZwOptions& options) {
  const std::array<Wrench<double>, 6> w = primitive_wrenches(g);
  return zw_q_distance(w.data(), w.size(), options);
}

bool zw_force_closure(const ConeGrasp<double>& g) { return zw_q_distance(g).force_closure; }

}  // namespace fc
