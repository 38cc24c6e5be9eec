// The mesh formats CGAL's own readers read exactly (why these and not the
// others: corpus/3d/mesh_formats3.hpp).
#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>
#include <CGAL/Simple_cartesian.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "corpus/3d/mesh_formats3.hpp"
#include "corpus/line_reader.hpp"
#include "corpus/rational_text.hpp"

namespace fc {

namespace {

// The point type CGAL's OBJ reader fills: it reads a vertex with `iss >> p`,
// so the three coordinate tokens arrive here as text and are parsed exactly.
struct ExactTextPoint {
  Vec3Q c;
};

// Why the last token failed; CGAL only sees the stream's fail bit. One per
// thread, so two threads reading two files do not mix their reasons.
thread_local std::string obj_number_error;

std::istream& operator>>(std::istream& in, ExactTextPoint& p) {
  for (int i = 0; i < 3; ++i) {
    std::string token;
    if (!(in >> token)) {
      obj_number_error = "a vertex has fewer than 3 coordinates";
      return in;
    }
    std::string why;
    auto v = parse_rational(token, &why);
    if (!v) {
      obj_number_error = "bad vertex coordinate " + line_reader::quote(token) + ": " + why;
      in.setstate(std::ios::failbit);
      return in;
    }
    p.c[i] = std::move(*v);
  }
  return in;
}

using BinaryPoint = CGAL::Simple_cartesian<double>::Point_3;
using Polygons = std::vector<std::vector<std::size_t>>;

// A binary coordinate is a float32 or float64 that CGAL hands over in a
// double (exactly: a float32 widens without rounding); mpq_class(double) is
// exact, so the soup holds the very dyadic the file stores.
PolygonSoup3 exact_soup(const std::vector<BinaryPoint>& points, Polygons polygons) {
  PolygonSoup3 soup;
  soup.points.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const BinaryPoint& p = points[i];
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(p[k]))
        throw MeshFormatError(0, "vertex " + std::to_string(i) + " has a coordinate that is not a finite number");
    soup.points.push_back({mpq_class(p.x()), mpq_class(p.y()), mpq_class(p.z())});
  }
  soup.polygons = std::move(polygons);
  return soup;
}

}  // namespace

PolygonSoup3 read_obj_cgal(std::istream& in) {
  std::vector<ExactTextPoint> points;
  Polygons polygons;
  obj_number_error.clear();
  if (!CGAL::IO::read_OBJ(in, points, polygons))
    throw MeshFormatError(0, obj_number_error.empty() ? "CGAL's OBJ reader refused the file" : obj_number_error);
  if (!obj_number_error.empty()) throw MeshFormatError(0, obj_number_error);
  PolygonSoup3 soup;
  soup.points.reserve(points.size());
  for (ExactTextPoint& p : points) soup.points.push_back(std::move(p.c));
  soup.polygons = std::move(polygons);
  return soup;
}

PolygonSoup3 read_stl_binary_cgal(std::istream& in) {
  std::vector<BinaryPoint> points;
  std::vector<std::array<std::size_t, 3>> triangles;
  if (!CGAL::IO::read_STL(in, points, triangles)) throw MeshFormatError(0, "CGAL's STL reader refused the file");
  Polygons polygons;
  polygons.reserve(triangles.size());
  for (const auto& t : triangles) polygons.push_back({t[0], t[1], t[2]});
  return exact_soup(points, std::move(polygons));
}

PolygonSoup3 read_ply_binary_cgal(std::istream& in) {
  std::vector<BinaryPoint> points;
  Polygons polygons;
  if (!CGAL::IO::read_PLY(in, points, polygons)) throw MeshFormatError(0, "CGAL's PLY reader refused the file");
  return exact_soup(points, std::move(polygons));
}

PolygonSoup3 read_off_binary_cgal(std::istream& in) {
  std::vector<BinaryPoint> points;
  Polygons polygons;
  if (!CGAL::IO::read_OFF(in, points, polygons)) throw MeshFormatError(0, "CGAL's OFF reader refused the file");
  return exact_soup(points, std::move(polygons));
}

}  // namespace fc
