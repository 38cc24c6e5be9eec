// read_mesh_file: every format gives the exact coordinates its file states
// (0.1 is 1/10 in text, the float32 or float64 nearest 0.1 in a binary
// file), polygons are fanned, and open, inconsistent or flat meshes are
// refused with `file: reason`. Expected volumes and coordinates are derived
// by hand from the shapes written here.
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>

#include "corpus/3d/closed_mesh3.hpp"
#include "corpus/3d/mesh_file3.hpp"
#include "test_support.hpp"

using fc::test::q;

namespace {

// The cube [0, 1/10]^3 as six quads, outward (counter-clockwise from
// outside); OFF indices from 0. Its volume is 1/1000, six times that 6/1000.
const char* const kCubeVertices[8] = {"0 0 0",     "0.1 0 0",     "0.1 0.1 0", "0 0.1 0",
                                      "0 0 0.1",   "0.1 0 0.1",   "0.1 0.1 0.1", "0 0.1 0.1"};
const int kCubeQuads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

std::string cube_off(bool inward, int faces = 6) {
  std::string s = "OFF\n# a cube of side 0.1\n8 " + std::to_string(faces) + " 0\n";
  for (const char* v : kCubeVertices) s += std::string(v) + "\n";
  for (int f = 0; f < faces; ++f) {
    s += "4";
    for (int k = 0; k < 4; ++k) s += " " + std::to_string(kCubeQuads[f][inward ? 3 - k : k]);
    s += "\n";
  }
  return s;
}

void write(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

std::string error_of(const std::string& path) {
  try {
    fc::read_mesh_file(path);
  } catch (const fc::MeshFileError& e) {
    return e.what();
  }
  return "(no error)";
}

void check_cube(const fc::TriangleMesh3& m) {
  CHECK(m.vertices.size() == 8);
  CHECK(m.triangles.size() == 12);  // six quads, fanned
  CHECK(fc::signed_volume6(m) == q("6/1000"));
  CHECK(m.vertices[1][0] == q("1/10"));  // exactly, not the double nearest 0.1
  CHECK(m.vertices[6][2] == q("1/10"));
}

std::string le32(std::uint32_t v) {
  std::string s(4, '\0');
  for (int i = 0; i < 4; ++i) s[i] = char((v >> (8 * i)) & 0xff);
  return s;
}
std::string le64(std::uint64_t v) { return le32(std::uint32_t(v)) + le32(std::uint32_t(v >> 32)); }

// The tetrahedron (0,0,0), (t,0,0), (0,t,0), (0,0,t), faces outward.
const int kTetra[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

}  // namespace

TEST_CASE("mesh OFF: quads fanned, 0.1 is exactly 1/10, inward files are turned outward", "[3d][mesh]") {
  fc::test::TempDir dir("mesh_off");
  write(dir.sub("out.off"), cube_off(false));
  write(dir.sub("in.off"), cube_off(true));
  const fc::TriangleMesh3 out = fc::read_mesh_file(dir.sub("out.off"));
  CHECK(out.name == "out");
  check_cube(out);
  check_cube(fc::read_mesh_file(dir.sub("in.off")));  // flipped to outward: the volume is positive

  // Counts on the keyword line, colours after a face, a homogeneous 4OFF.
  write(dir.sub("tet.off"), "OFF 4 4 0\n0 0 0\n3 0 0\n0 3 0\n0 0 3\n3 0 2 1 255 0 0\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  CHECK(fc::signed_volume6(fc::read_mesh_file(dir.sub("tet.off"))) == 27);
  write(dir.sub("h.off"), "4OFF\n4 4 0\n0 0 0 1\n1 0 0 10\n0 1 0 10\n0 0 1 10\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  const fc::TriangleMesh3 h = fc::read_mesh_file(dir.sub("h.off"));
  CHECK(h.vertices[1][0] == q("1/10"));
  CHECK(fc::signed_volume6(h) == q("1/1000"));
}

TEST_CASE("mesh OBJ through CGAL's reader: exact coordinates, v/vt/vn faces", "[3d][mesh]") {
  fc::test::TempDir dir("mesh_obj");
  std::string s = "# cube\n";
  for (const char* v : kCubeVertices) s += std::string("v ") + v + "\n";
  s += "vn 0 0 1\n";
  for (const auto& f : kCubeQuads) {
    s += "f";
    for (int k = 0; k < 4; ++k) s += " " + std::to_string(f[k] + 1) + "//1";
    s += "\n";
  }
  write(dir.sub("cube.obj"), s);
  check_cube(fc::read_mesh_file(dir.sub("cube.obj")));
  write(dir.sub("bad.obj"), "v 0 0 0\nv 1 0 0x\nv 0 1 0\nf 1 2 3\n");
  CHECK_THAT(error_of(dir.sub("bad.obj")), Catch::StartsWith(dir.sub("bad.obj") + ": bad vertex coordinate '0x'"));
}

TEST_CASE("mesh STL: ASCII exact with shared vertices merged, binary float32 exact", "[3d][mesh]") {
  fc::test::TempDir dir("mesh_stl");
  const char* const tv[4] = {"0 0 0", "0.1 0 0", "0 0.1 0", "0 0 0.1"};
  std::string s = "solid tet\n";
  for (const auto& f : kTetra) {
    s += "  facet normal 0 0 0\n    outer loop\n";
    for (int k : f) s += std::string("      vertex ") + tv[k] + "\n";
    s += "    endloop\n  endfacet\n";
  }
  s += "endsolid tet\n";
  write(dir.sub("tet.stl"), s);
  const fc::TriangleMesh3 a = fc::read_mesh_file(dir.sub("tet.stl"));
  CHECK(a.vertices.size() == 4);
  CHECK(fc::signed_volume6(a) == q("1/1000"));
  bool found = false;
  for (const auto& v : a.vertices) found |= v[0] == q("1/10");
  CHECK(found);

  // Binary: 0.1f is 0x3DCCCCCD = 13421773 / 2^27, taken exactly. The header
  // starts with "solid" on purpose: the size, not the first word, decides.
  std::string b = "solid but binary";
  b.resize(80, ' ');
  b += le32(4);
  const std::uint32_t tenth = 0x3DCCCCCDu, zero = 0;
  const std::uint32_t coords[4][3] = {{zero, zero, zero}, {tenth, zero, zero}, {zero, tenth, zero}, {zero, zero, tenth}};
  for (const auto& f : kTetra) {
    b += le32(0) + le32(0) + le32(0);
    for (int k : f)
      for (int c = 0; c < 3; ++c) b += le32(coords[k][c]);
    b += std::string(2, '\0');
  }
  write(dir.sub("tetb.stl"), b);
  const fc::TriangleMesh3 m = fc::read_mesh_file(dir.sub("tetb.stl"));
  REQUIRE(m.vertices.size() == 4);
  const mpq_class t = q("13421773/134217728");
  CHECK(fc::signed_volume6(m) == t * t * t);
}

TEST_CASE("mesh PLY: ASCII exact (not through its float type), binary float64 exact", "[3d][mesh]") {
  fc::test::TempDir dir("mesh_ply");
  std::string s =
      "ply\nformat ascii 1.0\ncomment a cube\nelement vertex 8\nproperty float x\nproperty float y\n"
      "property float z\nproperty uchar red\nelement face 6\nproperty list uchar int vertex_indices\nend_header\n";
  for (const char* v : kCubeVertices) s += std::string(v) + " 7\n";
  for (const auto& f : kCubeQuads) s += "4 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " +
                                        std::to_string(f[2]) + " " + std::to_string(f[3]) + "\n";
  write(dir.sub("cube.ply"), s);
  check_cube(fc::read_mesh_file(dir.sub("cube.ply")));

  // Binary little endian, double coordinates: 0.1 is the double nearest it.
  std::string b =
      "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty double x\nproperty double y\n"
      "property double z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n";
  const double tenth = 0.1;
  std::uint64_t bits;
  std::memcpy(&bits, &tenth, 8);
  const std::uint64_t coords[4][3] = {{0, 0, 0}, {bits, 0, 0}, {0, bits, 0}, {0, 0, bits}};
  for (const auto& v : coords)
    for (std::uint64_t c : v) b += le64(c);
  for (const auto& f : kTetra) {
    b += '\3';
    for (int k : f) b += le32(std::uint32_t(k));
  }
  write(dir.sub("tetb.ply"), b);
  const fc::TriangleMesh3 m = fc::read_mesh_file(dir.sub("tetb.ply"));
  REQUIRE(m.vertices.size() == 4);
  CHECK(m.vertices[1][0] == mpq_class(0.1));
  CHECK(m.vertices[1][0] != q("1/10"));
  CHECK(fc::signed_volume6(m) == mpq_class(0.1) * mpq_class(0.1) * mpq_class(0.1));
}

TEST_CASE("mesh errors: open, inconsistent, flat, bad numbers, missing, unknown format", "[3d][mesh]") {
  fc::test::TempDir dir("mesh_bad");
  const auto path = [&](const char* n) { return dir.sub(n); };
  write(path("open.off"), cube_off(false, 5));
  CHECK_THAT(error_of(path("open.off")), Catch::StartsWith(path("open.off") + ": not closed"));

  std::string flipped = cube_off(false);
  flipped.replace(flipped.find("4 4 5 6 7"), 9, "4 7 6 5 4");
  write(path("flip.off"), flipped);
  CHECK_THAT(error_of(path("flip.off")), Catch::Contains("traversed the same way"));

  write(path("flat.off"), "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 2 1\n");
  CHECK_THAT(error_of(path("flat.off")), Catch::Contains("encloses zero volume"));

  write(path("num.off"), "OFF\n4 4 0\n0 0 0\n1 0 nan\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  CHECK_THAT(error_of(path("num.off")), Catch::StartsWith(path("num.off") + ":4: bad z 'nan'"));

  write(path("idx.off"), "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 9\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  CHECK_THAT(error_of(path("idx.off")), Catch::StartsWith(path("idx.off") + ":7: vertex index 9 out of range"));

  write(path("short.off"), "OFF\n4 4 0\n0 0 0\n1 0 0\n");
  CHECK_THAT(error_of(path("short.off")), Catch::Contains("file ends after 2 of 4 vertices"));

  write(path("quad.stl"), "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
                          "vertex 1 1 0\nendloop\nendfacet\nendsolid\n");
  CHECK_THAT(error_of(path("quad.stl")), Catch::Contains("STL facets are triangles"));

  CHECK_THAT(error_of(path("missing.off")), Catch::StartsWith(path("missing.off") + ": "));
  write(path("x.vrml"), "nothing");
  CHECK_THAT(error_of(path("x.vrml")), Catch::Contains("unknown mesh format"));
}
