// The six built-in objects of the 3D study: closed meshes from CGAL's example
// data, which Debian ships in the libcgal-demo package
// (/usr/share/doc/libcgal-dev/data.tar.gz, folder data/meshes/). The build
// extracts just these six files (CMakeLists.txt); nothing is downloaded.
#pragma once

#include <string>
#include <vector>

#include "corpus/3d/triangle_mesh.hpp"

namespace fc {

struct BuiltinObject3 {
  std::string name;  // what --object takes
  std::string file;  // the mesh file's name in the mesh folder
  std::string why;   // its character, why the study has it
};

const std::vector<BuiltinObject3>& builtin_objects3();

// The object of that name, or nullptr.
const BuiltinObject3* find_object3(const std::string& name);

// The folders searched for the mesh files, in order: $FCSTUDY_MESH_DIR if
// set (and then only it), else the build's data folder (build/data/meshes,
// compiled in), then the installed one (share/fcstudy/meshes).
std::vector<std::string> mesh_search_path3();

// The object's mesh, read exactly and checked closed (read_mesh_file), named
// after the object. Throws MeshFileError (corpus/3d/mesh_file3.hpp) for an
// unknown name, or a file found nowhere (the message names the package to
// install), or a bad file.
TriangleMesh3 load_object3(const std::string& name);

}  // namespace fc
