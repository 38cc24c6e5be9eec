// Exact readers of the three text mesh forms whose CGAL reader goes through a
// floating-point type (corpus/3d/mesh_formats3.hpp says which and why): ASCII
// OFF, ASCII STL and ASCII PLY, each following the grammar CGAL's reader
// accepts, every coordinate parsed by parse_rational, every count and index
// by parse_integer. Errors name the file's line.
#include <algorithm>
#include <map>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "corpus/3d/mesh_formats3.hpp"
#include "corpus/line_reader.hpp"
#include "corpus/rational_text.hpp"
#include "support/integer_text.hpp"

namespace fc {

namespace {

// The lines of a text file, handed out as whitespace-separated tokens, with
// the number of the line each came from. `hash_comments`: `#` starts a
// comment to the end of the line (OFF); PLY and STL have none.
class TokenCursor {
 public:
  TokenCursor(std::istream& in, bool hash_comments) : in_(in), hash_comments_(hash_comments) {}

  std::size_t line() const { return line_number_; }

  // The tokens of the next line that has any; false at the end of the file.
  bool next_line(std::vector<std::string_view>* tokens) {
    while (std::getline(in_, text_)) {
      ++line_number_;
      split();
      if (!tokens_.empty()) {
        next_ = tokens_.size();
        *tokens = tokens_;
        return true;
      }
    }
    if (in_.bad()) throw MeshFormatError(line_number_, "read error");
    return false;
  }

  // The next token wherever it is (line ends are whitespace); false at the end.
  bool next_token(std::string_view* token) {
    while (next_ >= tokens_.size()) {
      if (!std::getline(in_, text_)) {
        if (in_.bad()) throw MeshFormatError(line_number_, "read error");
        return false;
      }
      ++line_number_;
      split();
      next_ = 0;
    }
    *token = tokens_[next_++];
    return true;
  }

  std::string_view expect_token(const char* what) {
    std::string_view t;
    if (!next_token(&t)) throw MeshFormatError(line_number_, std::string("file ends where ") + what + " should be");
    return t;
  }

  // The rest of the current line is not tokens (STL's solid name).
  void skip_rest_of_line() { next_ = tokens_.size(); }

 private:
  void split() {
    tokens_.clear();
    std::string_view s(text_);
    if (hash_comments_) s = s.substr(0, s.find('#'));
    std::size_t i = 0;
    while (i < s.size()) {
      while (i < s.size() && is_space(s[i])) ++i;
      const std::size_t start = i;
      while (i < s.size() && !is_space(s[i])) ++i;
      if (i > start) tokens_.push_back(s.substr(start, i - start));
    }
  }
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

