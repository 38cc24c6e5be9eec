#include "kernels/3d/qhull6.hpp"

#include <algorithm>
#include <cmath>

namespace fc {

QhullResult qhull6_force_closure(const std::vector<Wrench6d>& w, const char* options) {
  double largest = 0;
  for (const Wrench6d& x : w) {
    if (!x.allFinite()) return {false, true};
    largest = std::max(largest, x.cwiseAbs().maxCoeff());
  }
  const double unit = qhull_unit_factor(largest, 6);
  // qhull reads the points in place; one buffer per thread, kept between calls.
  thread_local std::vector<double> points;
  points.resize(6 * w.size());
  for (std::size_t i = 0; i < w.size(); ++i)
    for (int k = 0; k < 6; ++k) points[6 * i + static_cast<std::size_t>(k)] = unit * w[i][k];
  return qhull_origin_strictly_inside(points.data(), 6, w.size(), options);
}

QhullResult qhull6_force_closure(const Grasp3& g, int facets, const char* options) {
  return qhull6_force_closure(primitive_wrenches6(g, facets), options);
}

}  // namespace fc
