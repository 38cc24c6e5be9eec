// Builders for the 3D reference tests (hull-exact, lp, qhull): exact
// contacts from rational text, and seeded random generic grasps with the
// "near the boundary" test the differential tests use to excuse a
// disagreement.
#pragma once

#include <gmpxx.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "corpus/3d/grasp3.hpp"
#include "kernels/3d/hull_exact3d.hpp"

namespace fc::test3 {

inline mpq_class q(const char* text) {
  mpq_class r(text);
  r.canonicalize();
  return r;
}
inline Vec3Q v(const char* x, const char* y, const char* z) { return {q(x), q(y), q(z)}; }

inline Contact3 circular(Vec3Q p, Vec3Q n, const char* mu) { return Contact3::circular(std::move(p), std::move(n), q(mu)); }
inline Contact3 polyhedral(Vec3Q p, std::vector<Vec3Q> edges) {
  return Contact3::polyhedral(std::move(p), std::move(edges));
}
inline Grasp3 grasp3(Contact3 a, Contact3 b, Contact3 c) {
  Grasp3 g;
  g.contacts = {std::move(a), std::move(b), std::move(c)};
  return g;
}

// A dyadic rational with 2^-12 resolution near the double x.
inline mpq_class dyadic(double x) {
  mpq_class r(std::nearbyint(std::ldexp(x, 12)));
  mpq_div_2exp(r.get_mpq_t(), r.get_mpq_t(), 12);
  return r;
}

// A generic grasp: contact points uniform in [-1, 1]^3, each normal pointing
// from its contact towards the centroid of the three (a point of the contact
// plane) plus noise of up to 0.6 times that distance in each coordinate, so
// that most cones cross the contact plane and a fair share of the grasps is
// force closure; mu in [0.2, 1.2].
// Polyhedral cones have `edges` edges spread around the normal at the same
// friction (a pyramid inscribed in that circular cone, rounded).
inline Grasp3 random_grasp3(std::mt19937_64& rng, bool polyhedral_cones, int edges = 4) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), m(0.2, 1.2), phase(0.0, 6.283185307179586);
  Grasp3 g;
  double p3[3][3], centroid[3] = {0, 0, 0};
  for (auto& p : p3)
    for (int i = 0; i < 3; ++i) {
      p[i] = u(rng);
      centroid[i] += p[i] / 3;
    }
  for (int ci = 0; ci < 3; ++ci) {
    Contact3& c = g.contacts[static_cast<std::size_t>(ci)];
    const double* p = p3[ci];
    double n[3];
    double reach = 0;
    for (int i = 0; i < 3; ++i) reach += (centroid[i] - p[i]) * (centroid[i] - p[i]);
    reach = std::sqrt(reach);
    for (int i = 0; i < 3; ++i) n[i] = centroid[i] - p[i] + 0.6 * reach * u(rng);
    const double mu = m(rng);
    const Vec3Q pq = {dyadic(p[0]), dyadic(p[1]), dyadic(p[2])};
    if (!polyhedral_cones) {
      Vec3Q nq = {dyadic(n[0]), dyadic(n[1]), dyadic(n[2])};
      if (sgn(nq[0]) == 0 && sgn(nq[1]) == 0 && sgn(nq[2]) == 0) nq[2] = 1;
      c = Contact3::circular(pq, nq, dyadic(mu));
      continue;
    }
    // An orthonormal frame (a, b) about the normal, in double; rounded edges.
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) + 1e-9;
    double ax[3] = {n[0] / len, n[1] / len, n[2] / len};
    double a[3] = {ax[1], -ax[0], 0.0};
    if (std::fabs(ax[2]) > 0.9) a[0] = 0, a[1] = ax[2], a[2] = -ax[1];
    const double al = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    for (double& x : a) x /= al;
    const double b[3] = {ax[1] * a[2] - ax[2] * a[1], ax[2] * a[0] - ax[0] * a[2], ax[0] * a[1] - ax[1] * a[0]};
    const double t0 = phase(rng);
    std::vector<Vec3Q> e;
    for (int k = 0; k < edges; ++k) {
      const double t = t0 + 6.283185307179586 * k / edges;
      e.push_back({dyadic(ax[0] + mu * (std::cos(t) * a[0] + std::sin(t) * b[0])),
                   dyadic(ax[1] + mu * (std::cos(t) * a[1] + std::sin(t) * b[1])),
                   dyadic(ax[2] + mu * (std::cos(t) * a[2] + std::sin(t) * b[2]))});
    }
    c = Contact3::polyhedral(pq, std::move(e));
  }
  return g;
}

