#include "kernels/3d/gjk6.hpp"

#include <limits>

#include "kernels/3d/gjk6_simplex.hpp"
#include "kernels/3d/gjk6_support.hpp"
#include "predicates/sign.hpp"

namespace fc {

namespace {

double dot6(const double* a, const double* b) {
  double s = 0.0;
  for (int c = 0; c < kWrenchDim6; ++c) s += a[c] * b[c];
  return s;
}

}  // namespace

Gjk6Outcome gjk6_intersect(const Wrench6d* w, std::size_t n, const Gjk6Options& opt) {
  Gjk6Outcome out;
  if (n == 0) {  // the empty hull holds nothing
    out.stop = Gjk6Stop::Stalled;
    return out;
  }
  const double tol = opt.tolerance_ulps * std::numeric_limits<double>::epsilon();
  const Wrench6Columns columns(w, n);
  Wrench6Scratch scratch(n);
  Gjk6Simplex simplex;
  double v[kWrenchDim6];
  for (int c = 0; c < kWrenchDim6; ++c) v[c] = w[0][c];
  double previous = 0.0;
  for (int it = 1; it <= opt.max_iterations; ++it) {
    out.iterations = it;
    double d;
    const std::size_t best = columns.argmin(v, scratch.data(), d);  // the support point of -v
    if (sign(d) > 0) {
      out.stop = Gjk6Stop::SeparatingAxis;
      return out;
    }
    // Exact arithmetic never offers a point of W again (it would have
    // v.w = |v|^2 > 0 above): rounding does.
    if (simplex.holds_id(static_cast<int>(best)) ||
        simplex.add(w[best].data(), static_cast<int>(best), v) != Gjk6Simplex::AddResult::Moved) {
      out.stop = Gjk6Stop::Stalled;
      return out;
    }
    if (simplex.size() == kSimplex6Slots) {
      out.force_closure = true;
      out.stop = Gjk6Stop::FullSimplex;
      return out;
    }
    const double vv = dot6(v, v);
    if (sign(vv - tol * simplex.max_norm2()) <= 0) {
      out.force_closure = true;
      out.stop = Gjk6Stop::ZeroVector;
      return out;
    }
    // |v| strictly decreases from the second iteration on in exact arithmetic.
    if (it > 1 && sign(vv - previous) >= 0) {
      out.stop = Gjk6Stop::Stalled;
      return out;
    }
    previous = vv;
  }
  out.stop = Gjk6Stop::IterationCap;
  return out;
}

bool gjk6_force_closure(const Grasp3& g, int facets) {
  return gjk6_intersect(primitive_wrenches6(g, facets)).force_closure;
}

}  // namespace fc
