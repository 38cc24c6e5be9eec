// The distance subalgorithm of the 6D GJK (gjk6.hpp) and of Zheng and Chew's
// Gilbert iterations (zc6.hpp): given the simplex W (at most seven affinely
// independent points of R^6, the origin's nearest point v in conv(W) with
// positive barycentric weights) and a new point y, it replaces W by a subset
// of W + {y} whose hull holds a point v' with |v'| < |v|, and returns v'.
//
// Why not Johnson's subalgorithm, as the planar gjk.hpp has it: over seven
// slots it keeps the Delta determinants of all 127 subsets, and one addition
// recomputes the 64 subsets holding the new slot (about 900 multiply-adds
// before any test), which alone would cost a few microseconds a GJK run; its
// determinants, sums of products of differences of squared lengths, also
// lose the forces to cancellation next to torques ~100x larger, as the planar
// kernel's notes record. Instead: Wolfe's active-set method (P. Wolfe,
// "Finding the nearest point in a polytope", Math. Programming 11, 1976),
// the "minor cycles" of his algorithm, which van den Bergen's GJK admits as
// its distance subalgorithm (any subalgorithm returning a point of
// conv(W + {y}) nearer than v, with its support subset, keeps GJK's
// correctness and termination):
//
//   S := W + {y}, lambda := (weights of v in W, 0 for y)
//   repeat
//     alpha := the affine coordinates of the point of aff(S) nearest the
//              origin (a least-squares problem; see below)
//     if every alpha_i > 0: v' := that point; W := S; stop
//     theta := min over alpha_i <= 0 of lambda_i / (lambda_i - alpha_i)
//     lambda := lambda + theta (alpha - lambda); drop the points of S whose
//     weight became zero (at least one)
//
// In exact arithmetic the new point is never dropped in the first cycle and
// W + {y} is affinely independent whenever y is a GJK support point with
// v.y < |v|^2 (every point of aff(W) has v.x = |v|^2 when v is aff(W)'s
// nearest point), so |S| <= 7 in R^6 always. Rounding can break both; add()
// then reports no progress (AddResult::Dependent / ::NoProgress) and the
// callers stop without a verdict of enclosure.
//
// The least-squares problem. With base point y_0 of S and the differences
// e_j = y_j - y_0 (j = 1..k-1) factored E = QR by modified Gram-Schmidt with
// one reorthogonalisation ("twice is enough"), the nearest point of aff(S)
// is y_0 - Q Q^T y_0 (computed as that residual, accurate when it is small)
// and its coordinates are beta = -R^{-1} Q^T y_0, alpha_0 = 1 - sum beta.
// Adding a point appends one column of the factorisation; dropping one
// refactors (at most six columns of length six).
//
// Double only, no allocation, no state shared between objects: one simplex
// per call, so thread safe.
#pragma once

#include <cmath>

#include "predicates/sign.hpp"

namespace fc {

inline constexpr int kWrenchDim6 = 6;
inline constexpr int kSimplex6Slots = kWrenchDim6 + 1;
// A new difference column whose residual after orthogonalisation is below
// this fraction of its length is affinely dependent as far as double can
// tell. A genuine GJK step stays far above it: its support point is at least
// |v| from aff(W), and GJK stops at |v| <= ~1.5e-7 max|y| (tolerance 100 ulps).
inline constexpr double kSimplex6DependentRatio = 1e-10;

class Gjk6Simplex {
 public:
  enum class AddResult {
    Moved,       // v' computed; W replaced
    Dependent,   // rounding only: y in aff(W) as far as double can tell; W unchanged
    NoProgress,  // rounding only: the new point was dropped at once (W unchanged)
  };

  int size() const { return k_; }
  bool holds_id(int id) const {
    for (int i = 0; i < k_; ++i)
      if (id_[i] == id) return true;
    return false;
  }
  // max |y|^2 over the simplex (van den Bergen's scale for the zero test).
  double max_norm2() const {
    double m = 0.0;
    for (int i = 0; i < k_; ++i) {
      const double n = dot(y_[i], y_[i]);
      if (sign(n - m) > 0) m = n;
    }
    return m;
  }

