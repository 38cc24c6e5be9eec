// A closed triangle mesh with exact vertices: the 3D study's objects (CGAL's
// example meshes, or a user's own file). Every coordinate is the exact
// rational its decimal text in the file denotes (never read through a
// double), so that contacts sampled on a face, and the face's normal, are
// exact too. Triangles are oriented outward: counter-clockwise seen from
// outside, so (b - a) x (c - a) points out of the solid.
#pragma once

#include "corpus/3d/grasp3.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace fc {

struct TriangleMesh3 {
  std::string name;
  std::vector<Vec3Q> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

// One contact sampled on a mesh face: the point (a rational barycentric
// combination of the face's vertices) and the exact inward normal of the face
// (the unnormalised cross product, negated: any nonzero length is a valid
// normal in the input contract).
struct SurfaceContact3 {
  Vec3Q p;
  Vec3Q n;
  std::uint32_t face = 0;
};

}  // namespace fc
