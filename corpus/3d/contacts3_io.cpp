// The `.contacts3` reader and writer (format: corpus/3d/contacts3_io.hpp).
#include "corpus/3d/contacts3_io.hpp"

#include <istream>
#include <ostream>

#include "corpus/rational_text.hpp"

namespace fc {

namespace {

constexpr std::size_t kValues = 6;
const char* const kFields[kValues] = {"x", "y", "z", "nx", "ny", "nz"};

std::optional<SurfaceContact3> parse_line(std::string_view line, std::size_t column_base, std::string* why,
                                          bool* is_blank) {
  if (is_blank) *is_blank = false;
  std::string reason;
  auto tokens = line_reader::split_line(line, column_base, &reason);
  if (!tokens) {
    if (why) *why = reason;
    return std::nullopt;
  }
  if (tokens->empty()) {
    if (is_blank) *is_blank = true;
    return std::nullopt;
  }
  if (line_reader::is_unknown_keyword((*tokens)[0].text)) {
    if (why) *why = "unknown line kind " + line_reader::quote((*tokens)[0].text) + " (a line is x y z nx ny nz)";
    return std::nullopt;
  }
  if (tokens->size() != kValues) {
    if (why)
      *why = "wrong number of tokens: found " + std::to_string(tokens->size()) + ", expected 6 (x y z nx ny nz)";
    return std::nullopt;
  }
  SurfaceContact3 c;
  for (std::size_t i = 0; i < kValues; ++i) {
    auto v = parse_rational((*tokens)[i].text, &reason);
    if (!v) {
      if (why) *why = line_reader::bad_number(i + 1, kFields[i], (*tokens)[i], reason);
      return std::nullopt;
    }
    (i < 3 ? c.p[i] : c.n[i - 3]) = std::move(*v);
  }
  if (sgn(c.n[0]) == 0 && sgn(c.n[1]) == 0 && sgn(c.n[2]) == 0) {
    if (why) *why = "zero normal";
    return std::nullopt;
  }
  return c;
}

}  // namespace

std::optional<SurfaceContact3> parse_contact3_line(std::string_view line, std::string* why, bool* is_blank) {
  try {
    return parse_line(line, 0, why, is_blank);
  } catch (const std::bad_alloc&) {
    if (why) *why = "out of memory";
    if (is_blank) *is_blank = false;
    return std::nullopt;
  }
}

ContactsRead3 read_contacts3(std::istream& in, const std::string& name) {
  ContactsRead3 r;
  bool read_error = false;
  const std::size_t lines = line_reader::for_each_line(
      in,
      [&](std::size_t number, std::string_view line, std::size_t column_base) {
        std::string why;
        bool blank = false;
        std::optional<SurfaceContact3> c;
        try {
          c = parse_line(line, column_base, &why, &blank);
        } catch (const std::bad_alloc&) {
          why = "out of memory";
        }
        if (blank) return;
        if (c) r.contacts.push_back({std::move(*c), number});
        else r.errors.push_back({name, number, std::move(why)});
      },
      &read_error);
  if (read_error) r.errors.push_back({name, 0, "read error after line " + std::to_string(lines)});
  else if (r.contacts.empty() && r.errors.empty()) r.errors.push_back({name, 0, "no contacts"});
  return r;
}

ContactsRead3 read_contacts3_file(const std::string& path) {
  return line_reader::read_file<ContactsRead3>(
      path, [](std::istream& in, const std::string& name) { return read_contacts3(in, name); });
}

void write_contacts3(std::ostream& out, const std::vector<SurfaceContact3>& contacts,
                     const std::string& header_comment) {
  line_reader::write_comment(out, header_comment);
  for (const SurfaceContact3& c : contacts)
    out << format_rational(c.p[0]) << ' ' << format_rational(c.p[1]) << ' ' << format_rational(c.p[2]) << ' '
        << format_rational(c.n[0]) << ' ' << format_rational(c.n[1]) << ' ' << format_rational(c.n[2]) << '\n';
}

}  // namespace fc
