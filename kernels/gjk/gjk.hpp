// GJK's binary intersection query, van den Bergen's separating-axis variant
// (paper Sec. 4.1.3; G. van den Bergen, "A fast and robust GJK implementation
// for collision detection of convex objects", J. Graphics Tools 4(2), 1999,
// and his book "Collision Detection in Interactive 3D Environments", 2004),
// asked the force-closure question: is the origin in the convex hull of the
// six primitive wrenches (fx, fy, tau), torques about (0, 0)?
//
// Method. The hull is A, the other object is the single point {0}, so the
// Minkowski difference is A itself and its support mapping in a direction u is
// the wrench maximising u.w. Starting from v = w_0 and an empty simplex W:
//
//     repeat
//       w := s_A(-v)                        (the wrench minimising v.w)
//       if v.w > 0 then return NOT FC       (v is a separating axis)
//       v := the point of conv(W + {w}) closest to the origin
//       W := the smallest subset of W + {w} whose hull holds v   (Johnson)
//     until |W| = 4 or v = 0                (origin enclosed: "FC")
//
// Johnson's distance subalgorithm is the classic one, with van den Bergen's
// caching: dot products and the Delta determinants of every subset of the
// (at most four) simplex slots are kept across iterations; adding a point
// recomputes only the subsets that hold its slot. Subsets that hold the new
// point are tried first (the closest point always uses it in exact
// arithmetic); if rounding leaves no subset passing Johnson's test, his
// backup rule takes the passable subset whose point is nearest the origin.
//
// What it cannot distinguish. The early-out is the strict test v.w > 0, so
// an origin ON the hull's boundary (on a facet or edge, or inside a hull of
// lower dimension) is never separated: the iteration runs until v = 0 and
// reports FC. The force-closure meaning (docs/input.md) calls those grasps NOT
// FC; the exact instantiation of this kernel therefore answers "origin in
// the CLOSED hull", which differs from hull-exact exactly on boundary
// grasps (tests/test_gjk.cpp builds some and checks that it says FC).
//
// Number types and termination.
//  - Exact (mpq_class): no square root and no normalisation anywhere, so the
//    rational instantiation is the algorithm run exactly. From the second
//    iteration on |v| strictly decreases, and v is determined by its support
//    set; there are 6+15+20+15 = 56 possible support sets of at most four of
//    six wrenches, so exact GJK stops within 57 iterations, below the cap
//    (tests/test_gjk.cpp checks the bound on every exact run).
//  - Interval and filtered (BoundedDouble): the same algorithm with v = 0
//    tested by fc::sign, and a verdict only when it is certain: "separated"
//    needs v.w > 0 certified for every wrench, "enclosed" rests on Johnson's
//    certified signs; a lack of progress or the cap throws fc::Uncertain
//    (interval: undecided; filtered: the exact rerun, i.e. the closed-hull
//    answer above). Choosing the support point compares values that may be
//    tied (on symmetric input such as the circle corpus they often are); a
//    comparison the type cannot decide leaves the earlier candidate, since
//    any minimiser will do. Those caught fc::Uncertain make the filtered
//    build ~10x slower than double on the circle corpus.
//  - Floating types (double, long double, MpfrNumber<B>): the termination
//    test is van den Bergen's |v|^2 <= eps_tol * max{|y|^2 : y in W} with
//    eps_tol = tolerance_ulps * (machine epsilon of NT), 100 by default.
//    The test is relative to the largest simplex point, i.e. to the torques
//    where they dominate the forces. Two more stops exist only for rounded
//    arithmetic: "stalled" (|v| did not decrease, or the support point is
//    already in W) and the iteration cap (max_iterations, 64). Both answer
//    NOT FC: no separating axis was found, but neither was a certificate that
//    the origin is enclosed; gjk_intersect() reports the stop reason.
//    Scale (paper Sec. 4.2: torques ~100x the forces on objects of several
//    hundred units): with unit normals the double build makes no error on
//    circle grasps of radius 1 or 100, but at radius 1e4 and 1e6 Johnson's
//    determinants (differences of squared lengths dominated by the torques)
//    lose the forces to cancellation, and GJK stalls on FC grasps (false NOT
//    FC) or takes a non-zero v for zero (false FC).
//
// Entry points: fc::GjkKernel (function object over NT, for fc::evaluate)
// and fc::gjk_intersect<NT>(wrenches, options), which also reports the stop
// reason and the iteration count. zc.hpp reuses GjkSimplex for Gilbert's
// distance iteration.
#pragma once

