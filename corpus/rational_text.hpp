// Exact text form of one number of a corpus file (docs/input.md,
// "Numbers"): every token denotes an exact rational, so parsing never goes
// through a double, and formatting is lossless so a corpus written by a
// generator reads back to the very grasp it generated.
#pragma once

#include <gmpxx.h>

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace fc {

// Limits that keep a hostile token from costing unbounded time or memory.
// 10^100000 and 2^400000 are a few tens of kilobytes each as GMP integers.
inline constexpr std::size_t kMaxRationalTokenLength = 100000;
inline constexpr long kMaxDecimalExponent = 100000;  // |e| in 1.5e-3
inline constexpr long kMaxBinaryExponent = 400000;   // |p| in 0x1.8p-1

// Parses one token exactly. Accepted forms (an optional leading + or - on all):
//   integer    -3  +7  007
//   decimal    0.125  -1.5e-3  1E10  .5  5.
//   fraction   1120/6351  -2/4          (integers; unsigned nonzero
//                                         denominator; result canonicalized)
//   hexfloat   0x1.8p-1  -0X.8P3  0x10  0x1.8   (C99; the p-exponent is
//                                         optional, as for strtod)
// Everything else is rejected with a one-line reason in *why (if given):
// empty, junk, trailing garbage, whitespace or NUL inside, nan/inf/infinity in
// any case, a zero denominator, an exponent beyond the limits above
// ("exponent out of range"), a token longer than kMaxRationalTokenLength.
// Never throws on bad input and never builds an mpq from a NaN or infinity.
// Mantissas of at most 19 decimal or 16 hexadecimal significant digits (every
// double as a hexfloat, every integer below 10^19, most short decimals and
// fractions) are built from a machine word with a few mpz calls, without
// GMP's string conversion; longer ones go through it. The value is the same
// canonical rational either way.
std::optional<mpq_class> parse_rational(std::string_view token, std::string* why = nullptr);

// As parse_rational, into `out`, whose limbs are reused: a reader that
// parses line after line into the same numbers stops allocating once they
// are large enough. A rejected token leaves `out` as it was.
bool parse_rational_into(std::string_view token, mpq_class& out, std::string* why = nullptr);

// The same parser with every value built through GMP's string conversion:
// the reference the machine-word path is tested against (same acceptance,
// same reasons, same values). Slower; not for readers.
std::optional<mpq_class> parse_rational_general(std::string_view token, std::string* why = nullptr);

// Lossless text that parse_rational reads back to the same value:
//   an integer                        as a decimal integer      (-3, 0)
//   a dyadic (denominator 2^k, k > 0)  as a normalized hexfloat  (0x1.8p-1)
//   anything else                     as p/q in lowest terms    (1/3)
// The hexfloat is exact at any size (0x1p-1100 is not a double, and is fine);
// its exponent always carries a sign, as C's %a prints it. A form longer than
// kMaxRationalTokenLength (2^400000 in decimal, 10^-100000 as p/q) gives way
// to the shortest of the hexfloat and `m e k` (= m * 10^k) that states the
// number, so whatever parse_rational read, it reads back.
std::string format_rational(const mpq_class& q);

}  // namespace fc
