// Contacts on a mesh's surface, uniform by area, exact and the same on every
// machine for a seed: the contacts of the 3D study (docs/input.md,
// ".contacts3").
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "corpus/3d/triangle_mesh.hpp"

namespace fc {

// The integer weight of each triangle, proportional to its area up to one
// rounding: floor(sqrt(floor(2^80 * A2 / A2max))), where A2 is the exact
// squared length of (b - a) x (c - a) and A2max the largest of them. So the
// largest face weighs 2^40 and every weight is within 1 of 2^40 times the
// face's area over the largest area. Integers only (GMP's exact floor and
// integer square root): no floating-point operation decides anything.
// Throws std::invalid_argument for a mesh of more than 2^23 triangles (the
// total must fit 64 bits) or one whose triangles all have zero area.
std::vector<std::uint64_t> area_weights(const TriangleMesh3& mesh);

// n contacts. Each draws its face with probability weight / total (an
// integer drawn uniformly below the total, by rejection, from
// std::mt19937_64 seeded with `seed`: the standard fixes that engine's
// output, unlike std::uniform_int_distribution's), then its point at
// barycentric coordinates (u, v) = (s, t) / 2^32 from the two halves of the
// next engine output, reflected to (1 - u, 1 - v) when u + v > 1, so that the
// point is uniform on the triangle's grid: p = a + u (b - a) + v (c - a),
// exact. The normal is the face's exact inward normal, -(b - a) x (c - a),
// scaled to the primitive integer vector of that direction. The contacts
// for n are the first n of those for any larger n.
std::vector<SurfaceContact3> sample_contacts(const TriangleMesh3& mesh, std::size_t n, std::uint64_t seed);

}  // namespace fc
