// Number and name text for the readable outputs (tables, figures), shared by
// every writer so that all of them print alike. (CSV quoting is
// support/csv.hpp's; JSON is nlohmann-json's, support/json_text.hpp.)
#pragma once

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace fc {

// v with `digits` digits after the point; "n/a" for NaN and the infinities.
inline std::string fixed_text(double v, int digits) {
  if (!std::isfinite(v)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// v with thousands separators: 1,313,400.
inline std::string thousands(std::uint64_t v) {
  std::string digits = std::to_string(v), out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

// s in ASCII lower case (kernel names are matched case-insensitively).
inline std::string ascii_lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace fc
