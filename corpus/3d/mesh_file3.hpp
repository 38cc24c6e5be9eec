// A user's mesh file, or a built-in object's, as the exact closed outward
// triangle mesh the 3D study samples contacts on (docs/input.md, "Meshes").
#pragma once

#include <stdexcept>
#include <string>

#include "corpus/3d/triangle_mesh.hpp"

namespace fc {

// The one error of mesh reading: what() is "file: reason" or
// "file:line: reason" (the command line prints it and exits with status 2).
struct MeshFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Reads an OFF, OBJ, STL or PLY file (chosen by its extension, in any case;
// ASCII or binary, told apart by the content) with every coordinate exact
// (corpus/3d/mesh_formats3.hpp), then triangulates, checks closedness and
// orients outward (corpus/3d/closed_mesh3.hpp). The mesh is named after the
// file's stem. Throws MeshFileError.
TriangleMesh3 read_mesh_file(const std::string& path);

}  // namespace fc
