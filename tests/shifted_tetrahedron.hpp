// The wrench set the LP kernels' tests (liu, zw) build by hand: a regular
// tetrahedron moved off the origin, on which both kernels' answers (Liu's exit
// parameter, Zhu and Wang's Q+ and Q-) can be derived exactly.
#pragma once

#include <array>

#include "kernels/wrenches.hpp"

namespace fc::test {

// The regular tetrahedron T with vertices v = (1,1,1), (1,-1,-1), (-1,1,-1),
// (-1,-1,1), translated by c, as four double wrenches (exact for small dyadic
// c). T = { x : s.x >= -1 for each vertex s } (the facet opposite v is
// s.x = -1 for s = v), and the centroid of T + c is c.
inline std::array<Wrench<double>, 4> shifted_tetrahedron(double cx, double cy, double cz) {
  return {
      {{1 + cx, 1 + cy, 1 + cz}, {1 + cx, -1 + cy, -1 + cz}, {-1 + cx, 1 + cy, -1 + cz}, {-1 + cx, -1 + cy, 1 + cz}}};
}

}  // namespace fc::test
