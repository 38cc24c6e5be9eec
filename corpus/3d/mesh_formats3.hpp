// The readers of the mesh formats read_mesh_file (corpus/3d/mesh_file3.hpp)
// accepts, each giving the exact polygon soup its file states. Every vertex
// coordinate is the exact rational its text denotes (docs/input.md,
// "Numbers"), or, in a binary file, the exact value of its IEEE float32 or
// float64 (every such value is a dyadic rational).
//
// CGAL 5.5's own readers are used where they keep coordinates exact:
//   OBJ            CGAL::IO::read_OBJ reads a vertex with the point type's
//                  operator>>, and ours parses the token text exactly;
//   binary STL     CGAL::IO::read_STL reads float32 coordinates;
//   binary PLY     CGAL::IO::read_PLY reads float32/float64 properties (into
//                  double, which holds both exactly);
//   binary OFF     CGAL::IO::read_OFF reads float32 coordinates.
// CGAL's ASCII readers of OFF and STL parse every coordinate into a double
// (File_scanner_OFF::scan_vertex, parse_ASCII_STL), and its ASCII PLY reader
// into the property's declared type (float rounds 0.1 to 13421773/2^27), so
// those three text forms are read by our own exact tokenizers instead
// (mesh_text_formats3.cpp), which follow the same grammars.
#pragma once

#include <istream>
#include <string>

#include "corpus/3d/polygon_soup3.hpp"

namespace fc {

// Each throws MeshFormatError on a file it cannot read.
PolygonSoup3 read_off_text(std::istream& in);  // OFF, COFF, NOFF, CNOFF, 4OFF (ASCII)
PolygonSoup3 read_stl_text(std::istream& in);  // ASCII STL (identical vertices merged)
PolygonSoup3 read_ply_text(std::istream& in);  // PLY "format ascii 1.0"

PolygonSoup3 read_obj_cgal(std::istream& in);
PolygonSoup3 read_stl_binary_cgal(std::istream& in);
PolygonSoup3 read_ply_binary_cgal(std::istream& in);
PolygonSoup3 read_off_binary_cgal(std::istream& in);

}  // namespace fc
