// Stand-in objects for the 3D study, built in code with exact rational
// vertices: an octahedron, a 2 x 1 x 1 box and an "octasphere" (every face
// of the octahedron split into 16 triangles, the vertices pushed out near the
// unit sphere by rational factors). Closed, outward-oriented meshes. Their
// contact sampler is equally simple: a seeded face (uniform over faces, not
// over area) and a rational barycentric point of it with 1/64 steps, strictly
// inside the face, with the face's exact inward normal. Enough for tests and
// for developing the study; the study's real objects are read from mesh
// files and sampled by area elsewhere, behind study_objects3().
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "corpus/3d/triangle_mesh.hpp"

namespace fc {

TriangleMesh3 octahedron_mesh();
TriangleMesh3 box_mesh();
TriangleMesh3 octasphere_mesh();

// The three, in that order.
std::vector<TriangleMesh3> stand_in_meshes3();

std::vector<SurfaceContact3> stand_in_contacts(const TriangleMesh3& mesh, std::size_t n, std::uint64_t seed);

// The exact inward normal of face f: -(b - a) x (c - a).
Vec3Q inward_face_normal(const TriangleMesh3& mesh, std::uint32_t f);

}  // namespace fc
