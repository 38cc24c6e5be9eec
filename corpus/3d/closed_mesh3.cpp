// Triangulation, closedness and orientation of a mesh (what and why:
// corpus/3d/closed_mesh3.hpp).
#include "corpus/3d/closed_mesh3.hpp"

#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <unordered_map>
#include <utility>
#include <vector>

namespace fc {

namespace {

using Triangle = std::array<std::uint32_t, 3>;

mpq_class det3(const Vec3Q& a, const Vec3Q& b, const Vec3Q& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
         a[2] * (b[0] * c[1] - b[1] * c[0]);
}

std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) { return (std::uint64_t(a) << 32) | b; }

std::size_t find_root(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

std::vector<Triangle> fan_triangles(const PolygonSoup3& soup) {
  std::vector<Triangle> triangles;
  triangles.reserve(soup.polygons.size());
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    const std::vector<std::size_t>& poly = soup.polygons[f];
    if (poly.size() < 3)
      throw std::invalid_argument("face " + std::to_string(f) + " has " + std::to_string(poly.size()) +
                                  " vertices (a face needs at least 3)");
    for (std::size_t i = 0; i < poly.size(); ++i) {
      if (poly[i] >= soup.points.size())
        throw std::invalid_argument("face " + std::to_string(f) + " names vertex " + std::to_string(poly[i]) +
                                    " of " + std::to_string(soup.points.size()));
      for (std::size_t j = 0; j < i; ++j)
        if (poly[j] == poly[i])
          throw std::invalid_argument("face " + std::to_string(f) + " lists vertex " + std::to_string(poly[i]) +
                                      " twice");
    }
    for (std::size_t i = 1; i + 1 < poly.size(); ++i)
      triangles.push_back({std::uint32_t(poly[0]), std::uint32_t(poly[i]), std::uint32_t(poly[i + 1])});
  }
  if (triangles.empty()) throw std::invalid_argument("no faces");
  return triangles;
}

}  // namespace

mpq_class signed_volume6(const TriangleMesh3& mesh) {
  mpq_class v = 0;
  for (const Triangle& t : mesh.triangles) v += det3(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
  return v;
}

TriangleMesh3 closed_mesh(std::string name, PolygonSoup3 soup) {
  if (soup.points.size() > std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("more than 2^32 - 1 vertices");
  TriangleMesh3 mesh;
  mesh.name = std::move(name);
  mesh.triangles = fan_triangles(soup);
  mesh.vertices = std::move(soup.points);

  // Every directed edge once, and its reverse once: closed and consistent.
  std::unordered_map<std::uint64_t, std::size_t> owner;  // directed edge -> triangle
  owner.reserve(mesh.triangles.size() * 3);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = mesh.triangles[t][k], b = mesh.triangles[t][(k + 1) % 3];
      if (!owner.emplace(edge_key(a, b), t).second)
        throw std::invalid_argument("edge between vertices " + std::to_string(a) + " and " + std::to_string(b) +
                                    " is traversed the same way by two faces (inconsistent orientation, or more "
                                    "than two faces meet there)");
    }
  std::vector<std::size_t> parent(mesh.triangles.size());
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  for (const auto& [key, t] : owner) {
    const std::uint32_t a = std::uint32_t(key >> 32), b = std::uint32_t(key);
    const auto twin = owner.find(edge_key(b, a));
    if (twin == owner.end())
      throw std::invalid_argument("not closed: the edge between vertices " + std::to_string(a) + " and " +
                                  std::to_string(b) + " borders only one face");
    parent[find_root(parent, t)] = find_root(parent, twin->second);
  }

  // Orient each component outward by the sign of its exact volume.
  std::unordered_map<std::size_t, mpq_class> volume6;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Triangle& tr = mesh.triangles[t];
    volume6[find_root(parent, t)] += det3(mesh.vertices[tr[0]], mesh.vertices[tr[1]], mesh.vertices[tr[2]]);
  }
  for (const auto& [root, v] : volume6)
    if (sgn(v) == 0)
      throw std::invalid_argument("a closed component (triangle " + std::to_string(root) + ") encloses zero volume");
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    if (sgn(volume6[find_root(parent, t)]) < 0) std::swap(mesh.triangles[t][1], mesh.triangles[t][2]);
  return mesh;
}

}  // namespace fc
