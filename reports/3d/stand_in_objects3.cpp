#include "reports/3d/stand_in_objects3.hpp"

#include <cmath>
#include <map>
#include <random>
#include <stdexcept>

namespace fc {

namespace {

Vec3Q vec(const mpq_class& x, const mpq_class& y, const mpq_class& z) { return {x, y, z}; }

Vec3Q sub(const Vec3Q& a, const Vec3Q& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

Vec3Q cross(const Vec3Q& a, const Vec3Q& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

mpq_class dot(const Vec3Q& a, const Vec3Q& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Every triangle turned so that its normal points away from `centre` (the
// meshes here are star-shaped about it).
void orient_outward(TriangleMesh3& m, const Vec3Q& centre) {
  for (auto& t : m.triangles) {
    const Vec3Q& a = m.vertices[t[0]];
    const Vec3Q n = cross(sub(m.vertices[t[1]], a), sub(m.vertices[t[2]], a));
    if (sgn(dot(n, sub(a, centre))) < 0) std::swap(t[1], t[2]);
  }
}

// The eight faces of the octahedron |x| + |y| + |z| = 1, each subdivided
// into f^2 triangles; vertices shared by their exact coordinates.
TriangleMesh3 subdivided_octahedron(int f, std::map<std::string, std::uint32_t>& index) {
  TriangleMesh3 m;
  auto vertex = [&](const Vec3Q& v) {
    const std::string key = v[0].get_str() + " " + v[1].get_str() + " " + v[2].get_str();
    auto it = index.find(key);
    if (it != index.end()) return it->second;
    const auto id = static_cast<std::uint32_t>(m.vertices.size());
    m.vertices.push_back(v);
    index.emplace(key, id);
    return id;
  };
  for (int sx = -1; sx <= 1; sx += 2)
    for (int sy = -1; sy <= 1; sy += 2)
      for (int sz = -1; sz <= 1; sz += 2) {
        // Barycentric grid point (i, j, f - i - j) / f of the face.
        auto at = [&](int i, int j) {
          return vertex(vec(mpq_class(sx * i, f), mpq_class(sy * j, f), mpq_class(sz * (f - i - j), f)));
        };
        for (int i = 0; i < f; ++i)
          for (int j = 0; i + j < f; ++j) {
            m.triangles.push_back({at(i, j), at(i + 1, j), at(i, j + 1)});
            if (i + j + 2 <= f) m.triangles.push_back({at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
          }
      }
  return m;
}

}  // namespace

Vec3Q inward_face_normal(const TriangleMesh3& mesh, std::uint32_t f) {
  const auto& t = mesh.triangles.at(f);
  const Vec3Q& a = mesh.vertices[t[0]];
  Vec3Q n = cross(sub(mesh.vertices[t[1]], a), sub(mesh.vertices[t[2]], a));
  for (mpq_class& x : n) x = -x;
  return n;
}

TriangleMesh3 octahedron_mesh() {
  std::map<std::string, std::uint32_t> index;
  TriangleMesh3 m = subdivided_octahedron(1, index);
  m.name = "octahedron";
  orient_outward(m, vec(0, 0, 0));
  return m;
}

TriangleMesh3 box_mesh() {
  TriangleMesh3 m;
  m.name = "box";
  for (int i = 0; i < 8; ++i) m.vertices.push_back(vec(i & 1 ? 2 : 0, i & 2 ? 1 : 0, i & 4 ? 1 : 0));
  // Each face of the cube as a quad of corner indices, split in two.
  const int quads[6][4] = {{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.push_back({std::uint32_t(q[0]), std::uint32_t(q[1]), std::uint32_t(q[2])});
    m.triangles.push_back({std::uint32_t(q[0]), std::uint32_t(q[2]), std::uint32_t(q[3])});
  }
  orient_outward(m, vec(1, mpq_class(1, 2), mpq_class(1, 2)));
  return m;
}

TriangleMesh3 octasphere_mesh() {
  std::map<std::string, std::uint32_t> index;
  TriangleMesh3 m = subdivided_octahedron(4, index);
  m.name = "octasphere";
  // Pushed out to radius about 1 by a rational factor (1/1024 steps of the
  // double reciprocal length): exact vertices, star-shaped about 0.
  for (Vec3Q& v : m.vertices) {
    const double len = std::sqrt(dot(v, v).get_d());
    const mpq_class s(static_cast<long>(std::lround(1024.0 / len)), 1024);
    for (mpq_class& x : v) x *= s;
  }
  orient_outward(m, vec(0, 0, 0));
  return m;
}

std::vector<TriangleMesh3> stand_in_meshes3() { return {octahedron_mesh(), box_mesh(), octasphere_mesh()}; }

std::vector<SurfaceContact3> stand_in_contacts(const TriangleMesh3& mesh, std::size_t n, std::uint64_t seed) {
  if (mesh.triangles.empty()) throw std::invalid_argument("mesh '" + mesh.name + "' has no triangles");
  std::mt19937_64 rng(seed);
  std::vector<SurfaceContact3> out;
  out.reserve(n);
  constexpr std::uint64_t kSteps = 64;
  while (out.size() < n) {
    const auto f = static_cast<std::uint32_t>(rng() % mesh.triangles.size());
    const std::uint64_t i = 1 + rng() % (kSteps - 2), j = 1 + rng() % (kSteps - 2);
    if (i + j >= kSteps) continue;  // strictly inside the face
    const std::uint64_t k = kSteps - i - j;
    const auto& t = mesh.triangles[f];
    SurfaceContact3 c;
    for (int a = 0; a < 3; ++a)
      c.p[a] = (mesh.vertices[t[0]][a] * mpq_class(i) + mesh.vertices[t[1]][a] * mpq_class(j) +
                mesh.vertices[t[2]][a] * mpq_class(k)) /
               mpq_class(kSteps);
    c.n = inward_face_normal(mesh, f);
    c.face = f;
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace fc