// number_types.hpp first: every fc::sign overload must be visible before the
// templates below are defined (mpq_class lives in the global namespace).
#include "predicates/number_types.hpp"

#include <array>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "kernels/cone_grasp.hpp"
#include "kernels/wrenches.hpp"

namespace fc {

inline constexpr int kGjkMaxIterations = 64;
inline constexpr double kGjkToleranceUlps = 100.0;

namespace gjk_detail {

// Types whose arithmetic rounds silently: they need a tolerance to see a
// zero vector. Exact and certified types (mpq_class, Interval, BoundedDouble)
// test v = 0 with fc::sign, which either knows or throws.
template <class NT> struct rounds_silently : std::is_floating_point<NT> {};
template <int B> struct rounds_silently<MpfrNumber<B>> : std::true_type {};

// Machine epsilon (2^(1-p) for p significand bits) of a silently rounding type.
template <class NT>
NT machine_epsilon() {
  if constexpr (std::is_floating_point<NT>::value) {
    return std::numeric_limits<NT>::epsilon();
  } else {
    NT e(1);
    const NT half(0.5);
    for (long i = 1; i < static_cast<long>(NT::precision()); ++i) e *= half;
    return e;
  }
}

}  // namespace gjk_detail

template <class NT>
struct GjkPoint {
  NT x, y, z;
};

template <class NT>
inline NT gjk_dot(const GjkPoint<NT>& a, const GjkPoint<NT>& b) {
  const NT xx = a.x * b.x, yy = a.y * b.y, zz = a.z * b.z;
  const NT s = xx + yy;
  return s + zz;
}

// The simplex of GJK and Johnson's distance subalgorithm on it. Up to four
// slots; each point carries an id (which input point it is) so that a double
// run can see that a support point is already in the simplex.
template <class NT>
class GjkSimplex {
 public:
  using P = GjkPoint<NT>;

  int size() const { return popcount(bits_); }
  bool holds_id(int id) const {
    for (int s = 0; s < 4; ++s)
      if ((bits_ >> s & 1u) && id_[s] == id) return true;
    return false;
  }
  // max |y|^2 over the simplex (van den Bergen's scale for the zero test).
  NT max_norm2() const {
    NT m(0);
    for (int s = 0; s < 4; ++s)
      if ((bits_ >> s & 1u) && sign(dot_[s][s] - m) > 0) m = dot_[s][s];
    return m;
  }

  // Adds y to the simplex, replaces the simplex by the smallest subset of
  // W + {y} whose hull holds the point of conv(W + {y}) nearest the origin,
  // and returns that point in v.
  void add(const P& y, int id, P& v) {
    int s = 0;
    while (bits_ >> s & 1u) ++s;  // a free slot: |W| <= 3 here
    y_[s] = y;
    id_[s] = id;
    const unsigned slot = 1u << s;
    const unsigned all = bits_ | slot;
    for (int i = 0; i < 4; ++i)
      if (all >> i & 1u) dot_[i][s] = dot_[s][i] = gjk_dot(y_[i], y);
    // Delta of every subset holding the new slot, smaller subsets first.
    for (unsigned m : kBySize) {
      if ((m & slot) == 0 || (m & ~all) != 0) continue;
      if (m == slot) {
        delta_[m][s] = NT(1);
        continue;
      }
      for (int j = 0; j < 4; ++j) {
        if ((m >> j & 1u) == 0) continue;
        const unsigned x = m & ~(1u << j);
        const int k = lowest(x);
        NT d(0);
        for (int i = 0; i < 4; ++i) {
          if ((x >> i & 1u) == 0) continue;
          const NT diff = dot_[i][k] - dot_[i][j];
          const NT term = delta_[x][i] * diff;
          d += term;
        }
        delta_[m][j] = d;
      }
    }
    // Johnson's test on the subsets that hold the new point.
    for (unsigned sub = bits_;; sub = (sub - 1) & bits_) {
      const unsigned x = sub | slot;
      if (passes(x, all)) {
        finish(x, v);
        return;
      }
      if (sub == 0) break;
    }
    // Rounding only: the other subsets, then van den Bergen's backup rule.
    for (unsigned x = 1; x < 16; ++x) {
      if ((x & ~all) != 0 || (x & slot) != 0) continue;
      if (passes(x, all)) {
        finish(x, v);
        return;
      }
    }
    unsigned best = slot;
    P best_v;
    closest(slot, best_v);
    NT best_n = gjk_dot(best_v, best_v);
    for (unsigned x = 1; x < 16; ++x) {
      if ((x & ~all) != 0 || x == slot || !positive(x)) continue;
      P cand;
      closest(x, cand);
      const NT n = gjk_dot(cand, cand);
      if (sign(n - best_n) < 0) {
        best = x;
        best_v = cand;
        best_n = n;
      }
    }
    bits_ = best;
    v = best_v;
  }