// Every cone of g narrowed (s < 1) or widened (s > 1): a circular cone's mu
// times s; a polyhedral cone's edges e -> a + s (e - a), a the mean edge.
// Monotone in s: for s < 1 each new edge is a convex combination of e and a
// (inside the old cone); for s > 1 each old edge e = e'/s + (1 - 1/s) a is one
// of the new edge e' and a (a is also the new edges' mean).
inline Grasp3 scaled_cones(const Grasp3& g, const mpq_class& s) {
  Grasp3 h = g;
  for (Contact3& c : h.contacts) {
    if (c.form == Contact3::Form::Circular) {
      c.mu *= s;
      continue;
    }
    Vec3Q a = {0, 0, 0};
    for (const Vec3Q& e : c.edges)
      for (int i = 0; i < 3; ++i) a[i] += e[i];
    for (mpq_class& x : a) x /= static_cast<long>(c.edges.size());
    for (Vec3Q& e : c.edges)
      for (int i = 0; i < 3; ++i) e[i] = a[i] + s * (e[i] - a[i]);
  }
  return h;
}

// Whether g's exact verdict changes when its cones are narrowed to (1 - eps)
// and widened to (1 + eps) (then a double peer may disagree with it without
// being wrong by more than eps in the cones' width); `lo`, `hi` scale the
// two ends further (a linearization's own band: see the lp and qhull tests).
inline bool near_boundary(const Grasp3& g, const mpq_class& lo, const mpq_class& hi) {
  return hull_exact3d(scaled_cones(g, lo)) != hull_exact3d(scaled_cones(g, hi));
}

// The hand-built grasps of the 3D tests, each with its derivation.

// Three contacts on the unit circle of the plane z = 0 (the equator of the
// unit sphere): p1 = (1, 0, 0), p2 = (-3/5, 4/5, 0), p3 = (-3/5, -4/5, 0), at
// angles 0, ~126.9, ~233.1 degrees, every gap below 180 degrees, so the
// origin is strictly inside their triangle: a1 p1 + a2 p2 + a3 p3 = 0 with
// a1 = 6, a2 = a3 = 5 (6 - 3 - 3 = 0, 4 - 4 = 0). Inward normals n_i = -p_i
// (unit), tangents tau_i = (-p_iy, p_ix, 0) (unit, in the plane), z = (0,0,1).
//
// Claim: with the four edges n_i + s tau_i, n_i - s tau_i, n_i + s z,
// n_i - s z at each contact (any s > 0), the grasp is force closure.
// Torques about the origin: p_i x n_i = 0, p_i x tau_i = z, so the wrenches
// are (n_i + s tau_i; s z), (n_i - s tau_i; -s z), (n_i + s z; s p_i x z),
// (n_i - s z; -s p_i x z). (b) With weight a_i on all four edges of contact
// i the sum is 4 sum a_i (n_i; 0) = 0: a strictly positive zero combination.
// (a) Half-sums and half-differences give (n_i; 0), (tau_i; z), and
// (z; p_i x z) = (0, 0, 1; y_i, -x_i, 0). (n_1; 0), (n_2; 0), (tau_1; z) span
// the planar part (fx, fy, tau_z) (n_1, n_2 independent, tau_1's torque
// nonzero); the three (1; y_i, -x_i) in (fz, tau_x, tau_y) are independent
// because the p_i are not collinear. Rank 6, so force closure by the
// theorem of kernels/3d/positive_span6.hpp.
//
// For s <= mu every such edge is in the circular cone of friction mu
// (|t| = s <= mu |n_i| with t orthogonal to n_i), so the circular grasp is
// force closure for EVERY mu > 0: concurrent normals through a point inside
// the contact triangle, friction supplying both signs of every torque.
inline Grasp3 equator_grasp(const char* mu) {
  return grasp3(circular(v("1", "0", "0"), v("-1", "0", "0"), mu),
                circular(v("-3/5", "4/5", "0"), v("3/5", "-4/5", "0"), mu),
                circular(v("-3/5", "-4/5", "0"), v("3/5", "4/5", "0"), mu));
}

