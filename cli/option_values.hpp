// Parsing of option values shared by the subcommands, so every command
// accepts and refuses the same spellings.
#pragma once

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <string>

namespace fc::cli {

// A decimal count in [lo, hi] (lo >= 0): digits only, no sign, no spaces.
inline bool parse_count(const std::string& s, long long lo, long long hi, long long& v) {
  if (s.empty() || s.size() > 19) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  errno = 0;
  char* end = nullptr;
  const unsigned long long x = std::strtoull(s.c_str(), &end, 10);
  if (errno != 0 || *end != '\0' || x > static_cast<unsigned long long>(hi) || static_cast<long long>(x) < lo)
    return false;
  v = static_cast<long long>(x);
  return true;
}

}  // namespace fc::cli
