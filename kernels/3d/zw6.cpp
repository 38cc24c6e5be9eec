#include "kernels/3d/zw6.hpp"

#include <glpk.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "kernels/glpk_problem.hpp"
#include "kernels/glpk_thread_workspace.hpp"
#include "kernels/lp_support.hpp"
#include "predicates/sign.hpp"

namespace fc {

namespace {

constexpr int kDim = 6;
constexpr int kRulerVertices = kDim + 1;

using Ruler = std::array<std::array<double, kDim>, kRulerVertices>;

// The regular 6-simplex of unit circumradius centred at the origin (zw6.hpp):
// e_1..e_6 and a (1, ..., 1), a = (1 - sqrt 7)/6, are pairwise sqrt 2 apart.
Ruler make_ruler() {
  const double a = (1.0 - std::sqrt(7.0)) / 6.0;
  Ruler u{};
  for (int j = 0; j < kDim; ++j) u[j][j] = 1.0;
  u[kDim].fill(a);
  std::array<double, kDim> centre{};
  for (const auto& x : u)
    for (int k = 0; k < kDim; ++k) centre[k] += x[k] / kRulerVertices;
  for (auto& x : u) {
    double norm2 = 0.0;
    for (int k = 0; k < kDim; ++k) {
      x[k] -= centre[k];
      norm2 += x[k] * x[k];
    }
    const double norm = std::sqrt(norm2);
    for (int k = 0; k < kDim; ++k) x[k] /= norm;
  }
  return u;
}

const Ruler& ruler() {
  static const Ruler r = make_ruler();  // thread-safe initialisation
  return r;
}

// The planar scale_wrenches (kernels/wrench_scaling.hpp) for 6-vectors: one
// power of two for the forces (largest |f_k|), one for the torques.
WrenchCheck scale_wrenches6(const Wrench6d* w, std::size_t n, WrenchScaling scaling, std::vector<Wrench6d>& out) {
  double F = 0.0, T = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!w[i].allFinite()) return WrenchCheck::NotFinite;
    for (int k = 0; k < 3; ++k) {
      F = std::max(F, std::fabs(w[i][k]));
      T = std::max(T, std::fabs(w[i][k + 3]));
    }
  }
  if (sign(F) == 0 && sign(T) == 0) return WrenchCheck::AllZero;
  double force_unit = 1.0, torque_unit = 1.0;
  if (scaling == WrenchScaling::Uniform) {
    force_unit = torque_unit = std::ldexp(1.0, -std::ilogb(std::max(F, T)));
  } else if (scaling == WrenchScaling::ForceTorque) {
    force_unit = sign(F) > 0 ? std::ldexp(1.0, -std::ilogb(F)) : 1.0;
    torque_unit = sign(T) > 0 ? std::ldexp(1.0, -std::ilogb(T)) : 1.0;
  }
  out.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    out[i].head<3>() = force_unit * w[i].head<3>();
    out[i].tail<3>() = torque_unit * w[i].tail<3>();
  }
  return WrenchCheck::Ok;
}

// Q+: columns lambda_1..lambda_n, nu_1..nu_7 (all >= 0); rows k = 1..6:
// sum_i lambda_i w_ik - sum_j nu_j q_jk = 0, row 7: sum_i lambda_i = 1;
// minimise sum_j nu_j.
void build_q_plus(GlpkProblem& lp, std::size_t n) {
  lp.recreate(n);
  const int N = static_cast<int>(n);
  glp_set_obj_dir(lp.p, GLP_MIN);
  glp_add_rows(lp.p, kDim + 1);
  glp_add_cols(lp.p, N + kRulerVertices);
  for (int j = 1; j <= N + kRulerVertices; ++j) glp_set_col_bnds(lp.p, j, GLP_LO, 0.0, 0.0);
  for (int j = 1; j <= kRulerVertices; ++j) glp_set_obj_coef(lp.p, N + j, 1.0);
  for (int k = 1; k <= kDim; ++k) glp_set_row_bnds(lp.p, k, GLP_FX, 0.0, 0.0);
  glp_set_row_bnds(lp.p, kDim + 1, GLP_FX, 1.0, 1.0);
}