  AddResult add(const double* y, int id, double* v) {
    if (k_ == kSimplex6Slots) return AddResult::Dependent;  // cannot happen: callers stop at 7
    for (int c = 0; c < kWrenchDim6; ++c) y_[k_][c] = y[c];
    id_[k_] = id;
    lambda_[k_] = 0.0;
    ++k_;
    if (k_ > 1 && !append_column(k_ - 1)) {
      --k_;
      return AddResult::Dependent;
    }
    const int new_slot = k_ - 1;
    bool first_cycle = true;
    for (;;) {
      double alpha[kSimplex6Slots];
      double x[kWrenchDim6];
      affine_minimum(alpha, x);
      int worst = -1;
      double theta = 1.0;
      for (int i = 0; i < k_; ++i) {
        if (sign(alpha[i]) > 0) continue;
        const double t = lambda_[i] / (lambda_[i] - alpha[i]);
        if (worst < 0 || sign(t - theta) < 0) {
          worst = i;
          theta = t;
        }
      }
      if (worst < 0) {  // the affine minimum is in the relative interior of conv(S)
        for (int i = 0; i < k_; ++i) lambda_[i] = alpha[i];
        for (int c = 0; c < kWrenchDim6; ++c) v[c] = x[c];
        return AddResult::Moved;
      }
      if (first_cycle && worst == new_slot) {
        // Exact arithmetic keeps the new point (Wolfe's lemma): rounding
        // only. Nothing else has changed yet, and the new point's column is
        // the last of the factorisation: forgetting it restores W.
        --k_;
        return AddResult::NoProgress;
      }
      first_cycle = false;
      for (int i = 0; i < k_; ++i) lambda_[i] += theta * (alpha[i] - lambda_[i]);
      lambda_[worst] = 0.0;
      drop_nonpositive();
      // The weights still sum to 1, so some point is left; only a rounding
      // disaster could empty S, and then there is no point to return.
      if (k_ == 0) return AddResult::NoProgress;
    }
  }

 private:
  static double dot(const double* a, const double* b) {
    double s = 0.0;
    for (int c = 0; c < kWrenchDim6; ++c) s += a[c] * b[c];
    return s;
  }

  // Orthogonalises e = y_i - y_0 against the columns 0..i-2 of Q (column
  // j - 1 belongs to point j) and stores it as column i - 1; false if e is
  // (numerically) in their span.
  bool append_column(int i) {
    const int col = i - 1;
    double e[kWrenchDim6];
    for (int c = 0; c < kWrenchDim6; ++c) e[c] = y_[i][c] - y_[0][c];
    const double length = std::sqrt(dot(e, e));
    for (int j = 0; j < col; ++j) r_[j][col] = 0.0;
    for (int pass = 0; pass < 2; ++pass) {
      for (int j = 0; j < col; ++j) {
        const double h = dot(q_[j], e);
        r_[j][col] += h;
        for (int c = 0; c < kWrenchDim6; ++c) e[c] -= h * q_[j][c];
      }
    }
    const double rho = std::sqrt(dot(e, e));
    if (!(sign(rho - kSimplex6DependentRatio * length) > 0)) return false;
    r_[col][col] = rho;
    for (int c = 0; c < kWrenchDim6; ++c) q_[col][c] = e[c] / rho;
    return true;
  }

  // The factorisation from scratch, after a point was dropped. The points
  // left are a subset of an independent set: no column can fail in exact
  // arithmetic; if rounding says otherwise the dependent point is dropped.
  void rebuild() {
    for (int i = 1; i < k_; ++i) {
      if (!append_column(i)) {
        remove_point(i);
        --i;
      }
    }
  }

  void remove_point(int i) {
    for (int j = i; j + 1 < k_; ++j) {
      for (int c = 0; c < kWrenchDim6; ++c) y_[j][c] = y_[j + 1][c];
      id_[j] = id_[j + 1];
      lambda_[j] = lambda_[j + 1];
    }
    --k_;
  }

  void drop_nonpositive() {
    int kept = 0;
    for (int i = 0; i < k_; ++i) {
      if (!(sign(lambda_[i]) > 0)) continue;
      if (kept != i) {
        for (int c = 0; c < kWrenchDim6; ++c) y_[kept][c] = y_[i][c];
        id_[kept] = id_[i];
        lambda_[kept] = lambda_[i];
      }
      ++kept;
    }
    k_ = kept;
    rebuild();
  }

  // alpha: the affine coordinates, x: the point, of aff(S)'s point nearest
  // the origin.
  void affine_minimum(double* alpha, double* x) const {
    const int m = k_ - 1;  // columns
    double g[kWrenchDim6];  // Q^T y_0
    for (int j = 0; j < m; ++j) g[j] = dot(q_[j], y_[0]);
    for (int c = 0; c < kWrenchDim6; ++c) x[c] = y_[0][c];
    for (int j = 0; j < m; ++j)
      for (int c = 0; c < kWrenchDim6; ++c) x[c] -= g[j] * q_[j][c];
    double sum = 0.0;
    for (int j = m - 1; j >= 0; --j) {  // R beta = -g
      double s = -g[j];
      for (int l = j + 1; l < m; ++l) s -= r_[j][l] * alpha[l + 1];
      alpha[j + 1] = s / r_[j][j];
      sum += alpha[j + 1];
    }
    alpha[0] = 1.0 - sum;
  }

  double y_[kSimplex6Slots][kWrenchDim6];
  int id_[kSimplex6Slots];
  double lambda_[kSimplex6Slots];
  double q_[kWrenchDim6][kWrenchDim6];  // q_[j]: column j of Q
  double r_[kWrenchDim6][kWrenchDim6];  // upper triangle of R
  int k_ = 0;
};

}  // namespace fc
