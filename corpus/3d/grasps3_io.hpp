// Reading and writing `.grasps3` corpus files: spatial three-contact grasps
// (the input contract: docs/input.md, "3D grasps"). The line machinery is the
// `.grasps` reader's (corpus/line_reader.hpp): one grasp a line, `#`
// comments, blank lines ignored, spaces or tabs between tokens, CRLF, a
// UTF-8 byte order mark, NUL bytes and invalid UTF-8 rejected, every number
// an exact rational in any form corpus/rational_text.hpp reads, a token
// capped at kMaxRationalTokenLength, every bad line reported as
// `file:line: reason`.
//
// Line kinds (`expected`, optional, is the exact verdict, `0` or `1`):
//   circular   x1 y1 z1 nx1 ny1 nz1  x2 y2 z2 nx2 ny2 nz2  x3 y3 z3 nx3 ny3 nz3  mu  [expected]
//              19 or 20 tokens: inward normals, one mu shared by all contacts.
//   edges      edges K  x1 y1 z1 e1.1x e1.1y e1.1z .. e1.Kx e1.Ky e1.Kz  x2 y2 z2 ..  x3 y3 z3 ..  [expected]
//              the word `edges`, the edge count K (an integer from 1 to 64),
//              then 3(3 + 3K) tokens: each contact's position and then its
//              K edge directions (polyhedral cones; K = 1 is frictionless).
// Messages name a polyhedral number as e<contact>.<edge><axis>, e.g. e2.5y.
//
// Bad means: a wrong token count (for K, too), an unparsable token (NaN and
// infinity included), a zero normal, mu <= 0, K not an integer from 1 to 64,
// a zero edge, edges that do not lie in an open half-space (not a pointed
// cone: some nonnegative combination of them is zero, decided exactly by
// corpus/3d/pointed_cone.hpp), an expected verdict other than 0 or 1, a NUL
// byte or invalid UTF-8.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "corpus/3d/grasp3.hpp"
#include "corpus/line_reader.hpp"  // ReadError, ReadEntry

namespace fc {

struct Grasp3Line {
  Grasp3 grasp;
  std::size_t line_number;  // 1-based
};

// As ReadResult of the `.grasps` reader, for 3D grasps.
struct ReadResult3 {
  std::vector<Grasp3Line> grasps;  // the good lines, in file order
  // The bad lines, in file order, then at most one error about the whole file
  // (line 0): it could not be opened or read, or it holds no grasp line and
  // no bad line at all ("no grasps").
  std::vector<ReadError> errors;
  // Every grasp line and bad line in file order (not the line-0 errors).
  std::vector<ReadEntry> entries;

  bool ok() const { return errors.empty(); }
};

// Reads the whole stream, collecting every bad line rather than stopping at
// the first. `name` is the file name the errors carry.
ReadResult3 read_grasps3(std::istream& in, const std::string& name);

// As read_grasps3; a file that cannot be opened or read (missing, a
// directory, no permission) is one ReadError with line 0.
ReadResult3 read_grasps3_file(const std::string& path);

// Parses one line (without its newline; a trailing CR is allowed). A blank or
// comment-only line gives nullopt with *is_blank = true; a bad line gives
// nullopt with *is_blank = false and the reason in *why. Either pointer may be
// null. Throws nothing.
std::optional<Grasp3> parse_grasp3_line(std::string_view line, std::string* why = nullptr,
                                        bool* is_blank = nullptr);

// As parse_grasp3_line, for a reader that splits the file itself
// (corpus/stream_reader.hpp): `column_base` bytes (a byte order mark) were
// cut off the line, so message columns are the file's; a good line's grasp
// is moved into `out`. False for a blank or bad line (as parse_grasp3_line's
// nullopt; `out` is then unchanged). A std::bad_alloc is the caller's to turn
// into "out of memory". Safe to call from several threads at once.
bool parse_grasp3_file_line(std::string_view line, std::size_t column_base, Grasp3& out, std::string* why,
                            bool* is_blank);

// Writes one grasp as one line ending in '\n', every number lossless
// (format_rational):
//   - every contact circular with one shared mu: a circular line;
//   - every contact polyhedral: an edges line with K the largest edge count;
//     a contact with fewer edges has its last edge repeated up to K (the same
//     cone exactly; it reads back with the repeats);
//   - anything else has no exact line and is refused with
//     std::invalid_argument, the stream untouched: circular contacts with
//     different mus (a circular line carries one mu), a mix of circular and
//     polyhedral contacts (a circular cone is no polyhedral cone, so there
//     are no exact edges to write), or a polyhedral contact without edges.
// Otherwise the grasp is written as it is, even if it is one the reader
// rejects (mu <= 0, a zero normal, more than 64 edges, ...).
void write_grasp3_line(std::ostream& out, const Grasp3& g);

// Writes `header_comment` (each of its lines prefixed by "# ", if not empty)
// and then one line per grasp. Throws as write_grasp3_line; every grasp is
// checked before the first byte is written.
void write_grasps3(std::ostream& out, const std::vector<Grasp3>& gs,
                   const std::string& header_comment = "");

}  // namespace fc
