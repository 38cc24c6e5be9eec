// How the verdict-agreement harness turns raw fuzzer bytes into a `.grasps`
// line (and how the seed writer turns a grasp back into bytes). The harness
// never builds a grasp from the bytes itself: it writes the line's text and
// lets the reader parse it, so that NaN, infinities, zero normals and mu <= 0
// reach the very validation a corpus file goes through, and only a grasp the
// reader accepted reaches the kernels.
//
// Byte layout (missing bytes read as 0, extra bytes are ignored):
//
//   byte 0   bits 0-1  number mode (NumberMode)
//            bits 2-3  line kind: 0 plain, 1 mus, 2 cone, 3 plain
//            bits 4-5  spelling of a double (DoubleSpelling)
//   byte 1   MPFR precision of the Mpfr<0> run: 2 + byte % 127 bits
//   ScaledSmall only: bytes 2-3 and 4-5, little-endian int16 each, give the
//            exponents k (positions) and j (directions: normals, cone edges),
//            reduced to [-1100, 1100]
//   then the line's numbers in line order (13 plain, 15 mus, 18 cone), each:
//     RawDoubles      8 bytes, the little-endian IEEE bit pattern: every
//                     double occurs, NaN, infinities, subnormals, -0 included
//     SmallFractions  1 byte (small_value): n/d with n in [-8, 7] and d in
//                     {1, 2, 3, 4, 5, 8}, where collinear contacts, repeated
//                     contacts, zero torques and concurrent lines are frequent
//     Mixed           a tag byte, then by tag % 4:
//                       0  1 byte, a small fraction
//                       1  8 bytes, a raw double
//                       2  2 bytes, +-2^e with e in [-1074, 1023] (sign: tag bit 2)
//                       3  2 bytes, a small fraction rounded to a double and
//                          moved by a signed number of ulps (the second byte,
//                          int8): near-degenerate inputs, where error bounds
//                          are really tested
//     ScaledSmall     1 byte, a small fraction; positions are multiplied by
//                     2^k and directions by 2^j (mu is left alone), which
//                     does not change the exact verdict, so the harness also
//                     checks that invariance against the unscaled line.
#pragma once

#include <gmpxx.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "corpus/rational_text.hpp"
#include "predicates/number_types.hpp"

namespace fc::fuzz {

enum class NumberMode : std::uint8_t { RawDoubles = 0, SmallFractions = 1, Mixed = 2, ScaledSmall = 3 };
enum class LineKind : std::uint8_t { Plain, Mus, Cone };
// How a finite double is written. All are exact: printf's %a is, and glibc's
// %e prints the exact decimal expansion once the precision is large enough
// (a double has at most 767 significant decimal digits).
enum class DoubleSpelling : std::uint8_t { FormatRational = 0, PrintfHex = 1, ExactDecimal = 2, Alternating = 3 };

// What a number of the line is to its contact; it decides how ScaledSmall
// scales it and what the validity rules ask of it.
enum class Role : std::uint8_t { Position, Direction, Mu };

inline constexpr long kMaxScaleExponent = 1100;
inline constexpr int kSmallDenominators[16] = {1, 1, 1, 1, 1, 1, 1, 1, 2, 2, 2, 3, 3, 4, 5, 8};

inline std::size_t number_count(LineKind k) { return k == LineKind::Plain ? 13 : k == LineKind::Mus ? 15 : 18; }
inline const char* keyword(LineKind k) { return k == LineKind::Plain ? "" : k == LineKind::Mus ? "mus" : "cone"; }
inline std::size_t per_contact(LineKind k) { return k == LineKind::Plain ? 4 : k == LineKind::Mus ? 5 : 6; }

inline Role role(LineKind k, std::size_t index) {
  if (k == LineKind::Plain && index == 12) return Role::Mu;
  const std::size_t field = index % per_contact(k);
  if (field < 2) return Role::Position;
  if (k == LineKind::Mus && field == 4) return Role::Mu;
  return Role::Direction;
}

// One number of the line: its text and, if it has one, its exact value.
struct DecodedNumber {
  std::string text;
  std::optional<mpq_class> value;  // nullopt: NaN or an infinity, not a rational
};

struct DecodedGraspLine {
  NumberMode mode = NumberMode::RawDoubles;
  LineKind kind = LineKind::Plain;
  int mpfr_bits = 2;
  long position_exponent = 0, direction_exponent = 0;  // ScaledSmall only
  std::vector<DecodedNumber> numbers;                  // in line order
  std::vector<mpq_class> unscaled;                     // ScaledSmall only: before scaling

  std::string line() const { return join(numbers_text(numbers)); }
  // ScaledSmall: the same line with k = j = 0.
  std::string unscaled_line() const {
    std::vector<std::string> t;
    for (const mpq_class& q : unscaled) t.push_back(format_rational(q));
    return join(t);
  }

