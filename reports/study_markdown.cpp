#include "reports/study_markdown.hpp"

#include <algorithm>
#include <cmath>
#include <ostream>

#include "support/text_formats.hpp"

namespace fc {

std::string dash(std::uint64_t v) { return v == 0 ? "-" : thousands(v); }

std::string pct_text(double v) { return std::isfinite(v) ? fixed_text(v, v < 10 ? 1 : 0) : "n/a"; }

std::string seconds_text(double v) {
  if (!std::isfinite(v)) return "n/a";
  if (v >= 0.1 || v <= 0) return fixed_text(v, 3);
  return fixed_text(v, std::min(12, 2 - static_cast<int>(std::floor(std::log10(v)))));
}

std::string us_per_test(double seconds, std::uint64_t tests) {
  return tests ? fixed_text(seconds / tests * 1e6, 3) : "n/a";
}

std::string join(const std::vector<std::string>& parts, const std::string& sep) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) out += (i ? sep : "") + parts[i];
  return out;
}

void markdown_row(std::ostream& out, const std::vector<std::string>& cells) {
  out << '|';
  for (const std::string& c : cells) out << ' ' << c << " |";
  out << '\n';
}

void markdown_header(std::ostream& out, const std::vector<std::string>& cells) {
  markdown_row(out, cells);
  out << '|';
  for (std::size_t i = 0; i < cells.size(); ++i) out << (i == 0 ? ":---|" : "---:|");
  out << '\n';
}

}  // namespace fc