 private:
  static constexpr unsigned kBySize[15] = {1, 2, 4, 8, 3, 5, 6, 9, 10, 12, 7, 11, 13, 14, 15};
  static int popcount(unsigned m) { return (m & 1u) + (m >> 1 & 1u) + (m >> 2 & 1u) + (m >> 3 & 1u); }
  static int lowest(unsigned m) {
    int k = 0;
    while ((m >> k & 1u) == 0) ++k;
    return k;
  }
  bool positive(unsigned x) const {
    for (int i = 0; i < 4; ++i)
      if ((x >> i & 1u) && sign(delta_[x][i]) <= 0) return false;
    return true;
  }
  // Johnson: every Delta_i(X) > 0, and Delta_j(X + {j}) <= 0 for the others.
  bool passes(unsigned x, unsigned all) const {
    if (!positive(x)) return false;
    for (int j = 0; j < 4; ++j) {
      if ((all >> j & 1u) == 0 || (x >> j & 1u)) continue;
      if (sign(delta_[x | (1u << j)][j]) > 0) return false;
    }
    return true;
  }
  // v = sum Delta_i(X) y_i / Delta(X); X must be positive().
  void closest(unsigned x, P& v) const {
    NT total(0);
    for (int i = 0; i < 4; ++i)
      if (x >> i & 1u) total += delta_[x][i];
    v = {NT(0), NT(0), NT(0)};
    for (int i = 0; i < 4; ++i) {
      if ((x >> i & 1u) == 0) continue;
      const NT l = delta_[x][i] / total;
      const NT px = l * y_[i].x, py = l * y_[i].y, pz = l * y_[i].z;
      v.x += px;
      v.y += py;
      v.z += pz;
    }
  }
  void finish(unsigned x, P& v) {
    closest(x, v);
    bits_ = x;
  }

