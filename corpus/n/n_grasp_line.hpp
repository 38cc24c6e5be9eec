// The `n` line kind of `.grasps` files (docs/input.md, "N planar contacts"):
//
//     n N  x1 y1 nx1 ny1 mu1  ...  xN yN nxN nyN muN  [expected]
//
// N from kMinContactsN to kMaxContactsN, then exactly 5 N numbers and the
// optional exact verdict (0 or 1). Every number is an exact rational
// (corpus/rational_text.hpp); a zero normal or a negative mu makes the line
// bad, mu = 0 is a frictionless contact. The `.grasps` reader hands a line
// whose first token is `n` to parse_n_grasp_tokens; the rest of the line
// machinery (comments, UTF-8, CRLF, messages) is the reader's.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "corpus/line_reader.hpp"
#include "corpus/n/n_grasp.hpp"

namespace fc {

// `tokens` is the whole split line, tokens[0] being `n`. A bad line gives
// nullopt and a one-line reason in *why (may be null).
std::optional<NGrasp> parse_n_grasp_tokens(const std::vector<line_reader::Token>& tokens, std::string* why);

// One `n` line ending in '\n', every number lossless (format_rational), so
// that it reads back to the same grasp. A cone-form contact has no `n` line
// form (its edges are not n +- mu rot90(n) for a rational mu in general):
// std::invalid_argument. Like the three-contact writer, it writes what it
// is given, even a grasp the reader refuses (no contacts, mu < 0).
void write_n_grasp_line(std::ostream& out, const NGrasp& g);

}  // namespace fc
