// CSV text as RFC 4180 quotes it, for every table the tools write: a field
// that holds a comma, a double quote, CR or LF is enclosed in double quotes
// with each double quote doubled; any other field is written as it is, so
// numbers and plain names stay bare. Rows end with '\n' (not RFC 4180's CRLF)
// because every reader the project meets (Python's csv, pandas, spreadsheets,
// awk on plain rows) takes LF, and the files are diffed on Unix.
#pragma once

#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace fc {

// Whether RFC 4180 requires the field to be quoted.
inline bool csv_needs_quotes(std::string_view field) {
  return field.find_first_of(",\"\r\n") != std::string_view::npos;
}

// The field as it appears in a CSV row.
inline std::string csv_field(std::string_view field) {
  if (!csv_needs_quotes(field)) return std::string(field);
  std::string out = "\"";
  for (char c : field) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
  return out;
}

// v as a CSV number, 9 significant digits; an empty field for NaN and the
// infinities (no number to give).
inline std::string csv_number(double v) {
  if (!std::isfinite(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

// One row: the fields, each through csv_field, separated by commas, then '\n'.
inline void write_csv_row(std::ostream& out, const std::vector<std::string>& fields) {
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i) out << ',';
    out << csv_field(fields[i]);
  }
  out << '\n';
}

}  // namespace fc