  P y_[4];
  int id_[4] = {-1, -1, -1, -1};
  NT dot_[4][4];
  NT delta_[16][4];
  unsigned bits_ = 0;
};

enum class GjkStop : std::uint8_t {
  SeparatingAxis,  // v.w > 0: NOT FC (certain in exact arithmetic)
  FullSimplex,     // a tetrahedron of wrenches encloses the origin: FC
  ZeroVector,      // v = 0 (exact) or |v|^2 <= eps_tol max|y|^2: FC
  Stalled,         // rounded arithmetic only: no progress; NOT FC
  IterationCap,    // rounded arithmetic only: max_iterations reached; NOT FC
};

struct GjkOutcome {
  bool force_closure = false;
  GjkStop stop = GjkStop::IterationCap;
  int iterations = 0;
};

struct GjkOptions {
  int max_iterations = kGjkMaxIterations;
  double tolerance_ulps = kGjkToleranceUlps;  // floating types only (see top)
};

namespace gjk_detail {

// a < b where the number type can tell; false where it cannot. Used only to
// pick a support point: values it cannot order are tied as far as NT knows,
// and the verdicts below never rest on which of them was picked.
template <class NT>
bool surely_less(const NT& a, const NT& b) {
  if constexpr (rounds_silently<NT>::value || std::is_same<NT, Rational>::value) {
    return sign(a - b) < 0;
  } else {
    try {
      return sign(a - b) < 0;
    } catch (const Uncertain&) {
      return false;
    }
  }
}

}  // namespace gjk_detail

// The separating-axis GJK on any set of points (n >= 1): is the origin in
// their convex hull (closed: boundary counts as inside, see top)?
//
// Certified types (Interval, BoundedDouble): a verdict is returned only when
// it is certain. "Separated" needs v.p > 0 certified for EVERY point (not
// just the support point picked, which may be tied with another: on the
// hull's nearest face all its points are exactly tied), "enclosed" comes from
// Johnson's certified signs; a stall or the cap throws fc::Uncertain.
template <class NT, std::size_t N>
GjkOutcome gjk_intersect(const std::array<GjkPoint<NT>, N>& p, const GjkOptions& opt = {}) {
  static_assert(N >= 1, "GJK needs a point");
  constexpr bool rounded = gjk_detail::rounds_silently<NT>::value;
  constexpr bool certified = !rounded && !std::is_same<NT, Rational>::value;
  GjkOutcome out;
  GjkSimplex<NT> simplex;
  GjkPoint<NT> v = p[0];
  [[maybe_unused]] NT previous(0);
  for (int it = 1; it <= opt.max_iterations; ++it) {
    out.iterations = it;
    std::array<NT, N> d;
    for (std::size_t i = 0; i < N; ++i) d[i] = gjk_dot(v, p[i]);
    // Certified types leave the simplex's own points out of the choice: they
    // are exactly tied (v is orthogonal to their face), so comparing them can
    // only be uncertain, and in exact arithmetic the support point of an
    // unseparated v is never one of them (it would have v.w = |v|^2 > 0).
    std::size_t best = N;
    for (std::size_t i = 0; i < N; ++i) {
      if (certified && simplex.holds_id(static_cast<int>(i))) continue;
      if (best == N || gjk_detail::surely_less(d[i], d[best])) best = i;
    }
    if (best == N) throw Uncertain();  // certified, fewer than four points, all in W
    bool separated;
    if constexpr (certified) {
      separated = true;
      for (std::size_t i = 0; i < N && separated; ++i) separated = sign(d[i]) > 0;
    } else {
      separated = sign(d[best]) > 0;
    }
    if (separated) {
      out.stop = GjkStop::SeparatingAxis;
      return out;
    }
    // Exact arithmetic never gets here with the support point already in W
    // (it would give v.w = |v|^2 > 0 above): rounding does.
    if (simplex.holds_id(static_cast<int>(best))) {
      if constexpr (certified) throw Uncertain();
      out.stop = GjkStop::Stalled;
      return out;
    }
    simplex.add(p[best], static_cast<int>(best), v);
    if (simplex.size() == 4) {
      out.force_closure = true;
      out.stop = GjkStop::FullSimplex;
      return out;
    }
    const NT vv = gjk_dot(v, v);
    bool zero;
    if constexpr (rounded) {
      const NT tol = NT(opt.tolerance_ulps) * gjk_detail::machine_epsilon<NT>();
      const NT bound = tol * simplex.max_norm2();
      zero = sign(vv - bound) <= 0;
    } else {
      zero = sign(vv) == 0;
    }
    if (zero) {
      out.force_closure = true;
      out.stop = GjkStop::ZeroVector;
      return out;
    }
    // |v| strictly decreases from the second iteration on in exact arithmetic;
    // certified types leave a lack of progress to the cap.
    if constexpr (rounded) {
      if (it > 1 && sign(vv - previous) >= 0) {
        out.stop = GjkStop::Stalled;
        return out;
      }
      previous = vv;
    }
  }
  if constexpr (certified) throw Uncertain();
  out.stop = GjkStop::IterationCap;
  return out;
}

// The six primitive wrenches of g (torques about (0, 0)) as GJK points.
template <class NT>
std::array<GjkPoint<NT>, 6> gjk_points(const ConeGrasp<NT>& g) {
  const std::array<Wrench<NT>, 6> w = primitive_wrenches(g);
  std::array<GjkPoint<NT>, 6> p;
  for (int i = 0; i < 6; ++i) p[i] = {w[i].fx, w[i].fy, w[i].tau};
  return p;
}

template <class NT>
GjkOutcome gjk_intersect(const ConeGrasp<NT>& g, const GjkOptions& opt = {}) {
  return gjk_intersect(gjk_points(g), opt);
}

// The kernel: FC iff GJK finds the origin in the (closed) hull of the wrenches.
struct GjkKernel {
  GjkOptions options;
  template <class NT>
  bool operator()(const ConeGrasp<NT>& g) const {
    return gjk_intersect(g, options).force_closure;
  }
};

}  // namespace fc