 private:
  static std::vector<std::string> numbers_text(const std::vector<DecodedNumber>& ns) {
    std::vector<std::string> t;
    for (const DecodedNumber& n : ns) t.push_back(n.text);
    return t;
  }
  std::string join(const std::vector<std::string>& tokens) const {
    std::string out = keyword(kind);
    for (const std::string& t : tokens) {
      if (!out.empty()) out += ' ';
      out += t;
    }
    return out;
  }
};

// Reads the fuzzer's bytes front to back; past the end every byte is 0, so
// every input, even the empty one, decodes to some line.
class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  std::uint16_t u16() {
    const std::uint16_t lo = byte();
    return static_cast<std::uint16_t>(lo | (byte() << 8));
  }
  std::uint64_t u64() {
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(byte()) << (8 * i);
    return v;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

inline double double_from_bits(std::uint64_t bits) {
  double d;
  std::memcpy(&d, &bits, sizeof d);
  return d;
}

inline long scale_exponent(std::uint16_t raw) {
  return static_cast<long>(static_cast<std::int16_t>(raw)) % (kMaxScaleExponent + 1);
}

inline mpq_class small_value(std::uint8_t b) {
  mpq_class q((b >> 4) - 8, kSmallDenominators[b & 15]);
  q.canonicalize();
  return q;
}

// As the byte states it, unreduced ("-6/8", "0/3"), so the reader's
// canonicalization is part of what is exercised.
inline std::string small_text(std::uint8_t b) {
  const int n = (b >> 4) - 8, d = kSmallDenominators[b & 15];
  return d == 1 ? std::to_string(n) : std::to_string(n) + "/" + std::to_string(d);
}

inline std::string printf_text(const char* format, double d) {
  const int size = std::snprintf(nullptr, 0, format, d);
  std::string out(static_cast<std::size_t>(size) + 1, '\0');
  std::snprintf(out.data(), out.size(), format, d);
  out.resize(static_cast<std::size_t>(size));
  return out;
}

// A double as the line states it. A non-finite one gets a spelling that
// printf, numpy or JavaScript would print; the reader must refuse all of them.
inline DecodedNumber double_number(double d, DoubleSpelling spelling, std::size_t index) {
  if (spelling == DoubleSpelling::Alternating) spelling = static_cast<DoubleSpelling>(index % 3);
  if (!std::isfinite(d)) {
    if (spelling == DoubleSpelling::FormatRational)
      return {std::isnan(d) ? "NaN" : d > 0 ? "Infinity" : "-Infinity", std::nullopt};
    return {printf_text("%a", d), std::nullopt};  // inf, -inf, nan, -nan
  }
  const mpq_class exact(d);  // exact for every finite double
  switch (spelling) {
    case DoubleSpelling::PrintfHex: return {printf_text("%a", d), exact};
    case DoubleSpelling::ExactDecimal: return {printf_text("%.800e", d), exact};
    default: return {format_rational(exact), exact};
  }
}

inline DecodedNumber rational_number(const mpq_class& q) { return {format_rational(q), q}; }

inline double nudged(double d, int ulps) {
  const double toward = ulps < 0 ? -INFINITY : INFINITY;
  for (int i = 0; i < (ulps < 0 ? -ulps : ulps); ++i) d = std::nextafter(d, toward);
  return d;
}

inline DecodedGraspLine decode_grasp_line(const std::uint8_t* data, std::size_t size) {
  ByteReader in(data, size);
  DecodedGraspLine out;
  const std::uint8_t header = in.byte();
  out.mode = static_cast<NumberMode>(header & 3);
  const int kind = (header >> 2) & 3;
  out.kind = kind == 1 ? LineKind::Mus : kind == 2 ? LineKind::Cone : LineKind::Plain;
  const auto spelling = static_cast<DoubleSpelling>((header >> 4) & 3);
  out.mpfr_bits = 2 + in.byte() % 127;
  if (out.mode == NumberMode::ScaledSmall) {
    out.position_exponent = scale_exponent(in.u16());
    out.direction_exponent = scale_exponent(in.u16());
  }

  const std::size_t count = number_count(out.kind);
  for (std::size_t i = 0; i < count; ++i) {
    switch (out.mode) {
      case NumberMode::RawDoubles:
        out.numbers.push_back(double_number(double_from_bits(in.u64()), spelling, i));
        break;
      case NumberMode::SmallFractions: {
        const std::uint8_t b = in.byte();
        out.numbers.push_back({small_text(b), small_value(b)});
        break;
      }
      case NumberMode::Mixed: {
        const std::uint8_t tag = in.byte();
        switch (tag & 3) {
          case 0: {
            const std::uint8_t b = in.byte();
            out.numbers.push_back({small_text(b), small_value(b)});
            break;
          }
          case 1: out.numbers.push_back(double_number(double_from_bits(in.u64()), spelling, i)); break;
          case 2: {
            const int e = -1074 + static_cast<int>(in.u16() % 2098);
            const double d = std::ldexp((tag & 4) ? -1.0 : 1.0, e);
            out.numbers.push_back(double_number(d, spelling, i));
            break;
          }
          default: {
            const double base = nearest_double(small_value(in.byte()));
            const int ulps = static_cast<std::int8_t>(in.byte());
            out.numbers.push_back(double_number(nudged(base, ulps), spelling, i));
            break;
          }
        }
        break;
      }
      case NumberMode::ScaledSmall: {
        const mpq_class q = small_value(in.byte());
        out.unscaled.push_back(q);
        const Role r = role(out.kind, i);
        const long e = r == Role::Position ? out.position_exponent
                       : r == Role::Direction ? out.direction_exponent : 0;
        mpq_class scaled = q;
        if (e >= 0) mpq_mul_2exp(scaled.get_mpq_t(), q.get_mpq_t(), static_cast<mp_bitcnt_t>(e));
        else mpq_div_2exp(scaled.get_mpq_t(), q.get_mpq_t(), static_cast<mp_bitcnt_t>(-e));
        out.numbers.push_back(rational_number(scaled));
        break;
      }
    }
  }
  return out;
}

// The input rules of docs/input.md, restated here independently of the reader:
// every number finite, every normal nonzero, every mu > 0, every cone edge
// nonzero and no cone with edges in exactly opposite directions. The harness
// requires the reader to accept the line exactly when this holds.
inline bool states_valid_grasp(const DecodedGraspLine& d) {
  for (const DecodedNumber& n : d.numbers)
    if (!n.value) return false;
  const std::size_t per = per_contact(d.kind);
  for (std::size_t c = 0; c < 3; ++c) {
    auto v = [&](std::size_t field) -> const mpq_class& { return *d.numbers[c * per + field].value; };
    if (d.kind == LineKind::Cone) {
      const mpq_class &lx = v(2), &ly = v(3), &rx = v(4), &ry = v(5);
      if (sgn(lx) == 0 && sgn(ly) == 0) return false;
      if (sgn(rx) == 0 && sgn(ry) == 0) return false;
      if (lx * ry == ly * rx && sgn(mpq_class(lx * rx + ly * ry)) < 0) return false;
    } else {
      if (sgn(v(2)) == 0 && sgn(v(3)) == 0) return false;
      const mpq_class& mu = d.kind == LineKind::Mus ? v(4) : *d.numbers[12].value;
      if (sgn(mu) <= 0) return false;
    }
  }
  return true;
}

// The other direction, for the seed writer: bytes that decode to a line.
class GraspBytesWriter {
 public:
  GraspBytesWriter(NumberMode mode, LineKind kind, DoubleSpelling spelling = DoubleSpelling::FormatRational,
                   int mpfr_bits = 53) {
    const int k = kind == LineKind::Mus ? 1 : kind == LineKind::Cone ? 2 : 0;
    bytes_.push_back(static_cast<std::uint8_t>(static_cast<int>(mode) | k << 2 | static_cast<int>(spelling) << 4));
    bytes_.push_back(static_cast<std::uint8_t>((mpfr_bits - 2) % 127));
  }
  // ScaledSmall: right after the constructor.
  void scale_exponents(int k, int j) {
    u16(static_cast<std::uint16_t>(static_cast<std::int16_t>(k)));
    u16(static_cast<std::uint16_t>(static_cast<std::int16_t>(j)));
  }
  // n/d with n in [-8, 7] and d one of kSmallDenominators; false otherwise.
  bool small(int n, int d) {
    if (n < -8 || n > 7) return false;
    for (int i = 0; i < 16; ++i)
      if (kSmallDenominators[i] == d) {
        bytes_.push_back(static_cast<std::uint8_t>((n + 8) << 4 | i));
        return true;
      }
    return false;
  }
  void raw(double d) {
    std::uint64_t bits;
    std::memcpy(&bits, &d, sizeof bits);
    for (int i = 0; i < 8; ++i) bytes_.push_back(static_cast<std::uint8_t>(bits >> (8 * i)));
  }
  // Mixed mode: one number each.
  bool mixed_small(int n, int d) { bytes_.push_back(0); return small(n, d); }
  void mixed_raw(double d) { bytes_.push_back(1); raw(d); }
  void mixed_power_of_two(bool negative, int e) {
    bytes_.push_back(negative ? 6 : 2);
    u16(static_cast<std::uint16_t>(e + 1074));
  }
  bool mixed_nudged(int n, int d, int ulps) {
    bytes_.push_back(3);
    if (!small(n, d)) return false;
    bytes_.push_back(static_cast<std::uint8_t>(static_cast<std::int8_t>(ulps)));
    return true;
  }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  void u16(std::uint16_t v) {
    bytes_.push_back(static_cast<std::uint8_t>(v & 0xff));
    bytes_.push_back(static_cast<std::uint8_t>(v >> 8));
  }
  std::vector<std::uint8_t> bytes_;
};

}  // namespace fc::fuzz
