// Reading and writing `.grasps` corpus files (docs/input.md, "Planar
// grasps"). One grasp a line; `#` starts a comment to the end of the line;
// blank and comment-only lines are ignored; tokens are separated by spaces or
// tabs; a line may end in CRLF; a UTF-8 byte order mark at the very start of a
// file is skipped. Every number is read exactly (corpus/rational_text.hpp).
//
// Line kinds (`expected`, optional, is the exact verdict, `0` or `1`):
//   plain   x1 y1 nx1 ny1  x2 y2 nx2 ny2  x3 y3 nx3 ny3  mu  [expected]
//           13 or 14 tokens; inward normals, one mu shared by all contacts.
//   mus     mus  x1 y1 nx1 ny1 mu1  x2 y2 nx2 ny2 mu2  x3 y3 nx3 ny3 mu3  [expected]
//           the word `mus`, then 15 or 16 tokens; a mu per contact.
//   cone    cone  x1 y1 lx1 ly1 rx1 ry1  ...  x3 y3 lx3 ly3 rx3 ry3  [expected]
//           the word `cone`, then 18 or 19 tokens; each contact's left and
//           right cone edge directions given directly.
//
// A bad line is an error naming its line and a one-line reason; nothing is
// silently skipped. Bad means: wrong token count, an unparsable token (NaN and
// infinity included), a zero normal, mu <= 0, a zero cone edge, cone edges in
// exactly opposite directions (a half-angle of 90 degrees is not a friction
// cone), an expected verdict other than 0 or 1, a NUL byte or invalid UTF-8
// anywhere in the line (comments included). Lines may be of any length; only
// a single token is capped (kMaxRationalTokenLength).
#pragma once

#include <array>
#include <cstddef>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "corpus/grasp.hpp"
#include "corpus/line_reader.hpp"  // ReadError, ReadEntry

namespace fc {

struct GraspLine {
  Grasp grasp;
  std::size_t line_number;  // 1-based
};

struct ReadResult {
  std::vector<GraspLine> grasps;  // the good lines, in file order
  // The bad lines, in file order, then at most one error about the whole file
  // (line 0): it could not be opened or read, or it holds no grasp line and
  // no bad line at all ("no grasps").
  std::vector<ReadError> errors;
  // Every grasp line and bad line in file order (not the line-0 errors), so a
  // caller can print a result or a marker per line:
  //   for (const ReadEntry& e : r.entries)
  //     if (e.is_grasp) use(r.grasps[e.index]); else mark(r.errors[e.index]);
  std::vector<ReadEntry> entries;

  bool ok() const { return errors.empty(); }
};

// Reads the whole stream, collecting every bad line rather than stopping at
// the first. `name` is the file name the errors carry.
ReadResult read_grasps(std::istream& in, const std::string& name);

// As read_grasps; a file that cannot be opened or read (missing, a directory,
// no permission) is one ReadError with line 0.
ReadResult read_grasps_file(const std::string& path);

// Parses one line (without its newline; a trailing CR is allowed). A blank or
// comment-only line gives nullopt with *is_blank = true; a bad line gives
// nullopt with *is_blank = false and the reason in *why. Either pointer may be
// null. Throws nothing.
std::optional<Grasp> parse_grasp_line(std::string_view line, std::string* why = nullptr,
                                      bool* is_blank = nullptr);

// As parse_grasp_line, for a reader that splits the file itself
// (corpus/stream_reader.hpp): `column_base` bytes (a byte order mark) were
// cut off the line, so message columns are the file's; the grasp is parsed
// into `out` in place, reusing its numbers' memory (a reader that keeps its
// grasps from line to line allocates almost nothing), and on a good line it is
// exactly the grasp parse_grasp_line gives. False for a blank or bad line (as
// parse_grasp_line's nullopt; `out` is then unspecified). A std::bad_alloc
// is the caller's to turn into "out of memory". Safe to call from several
// threads at once on different grasps.
bool parse_grasp_file_line(std::string_view line, std::size_t column_base, Grasp& out, std::string* why,
                           bool* is_blank);

// Writes one grasp as one line ending in '\n', every number lossless
// (format_rational). The kind is the simplest that states the grasp: plain
// when every contact is in normal form and all share one mu, else `mus` when
// every contact is in normal form, else `cone`; a normal-form contact on a
// cone line is written as its exact edges n ± mu*rot90(n), so it reads back as
// a cone-form contact with the same cone. The grasp is written as it is, even
// if it is one the reader rejects (mu <= 0, say).
void write_grasp_line(std::ostream& out, const Grasp& g);

// The contacts of a three-contact grasp in normal form as doubles, each
// meaning its exact binary value: contact-major x, y, nx, ny, mu.
using DoubleContacts = std::array<std::array<double, 5>, 3>;

// Appends to `out` the very line write_grasp_line writes for the exact grasp
// of these doubles (byte for byte), without making a rational: the writer of
// float64 arrays (the Python module's write_grasps), where the GMP route
// costs most of the time. The doubles must be finite.
void append_grasp_line(std::string& out, const DoubleContacts& contacts, const std::optional<bool>& expected);

// Writes `header_comment` (each of its lines prefixed by "# ", if not empty)
// and then one line per grasp.
void write_grasps(std::ostream& out, const std::vector<Grasp>& gs,
                  const std::string& header_comment = "");

}  // namespace fc
