// The one view of the 3D figures: an orthographic projection from a fixed
// direction (azimuth 35 degrees, elevation 25), screen x to the right,
// screen y up, and the depth towards the viewer; and the shading of a face
// by a light from the upper left of the viewer.
#pragma once

#include <array>
#include <cmath>

#include "corpus/3d/grasp3.hpp"

namespace fc::figure {

using Vec3 = std::array<double, 3>;

inline Vec3 to_vec(const Vec3Q& v) { return {v[0].get_d(), v[1].get_d(), v[2].get_d()}; }
inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 scale(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline Vec3 unit(const Vec3& a) {
  const double l = norm(a);
  return l > 0 ? scale(a, 1 / l) : a;
}

struct Projection {
  Vec3 right, up, towards;  // orthonormal, right-handed
  Projection() {
    const double az = 35 * M_PI / 180, el = 25 * M_PI / 180;
    towards = {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
    right = unit(cross({0, 0, 1}, towards));
    up = cross(towards, right);
  }
  double x(const Vec3& p) const { return dot(p, right); }
  double y(const Vec3& p) const { return dot(p, up); }
  double depth(const Vec3& p) const { return dot(p, towards); }
  // Grey level of a face with outward normal n, in [0, 1].
  double shade(const Vec3& n) const {
    const Vec3 light = unit(add(add(towards, scale(up, 0.6)), scale(right, -0.4)));
    return 0.25 + 0.75 * std::fmax(0.0, dot(unit(n), light));
  }
};

}  // namespace fc::figure
