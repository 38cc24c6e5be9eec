// The NS test (kernels/ns/ns.hpp, origin contact 0) on a block of lanes of a
// GraspBatch, as straight-line code over a structure of arrays: every lane
// computes every predicate of NS's generic path, and the verdict follows by
// selections, so that no branch depends on a lane's signs (the one-grasp
// build's branches on them mispredict on most grasps) and the compiler
// vectorises each stage:
//
//   A  edges, (for the static filter) the scaling to unit size, torques;
//   B  steps 2-4: the torque signs, the grouping (NsGrouping) and so the four
//      hull points and the segment, each slot selected by its rank among
//      the points that ns_dual_configuration() appends in that order;
//   C  the four orientations of four_point_hull() and the side of each hull
//      point w.r.t. the segment's line (Algorithm 2's t^s);
//   D  the hull of the paper's generic cases (generic_four_point_hull(),
//      through a table of its sixteen sign patterns) as a cycle of vertices;
//   E  Algorithm 2's cases 1 and 2 on every edge, and the verdict.
//
// Every value is the same floating-point expression, in the same order, as
// the one-grasp build on the lane's doubles computes (the layers build with
// -ffp-contract=off, so no variant fuses a product into an FMA): the values,
// and so the verdicts, are bit for bit the one-grasp ones. A lane leaves the
// batch (kFallback) when a sign the one-grasp build would take on its way to
// the verdict is zero, or within the static bound: then the one-grasp build
// would leave the generic path (or the static filter would throw), and the
// caller runs the lane one grasp at a time. A lane may leave where the
// one-grasp build would not have needed that sign (every edge's signs are
// asked for once the line of s meets the hull); it is then decided one grasp
// at a time as before, only slower.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "kernels/batch/grasp_batch.hpp"
#include "kernels/evaluate.hpp"
#include "kernels/ns/four_point_hull.hpp"
#include "kernels/static_filter_grasp.hpp"
#include "predicates/static_filter_double.hpp"

#if defined(__GNUC__)
#define FC_LANES_INLINE inline __attribute__((always_inline))
// Unrolled before the vectoriser runs, which takes only innermost loops
// without control flow.
#define FC_LANES_UNROLL _Pragma("GCC unroll 8")
#else
#define FC_LANES_INLINE inline
#define FC_LANES_UNROLL
#endif

