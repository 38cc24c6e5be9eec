// Seeded random exact spatial grasps for the 3D reduction tests and the
// timing: contacts near a sphere with roughly inward cones, circular or
// polyhedral, so that both verdicts and every crossing kind occur.
#pragma once

#include <gmpxx.h>

#include <random>
#include <vector>

#include "corpus/3d/grasp3.hpp"

namespace fc::test3 {

inline long uniform(std::mt19937_64& rng, long lo, long hi) {
  return lo + static_cast<long>(rng() % static_cast<unsigned long>(hi - lo + 1));
}

// A rational point on the sphere of radius r about 0: the inverse
// stereographic image of (s, t), s, t rationals with denominators <= 64.
inline Vec3Q sphere_point(std::mt19937_64& rng, const mpq_class& r) {
  mpq_class s(uniform(rng, -128, 128), uniform(rng, 1, 64)), t(uniform(rng, -128, 128), uniform(rng, 1, 64));
  s.canonicalize();
  t.canonicalize();
  const mpq_class d = s * s + t * t + 1;
  return {r * 2 * s / d, r * 2 * t / d, r * (s * s + t * t - 1) / d};
}

inline Vec3Q integer_vector(std::mt19937_64& rng, long bound) {
  return {mpq_class(uniform(rng, -bound, bound)), mpq_class(uniform(rng, -bound, bound)),
          mpq_class(uniform(rng, -bound, bound))};
}

inline mpq_class dot(const Vec3Q& a, const Vec3Q& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// A rational point near the circle of radius 100 in z = 0: (x, y) on the
// circle, z in [-20, 20], so that contact planes pass near the centre and
// inward cones often cross them.
inline Vec3Q near_equator_point(std::mt19937_64& rng) {
  mpq_class t(uniform(rng, -256, 256), uniform(rng, 1, 64));
  t.canonicalize();
  const mpq_class d = 1 + t * t;
  return {100 * (1 - t * t) / d, 100 * 2 * t / d, mpq_class(uniform(rng, -20, 20))};
}

// A contact near the equator with its cone around -p tilted by a random
// vector: circular with mu in [1/4, 2], or K = 2..6 edges -p + d_j with
// (-p + d_j).(-p) > 0 (a pointed cone).
inline Contact3 random_contact(std::mt19937_64& rng, bool circular) {
  const Vec3Q p = near_equator_point(rng);
  const Vec3Q tilt = integer_vector(rng, 20);
  const Vec3Q n = {tilt[0] - p[0], tilt[1] - p[1], tilt[2] - p[2]};
  if (circular) return Contact3::circular(p, n, mpq_class(uniform(rng, 2, 16), 8));
  std::vector<Vec3Q> edges;
  const long k = uniform(rng, 2, 6);
  while (static_cast<long>(edges.size()) < k) {
    const Vec3Q d = integer_vector(rng, 90);
    Vec3Q e = {n[0] + d[0], n[1] + d[1], n[2] + d[2]};
    if (dot(e, n) > 0) edges.push_back(e);
  }
  return Contact3::polyhedral(p, edges);
}

// mode 0: all circular; 1: all polyhedral; 2: mixed.
inline Grasp3 random_grasp3(std::mt19937_64& rng, int mode) {
  Grasp3 g;
  for (auto& c : g.contacts) c = random_contact(rng, mode == 0 || (mode == 2 && rng() % 2 == 0));
  return g;
}

}  // namespace fc::test3
