// From a polygon soup to a closed, outward triangle mesh, exactly: the
// check every mesh passes before the study samples contacts on it (a contact
// normal is only "inward" if the surface encloses a solid and we know which
// side it is on).
#pragma once

#include <gmpxx.h>

#include <string>

#include "corpus/3d/polygon_soup3.hpp"
#include "corpus/3d/triangle_mesh.hpp"

namespace fc {

// Triangulates, checks and orients; throws std::invalid_argument with a
// one-line reason when the soup is no closed surface.
//   - A polygon of k > 3 vertices becomes the fan (v0, vi, vi+1), i = 1..k-2:
//     right for the convex planar faces mesh files use; a non-convex face
//     would need a real triangulation, and its fan may overlap itself.
//   - Closed and consistently oriented: every directed edge (a, b) of a
//     triangle occurs exactly once, and so does its reverse (b, a). So every
//     edge borders exactly two triangles that traverse it in opposite
//     directions; a hole, a non-manifold edge or a flipped face is refused.
//     A polygon with fewer than 3 vertices or a repeated vertex is refused.
//   - Outward: each connected component (triangles joined across edges) is
//     a closed surface with an exact signed volume; one whose volume is
//     negative is flipped, one whose volume is zero (flat) is refused. Each
//     component is taken as a solid of its own (a hollow shell's inner
//     surface would be turned outward too).
// Unreferenced vertices are kept (they do no harm and keep the file's
// numbering). `name` becomes the mesh's name.
TriangleMesh3 closed_mesh(std::string name, PolygonSoup3 soup);

// Six times the signed volume of a mesh's triangles: the sum over triangles
// (a, b, c) of det(a, b, c), exact; positive for a closed outward mesh.
mpq_class signed_volume6(const TriangleMesh3& mesh);

}  // namespace fc