// Q-: columns lambda_ij (column j n + i, i = 1..n, j = 0..6) and s (column
// 7n + 1), all >= 0; rows 6j + k (k = 1..6): sum_i lambda_ij w_ik - s q_jk = 0,
// rows 42 + j + 1: sum_i lambda_ij = 1; maximise s.
void build_q_minus(GlpkProblem& lp, std::size_t n) {
  lp.recreate(n);
  const int N = static_cast<int>(n);
  const int cols = kRulerVertices * N + 1;
  glp_set_obj_dir(lp.p, GLP_MAX);
  glp_add_rows(lp.p, kRulerVertices * (kDim + 1));
  glp_add_cols(lp.p, cols);
  for (int j = 1; j <= cols; ++j) glp_set_col_bnds(lp.p, j, GLP_LO, 0.0, 0.0);
  glp_set_obj_coef(lp.p, cols, 1.0);
  for (int r = 1; r <= kRulerVertices * kDim; ++r) glp_set_row_bnds(lp.p, r, GLP_FX, 0.0, 0.0);
  for (int j = 0; j < kRulerVertices; ++j) glp_set_row_bnds(lp.p, kRulerVertices * kDim + j + 1, GLP_FX, 1.0, 1.0);
}

}  // namespace

struct Zw6Workspace::Impl {
  GlpkProblem q_plus, q_minus;
  std::vector<Wrench6d> scaled;
  GlpkTriplets matrix;
};

Zw6Workspace::Zw6Workspace() : impl_(new Impl) {}
Zw6Workspace::~Zw6Workspace() = default;

const double* zw6_ruler_vertex(int j) { return ruler()[j].data(); }

Zw6Result zw6_q_distance(const Wrench6d* w, std::size_t n, const Zw6Options& o, Zw6Workspace& workspace) {
  Zw6Result r;
  if (n == 0) {
    r.library_error = true;
    return r;
  }
  Zw6Workspace::Impl& ws = *workspace.impl_;
  switch (scale_wrenches6(w, n, o.scaling, ws.scaled)) {
    case WrenchCheck::NotFinite:
      r.library_error = true;
      return r;
    case WrenchCheck::AllZero:  // A is the origin, no interior
      r.equilibrium = true;
      return r;
    case WrenchCheck::Ok:
      break;
  }
  for (const Wrench6d& x : ws.scaled) r.scale = std::max(r.scale, x.cwiseAbs().maxCoeff());
  const Wrench6d* v = ws.scaled.data();
  const Ruler& q = ruler();
  const double threshold = o.tolerance * r.scale;
  const int N = static_cast<int>(n);

  if (o.run_q_plus) {
    if (ws.q_plus.n != n) build_q_plus(ws.q_plus, n);
    glp_prob* p = ws.q_plus.p;
    ws.matrix.clear();
    for (int i = 1; i <= N; ++i) {
      for (int k = 0; k < kDim; ++k) ws.matrix.put(k + 1, i, v[i - 1][k]);
      ws.matrix.put(kDim + 1, i, 1.0);
    }
    for (int j = 0; j < kRulerVertices; ++j)
      for (int k = 0; k < kDim; ++k) ws.matrix.put(k + 1, N + j + 1, -q[j][k]);
    ws.matrix.load_into(p);
    r.glpk_return = run_simplex(p, o.presolve, o.warm_start, o.iteration_limit);
    r.glpk_status = r.glpk_return == 0 ? glp_get_status(p) : 0;
    if (r.glpk_status != GLP_OPT) {  // feasible and bounded below by 0: anything else is GLPK's failure
      r.library_error = true;
      return r;
    }
    r.q_plus = glp_get_obj_val(p);
    if (sign(r.q_plus - threshold) > 0) return r;  // the origin is outside A
    r.equilibrium = true;
  }

  if (ws.q_minus.n != n) build_q_minus(ws.q_minus, n);
  glp_prob* p = ws.q_minus.p;
  ws.matrix.clear();
  const int s_col = kRulerVertices * N + 1;
  for (int j = 0; j < kRulerVertices; ++j) {
    for (int i = 1; i <= N; ++i) {
      const int col = j * N + i;
      for (int k = 0; k < kDim; ++k) ws.matrix.put(kDim * j + k + 1, col, v[i - 1][k]);
      ws.matrix.put(kRulerVertices * kDim + j + 1, col, 1.0);
    }
    for (int k = 0; k < kDim; ++k) ws.matrix.put(kDim * j + k + 1, s_col, -q[j][k]);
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
  if (r.glpk_status != GLP_OPT) {  // A is bounded: anything else is GLPK's failure
    r.library_error = true;
    return r;
  }
  r.equilibrium = true;
  r.q_minus = glp_get_obj_val(p);
  r.force_closure = sign(r.q_minus - threshold) > 0;
  return r;
}

Zw6Result zw6_q_distance(const Wrench6d* w, std::size_t n, const Zw6Options& options) {
  thread_local GlpkThreadWorkspace<Zw6Workspace> workspace;
  return zw6_q_distance(w, n, options, workspace.get());
}

bool zw6_force_closure(const Grasp3& g, int facets) {
  const std::vector<Wrench6d> w = primitive_wrenches6(g, facets);
  return zw6_q_distance(w.data(), w.size()).force_closure;
}

}  // namespace fc
