// How the 3D verdict harness turns raw fuzzer bytes into a `.grasps3` line.
// As in 2D (grasp_line_from_bytes.hpp, whose number helpers this reuses) the
// harness never builds a grasp itself: it writes the line's text, and only
// what the 3D reader accepts reaches the kernels.
//
// Byte layout (missing bytes read as 0, extra bytes are ignored):
//
//   byte 0   bit 7 set: Text mode, the remaining bytes up to the first
//            newline are the line itself (dictionary words such as `edges`
//            matter here; the reader decides alone what is valid).
//            Otherwise:
//            bits 0-1  number mode (NumberMode of the 2D header)
//            bit  2    line kind: 0 circular (19 numbers), 1 `edges K`
//            bits 3-4  K - 1 (K = 1..4; edges lines only)
//            bits 5-6  spelling of a double (DoubleSpelling)
//   byte 1   MPFR precision of the Mpfr<0> run: 2 + byte % 127 bits
//   ScaledSmall only: bytes 2-3 and 4-5, little-endian int16 each, give the
//            exponents k (positions) and j (normals, edges), in [-1100, 1100]
//   then the line's numbers in line order (19 circular, 3(3 + 3K) edges):
//     RawDoubles      8 bytes, an IEEE bit pattern (NaN, inf, subnormals, -0)
//     SmallFractions  1 byte, small_value: n/d, n in [-8, 7], d in {1,2,3,4,5,8}
//     Mixed           a tag byte, then by tag % 8:
//                       0  1 byte, a small fraction as an unreduced fraction
//                       1  8 bytes, a raw double
//                       2  2 bytes, +-2^e, e in [-1074, 1023] (sign: tag bit 3)
//                       3  2 bytes, a small fraction rounded to a double and
//                          moved by int8 ulps
//                       4  3 bytes, a decimal m e k: m int8, k in [-2000, 2000]
//                          (far past double's range both ways)
//                       5  3 bytes, a hexfloat 0xH.Hp+-e with e in [-5000, 5000]
//                          (sign: tag bit 3)
//                       6  1 byte, a token the reader must refuse: NaN and
//                          infinity spellings, 1/0, an exponent out of range
//                       7  1 byte, a small fraction as a decimal (-0.375,
//                          +2.5, 0.2) when it has one, else as n/d
//     ScaledSmall     1 byte, a small fraction; positions are multiplied by
//                     2^k and normals and edges by 2^j (mu is left alone):
//                     the exact verdict must not change.
#pragma once

#include <gmpxx.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "fuzz/harnesses/grasp_line_from_bytes.hpp"

namespace fc::fuzz {

enum class Line3Kind : std::uint8_t { Circular, Edges };

inline constexpr std::uint8_t kTextModeBit = 0x80;

struct DecodedGrasp3Line {
  bool text_mode = false;
  std::string text;  // Text mode: the line as given
  NumberMode mode = NumberMode::RawDoubles;
  Line3Kind kind = Line3Kind::Circular;
  std::size_t edges = 0;  // K, edges lines only
  int mpfr_bits = 2;
  long position_exponent = 0, direction_exponent = 0;
  std::vector<DecodedNumber> numbers;
  std::vector<mpq_class> unscaled;  // ScaledSmall only

  std::size_t per_contact() const { return kind == Line3Kind::Circular ? 6 : 3 + 3 * edges; }
  std::string prefix() const { return kind == Line3Kind::Circular ? "" : "edges " + std::to_string(edges); }
  std::string line() const {
    if (text_mode) return text;
    std::vector<std::string> t;
    for (const DecodedNumber& n : numbers) t.push_back(n.text);
    return join(t);
  }
  std::string unscaled_line() const {
    std::vector<std::string> t;
    for (const mpq_class& q : unscaled) t.push_back(format_rational(q));
    return join(t);
  }

