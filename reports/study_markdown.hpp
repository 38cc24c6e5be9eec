// The cells and rows of the study's Markdown tables (ours and the paper
// comparison), so that both print a count, a ratio or a time alike.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace fc {

// A count with separators, "-" for zero (the paper's way of saying no error).
std::string dash(std::uint64_t v);
// A percentage: one decimal below 10, none above; "n/a" if not finite.
std::string pct_text(double v);
// Seconds with three significant digits in fixed notation: 0.0123, 0.0000509.
std::string seconds_text(double v);
// Microseconds per test, three decimals; "n/a" for no test.
std::string us_per_test(double seconds, std::uint64_t tests);
// parts joined by sep.
std::string join(const std::vector<std::string>& parts, const std::string& sep);

// One table row, and a header row with its alignment line (first column
// left, the others right).
void markdown_row(std::ostream& out, const std::vector<std::string>& cells);
void markdown_header(std::ostream& out, const std::vector<std::string>& cells);

}  // namespace fc
