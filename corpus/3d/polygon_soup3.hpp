// A mesh file as its reader found it, before any check: exact vertices and
// polygons as vertex-index lists (any length, any orientation). Every format
// reader (corpus/3d/mesh_formats3.hpp) produces one; closed_mesh()
// (corpus/3d/closed_mesh3.hpp) turns it into an outward triangle mesh or says
// why it cannot.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "corpus/3d/grasp3.hpp"

namespace fc {

struct PolygonSoup3 {
  std::vector<Vec3Q> points;
  std::vector<std::vector<std::size_t>> polygons;
};

// What a format reader throws: the reason, and the 1-based line it is about
// when the format has lines and the reader knows it (0 otherwise).
struct MeshFormatError : std::runtime_error {
  std::size_t line;
  MeshFormatError(std::size_t line_number, const std::string& reason)
      : std::runtime_error(reason), line(line_number) {}
};

}  // namespace fc
