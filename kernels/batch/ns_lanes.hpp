// The NS test (kernels/ns/ns.hpp, origin contact 0) on a block of lanes of a
// GraspBatch, restructured so that the arithmetic runs in loops over lanes
// the compiler vectorises and only the decisions are per lane:
//
//   A  edges, (for the static filter) the scaling to unit size, torques;
//   B  per lane: torque signs, the grouping of NS step 4, the four hull
//      points and the segment, written compacted for the lanes that go on;
//   C  the four orientations of the hull test and the side of each hull
//      point w.r.t. the segment's line;
//   D  per lane: the hull (the paper's generic cases, four_point_hull.hpp)
//      and the early "the line misses the hull" exit, then the polygon's
//      edges written compacted;
//   E  the orientations of Algorithm 2's cases 1-3 on every edge;
//   F  per lane: the cases, as segment_meets_hull.hpp takes them.
//
// Every value is the same floating-point expression, in the same order, as
// the one-grasp build on the lane's doubles computes (the layers build with
// -ffp-contract=off, so no clone fuses a product into an FMA): the values,
// and so the verdicts, are bit for bit the one-grasp ones. A lane leaves the
// batch (kFallback) wherever the one-grasp build would leave the
// generic path or the static filter would throw: a sign the batch takes is
// zero, or within the static bound. The caller runs those lanes one grasp at
// a time, which then decides them as the one-grasp path always does.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "kernels/batch/grasp_batch.hpp"
#include "kernels/evaluate.hpp"
#include "kernels/ns/four_point_hull.hpp"
#include "kernels/static_filter_grasp.hpp"
#include "predicates/static_filter_double.hpp"

#if defined(__GNUC__)
#define FC_LANES_INLINE inline __attribute__((always_inline))
#else
#define FC_LANES_INLINE inline
#endif

namespace fc::batch {

// A lane's result is its verdict, or kFallback: the double and filtered
// policies never answer Undecided, so it can mark the lanes handed on.
constexpr Verdict kFallback = Verdict::Undecided;

// Lanes per block: the block's work arrays stay in the first-level cache.
constexpr std::size_t kLaneBlock = 64;

// HomogeneousDualPlane on lanes: a point is (x, y, w).
struct HomogeneousLanes {
  static FC_LANES_INLINE void dual_point(double fx, double fy, double tau, int s, double& x, double& y, double& w) {
    if (s < 0) {
      x = -fx; y = -fy; w = -tau;
    } else {
      x = fx; y = fy; w = tau;
    }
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
  static FC_LANES_INLINE void dual_point(double fx, double fy, double tau, int, double& x, double& y, double& w) {
    x = fx / tau; y = fy / tau; w = 1.0;
  }
  // The flagged orient() of predicates/orient.hpp: each rule's value, as
  // selections; sign 0 for three points at infinity.
  static FC_LANES_INLINE double orient(double ax, double ay, double aw, double bx, double by, double bw, double cx,
                                       double cy, double cw) {
    const bool ai = aw == 0.0, bi = bw == 0.0, ci = cw == 0.0;
    const double xx = bi ? bx : bx - ax, xy = bi ? by : by - ay;
    const double yx = ci ? cx : cx - ax, yy = ci ? cy : cy - ay;
    const double ordinary = xx * yy - xy * yx;
    const double both = ci ? 0.0 : ax * by - ay * bx;
    const double zx = ci ? cx : cx - bx, zy = ci ? cy : cy - by;
    const double first = zx * ay - zy * ax;
    return !ai ? ordinary : bi ? both : first;
  }
  static FC_LANES_INLINE void interior_point(double ax, double ay, double aw, double bx, double by, double bw,
                                             double& x, double& y, double& w) {
    const bool ray = aw == 0.0 || bw == 0.0;
    x = ray ? ax + bx : (ax + bx) / 2.0;
    y = ray ? ay + by : (ay + by) / 2.0;
    w = 1.0;
  }
};

// The sign the batch takes: +-1 beyond the bound, 0 (the lane leaves) within.
FC_LANES_INLINE int lane_sign(double v, double bound) { return (v > bound) - (v < -bound); }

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
  alignas(64) unsigned char usable[B];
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
      usable[i] = ok && finite == 0.0;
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