 private:
  std::string join(const std::vector<std::string>& tokens) const {
    std::string out = prefix();
    for (const std::string& t : tokens) {
      if (!out.empty()) out += ' ';
      out += t;
    }
    return out;
  }
};

inline Role role3(const DecodedGrasp3Line& d, std::size_t index) {
  if (d.kind == Line3Kind::Circular && index == 18) return Role::Mu;
  return index % d.per_contact() < 3 ? Role::Position : Role::Direction;
}

// m * 10^k exactly, written as the reader's `m e k` form.
inline DecodedNumber decimal_exponent_number(int m, long k) {
  mpz_class p;
  mpz_ui_pow_ui(p.get_mpz_t(), 10, static_cast<unsigned long>(std::labs(k)));
  mpq_class q = k >= 0 ? mpq_class(m * p) : mpq_class(mpz_class(m), p);
  q.canonicalize();
  return {std::to_string(m) + "e" + std::to_string(k), q};
}

inline DecodedNumber hexfloat_number(bool negative, std::uint8_t digits, long e) {
  static const char hex[] = "0123456789abcdef";
  std::string text = negative ? "-0x" : "0x";
  text += hex[digits >> 4];
  text += '.';
  text += hex[digits & 15];
  text += 'p' + std::to_string(e);
  mpq_class q(static_cast<long>(digits), 16);  // (H.H)_16 = digits / 16
  if (negative) q = -q;
  const long total = e;
  if (total >= 0) mpq_mul_2exp(q.get_mpq_t(), q.get_mpq_t(), static_cast<mp_bitcnt_t>(total));
  else mpq_div_2exp(q.get_mpq_t(), q.get_mpq_t(), static_cast<mp_bitcnt_t>(-total));
  q.canonicalize();
  return {text, q};
}

// Tokens the reader must refuse (docs/input.md, "Numbers").
inline DecodedNumber refused_number(std::uint8_t b) {
  static const char* const tokens[] = {"nan", "-NaN", "inf", "+Inf", "-infinity", "Infinity", "1/0", "1e100001"};
  return {tokens[b % 8], std::nullopt};
}

// A small fraction as a terminating decimal (denominators 1, 2, 4, 5, 8
// divide 1000), with a leading + on odd bytes; thirds stay fractions.
inline DecodedNumber small_decimal_number(std::uint8_t b) {
  const int n = (b >> 4) - 8, d = kSmallDenominators[b & 15];
  if (1000 % d != 0) return {small_text(b), small_value(b)};
  const int thousandths = n * (1000 / d);
  const int a = std::abs(thousandths);
  std::string frac = std::to_string(1000 + a % 1000).substr(1);
  while (!frac.empty() && frac.back() == '0') frac.pop_back();
  std::string text = thousandths < 0 ? "-" : (b & 1) ? "+" : "";
  text += std::to_string(a / 1000);
  if (!frac.empty()) text += "." + frac;
  return {text, small_value(b)};
}

inline DecodedGrasp3Line decode_grasp3_line(const std::uint8_t* data, std::size_t size) {
  ByteReader in(data, size);
  DecodedGrasp3Line out;
  const std::uint8_t header = in.byte();
  if (header & kTextModeBit) {
    out.text_mode = true;
    out.mpfr_bits = 53;
    for (std::size_t i = 1; i < size && data[i] != '\n'; ++i) out.text += static_cast<char>(data[i]);
    return out;
  }
  out.mode = static_cast<NumberMode>(header & 3);
  out.kind = (header & 4) ? Line3Kind::Edges : Line3Kind::Circular;
  out.edges = out.kind == Line3Kind::Edges ? 1 + ((header >> 3) & 3) : 0;
  const auto spelling = static_cast<DoubleSpelling>((header >> 5) & 3);
  out.mpfr_bits = 2 + in.byte() % 127;
  if (out.mode == NumberMode::ScaledSmall) {
    out.position_exponent = scale_exponent(in.u16());
    out.direction_exponent = scale_exponent(in.u16());
  }
  const std::size_t count = out.kind == Line3Kind::Circular ? 19 : 3 * out.per_contact();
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
        const bool negative = (tag & 8) != 0;
        switch (tag & 7) {
          case 0: {
            const std::uint8_t b = in.byte();
            out.numbers.push_back({small_text(b), small_value(b)});
            break;
          }
          case 1: out.numbers.push_back(double_number(double_from_bits(in.u64()), spelling, i)); break;
          case 2: {
            const int e = -1074 + static_cast<int>(in.u16() % 2098);
            out.numbers.push_back(double_number(std::ldexp(negative ? -1.0 : 1.0, e), spelling, i));
            break;
          }
          case 3: {
            const double base = nearest_double(small_value(in.byte()));
            out.numbers.push_back(double_number(nudged(base, static_cast<std::int8_t>(in.byte())), spelling, i));
            break;
          }
          case 4: {
            const int m = static_cast<std::int8_t>(in.byte());
            out.numbers.push_back(decimal_exponent_number(m, static_cast<std::int16_t>(in.u16()) % 2001));
            break;
          }
          case 5: {
            const std::uint8_t digits = in.byte();
            out.numbers.push_back(hexfloat_number(negative, digits, static_cast<std::int16_t>(in.u16()) % 5001));
            break;
          }
          case 6: out.numbers.push_back(refused_number(in.byte())); break;
          default: out.numbers.push_back(small_decimal_number(in.byte())); break;
        }
        break;
      }
      case NumberMode::ScaledSmall: {
        const mpq_class q = small_value(in.byte());
        out.unscaled.push_back(q);
        const Role r = role3(out, i);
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

// The input rules of docs/input.md ("3D grasps"), restated independently of
// the reader (which decides pointedness by an incremental search,
// corpus/3d/pointed_cone.hpp): every number finite; circular: every normal
// nonzero and mu > 0; edges: every edge nonzero and the origin not in the
// convex hull of a contact's edges. By Caratheodory the origin is in that
// hull iff it is a positive combination of at most 4 affinely independent
// edges, which is checked subset by subset with exact determinants (K <= 4
// here, so at most 15 subsets).
using Vec3 = std::array<mpq_class, 3>;

inline mpq_class dot3(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross3(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline mpq_class det3(const Vec3& a, const Vec3& b, const Vec3& c) { return dot3(a, cross3(b, c)); }
inline bool zero3(const Vec3& a) { return sgn(a[0]) == 0 && sgn(a[1]) == 0 && sgn(a[2]) == 0; }

// 0 = sum of lambda_i v_i with every lambda_i > 0, for |v| = 2, 3 or 4.
inline bool origin_positive_combination(const std::vector<Vec3>& v) {
  if (v.size() == 2) return zero3(cross3(v[0], v[1])) && sgn(dot3(v[0], v[1])) < 0;
  if (v.size() == 3) {
    // Coplanar with the origin, and a x b, b x c, c x a positive multiples
    // of one nonzero normal (c = -(alpha a + beta b)/gamma gives exactly that).
    if (sgn(det3(v[0], v[1], v[2])) != 0) return false;
    const Vec3 ab = cross3(v[0], v[1]), bc = cross3(v[1], v[2]), ca = cross3(v[2], v[0]);
    return !zero3(ab) && sgn(dot3(ab, bc)) > 0 && sgn(dot3(ab, ca)) > 0 && zero3(cross3(ab, bc)) &&
           zero3(cross3(ab, ca));
  }
  // Four: by Cramer's rule lambda_i is proportional to (-1)^i det(the others).
  const int s0 = sgn(det3(v[1], v[2], v[3])), s1 = -sgn(det3(v[0], v[2], v[3]));
  const int s2 = sgn(det3(v[0], v[1], v[3])), s3 = -sgn(det3(v[0], v[1], v[2]));
  return s0 != 0 && s0 == s1 && s1 == s2 && s2 == s3;
}

inline bool pointed_edges(const std::vector<Vec3>& edges) {
  const std::size_t k = edges.size();
  for (unsigned mask = 1; mask < (1u << k); ++mask) {
    std::vector<Vec3> subset;
    for (std::size_t i = 0; i < k; ++i)
      if (mask & (1u << i)) subset.push_back(edges[i]);
    if (subset.size() == 1 ? zero3(subset[0]) : subset.size() <= 4 && origin_positive_combination(subset))
      return false;
  }
  return true;
}

inline bool states_valid_grasp3(const DecodedGrasp3Line& d) {
  for (const DecodedNumber& n : d.numbers)
    if (!n.value) return false;
  auto v = [&](std::size_t i) -> const mpq_class& { return *d.numbers[i].value; };
  const std::size_t per = d.per_contact();
  for (std::size_t c = 0; c < 3; ++c) {
    if (d.kind == Line3Kind::Circular) {
      if (sgn(v(c * per + 3)) == 0 && sgn(v(c * per + 4)) == 0 && sgn(v(c * per + 5)) == 0) return false;
      if (sgn(v(18)) <= 0) return false;
    } else {
      std::vector<Vec3> edges;
      for (std::size_t e = 0; e < d.edges; ++e) {
        const std::size_t at = c * per + 3 + 3 * e;
        edges.push_back({v(at), v(at + 1), v(at + 2)});
      }
      if (!pointed_edges(edges)) return false;
    }
  }
  return true;
}

}  // namespace fc::fuzz
