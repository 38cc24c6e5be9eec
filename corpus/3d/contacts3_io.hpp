// Reading and writing `.contacts3` files: contacts sampled on a 3D object,
// one `x y z nx ny nz` line each (point, inward normal), every number an
// exact rational (docs/input.md, ".contacts3"). The line rules are those of
// every corpus reader (corpus/line_reader.hpp): `#` comments, blank lines
// ignored, spaces or tabs, CRLF, a byte order mark, NUL bytes and invalid
// UTF-8 refused, every bad line reported as `file:line: reason`. Bad means:
// not 6 tokens, an unparsable number, a zero normal.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "corpus/3d/triangle_mesh.hpp"
#include "corpus/line_reader.hpp"  // ReadError

namespace fc {

struct Contact3Line {
  SurfaceContact3 contact;  // face is 0: the file does not record it
  std::size_t line_number;  // 1-based
};

struct ContactsRead3 {
  std::vector<Contact3Line> contacts;  // the good lines, in file order
  // The bad lines in file order, then at most one line-0 error: the file
  // could not be opened or read, or it holds no contact line ("no contacts").
  std::vector<ReadError> errors;
  bool ok() const { return errors.empty(); }
};

ContactsRead3 read_contacts3(std::istream& in, const std::string& name);
ContactsRead3 read_contacts3_file(const std::string& path);

// One line, or nullopt with the reason in *why (a blank or comment-only line:
// nullopt with *is_blank = true). Throws nothing.
std::optional<SurfaceContact3> parse_contact3_line(std::string_view line, std::string* why = nullptr,
                                                   bool* is_blank = nullptr);

// `header_comment` as `#` lines, then one lossless line per contact
// (format_rational), so the file reads back to the very contacts.
void write_contacts3(std::ostream& out, const std::vector<SurfaceContact3>& contacts,
                     const std::string& header_comment = "");

}  // namespace fc