  // B: steps 2-4 per lane; the lanes that reach step 5 are compacted.
  alignas(64) double hx[4][B], hy[4][B], hw[4][B], sx[2][B], sy[2][B], sw[2][B];
  std::uint16_t lane_of[B];
  std::size_t m = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (Static && !usable[i]) {
      out[i] = kFallback;
      continue;
    }
    int s[4], positive = 0, zero = 0;
    for (int k = 0; k < 4; ++k) {
      s[k] = lane_sign(tau[k][i], torque_bound);
      positive += s[k] > 0;
      zero += s[k] == 0;
    }
    if (zero) {
      out[i] = kFallback;  // a zero torque: a point at infinity the generic path does not take
      continue;
    }
    if (positive == 0 || positive == 4) {
      out[i] = Verdict::NotForceClosure;  // NS step 2: one-sided
      continue;
    }
    const double fx[4] = {e[1][0][i], e[1][2][i], e[2][0][i], e[2][2][i]};
    const double fy[4] = {e[1][1][i], e[1][3][i], e[2][1][i], e[2][3][i]};
    int nh = 0, ns = 0;
    auto to_hull = [&](double x, double y, double w) {
      hx[nh][m] = x; hy[nh][m] = y; hw[nh][m] = w; ++nh;
    };
    auto to_segment = [&](double x, double y, double w) {
      sx[ns][m] = x; sy[ns][m] = y; sw[ns][m] = w; ++ns;
    };
    const double ulx = e[0][0][i], uly = e[0][1][i], vrx = e[0][2][i], vry = e[0][3][i];
    if (positive == 2) {  // NsGrouping::TwoTwo
      to_hull(ulx, uly, 0.0);
      to_hull(vrx, vry, 0.0);
      for (int k = 0; k < 4; ++k) {
        double x, y, w;
        Lanes::dual_point(fx[k], fy[k], tau[k][i], s[k], x, y, w);
        if (s[k] > 0) to_hull(x, y, w); else to_segment(x, y, w);
      }
    } else {  // NsGrouping::ThreeOne, NsGrouping::OneThree
      const bool hull_is_negative = positive == 1;
      if (hull_is_negative) {
        to_hull(-vrx, -vry, 0.0);
        to_segment(ulx, uly, 0.0);
      } else {
        to_hull(ulx, uly, 0.0);
        to_segment(-vrx, -vry, 0.0);
      }
      for (int k = 0; k < 4; ++k) {
        double x, y, w;
        Lanes::dual_point(fx[k], fy[k], tau[k][i], s[k], x, y, w);
        if ((s[k] < 0) == hull_is_negative) to_hull(x, y, w); else to_segment(x, y, w);
      }
    }
    lane_of[m++] = static_cast<std::uint16_t>(i);
  }

  // C: four_point_hull's t^p_1, t^p_2, t^q_1, t^q_2, and each hull point's
  // side of the segment's line (Algorithm 2's t^s).
  alignas(64) double t[4][B], side[4][B];
  constexpr int tri[4][3] = {{0, 1, 2}, {0, 1, 3}, {2, 3, 0}, {2, 3, 1}};
  for (int k = 0; k < 4; ++k) {
    const int a = tri[k][0], bb = tri[k][1], c = tri[k][2];
    for (std::size_t j = 0; j < m; ++j)
      t[k][j] = Lanes::orient(hx[a][j], hy[a][j], hw[a][j], hx[bb][j], hy[bb][j], hw[bb][j], hx[c][j], hy[c][j],
                              hw[c][j]);
  }
  for (int k = 0; k < 4; ++k)
    for (std::size_t j = 0; j < m; ++j)
      side[k][j] = Lanes::orient(sx[0][j], sy[0][j], sw[0][j], sx[1][j], sy[1][j], sw[1][j], hx[k][j], hy[k][j],
                                 hw[k][j]);

