// read_mesh_file: the format by extension, ASCII or binary by content, the
// reader of that form (corpus/3d/mesh_formats3.hpp), then the closedness
// check (corpus/3d/closed_mesh3.hpp).
#include "corpus/3d/mesh_file3.hpp"

#include <cctype>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <new>
#include <sstream>

#include "corpus/3d/closed_mesh3.hpp"
#include "corpus/3d/mesh_formats3.hpp"
#include "corpus/line_reader.hpp"

namespace fc {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::vector<std::string> first_line_words(std::istream& in, const std::string& skip_comment_from) {
  std::string line;
  std::vector<std::string> words;
  while (words.empty() && std::getline(in, line)) {
    if (!skip_comment_from.empty()) line = line.substr(0, line.find(skip_comment_from));
    std::istringstream s(line);
    for (std::string w; s >> w;) words.push_back(w);
  }
  in.clear();
  in.seekg(0);
  return words;
}

// A binary STL is an 80-byte header, a little-endian uint32 count N and N
// records of 50 bytes; its size says so. Anything else is taken as ASCII
// (whose first word must be `solid`); a binary header may itself begin
// with "solid", so the first word alone cannot tell.
bool is_binary_stl(std::istream& in, std::uintmax_t size) {
  if (size < 84) return false;
  unsigned char b[4];
  in.seekg(80);
  in.read(reinterpret_cast<char*>(b), 4);
  const bool read = bool(in);
  in.clear();
  in.seekg(0);
  if (!read) return false;
  const std::uint64_t n = std::uint64_t(b[0]) | std::uint64_t(b[1]) << 8 | std::uint64_t(b[2]) << 16 |
                          std::uint64_t(b[3]) << 24;
  return size == 84 + 50 * n;
}

bool is_ascii_ply(std::istream& in) {
  std::string line;
  bool ascii = false;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string w, kind;
    s >> w >> kind;
    if (w == "format") {
      ascii = kind == "ascii";
      break;
    }
    if (w == "end_header") break;
  }
  in.clear();
  in.seekg(0);
  return ascii;
}

PolygonSoup3 read_soup(const std::string& path, const std::string& ext, std::ifstream& in) {
  if (ext == ".obj") return read_obj_cgal(in);
  if (ext == ".off") {
    const std::vector<std::string> w = first_line_words(in, "#");
    if (w.size() >= 2 && w[1] == "BINARY") return read_off_binary_cgal(in);
    return read_off_text(in);
  }
  if (ext == ".stl") {
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec && is_binary_stl(in, size)) return read_stl_binary_cgal(in);
    return read_stl_text(in);
  }
  if (ext == ".ply") return is_ascii_ply(in) ? read_ply_text(in) : read_ply_binary_cgal(in);
  throw MeshFormatError(0, "unknown mesh format '" + ext + "' (the formats are .off, .obj, .stl and .ply)");
}

}  // namespace

TriangleMesh3 read_mesh_file(const std::string& path) {
  const std::filesystem::path p(path);
  const std::string ext = lower(p.extension().string());
  std::ifstream in;
  std::string why;
  if (!line_reader::open_corpus_file(path, in, &why)) throw MeshFileError(ReadError{path, 0, why}.message());
  try {
    return closed_mesh(p.stem().string(), read_soup(path, ext, in));
  } catch (const MeshFormatError& e) {
    throw MeshFileError(ReadError{path, e.line, e.what()}.message());
  } catch (const std::invalid_argument& e) {
    throw MeshFileError(ReadError{path, 0, e.what()}.message());
  } catch (const std::bad_alloc&) {
    throw MeshFileError(ReadError{path, 0, "out of memory"}.message());
  }
}

}  // namespace fc
