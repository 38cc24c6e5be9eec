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
// those named in `names` (empty: all), in that order. Throws
// std::invalid_argument naming the known objects for an unknown name.
//
// This is the one function that decides which objects the study runs on;
// for now it serves the stand-in polyhedra (stand_in_objects3.hpp).
std::vector<Object3Input> study_objects3(const std::vector<std::string>& names, std::size_t n, std::uint64_t seed);

// The names study_objects3 accepts, in its default order.
std::vector<std::string> study_object3_names();

}  // namespace fc