  // D: the hull, the early exit, and the polygon's cycle of vertices
  // (v[0..k), then v[0], v[1] again: four edges, the fourth a repeat when
  // k = 3), compacted.
  alignas(64) double vx[5][B], vy[5][B], vw[5][B], qx[2][B], qy[2][B], qw[2][B];
  std::uint16_t lane2[B];
  std::uint8_t count2[B];
  std::int8_t vside[4][B];
  std::size_t m2 = 0;
  for (std::size_t j = 0; j < m; ++j) {
    const std::size_t i = lane_of[j];
    int tv[4];
    bool zero = false;
    for (int k = 0; k < 4; ++k) {
      tv[k] = lane_sign(t[k][j], orient_bound);
      zero |= tv[k] == 0;
    }
    if (zero) {
      out[i] = kFallback;  // a collinear triple: the degenerate hull
      continue;
    }
    const DualHull h = detail::generic_four_point_hull(0, 1, 2, 3, tv[0], tv[1], tv[2], tv[3]);
    const int k = h.count;
    int left = 0, right = 0;
    for (int v = 0; v < k; ++v) {
      const int sv = lane_sign(side[h.vertex[v]][j], orient_bound);
      zero |= sv == 0;
      left += sv > 0;
      right += sv < 0;
      vside[v][m2] = static_cast<std::int8_t>(sv);
    }
    if (zero) {
      out[i] = kFallback;  // a vertex on the segment's line
      continue;
    }
    if (left == 0 || right == 0) {
      out[i] = Verdict::NotForceClosure;  // the line of s misses the hull
      continue;
    }
    for (int v = 0; v < 5; ++v) {
      const int p = h.vertex[v % k];
      vx[v][m2] = hx[p][j];
      vy[v][m2] = hy[p][j];
      vw[v][m2] = hw[p][j];
    }
    for (int q = 0; q < 2; ++q) {
      qx[q][m2] = sx[q][j];
      qy[q][m2] = sy[q][j];
      qw[q][m2] = sw[q][j];
    }
    count2[m2] = static_cast<std::uint8_t>(k);
    lane2[m2++] = static_cast<std::uint16_t>(i);
  }

  // E: per edge, the interior point's side (case 1) and the segment ends'.
  alignas(64) double inner[4][B], end1[4][B], end2[4][B];
  for (int v = 0; v < 4; ++v)
    for (std::size_t j = 0; j < m2; ++j) {
      double mx, my, mw;
      Lanes::interior_point(qx[0][j], qy[0][j], qw[0][j], qx[1][j], qy[1][j], qw[1][j], mx, my, mw);
      const double ax = vx[v][j], ay = vy[v][j], aw = vw[v][j];
      const double bx = vx[v + 1][j], by = vy[v + 1][j], bw = vw[v + 1][j];
      inner[v][j] = Lanes::orient(ax, ay, aw, bx, by, bw, mx, my, mw);
      end1[v][j] = Lanes::orient(ax, ay, aw, bx, by, bw, qx[0][j], qy[0][j], qw[0][j]);
      end2[v][j] = Lanes::orient(ax, ay, aw, bx, by, bw, qx[1][j], qy[1][j], qw[1][j]);
    }

  // F: Algorithm 2's cases, in segment_meets_hull's order of signs.
  for (std::size_t j = 0; j < m2; ++j) {
    const std::size_t i = lane2[j];
    const int k = count2[j];
    Verdict r = Verdict::NotForceClosure;
    bool decided = false;
    bool inside = true;  // case 1
    for (int v = 0; v < k && inside; ++v) {
      const int o = lane_sign(inner[v][j], orient_bound);
      if (o == 0) {
        r = kFallback;
        decided = true;
        break;
      }
      inside = o > 0;
    }
    if (!decided && inside) {
      r = Verdict::ForceClosure;
      decided = true;
    }
    for (int v = 0; v < k && !decided; ++v) {
      const int o1 = lane_sign(end1[v][j], orient_bound), o2 = lane_sign(end2[v][j], orient_bound);
      if (o1 == 0 || o2 == 0) {
        r = kFallback;
        break;
      }
      if (o1 * o2 >= 0) continue;
      // Case 2 (no side is zero here, so case 3 never applies).
      if (vside[v][j] * vside[(v + 1) % k][j] < 0) {
        r = Verdict::ForceClosure;
        break;
      }
    }
    out[i] = r;
  }
}

}  // namespace fc::batch
