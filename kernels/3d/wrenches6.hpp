// The primitive wrenches (f, p x f) in R^6 of a spatial three-contact grasp, in
// double, for the 6D peers (gjk, zc, zw, qhull, lp): they see every cone as a
// finite set of edges. A polyhedral cone gives its edges as stated; a circular
// cone is linearized, as the paper's peers had it, by the inscribed pyramid of
// `facets` edges on its boundary (default 16): the peers' answers are those of
// that pyramid, which is a subset of the cone, so the study can tell a
// linearization error from an arithmetic one. Torques are about the origin.
#pragma once

#include <Eigen/Dense>

#include <cmath>
#include <vector>

#include "corpus/3d/grasp3.hpp"
#include "predicates/number_types.hpp"

namespace fc {

using Vec3d = Eigen::Vector3d;
using Wrench6d = Eigen::Matrix<double, 6, 1>;

inline constexpr int kDefaultPyramidFacets = 16;

inline Vec3d to_vec3d(const Vec3Q& v) {
  return {nearest_double(v[0]), nearest_double(v[1]), nearest_double(v[2])};
}

// The `facets` edge directions of the pyramid inscribed in the circular cone
// of axis n and friction mu: n/|n| + mu (cos t_k a + sin t_k b), t_k = 2 pi k /
// facets, with (a, b) an orthonormal pair perpendicular to n. The first edge's
// direction a is fixed by n alone (the axis least aligned with n, crossed with
// n), so the same contact gives the same pyramid in every run.
inline std::vector<Vec3d> inscribed_pyramid_edges(const Vec3d& n, double mu, int facets) {
  const Vec3d axis = n.normalized();
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (std::fabs(axis[i]) < std::fabs(axis[k])) k = i;
  const Vec3d a = axis.cross(Vec3d::Unit(k)).normalized();
  const Vec3d b = axis.cross(a);
  std::vector<Vec3d> edges;
  edges.reserve(facets);
  const double two_pi = 2 * std::acos(-1.0);
  for (int j = 0; j < facets; ++j) {
    const double t = two_pi * j / facets;
    edges.push_back(axis + mu * (std::cos(t) * a + std::sin(t) * b));
  }
  return edges;
}

inline Wrench6d wrench6(const Vec3d& p, const Vec3d& f) {
  Wrench6d w;
  w.head<3>() = f;
  w.tail<3>() = p.cross(f);
  return w;
}

// Every primitive wrench of the grasp, contact by contact, in edge order.
inline std::vector<Wrench6d> primitive_wrenches6(const Grasp3& g, int facets = kDefaultPyramidFacets) {
  std::vector<Wrench6d> w;
  for (const Contact3& c : g.contacts) {
    const Vec3d p = to_vec3d(c.p);
    if (c.form == Contact3::Form::Polyhedral) {
      for (const Vec3Q& e : c.edges) w.push_back(wrench6(p, to_vec3d(e)));
    } else {
      for (const Vec3d& e : inscribed_pyramid_edges(to_vec3d(c.n), nearest_double(c.mu), facets))
        w.push_back(wrench6(p, e));
    }
  }
  return w;
}

}  // namespace fc