  std::istream& in_;
  bool hash_comments_;
  std::string text_;
  std::vector<std::string_view> tokens_;
  std::size_t next_ = 0;
  std::size_t line_number_ = 0;
};

mpq_class coordinate(std::string_view token, std::size_t line, const char* what) {
  std::string why;
  auto v = parse_rational(token, &why);
  if (!v) throw MeshFormatError(line, std::string("bad ") + what + " " + line_reader::quote(token) + ": " + why);
  return std::move(*v);
}

std::size_t count(std::string_view token, std::size_t line, const char* what) {
  const auto v = parse_integer<std::size_t>(token);
  if (!v) throw MeshFormatError(line, std::string("bad ") + what + " " + line_reader::quote(token) +
                                          ": not a nonnegative integer");
  return *v;
}

// A polygon's vertex indices, each checked against the vertex count.
std::size_t vertex_index(std::string_view token, std::size_t line, std::size_t vertices) {
  const std::size_t i = count(token, line, "vertex index");
  if (i >= vertices)
    throw MeshFormatError(line, "vertex index " + std::to_string(i) + " out of range (the file has " +
                                    std::to_string(vertices) + " vertices)");
  return i;
}

// Face counts in a header are trusted only this far before the faces are
// read: a hostile header cannot make the reader reserve unbounded memory.
constexpr std::size_t kReserveCap = 1 << 20;

}  // namespace

// OFF: a keyword ([ST][C][N][4]OFF), the counts `V F E` (on the keyword's
// line or the next), V vertex lines (x y z, or x y z w for 4OFF; what
// follows, normals, colours, texture coordinates, is ignored), F face lines
// (`k i1 .. ik`, then an optional colour). `#` comments anywhere.
PolygonSoup3 read_off_text(std::istream& in) {
  TokenCursor cur(in, true);
  std::vector<std::string_view> t;
  if (!cur.next_line(&t)) throw MeshFormatError(0, "empty file (no OFF keyword)");
  std::string keyword(t[0]);
  const bool ok_keyword = keyword.size() >= 3 && keyword.compare(keyword.size() - 3, 3, "OFF") == 0 &&
                          keyword.find_first_not_of("STCN4") == keyword.size() - 3;
  if (!ok_keyword) throw MeshFormatError(cur.line(), "not an OFF file: first word " + line_reader::quote(keyword));
  const bool homogeneous = keyword.find('4') != std::string::npos;
  std::vector<std::string_view> counts(t.begin() + 1, t.end());
  if (counts.empty()) {
    if (!cur.next_line(&t)) throw MeshFormatError(cur.line(), "file ends before the vertex and face counts");
    counts = t;
  }
  if (counts.size() < 2) throw MeshFormatError(cur.line(), "expected the counts `vertices faces edges`");
  const std::size_t nv = count(counts[0], cur.line(), "vertex count");
  const std::size_t nf = count(counts[1], cur.line(), "face count");
  PolygonSoup3 soup;
  soup.points.reserve(std::min(nv, kReserveCap));
  soup.polygons.reserve(std::min(nf, kReserveCap));
  const std::size_t need = homogeneous ? 4 : 3;
  for (std::size_t i = 0; i < nv; ++i) {
    if (!cur.next_line(&t))
      throw MeshFormatError(cur.line(), "file ends after " + std::to_string(i) + " of " + std::to_string(nv) +
                                            " vertices");
    if (t.size() < need)
      throw MeshFormatError(cur.line(), "a vertex needs " + std::to_string(need) + " coordinates, found " +
                                            std::to_string(t.size()));
    Vec3Q p{coordinate(t[0], cur.line(), "x"), coordinate(t[1], cur.line(), "y"),
            coordinate(t[2], cur.line(), "z")};
    if (homogeneous) {
      const mpq_class w = coordinate(t[3], cur.line(), "w");
      if (sgn(w) == 0) throw MeshFormatError(cur.line(), "homogeneous coordinate w is 0 (a point at infinity)");
      for (mpq_class& c : p) c /= w;
    }
    soup.points.push_back(std::move(p));
  }
  for (std::size_t f = 0; f < nf; ++f) {
    if (!cur.next_line(&t))
      throw MeshFormatError(cur.line(), "file ends after " + std::to_string(f) + " of " + std::to_string(nf) +
                                            " faces");
    const std::size_t k = count(t[0], cur.line(), "face vertex count");
    if (t.size() < k + 1)
      throw MeshFormatError(cur.line(), "face of " + std::to_string(k) + " vertices lists only " +
                                            std::to_string(t.size() - 1));
    std::vector<std::size_t> polygon;
    polygon.reserve(k);
    for (std::size_t j = 1; j <= k; ++j) polygon.push_back(vertex_index(t[j], cur.line(), nv));
    soup.polygons.push_back(std::move(polygon));
  }
  return soup;
}

// ASCII STL: `solid [name]`, then facets `facet normal nx ny nz / outer loop
// / vertex x y z (three times) / endloop / endfacet`, then `endsolid
// [name]` (several solids may follow one another). The stated normal is
// ignored: the orientation comes from the vertex order, as in CGAL. STL
// repeats a shared vertex in every facet; exactly equal points are merged
// into one vertex (as CGAL's reader does), which is what makes the mesh
// closed.
PolygonSoup3 read_stl_text(std::istream& in) {
  TokenCursor cur(in, false);
  PolygonSoup3 soup;
  std::map<Vec3Q, std::size_t> index;
  std::string_view tok;
  bool any_solid = false;
  while (cur.next_token(&tok)) {
    if (tok != "solid") throw MeshFormatError(cur.line(), "expected `solid`, found " + line_reader::quote(tok));
    any_solid = true;
    cur.skip_rest_of_line();
    for (;;) {
      tok = cur.expect_token("`facet` or `endsolid`");
      if (tok == "endsolid") {
        cur.skip_rest_of_line();
        break;
      }
      if (tok != "facet") throw MeshFormatError(cur.line(), "expected `facet`, found " + line_reader::quote(tok));
      if (cur.expect_token("`normal`") != "normal") throw MeshFormatError(cur.line(), "expected `normal`");
      for (int k = 0; k < 3; ++k) cur.expect_token("a normal coordinate");
      if (cur.expect_token("`outer`") != "outer" || cur.expect_token("`loop`") != "loop")
        throw MeshFormatError(cur.line(), "expected `outer loop`");
      std::vector<std::size_t> polygon;
      for (;;) {
        tok = cur.expect_token("`vertex` or `endloop`");
        if (tok == "endloop") break;
        if (tok != "vertex") throw MeshFormatError(cur.line(), "expected `vertex`, found " + line_reader::quote(tok));
        Vec3Q p;
        for (int k = 0; k < 3; ++k) p[k] = coordinate(cur.expect_token("a vertex coordinate"), cur.line(), "coordinate");
        const auto [it, inserted] = index.emplace(std::move(p), soup.points.size());
        if (inserted) soup.points.push_back(it->first);
        polygon.push_back(it->second);
      }
      if (polygon.size() != 3)
        throw MeshFormatError(cur.line(), "a facet has " + std::to_string(polygon.size()) +
                                              " vertices (STL facets are triangles)");
      if (cur.expect_token("`endfacet`") != "endfacet") throw MeshFormatError(cur.line(), "expected `endfacet`");
      soup.polygons.push_back(std::move(polygon));
    }
  }
  if (!any_solid) throw MeshFormatError(0, "empty file (no `solid`)");
  return soup;
}

namespace {

struct PlyProperty {
  std::string name;
  bool list = false;
};
struct PlyElement {
  std::string name;
  std::size_t count = 0;
  std::vector<PlyProperty> properties;
};

}  // namespace

// ASCII PLY: the header (`ply`, `format ascii 1.0`, `comment`/`obj_info`
// lines, `element NAME N` each followed by its `property TYPE NAME` and
// `property list CTYPE ITYPE NAME` lines, `end_header`), then every element's
// items in header order, one value a scalar property, a count and that many
// values a list. The vertex element needs x, y, z; the face element a list
// named vertex_indices (or vertex_index). Other elements and properties are
// read past.
PolygonSoup3 read_ply_text(std::istream& in) {
  TokenCursor cur(in, false);
  std::vector<std::string_view> t;
  if (!cur.next_line(&t) || t[0] != "ply") throw MeshFormatError(cur.line(), "not a PLY file (no `ply` line)");
  std::vector<PlyElement> elements;
  bool format_seen = false;
  for (;;) {
    if (!cur.next_line(&t)) throw MeshFormatError(cur.line(), "file ends inside the header (no `end_header`)");
    if (t[0] == "end_header") break;
    if (t[0] == "comment" || t[0] == "obj_info") continue;
    if (t[0] == "format") {
      if (t.size() < 2 || t[1] != "ascii") throw MeshFormatError(cur.line(), "not an ASCII PLY format line");
      format_seen = true;
    } else if (t[0] == "element") {
      if (t.size() != 3) throw MeshFormatError(cur.line(), "expected `element NAME COUNT`");
      elements.push_back({std::string(t[1]), count(t[2], cur.line(), "element count"), {}});
    } else if (t[0] == "property") {
      if (elements.empty()) throw MeshFormatError(cur.line(), "a property before any element");
      const bool list = t.size() >= 2 && t[1] == "list";
      if (t.size() != (list ? 5u : 3u)) throw MeshFormatError(cur.line(), "malformed property line");
      elements.back().properties.push_back({std::string(t.back()), list});
    } else {
      throw MeshFormatError(cur.line(), "unknown header line " + line_reader::quote(t[0]));
    }
  }
  if (!format_seen) throw MeshFormatError(cur.line(), "the header has no `format` line");
  PolygonSoup3 soup;
  std::size_t vertices = 0;
  bool have_vertices = false, have_faces = false;
  for (const PlyElement& e : elements) {
    const bool is_vertex = e.name == "vertex" || e.name == "vertices";
    const bool is_face = e.name == "face" || e.name == "faces";
    int xyz[3] = {-1, -1, -1};
    int face_list = -1;
    for (std::size_t k = 0; k < e.properties.size(); ++k) {
      const PlyProperty& p = e.properties[k];
      if (is_vertex && !p.list && (p.name == "x" || p.name == "y" || p.name == "z")) xyz[p.name[0] - 'x'] = int(k);
      if (is_face && p.list && (p.name == "vertex_indices" || p.name == "vertex_index")) face_list = int(k);
    }
    if (is_vertex) {
      if (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0)
        throw MeshFormatError(0, "the vertex element lacks an x, y or z property");
      have_vertices = true;
      vertices = e.count;
      soup.points.reserve(std::min(e.count, kReserveCap));
    }
    if (is_face) {
      if (face_list < 0) throw MeshFormatError(0, "the face element has no vertex_indices list");
      if (!have_vertices) throw MeshFormatError(0, "the face element comes before the vertex element");
      have_faces = true;
      soup.polygons.reserve(std::min(e.count, kReserveCap));
    }
    for (std::size_t item = 0; item < e.count; ++item) {
      Vec3Q point;
      std::vector<std::size_t> polygon;
      for (std::size_t k = 0; k < e.properties.size(); ++k) {
        if (e.properties[k].list) {
          const std::size_t n = count(cur.expect_token("a list count"), cur.line(), "list count");
          if (int(k) == face_list) polygon.reserve(std::min(n, kReserveCap));
          for (std::size_t j = 0; j < n; ++j) {
            const std::string_view v = cur.expect_token("a list value");
            if (int(k) == face_list) polygon.push_back(vertex_index(v, cur.line(), vertices));
          }
        } else {
          const std::string_view v = cur.expect_token("a property value");
          for (int a = 0; a < 3; ++a)
            if (is_vertex && int(k) == xyz[a]) point[a] = coordinate(v, cur.line(), "coordinate");
        }
      }
      if (is_vertex) soup.points.push_back(std::move(point));
      if (is_face) soup.polygons.push_back(std::move(polygon));
    }
  }
  if (!have_vertices || !have_faces) throw MeshFormatError(0, "the file has no vertex or no face element");
  return soup;
}

}  // namespace fc