namespace fc::batch {

// A lane's result is its verdict, or kFallback: the double and filtered
// policies never answer Undecided, so it can mark the lanes handed on.
constexpr Verdict kFallback = Verdict::Undecided;

// Lanes per block: the block's work arrays stay in the first-level cache.
constexpr std::size_t kLaneBlock = 64;

// A lane's truth values, as wide as its doubles so that the vectoriser keeps
// one lane a vector element (bool would make it mix vector lengths); 0 or 1.
using Flag = std::int64_t;
static_assert(static_cast<int>(Verdict::NotForceClosure) == 0 && static_cast<int>(Verdict::ForceClosure) == 1,
              "a lane's verdict is its force-closure flag");

// m ? a : b for a flag m (0 or 1), on the bits: the vectoriser takes this
// for every pattern of flags, where a selection between doubles on a
// combination of truth values sometimes defeats it.
FC_LANES_INLINE double select(Flag m, double a, double b) {
  std::uint64_t ua, ub;
  std::memcpy(&ua, &a, sizeof a);
  std::memcpy(&ub, &b, sizeof b);
  const std::uint64_t mask = std::uint64_t{0} - static_cast<std::uint64_t>(m);
  const std::uint64_t r = (ua & mask) | (ub & ~mask);
  double d;
  std::memcpy(&d, &r, sizeof d);
  return d;
}

// HomogeneousDualPlane on lanes: a point is (x, y, w).
struct HomogeneousLanes {
  // tau is nonzero here; `positive` is sign(tau) > 0.
  static FC_LANES_INLINE void dual_point(double fx, double fy, double tau, Flag positive, double& x, double& y,
                                         double& w) {
    x = select(positive, fx, -fx);
    y = select(positive, fy, -fy);
    w = select(positive, tau, -tau);
  }
  // orient() of predicates/orient.hpp (and of the static filter): the same
  // expression in the same order.
  static FC_LANES_INLINE double orient(double ax, double ay, double aw, double bx, double by, double bw, double cx,
                                       double cy, double cw) {
    return aw * (bx * cy - by * cx) - bw * (ax * cy - ay * cx) + cw * (ax * by - ay * bx);
  }
  static FC_LANES_INLINE void interior_point(double ax, double ay, double aw, double bx, double by, double bw,
                                             double& x, double& y, double& w) {
    x = ax + bx; y = ay + by; w = aw + bw;
  }
};

// PaperDualPlane on lanes: w is the flag, 0 at infinity and 1 otherwise.
struct FlaggedLanes {
  static FC_LANES_INLINE void dual_point(double fx, double fy, double tau, Flag, double& x, double& y, double& w) {
    x = fx / tau; y = fy / tau; w = 1.0;
  }
  // The flagged orient() of predicates/orient.hpp: each rule's value, as
  // selections; sign 0 for three points at infinity.
  static FC_LANES_INLINE double orient(double ax, double ay, double aw, double bx, double by, double bw, double cx,
                                       double cy, double cw) {
    const Flag ai = aw == 0.0, bi = bw == 0.0, ci = cw == 0.0;
    const double xx = select(bi, bx, bx - ax), xy = select(bi, by, by - ay);
    const double yx = select(ci, cx, cx - ax), yy = select(ci, cy, cy - ay);
    const double ordinary = xx * yy - xy * yx;
    const double both = select(ci, 0.0, ax * by - ay * bx);
    const double zx = select(ci, cx, cx - bx), zy = select(ci, cy, cy - by);
    const double first = zx * ay - zy * ax;
    return select(ai ^ 1, ordinary, select(bi, both, first));
  }
  static FC_LANES_INLINE void interior_point(double ax, double ay, double aw, double bx, double by, double bw,
                                             double& x, double& y, double& w) {
    const Flag ray = Flag{aw == 0.0} | Flag{bw == 0.0};
    x = select(ray, ax + bx, (ax + bx) / 2.0);
    y = select(ray, ay + by, (ay + by) / 2.0);
    w = 1.0;
  }
};

// The generic hulls of four_point_hull.hpp by the pattern of the four
// orientations (bit k set when the k-th of t^p_1, t^p_2, t^q_1, t^q_2 is
// positive), made from generic_four_point_hull() itself, each as its cycle v[0..k)
// followed by v[0], v[1] (four edges; the fourth repeats the first when
// k = 3, which changes no conjunction or disjunction over the edges).
// Slot v of pattern c is nibble c of column[v]: the lanes look it up with a
// shift in their own registers rather than a gather from memory.
struct GenericHullTable {
  std::uint64_t column[5];
};
inline const GenericHullTable& generic_hull_table() {
  static const GenericHullTable table = [] {
    GenericHullTable t{};
    for (int code = 0; code < 16; ++code) {
      auto sg = [code](int bit) { return (code >> bit & 1) ? 1 : -1; };
      const DualHull h = detail::generic_four_point_hull(0, 1, 2, 3, sg(0), sg(1), sg(2), sg(3));
      for (int v = 0; v < 5; ++v)
        t.column[v] |= static_cast<std::uint64_t>(h.vertex[v % h.count]) << (4 * code);
    }
    return t;
  }();
  return table;
}

FC_LANES_INLINE double pick4(std::int64_t k, double a, double b, double c, double d) {
  return select(k == 0, a, select(k == 1, b, select(k == 2, c, d)));
}

// Lanes [begin, begin + n) of b, n <= kLaneBlock, into out[0..n). Static:
// the static filter (HomogeneousLanes only): the lane is first scaled to unit
// size as kernels/static_filter_grasp.hpp does, and signs within its bounds
// leave the batch.
template <class Lanes, bool Static>
FC_LANES_INLINE void ns_lane_block(const GraspBatch& b, std::size_t begin, std::size_t n, Verdict* out) {
  constexpr std::size_t B = kLaneBlock;
  const double torque_bound = Static ? StaticFilterDouble::kTorque : 0.0;
  const double orient_bound = Static ? StaticFilterDouble::kOrient : 0.0;

  // A: the cone grasp (kernels/cone_grasp.hpp), scaled for the filter, and
  // the four torques about contact 0.
  alignas(64) double px[3][B], py[3][B], e[3][4][B], tau[4][B];
  alignas(64) Flag unusable[B];
  for (int c = 0; c < 3; ++c) {
    const double *X = b.x[c] + begin, *Y = b.y[c] + begin;
    const double *NX = b.nx[c] + begin, *NY = b.ny[c] + begin, *MU = b.mu[c] + begin;
    for (std::size_t i = 0; i < n; ++i) {
      const double nx = NX[i], ny = NY[i], mu = MU[i];
      px[c][i] = X[i];
      py[c][i] = Y[i];
      e[c][0][i] = nx - mu * ny;
      e[c][1][i] = ny + mu * nx;
      e[c][2][i] = nx + mu * ny;
      e[c][3][i] = ny - mu * nx;
    }
  }
  for (std::size_t i = 0; i < n; ++i) unusable[i] = 0;
  if constexpr (Static) {
    for (std::size_t i = 0; i < n; ++i) {
      double positions = 0, finite = 0;
      for (int c = 0; c < 3; ++c) {
        positions = std::max({positions, std::fabs(px[c][i]), std::fabs(py[c][i])});
        finite += px[c][i] * 0.0 + py[c][i] * 0.0;
      }
      bool ok = true;
      const double sp = detail::unit_scale(positions, ok);
      for (int c = 0; c < 3; ++c) {
        finite += e[c][0][i] * 0.0 + e[c][1][i] * 0.0 + e[c][2][i] * 0.0 + e[c][3][i] * 0.0;
        const double sl = detail::unit_scale(std::max(std::fabs(e[c][0][i]), std::fabs(e[c][1][i])), ok);
        const double sr = detail::unit_scale(std::max(std::fabs(e[c][2][i]), std::fabs(e[c][3][i])), ok);
        px[c][i] *= sp;
        py[c][i] *= sp;
        e[c][0][i] *= sl;
        e[c][1][i] *= sl;
        e[c][2][i] *= sr;
        e[c][3][i] *= sr;
      }
      unusable[i] = !(ok && finite == 0.0);
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double d1x = px[1][i] - px[0][i], d1y = py[1][i] - py[0][i];
    const double d2x = px[2][i] - px[0][i], d2y = py[2][i] - py[0][i];
    tau[0][i] = d1x * e[1][1][i] - d1y * e[1][0][i];
    tau[1][i] = d1x * e[1][3][i] - d1y * e[1][2][i];
    tau[2][i] = d2x * e[2][1][i] - d2y * e[2][0][i];
    tau[3][i] = d2x * e[2][3][i] - d2y * e[2][2][i];
  }

  // B: steps 2-4. ns_dual_configuration() appends, in this order, the hull's
  // points at infinity (u and v for NsGrouping::TwoTwo, u for ThreeOne, -v
  // for OneThree) and then the dual points on the hull's side; the segment
  // gets -v (ThreeOne) or u (OneThree), then the other dual points. A dual
  // point's slot is its rank in that order.
  alignas(64) double hx[4][B], hy[4][B], hw[4][B], sx[2][B], sy[2][B], sw[2][B];
  alignas(64) Flag leaves[B], one_sided[B];
  for (std::size_t i = 0; i < n; ++i) {
    Flag pos[4], zero = 0, positive = 0;
    FC_LANES_UNROLL
    for (int k = 0; k < 4; ++k) {
      pos[k] = tau[k][i] > torque_bound;
      zero |= !(tau[k][i] > torque_bound) & !(tau[k][i] < -torque_bound);  // a point at infinity: not generic
      positive += pos[k];
    }
    leaves[i] = zero | unusable[i];
    one_sided[i] = (positive == 0) | (positive == 4);  // NsGrouping::OneSided
    const Flag two_two = positive == 2, hull_is_negative = positive == 1;
    const double fx[4] = {e[1][0][i], e[1][2][i], e[2][0][i], e[2][2][i]};
    const double fy[4] = {e[1][1][i], e[1][3][i], e[2][1][i], e[2][3][i]};
    const double ux = e[0][0][i], uy = e[0][1][i], vx = e[0][2][i], vy = e[0][3][i];
    // Slot 0 of the hull, and slot 1 for TwoTwo; slot 0 of the segment
    // unless TwoTwo.
    double x[4] = {select(hull_is_negative, -vx, ux), vx, 0, 0}, y[4] = {select(hull_is_negative, -vy, uy), vy, 0, 0};
    double w[4] = {0, 0, 0, 0};
    double qx[2] = {select(hull_is_negative, ux, -vx), 0}, qy[2] = {select(hull_is_negative, uy, -vy), 0};
    double qw[2] = {0, 0};
    // Ranks as doubles: small integers, exact; as integers the compiler
    // narrows them to truth values, which the vectoriser does not take.
    double hull_rank = select(two_two, 2.0, 1.0), segment_rank = select(two_two, 0.0, 1.0);
    FC_LANES_UNROLL
    for (int k = 0; k < 4; ++k) {
      double dx, dy, dw;
      Lanes::dual_point(fx[k], fy[k], tau[k][i], pos[k], dx, dy, dw);
      const Flag to_hull = pos[k] ^ hull_is_negative;
      FC_LANES_UNROLL
      for (int j = 1; j < 4; ++j) {
        const Flag here = to_hull & Flag{hull_rank == j};
        x[j] = select(here, dx, x[j]);
        y[j] = select(here, dy, y[j]);
        w[j] = select(here, dw, w[j]);
      }
      FC_LANES_UNROLL
      for (int j = 0; j < 2; ++j) {
        const Flag here = (to_hull ^ 1) & Flag{segment_rank == j};
        qx[j] = select(here, dx, qx[j]);
        qy[j] = select(here, dy, qy[j]);
        qw[j] = select(here, dw, qw[j]);
      }
      hull_rank += select(to_hull, 1.0, 0.0);
      segment_rank += select(to_hull, 0.0, 1.0);
    }
    FC_LANES_UNROLL
    for (int j = 0; j < 4; ++j) {
      hx[j][i] = x[j];
      hy[j][i] = y[j];
      hw[j][i] = w[j];
    }
    FC_LANES_UNROLL
    for (int j = 0; j < 2; ++j) {
      sx[j][i] = qx[j];
      sy[j][i] = qy[j];
      sw[j][i] = qw[j];
    }
  }

  // C: four_point_hull's t^p_1, t^p_2, t^q_1, t^q_2 as the pattern of the
  // generic hull table, and each hull point's side of the segment's line.
  alignas(64) double side[4][B];
  alignas(64) std::int64_t pattern[B];
  constexpr int tri[4][3] = {{0, 1, 2}, {0, 1, 3}, {2, 3, 0}, {2, 3, 1}};
  for (std::size_t i = 0; i < n; ++i) {
    std::int64_t code = 0;
    Flag zero = 0;
    FC_LANES_UNROLL
    for (int k = 0; k < 4; ++k) {
      const int a = tri[k][0], bb = tri[k][1], c = tri[k][2];
      const double t = Lanes::orient(hx[a][i], hy[a][i], hw[a][i], hx[bb][i], hy[bb][i], hw[bb][i], hx[c][i],
                                     hy[c][i], hw[c][i]);
      code |= (t > orient_bound ? std::int64_t{4} : std::int64_t{0}) << k;  // times 4: a nibble's shift
      zero |= !(t > orient_bound) & !(t < -orient_bound);  // a collinear triple: the degenerate hull
      side[k][i] = Lanes::orient(sx[0][i], sy[0][i], sw[0][i], sx[1][i], sy[1][i], sw[1][i], hx[k][i], hy[k][i],
                                 hw[k][i]);
    }
    pattern[i] = code;
    leaves[i] |= (one_sided[i] ^ 1) & zero;
  }

  // D: the hull's cycle of vertices, as indices of the hull points.
  const GenericHullTable& table = generic_hull_table();
  std::uint64_t column[5];
  for (int v = 0; v < 5; ++v) column[v] = table.column[v];

  // E: segment_meets_hull() without a zero sign: the line of s misses the
  // hull when no two vertices lie on opposite sides of it; else case 1 (the
  // interior point inside every edge) or case 2 (s crosses an edge's line
  // inside the edge). Case 3 needs a vertex on the line: such a lane leaves.
  alignas(64) Flag result[B];
  for (std::size_t i = 0; i < n; ++i) {
    double ax[5], ay[5], aw[5], ts[5];
    Flag left = 0, right = 0, zero = 0;
    FC_LANES_UNROLL
    for (int v = 0; v < 5; ++v) {
      const std::int64_t p = static_cast<std::int64_t>(column[v] >> pattern[i] & 3);
      ax[v] = pick4(p, hx[0][i], hx[1][i], hx[2][i], hx[3][i]);
      ay[v] = pick4(p, hy[0][i], hy[1][i], hy[2][i], hy[3][i]);
      aw[v] = pick4(p, hw[0][i], hw[1][i], hw[2][i], hw[3][i]);
      ts[v] = pick4(p, side[0][i], side[1][i], side[2][i], side[3][i]);
      left |= ts[v] > orient_bound;
      right |= ts[v] < -orient_bound;
      zero |= !(ts[v] > orient_bound) & !(ts[v] < -orient_bound);  // a vertex on the segment's line
    }
    const Flag line_misses = (left & right) ^ 1;
    double mx, my, mw;
    Lanes::interior_point(sx[0][i], sy[0][i], sw[0][i], sx[1][i], sy[1][i], sw[1][i], mx, my, mw);
    Flag inside = 1, crosses = 0, edge_zero = 0;
    FC_LANES_UNROLL
    for (int v = 0; v < 4; ++v) {
      const double inner = Lanes::orient(ax[v], ay[v], aw[v], ax[v + 1], ay[v + 1], aw[v + 1], mx, my, mw);
      const double end1 = Lanes::orient(ax[v], ay[v], aw[v], ax[v + 1], ay[v + 1], aw[v + 1], sx[0][i], sy[0][i],
                                        sw[0][i]);
      const double end2 = Lanes::orient(ax[v], ay[v], aw[v], ax[v + 1], ay[v + 1], aw[v + 1], sx[1][i], sy[1][i],
                                        sw[1][i]);
      inside &= inner > orient_bound;
      const Flag split = (Flag{end1 > orient_bound} & Flag{end2 < -orient_bound}) |
                         (Flag{end1 < -orient_bound} & Flag{end2 > orient_bound});
      const Flag edge_crossed = Flag{ts[v] > orient_bound} ^ Flag{ts[v + 1] > orient_bound};
      crosses |= split & edge_crossed;
      edge_zero |= (!(inner > orient_bound) & !(inner < -orient_bound)) |
                   (!(end1 > orient_bound) & !(end1 < -orient_bound)) |
                   (!(end2 > orient_bound) & !(end2 < -orient_bound));
    }
    const Flag generic = one_sided[i] | ((zero | ((line_misses ^ 1) & edge_zero)) ^ 1);
    const Flag force_closure = (one_sided[i] ^ 1) & (line_misses ^ 1) & (inside | crosses);
    const Flag fallback = leaves[i] | (generic ^ 1);
    result[i] = fallback * static_cast<Flag>(kFallback) + (fallback ^ 1) * force_closure;
  }
  for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<Verdict>(result[i]);
}

}  // namespace fc::batch
