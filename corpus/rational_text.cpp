#include "corpus/rational_text.hpp"

#include <gmp.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <numeric>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

namespace fc {
namespace {

// The parsers below write the value into `out` and return true, or leave
// `out` untouched and return false with the reason.
bool fail(std::string* why, std::string reason) {
  if (why) *why = std::move(reason);
  return false;
}

// The value of every byte as a digit: 0-15 for 0-9, a-f, A-F; 255 for any
// other. One lookup per character in the scans, which dominate the reader.
constexpr std::array<unsigned char, 256> kDigitValue = [] {
  std::array<unsigned char, 256> t{};
  for (int i = 0; i < 256; ++i) t[i] = 255;
  for (int i = 0; i < 10; ++i) t['0' + i] = static_cast<unsigned char>(i);
  for (int i = 0; i < 6; ++i) t['a' + i] = t['A' + i] = static_cast<unsigned char>(10 + i);
  return t;
}();

int digit_value(char c) { return kDigitValue[static_cast<unsigned char>(c)]; }

bool is_digit(char c) { return digit_value(c) < 10; }

bool is_hex_digit(char c) { return digit_value(c) < 16; }

char lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

bool starts_with_nocase(std::string_view s, std::string_view prefix) {
  if (s.size() < prefix.size()) return false;
  for (std::size_t i = 0; i < prefix.size(); ++i)
    if (lower(s[i]) != prefix[i]) return false;
  return true;
}

// The spellings printf, strtod and numpy use for non-finite values, named so
// that the reason says what the input meant rather than "junk".
bool is_non_finite_word(std::string_view body) {
  for (std::string_view word : {"nan", "inf", "infinity", "snan", "qnan"})
    if (body.size() == word.size() && starts_with_nocase(body, word)) return true;
  return starts_with_nocase(body, "nan(");  // strtod's nan(n-char-sequence)
}

// A byte as a reader can see it in a one-line message, even a control byte
// or one half of a multibyte character.
std::string describe_char(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (u >= 0x21 && u <= 0x7e) return std::string("'") + c + "'";
  char buf[16];
  std::snprintf(buf, sizeof buf, "byte 0x%02x", u);
  return buf;
}

std::string unexpected(std::string_view whole, std::size_t pos) {
  // Positions are 1-based within the whole token, sign included, so the
  // message points where the user looks.
  return "unexpected character " + describe_char(whole[pos]) + " at position " +
         std::to_string(pos + 1);
}

// Reads the digits of an exponent starting at s[*pos] (after e or p), with an
// optional sign. Leading zeros are harmless (1e0000005 is 1e5); the cap is
// checked before the value can overflow a long.
bool read_exponent(std::string_view whole, std::size_t* pos, long cap, long* out,
                   std::string* why) {
  std::size_t i = *pos;
  bool negative = false;
  if (i < whole.size() && (whole[i] == '+' || whole[i] == '-')) {
    negative = whole[i] == '-';
    ++i;
  }
  const std::size_t first = i;
  long value = 0;
  bool too_big = false;
  while (i < whole.size() && is_digit(whole[i])) {
    if (!too_big) {
      value = value * 10 + (whole[i] - '0');
      if (value > cap) too_big = true;
    }
    ++i;
  }
  if (i == first) {
    fail(why, "exponent has no digits");
    return false;
  }
  if (too_big) {
    fail(why, "exponent out of range (its magnitude may be at most " + std::to_string(cap) + ")");
    return false;
  }
  *pos = i;
  *out = negative ? -value : value;
  return true;
}

// mantissa * base^scale as a canonical rational.
mpq_class scaled(const mpz_class& mantissa, unsigned long base, long scale) {
  mpq_class q;
  if (base == 2) {
    q = mantissa;
    if (scale >= 0)
      mpq_mul_2exp(q.get_mpq_t(), q.get_mpq_t(), static_cast<mp_bitcnt_t>(scale));
    else
      mpq_div_2exp(q.get_mpq_t(), q.get_mpq_t(), static_cast<mp_bitcnt_t>(-scale));
    return q;  // the 2exp functions keep q canonical
  }
  mpz_class power;
  mpz_ui_pow_ui(power.get_mpz_t(), base, static_cast<unsigned long>(scale >= 0 ? scale : -scale));
  if (scale >= 0) return mpq_class(mantissa * power);
  q = mpq_class(mantissa, power);
  q.canonicalize();
  return q;
}

// The digits of a number as the token spells them: the integer part and the
// fraction part (either may be empty, not both), in base 10 or 16.
struct DigitRun {
  std::string_view integer, fraction;
};

// The machine-word path: a mantissa of at most 19 decimal or 16 hexadecimal
// significant digits fits a uint64 (10^19 - 1 < 2^64 and 16^16 = 2^64), which
// covers every double written as a hexfloat or as an integer, and most short
// decimals. Leading zeros are dropped, and so are trailing ones (each moves
// into the scale: D0 = D * base), so `0x1.8000p-1` and `1.50` take it too.
// Returns false, and the caller takes the general path, for longer mantissas.
bool small_mantissa(const DigitRun& d, unsigned base, std::uint64_t* mantissa, long* trailing_zeros) {
  const int max_digits = base == 16 ? 16 : 19;
  std::uint64_t m = 0;
  int used = 0;       // significant digits in m so far
  long pending = 0;   // zeros after the last nonzero digit, not yet in m
  for (std::string_view part : {d.integer, d.fraction}) {
    for (char c : part) {
      const int v = digit_value(c);
      if (v == 0) {
        if (m != 0) ++pending;
        continue;
      }
      if (used + pending + 1 > max_digits) return false;
      for (; pending > 0; --pending, ++used) m *= base;
      m = m * base + static_cast<unsigned>(v);
      ++used;
    }
  }
  *mantissa = m;
  *trailing_zeros = pending;
  return true;
}

// +-m * 2^scale, canonical: the odd part of m over a power of two, or times one.
// Both write into q's own limbs (a reused number allocates nothing).
void dyadic_from_word(std::uint64_t m, long scale, bool negative, mpq_class& q) {
  mpz_set_ui(q.get_den_mpz_t(), 1);
  mpz_set_ui(q.get_num_mpz_t(), 0);
  if (m == 0) return;
  const int t = __builtin_ctzll(m);
  m >>= t;
  scale += t;
  mpz_set_ui(q.get_num_mpz_t(), m);
  if (negative) mpz_neg(q.get_num_mpz_t(), q.get_num_mpz_t());
  if (scale > 0) mpz_mul_2exp(q.get_num_mpz_t(), q.get_num_mpz_t(), static_cast<mp_bitcnt_t>(scale));
  if (scale < 0) mpz_mul_2exp(q.get_den_mpz_t(), q.get_den_mpz_t(), static_cast<mp_bitcnt_t>(-scale));
}

// +-m * 10^scale, canonical: for a negative scale the factors 2 and 5 that m
// shares with 10^-scale = 2^a 5^a cancel, and what is left is coprime.
void decimal_from_word(std::uint64_t m, long scale, bool negative, mpq_class& q) {
  mpz_set_ui(q.get_den_mpz_t(), 1);
  mpz_set_ui(q.get_num_mpz_t(), 0);
  if (m == 0) return;
  mpz_ptr num = q.get_num_mpz_t();
  if (scale >= 0) {
    if (scale == 0) {
      mpz_set_ui(num, m);
    } else {
      mpz_ui_pow_ui(num, 10, static_cast<unsigned long>(scale));
      mpz_mul_ui(num, num, m);
    }
  } else {
    const unsigned long a = static_cast<unsigned long>(-scale);
    const unsigned long twos = std::min<unsigned long>(static_cast<unsigned long>(__builtin_ctzll(m)), a);
    m >>= twos;
    unsigned long fives = 0;
    while (fives < a && m % 5 == 0) {
      m /= 5;
      ++fives;
    }
    mpz_set_ui(num, m);
    mpz_ptr den = q.get_den_mpz_t();
    if (fives < a) mpz_ui_pow_ui(den, 5, a - fives);
    if (twos < a) mpz_mul_2exp(den, den, a - twos);
  }
  if (negative) mpz_neg(num, num);
}

// The general path: all digits through GMP's string conversion, at any length.
mpq_class positional_from_text(const DigitRun& d, bool hex, long exponent, bool negative) {
  std::string digits;
  digits.reserve(d.integer.size() + d.fraction.size());
  digits.append(d.integer).append(d.fraction);
  mpz_class mantissa;
  mantissa.set_str(digits, hex ? 16 : 10);  // digits are validated, so this cannot fail
  if (negative) mantissa = -mantissa;
  // Each hex fraction digit is 4 bits; the scale stays far inside a long
  // because both the digit count and the exponent are capped.
  const long fraction_digits = static_cast<long>(d.fraction.size());
  const long scale = hex ? exponent - 4 * fraction_digits : exponent - fraction_digits;
  return scaled(mantissa, hex ? 2 : 10, scale);
}

// The body of a decimal or hexadecimal number: digits [. digits] [e|p exp].
// `start` is where the digits begin in `whole` (after any sign and 0x).
// Validation is one pass whatever the path; `word_path` only chooses how the
// value is built, and both paths give the same canonical rational.
bool parse_positional(std::string_view whole, std::size_t start, bool hex, bool negative, bool word_path,
                      mpq_class& out, std::string* why) {
  const int base = hex ? 16 : 10;
  auto digit = [base](char c) { return digit_value(c) < base; };
  std::size_t i = start;
  while (i < whole.size() && digit(whole[i])) ++i;
  DigitRun d;
  d.integer = whole.substr(start, i - start);
  if (i < whole.size() && whole[i] == '.') {
    const std::size_t fraction_start = ++i;
    while (i < whole.size() && digit(whole[i])) ++i;
    d.fraction = whole.substr(fraction_start, i - fraction_start);
  }
  if (d.integer.empty() && d.fraction.empty()) {
    if (i == start && i < whole.size()) return fail(why, "not a number: " + unexpected(whole, i));
    return fail(why, hex ? "hexadecimal number has no digits" : "number has no digits");
  }
  long exponent = 0;
  const char exponent_mark = hex ? 'p' : 'e';
  if (i < whole.size() && lower(whole[i]) == exponent_mark) {
    ++i;
    if (!read_exponent(whole, &i, hex ? kMaxBinaryExponent : kMaxDecimalExponent, &exponent, why))
      return false;
  }
  if (i != whole.size()) return fail(why, unexpected(whole, i));

  std::uint64_t m = 0;
  long zeros = 0;
  if (word_path && small_mantissa(d, hex ? 16 : 10, &m, &zeros)) {
    const long fraction_digits = static_cast<long>(d.fraction.size());
    if (hex) dyadic_from_word(m, exponent + 4 * (zeros - fraction_digits), negative, out);
    else decimal_from_word(m, exponent + zeros - fraction_digits, negative, out);
    return true;
  }
  out = positional_from_text(d, hex, exponent, negative);
  return true;
}

// A run of decimal digits as a uint64, if it has at most 19 significant ones.
std::optional<std::uint64_t> small_integer(std::string_view digits) {
  std::size_t i = 0;
  while (i < digits.size() && digits[i] == '0') ++i;
  if (digits.size() - i > 19) return std::nullopt;
  std::uint64_t v = 0;
  for (; i < digits.size(); ++i) v = v * 10 + static_cast<unsigned>(digits[i] - '0');
  return v;
}

// p/q with p and q decimal integers; the sign (if any) was taken off p already.
bool parse_fraction(std::string_view whole, std::size_t start, std::size_t slash, bool negative,
                    bool word_path, mpq_class& out, std::string* why) {
  const char* const integers_only = " (a fraction's numerator and denominator are integers)";
  if (slash == start) return fail(why, "fraction has no numerator");
  for (std::size_t i = start; i < slash; ++i)
    if (!is_digit(whole[i])) return fail(why, unexpected(whole, i) + integers_only);
  if (slash + 1 == whole.size()) return fail(why, "fraction has no denominator");
  if (whole[slash + 1] == '+' || whole[slash + 1] == '-')
    return fail(why, "a fraction's denominator must be unsigned (put the sign on the numerator)");
  for (std::size_t i = slash + 1; i < whole.size(); ++i)
    if (!is_digit(whole[i])) return fail(why, unexpected(whole, i) + integers_only);

  const std::string_view num_text = whole.substr(start, slash - start), den_text = whole.substr(slash + 1);
  if (word_path) {
    const std::optional<std::uint64_t> p = small_integer(num_text), d = small_integer(den_text);
    if (p && d) {
      if (*d == 0) return fail(why, "zero denominator");
      const std::uint64_t g = std::gcd(*p, *d);  // gcd(0, d) = d gives 0/1
      mpz_set_ui(out.get_num_mpz_t(), *p / g);
      mpz_set_ui(out.get_den_mpz_t(), *d / g);
      if (negative) mpz_neg(out.get_num_mpz_t(), out.get_num_mpz_t());
      return true;
    }
  }
  mpz_class num(std::string(num_text), 10);
  mpz_class den(std::string(den_text), 10);
  if (den == 0) return fail(why, "zero denominator");
  if (negative) num = -num;
  mpq_class q(num, den);
  q.canonicalize();  // -2/4 must equal -1/2 for every comparison downstream
  out = std::move(q);
  return true;
}

bool parse_token(std::string_view token, bool word_path, mpq_class& out, std::string* why) {
  if (token.empty()) return fail(why, "empty token");
  if (token.size() > kMaxRationalTokenLength)
    return fail(why, "token too long (" + std::to_string(token.size()) +
                         " characters; the limit is " + std::to_string(kMaxRationalTokenLength) + ")");
  for (std::size_t i = 0; i < token.size(); ++i) {
    const char c = token[i];
    if (c == '\0') return fail(why, "contains a NUL byte at position " + std::to_string(i + 1));
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f')
      return fail(why, "contains whitespace at position " + std::to_string(i + 1));
  }

  std::size_t start = 0;
  bool negative = false;
  if (token[0] == '+' || token[0] == '-') {
    negative = token[0] == '-';
    start = 1;
  }
  if (start == token.size()) return fail(why, "sign without digits");
  const std::string_view body = token.substr(start);
  // Only a letter can start a non-finite spelling; numbers skip the five compares.
  const bool letter = (lower(body[0]) >= 'a' && lower(body[0]) <= 'z');
  if (letter && is_non_finite_word(body)) return fail(why, "not a finite number (NaN or infinity)");

  if (body.size() >= 2 && body[0] == '0' && lower(body[1]) == 'x')
    return parse_positional(token, start + 2, /*hex=*/true, negative, word_path, out, why);
  const std::size_t slash = token.find('/', start);
  if (slash != std::string_view::npos) return parse_fraction(token, start, slash, negative, word_path, out, why);
  return parse_positional(token, start, /*hex=*/false, negative, word_path, out, why);
}

}  // namespace

std::optional<mpq_class> parse_rational(std::string_view token, std::string* why) {
  std::optional<mpq_class> q(std::in_place);
  if (!parse_token(token, /*word_path=*/true, *q, why)) q.reset();
  return q;
}

bool parse_rational_into(std::string_view token, mpq_class& out, std::string* why) {
  return parse_token(token, /*word_path=*/true, out, why);
}

std::optional<mpq_class> parse_rational_general(std::string_view token, std::string* why) {
  std::optional<mpq_class> q(std::in_place);
  if (!parse_token(token, /*word_path=*/false, *q, why)) q.reset();
  return q;
}

namespace {

// q as a normalized hexfloat; q must be dyadic (its denominator a power of two).
std::string hexfloat_text(const mpq_class& q) {
  const mpz_class& num = q.get_num();
  const mpz_class& den = q.get_den();
  if (sgn(num) == 0) return "0";
  // value = |num| / 2^k = 1.f * 2^e, where |num| has b bits (its top bit is
  // the leading 1 and the other b-1 bits are f, written in hex).
  const mpz_class magnitude = abs(num);
  const long long k = static_cast<long long>(mpz_sizeinbase(den.get_mpz_t(), 2)) - 1;
  const long long b = static_cast<long long>(mpz_sizeinbase(magnitude.get_mpz_t(), 2));
  const long long exponent = (b - 1) - k;

  mpz_class fraction = magnitude;
  mpz_clrbit(fraction.get_mpz_t(), static_cast<mp_bitcnt_t>(b - 1));
  const long long fraction_bits = b - 1;
  const long long pad = (4 - fraction_bits % 4) % 4;  // whole hex digits
  fraction <<= static_cast<mp_bitcnt_t>(pad);
  const std::size_t hex_digits = static_cast<std::size_t>((fraction_bits + pad) / 4);

  std::string out = sgn(num) < 0 ? "-0x1" : "0x1";
  if (hex_digits > 0) {
    std::string hex = fraction.get_str(16);
    // Leading zeros are significant after the point; trailing ones are not.
    hex.insert(0, hex_digits - hex.size(), '0');
    while (!hex.empty() && hex.back() == '0') hex.pop_back();
    if (!hex.empty()) out += "." + hex;
  }
  out += exponent < 0 ? "p-" : "p+";
  out += std::to_string(exponent < 0 ? -exponent : exponent);
  return out;
}

// Digits of |m| with a point placed `places` digits from the right, and a
// zero before it when nothing is left ("0.001" for m = 1, places = 3).
std::string with_point(const mpz_class& m, long places, int base) {
  std::string digits = mpz_class(abs(m)).get_str(base);
  if (places <= 0) return digits;
  if (static_cast<long>(digits.size()) <= places) digits.insert(0, places + 1 - digits.size(), '0');
  digits.insert(digits.size() - places, ".");
  while (digits.back() == '0') digits.pop_back();
  if (digits.back() == '.') digits.pop_back();
  return digits;
}

// q = M * 2^E (M odd) as a hexfloat whose written exponent stays within the
// reader's cap: 0x3p+400000 rather than the normalized 0x1.8p+400001, and
// 0x0.8p-400000 rather than 0x1p-400001. q is dyadic.
std::string capped_hexfloat_text(const mpq_class& q) {
  if (sgn(q) == 0) return "0";
  const long t = static_cast<long>(mpz_scan1(q.get_num_mpz_t(), 0));
  const long k = static_cast<long>(mpz_sizeinbase(q.get_den_mpz_t(), 2)) - 1;  // den = 2^k
  mpz_class mantissa = abs(q.get_num()) >> static_cast<mp_bitcnt_t>(t);  // M
  const long E = t - k;
  const long e = std::clamp(E, -kMaxBinaryExponent, kMaxBinaryExponent);
  long places = 0;  // hex digits after the point
  if (E > e) {
    mantissa <<= static_cast<mp_bitcnt_t>(E - e);
  } else if (E < e) {  // M / 2^(e - E), in whole hex digits
    const long s = e - E, pad = (4 - s % 4) % 4;
    mantissa <<= static_cast<mp_bitcnt_t>(pad);
    places = (s + pad) / 4;
  }
  return std::string(sgn(q) < 0 ? "-0x" : "0x") + with_point(mantissa, places, 16) + (e < 0 ? "p-" : "p+") +
         std::to_string(e < 0 ? -e : e);
}

// q = m * 10^k (m an integer) as decimal text with its written exponent
// within the reader's cap, if q's denominator is 2^a 5^b.
std::optional<std::string> scientific_text(const mpq_class& q) {
  mpz_class den = q.get_den();
  const mp_bitcnt_t twos = mpz_scan1(den.get_mpz_t(), 0);
  mpz_tdiv_q_2exp(den.get_mpz_t(), den.get_mpz_t(), twos);
  const mpz_class five = 5;
  const unsigned long fives = mpz_remove(den.get_mpz_t(), den.get_mpz_t(), five.get_mpz_t());
  if (den != 1) return std::nullopt;
  const unsigned long shift = std::max<unsigned long>(twos, fives);
  mpz_class ten_power;
  mpz_ui_pow_ui(ten_power.get_mpz_t(), 10, shift);
  mpz_class m = q.get_num() * ten_power / q.get_den();  // exact: den divides 10^shift
  long k = -static_cast<long>(shift);
  const mpz_class ten = 10;
  if (sgn(m) != 0) k += static_cast<long>(mpz_remove(m.get_mpz_t(), m.get_mpz_t(), ten.get_mpz_t()));
  std::string sign = sgn(m) < 0 ? "-" : "";
  if (k > kMaxDecimalExponent) {  // trailing zeros on the mantissa instead: 10e100000
    mpz_ui_pow_ui(ten_power.get_mpz_t(), 10, static_cast<unsigned long>(k - kMaxDecimalExponent));
    return sign + mpz_class(abs(m) * ten_power).get_str(10) + "e" + std::to_string(kMaxDecimalExponent);
  }
  if (k < -kMaxDecimalExponent)  // a point in the mantissa instead: 0.1e-100000
    return sign + with_point(m, -kMaxDecimalExponent - k, 10) + "e" + std::to_string(-kMaxDecimalExponent);
  return sign + mpz_class(abs(m)).get_str(10) + "e" + std::to_string(k);
}

}  // namespace

std::string format_rational(const mpq_class& q) {
  const mpz_class& num = q.get_num();
  const mpz_class& den = q.get_den();
  const bool dyadic = mpz_popcount(den.get_mpz_t()) == 1;
  std::string text = den == 1 ? num.get_str(10) : dyadic ? hexfloat_text(q) : num.get_str(10) + "/" + den.get_str(10);
  // The canonical form is readable unless it is too long (2^400000 as an
  // integer, 10^-100000 as p/q) or a normalized hexfloat exponent passed the
  // cap (0x0.8p-400000 is 0x1p-400001). Then a number the reader took from a
  // token within the limits has a form within them among these.
  const bool exponent_ok = den == 1 || !dyadic ||
                           std::labs(static_cast<long>(mpz_sizeinbase(num.get_mpz_t(), 2)) -
                                     static_cast<long>(mpz_sizeinbase(den.get_mpz_t(), 2))) < kMaxBinaryExponent;
  if (text.size() <= kMaxRationalTokenLength && exponent_ok) return text;
  std::vector<std::string> forms;
  if (exponent_ok) forms.push_back(text);
  if (dyadic) forms.push_back(capped_hexfloat_text(q));
  if (auto s = scientific_text(q)) forms.push_back(std::move(*s));
  std::string best;
  for (std::string& f : forms)
    if (parse_rational(f) == q && (best.empty() || f.size() < best.size())) best = std::move(f);
  return best.empty() ? text : best;
}

}  // namespace fc
