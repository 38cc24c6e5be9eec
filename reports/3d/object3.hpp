// The 3D study's input: an object (its exact triangle mesh) and the contacts
// sampled on it, each a point of a face with that face's exact inward
// normal. Every study function takes a list of these, so where the objects
// come from is decided in one place: study_objects3() below.
#pragma once

#include <gmpxx.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "corpus/3d/grasp3.hpp"
#include "corpus/3d/triangle_mesh.hpp"

namespace fc {

struct Object3Input {
  std::string name;
  TriangleMesh3 mesh;
  std::vector<SurfaceContact3> contacts;
};

// The circular contacts of an object for friction coefficient mu (the
// paper's 3D cones: mu = 1120/6351, tan 10 degrees to 4 digits).
std::vector<Contact3> circular_contacts(const Object3Input& o, const mpq_class& mu);

// The objects of the study, each with `n` contacts sampled with `seed`:
// those named in `names`, in that order, then one a mesh file of
// `mesh_files` (named after the file's stem); both empty: the six built-in
// objects. A built-in object (corpus/3d/builtin_objects3.hpp) or a mesh file
// is read exactly and sampled by area (sample_contacts); a stand-in polyhedron
// (reports/3d/stand_in_objects3.hpp, for tests) by its own sampler. Throws
// std::invalid_argument naming the known objects for an unknown name, and
// MeshFileError for a mesh that cannot be read or is not closed.
std::vector<Object3Input> study_objects3(const std::vector<std::string>& names, std::size_t n, std::uint64_t seed,
                                         const std::vector<std::string>& mesh_files = {});

// The built-in objects' names, the study's default, in order.
std::vector<std::string> study_object3_names();

// The stand-in polyhedra's names (octahedron, box, octasphere).
std::vector<std::string> stand_in_object3_names();

// Throws std::invalid_argument, naming the known objects, unless every name
// is a built-in object or a stand-in. Reads nothing.
void check_object3_names(const std::vector<std::string>& names);

}  // namespace fc
