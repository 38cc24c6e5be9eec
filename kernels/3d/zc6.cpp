#include "kernels/3d/zc6.hpp"

#include <algorithm>
#include <cmath>

#include "kernels/3d/gjk6_simplex.hpp"
#include "predicates/sign.hpp"

namespace fc {

namespace {

using P6 = double[kWrenchDim6];

double dot6(const double* a, const double* b) {
  double s = 0.0;
  for (int c = 0; c < kWrenchDim6; ++c) s += a[c] * b[c];
  return s;
}

// Is the hull of the wrenches full-dimensional? Cholesky with diagonal
// pivoting of the scatter matrix about the centroid (see zc6.hpp), in units
// where the largest force and torque deviations are about 1 (powers of two:
// flatness does not depend on units, and torques ~1e4 times the forces would
// otherwise sink the force widths below the tolerance).
bool full_dimensional(const Wrench6d* w, std::size_t n, const double* c) {
  double F = 0.0, T = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    for (int r = 0; r < 3; ++r) {
      F = std::fmax(F, std::fabs(w[i][r] - c[r]));
      T = std::fmax(T, std::fabs(w[i][r + 3] - c[r + 3]));
    }
  if (!(sign(F) > 0) || !(sign(T) > 0)) return false;  // forces or torques all equal: flat
  const double force_unit = std::ldexp(1.0, -std::ilogb(F)), torque_unit = std::ldexp(1.0, -std::ilogb(T));
  double m[kWrenchDim6][kWrenchDim6] = {};
  for (std::size_t i = 0; i < n; ++i) {
    double a[kWrenchDim6];
    for (int r = 0; r < 3; ++r) {
      a[r] = force_unit * (w[i][r] - c[r]);
      a[r + 3] = torque_unit * (w[i][r + 3] - c[r + 3]);
    }
    for (int r = 0; r < kWrenchDim6; ++r)
      for (int s = r; s < kWrenchDim6; ++s) m[r][s] += a[r] * a[s];
  }
  for (int r = 0; r < kWrenchDim6; ++r)
    for (int s = 0; s < r; ++s) m[r][s] = m[s][r];
  double trace = 0.0;
  for (int r = 0; r < kWrenchDim6; ++r) trace += m[r][r];
  const double floor = kZc6RankTolerance * trace;
  bool used[kWrenchDim6] = {};
  for (int step = 0; step < kWrenchDim6; ++step) {
    int p = -1;
    for (int r = 0; r < kWrenchDim6; ++r)
      if (!used[r] && (p < 0 || sign(m[r][r] - m[p][p]) > 0)) p = r;
    const double pivot = m[p][p];
    if (!(sign(pivot - floor) > 0)) return false;
    used[p] = true;
    // The Schur complement of the pivot in the unused rows and columns.
    for (int r = 0; r < kWrenchDim6; ++r) {
      if (used[r]) continue;
      const double f = m[r][p] / pivot;
      for (int s = 0; s < kWrenchDim6; ++s)
        if (!used[s]) m[r][s] -= f * m[p][s];
    }
  }
  return true;
}

struct Gilbert {
  bool near = false;  // q within the near distance of H (or inside it)
  P6 v = {};          // x - q, x the approximate closest point of H
  int iterations = 0;
};

// Gilbert's distance iteration from q to conv(w), started at the hull point
// `start`, stopped at relative duality gap eps or as soon as |v|^2 <= near2.
// The points are y_i = w_i - q; v.y_i = v.w_i - v.q spares copying them.
Gilbert distance(const Wrench6d* w, std::size_t n, const double* q, const double* start, double eps, double near2) {
  Gilbert out;
  Gjk6Simplex simplex;
  double v[kWrenchDim6];
  for (int c = 0; c < kWrenchDim6; ++c) v[c] = start[c] - q[c];
  double previous = 0.0;
  for (int it = 1; it <= kZc6MaxGilbertIterations; ++it) {
    out.iterations = it;
    std::size_t best = 0;
    double best_d = dot6(v, w[0].data());
    for (std::size_t i = 1; i < n; ++i) {
      const double d = dot6(v, w[i].data());
      if (sign(d - best_d) < 0) {
        best = i;
        best_d = d;
      }
    }
    best_d -= dot6(v, q);
    const double vv = dot6(v, v);
    if (sign(vv - near2) <= 0) {
      out.near = true;
      return out;
    }
    const double gap = vv - best_d;  // |v|^2 - v.y: the duality gap (times |v|)
    if (sign(gap - eps * vv) <= 0 || simplex.holds_id(static_cast<int>(best))) break;  // distance known to eps
    double y[kWrenchDim6];
    for (int c = 0; c < kWrenchDim6; ++c) y[c] = w[best][c] - q[c];
    double next[kWrenchDim6];
    if (simplex.add(y, static_cast<int>(best), next) != Gjk6Simplex::AddResult::Moved) break;  // rounding
    std::copy(next, next + kWrenchDim6, v);
    if (simplex.size() == kSimplex6Slots) {  // q inside a 6-simplex of wrenches
      out.near = true;
      return out;
    }
    const double nv = dot6(v, v);
    if (sign(nv - near2) <= 0) {
      out.near = true;
      return out;
    }
    if (it > 1 && sign(nv - previous) >= 0) break;  // rounding: no progress
    previous = nv;
  }
  std::copy(v, v + kWrenchDim6, out.v);
  return out;
}

}  // namespace

Zc6Result zc6_ray_shoot(const Wrench6d* w, std::size_t n, double epsilon) {
  Zc6Result out;
  if (n == 0) {
    out.stop = Zc6Stop::NotFullDimensional;
    return out;
  }
  double c[kWrenchDim6] = {};
  for (std::size_t i = 0; i < n; ++i)
    for (int r = 0; r < kWrenchDim6; ++r) c[r] += w[i][r];
  for (int r = 0; r < kWrenchDim6; ++r) c[r] /= static_cast<double>(n);

  if (!full_dimensional(w, n, c)) {
    out.stop = Zc6Stop::NotFullDimensional;
    return out;
  }
  const double cc = dot6(c, c);
  if (sign(cc) == 0) {
    out.force_closure = true;
    out.stop = Zc6Stop::CentroidIsOrigin;
    return out;
  }

  double d[kWrenchDim6];  // the ray's direction O - c
  for (int r = 0; r < kWrenchDim6; ++r) d[r] = -c[r];
  double r2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) r2 = std::fmax(r2, dot6(w[i].data(), w[i].data()));
  const double nc = std::sqrt(cc);
  double t = 1 + 2 * std::sqrt(r2) / nc;  // |q(t)| >= 2 max|w| - |c| > max|w|: outside H
  double start[kWrenchDim6];
  std::copy(c, c + kWrenchDim6, start);
  for (int k = 1; k <= kZc6MaxDistanceComputations; ++k) {
    out.distance_computations = k;
    out.exit_parameter = t;
    double q[kWrenchDim6];
    for (int r = 0; r < kWrenchDim6; ++r) q[r] = c[r] + t * d[r];
    const double near = epsilon * t * nc;  // epsilon |q - P|
    const Gilbert g = distance(w, n, q, start, epsilon, near * near);
    out.gilbert_iterations += g.iterations;
    if (g.near) {
      out.force_closure = true;  // t > 1 here: an iterate <= 1 stopped earlier
      out.stop = Zc6Stop::ReachedBoundary;
      return out;
    }
    double normal[kWrenchDim6];  // q - x
    for (int r = 0; r < kWrenchDim6; ++r) normal[r] = -g.v[r];
    double h = dot6(normal, w[0].data());
    for (std::size_t i = 1; i < n; ++i) h = std::fmax(h, dot6(normal, w[i].data()));
    const double nd = dot6(normal, d);
    const double next = sign(nd) > 0 ? (h - dot6(normal, c)) / nd : t;
    if (sign(next - 1) <= 0) {
      out.exit_parameter = next;
      out.stop = Zc6Stop::PassedOrigin;
      return out;
    }
    if (sign(next - t) >= 0) {
      out.force_closure = true;
      out.stop = Zc6Stop::RoundingFloor;
      return out;
    }
    for (int r = 0; r < kWrenchDim6; ++r) start[r] = q[r] + g.v[r];
    t = next;
  }
  out.stop = Zc6Stop::IterationCap;
  return out;
}

bool zc6_force_closure(const Grasp3& g, int facets, double epsilon) {
  return zc6_ray_shoot(primitive_wrenches6(g, facets), epsilon).force_closure;
}

}  // namespace fc