// The four edges n +- s tau, n +- s z of the equator contact at p = (x, y, 0).
inline std::vector<Vec3Q> equator_edges(const mpq_class& x, const mpq_class& y, const mpq_class& s) {
  const Vec3Q n = {-x, -y, 0}, tau = {-y, x, 0};
  return {{n[0] + s * tau[0], n[1] + s * tau[1], 0},
          {n[0] - s * tau[0], n[1] - s * tau[1], 0},
          {n[0], n[1], s},
          {n[0], n[1], -s}};
}

inline Grasp3 equator_polyhedral(const mpq_class& s) {
  return grasp3(polyhedral(v("1", "0", "0"), equator_edges(1, 0, s)),
                polyhedral(v("-3/5", "4/5", "0"), equator_edges(q("-3/5"), q("4/5"), s)),
                polyhedral(v("-3/5", "-4/5", "0"), equator_edges(q("-3/5"), q("-4/5"), s)));
}

// The circle of radius 4/5 at height 3/5 on the unit sphere (latitude phi,
// tan phi = 3/4): p1 = (4/5, 0, 3/5), p2 = (-12/25, 16/25, 3/5),
// p3 = (-12/25, -16/25, 3/5) (4/5 times the equator points, lifted), inward
// normals n_i = -p_i. The contact plane is z = 3/5, m = z. n_i . m = -3/5,
// |n_i x m| = 4/5 (|n_i| = 1): every force of cone i has f . m <= 0 iff
// 3/5 >= mu 4/5, i.e. mu <= 3/4. So mu < 3/4: the cones miss the plane,
// mu = 3/4: they are tangent to it; both NOT force closure by the one-sided
// argument (kernels/3d/hull_exact3d.cpp). mu = 1: force closure: cone i
// contains the horizontal inward direction -u_i (u_i the unit vector of p_i's
// horizontal part; angle 36.87 < 45 degrees to n_i) and the four edges
// -u_i +- s tau_i, -u_i +- s z for s = 1/10 (checked: with f = -u + s tau,
// f . n = 4/5 and |f x n|^2 = 9/25 + s^2 <= 16/25 for s^2 <= 7/25; with
// f = -u +- s z, the condition is 7 s^2 +- 48 s - 7 <= 0, true for s <= 1/7).
// Those edges, about the circle's centre (0, 0, 3/5) (moving the torque
// origin keeps force closure), form the equator grasp above scaled by 4/5:
// force closure.
inline Grasp3 latitude_grasp(const char* mu) {
  return grasp3(circular(v("4/5", "0", "3/5"), v("-4/5", "0", "-3/5"), mu),
                circular(v("-12/25", "16/25", "3/5"), v("12/25", "-16/25", "-3/5"), mu),
                circular(v("-12/25", "-16/25", "3/5"), v("12/25", "16/25", "-3/5"), mu));
}

// Two square pyramids (friction 1) squeezing along the x axis, at (1, 0, 0)
// and (-1, 0, 0), and a third contact at (0, 1, 0) pressing along -y with
// the edges given. Torques about the origin: contact 1 (0, -f_z, f_y),
// contact 2 (0, f_z, -f_y), contact 3 (f_z, 0, -f_x). The squeeze can make
// no torque about the x axis (the line through its two contacts); only the
// third contact can, through f_z.
inline Grasp3 squeeze_grasp(std::vector<Vec3Q> third) {
  return grasp3(polyhedral(v("1", "0", "0"),
                           {v("-1", "1", "0"), v("-1", "-1", "0"), v("-1", "0", "1"), v("-1", "0", "-1")}),
                polyhedral(v("-1", "0", "0"),
                           {v("1", "1", "0"), v("1", "-1", "0"), v("1", "0", "1"), v("1", "0", "-1")}),
                polyhedral(v("0", "1", "0"), std::move(third)));
}

}  // namespace fc::test3
