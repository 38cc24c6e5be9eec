// corpus/rational_text's machine-word path (short mantissas built from a
// uint64) against its general path (every value through GMP's string
// conversion, parse_rational_general): on many seeded random tokens of every
// form, at the edges of the word path (16 hex digits, 19 decimal digits,
// 2^53, 2^64, 10^19), at double's extremes and subnormals and at the exponent
// caps, both paths accept the same tokens with the same reasons and give the
// same canonical rational. The general path is itself checked against GMP's
// p/q parser and strtod in test_rational_text.cpp.
#include <catch2/catch.hpp>

#include <gmpxx.h>

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "corpus/rational_text.hpp"
#include "test_support.hpp"

namespace {

std::uint64_t test_seed() { return fc::test::seed(0x5eed0f00d); }

// Both paths on one token: same verdict, same reason, same value, and the
// word path's value in lowest terms (mpq's == assumes it, so a non-canonical
// result could hide behind an unequal comparison of equal values).
void same_on_both_paths(const std::string& token) {
  std::string why_word, why_general;
  const auto word = fc::parse_rational(token, &why_word);
  const auto general = fc::parse_rational_general(token, &why_general);
  INFO("token '" << token << "'");
  REQUIRE(word.has_value() == general.has_value());
  CHECK(why_word == why_general);
  if (!word) return;
  CHECK(word->get_num() == general->get_num());
  CHECK(word->get_den() == general->get_den());
  mpz_class g;
  mpz_gcd(g.get_mpz_t(), word->get_num_mpz_t(), word->get_den_mpz_t());
  CHECK(g == 1);
  CHECK(sgn(word->get_den()) > 0);
}

std::string random_digits(std::mt19937_64& rng, int n, bool hex) {
  static const char* const digits = "0123456789abcdefABCDEF";
  std::string s;
  for (int i = 0; i < n; ++i) {
    // Zeros are frequent so that leading and trailing zero runs come up.
    if (rng() % 4 == 0) s += '0';
    else s += digits[rng() % (hex ? 22 : 10)];
  }
  return s;
}

std::string sign(std::mt19937_64& rng) {
  const auto r = rng() % 3;
  return r == 0 ? "-" : r == 1 ? "+" : "";
}

}  // namespace

TEST_CASE("word path = general path: hexfloats of doubles, subnormals and extremes", "[rational_text]") {
  const std::uint64_t seed = test_seed() ^ 0x4e7;
  INFO("seed " << seed << " (derived from FC_TEST_SEED)");
  std::mt19937_64 rng(seed);
  std::vector<double> values{0.0, -0.0, DBL_MIN, -DBL_MIN, DBL_MAX, -DBL_MAX, DBL_TRUE_MIN, -DBL_TRUE_MIN,
                             DBL_EPSILON, 1.0, 0.5, std::nextafter(DBL_MIN, 0.0), std::nextafter(1.0, 2.0),
                             9007199254740992.0, 9007199254740993.0};
  for (int i = 0; i < 3000; ++i) {
    std::uint64_t bits = rng();
    if (i % 3 == 0) bits &= 0x800fffffffffffffULL;  // subnormals
    double d;
    std::memcpy(&d, &bits, sizeof d);
    if (std::isfinite(d)) values.push_back(d);
  }
  for (double d : values) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%a", d);  // 0x1.xxxp+e, subnormals 0x0.xxxp-1022
    same_on_both_paths(buf);
    std::snprintf(buf, sizeof buf, "%.20A", d);  // trailing zeros past 16 digits, upper case
    same_on_both_paths(buf);
    // The number as the generic corpus writes it.
    same_on_both_paths(fc::format_rational(mpq_class(d)));
  }
}

TEST_CASE("word path = general path: random hex mantissas at the 16-digit edge and the caps",
          "[rational_text]") {
  const std::uint64_t seed = test_seed() ^ 0x4e8;
  INFO("seed " << seed << " (derived from FC_TEST_SEED)");
  std::mt19937_64 rng(seed);
  const long cap = fc::kMaxBinaryExponent;
  const std::vector<long> exponents{0, 1, -1, 52, -1074, -1075, 1023, 1024, cap, -cap, cap - 3, -cap + 7};
  for (int i = 0; i < 4000; ++i) {
    const int whole = static_cast<int>(rng() % 19), fraction = static_cast<int>(rng() % 19);
    std::string t = sign(rng) + (rng() % 2 ? "0x" : "0X") + random_digits(rng, whole, true);
    if (fraction > 0 || whole == 0 || rng() % 4 == 0) t += "." + random_digits(rng, fraction, true);
    if (rng() % 5) {
      const long e = rng() % 3 ? exponents[rng() % exponents.size()] : static_cast<long>(rng() % 4001) - 2000;
      t += (rng() % 2 ? "p" : "P") + std::string(e >= 0 && rng() % 2 ? "+" : "") + std::to_string(e);
    }
    same_on_both_paths(t);
  }
  for (const char* t : {"0xffffffffffffffff", "0x1ffffffffffffffff", "0x0000000000000000000001", "0x1.000000000000000000",
                        "0xffffffffffffffff.0p-400000", "0x.ffffffffffffffffp400000", "0x10000000000000000", "0x0",
                        "-0x0.0p-5", "0x1p400001", "0x1p-400001", "0x.p1", "0x", "0x1.8p", "0x1.8e3"})
    same_on_both_paths(t);
}

TEST_CASE("word path = general path: integers around 2^53, 2^63, 2^64 and 10^19", "[rational_text]") {
  const std::uint64_t seed = test_seed() ^ 0x1e7;
  INFO("seed " << seed << " (derived from FC_TEST_SEED)");
  std::mt19937_64 rng(seed);
  const std::vector<mpz_class> centres{mpz_class(1) << 53, mpz_class(1) << 63, mpz_class(1) << 64,
                                       mpz_class("10000000000000000000"), mpz_class(0), mpz_class(1) << 70};
  for (const mpz_class& c : centres)
    for (long k = -40; k <= 40; ++k) {
      const mpz_class z = c + k;
      same_on_both_paths(z.get_str(10));
      same_on_both_paths("-" + z.get_str(10));
      same_on_both_paths("000" + z.get_str(10));
      same_on_both_paths(z.get_str(10) + ".000");
      same_on_both_paths(z.get_str(10) + "/" + mpz_class(c + 3 * k + 1).get_str(10));
    }
  for (int i = 0; i < 3000; ++i) same_on_both_paths(sign(rng) + random_digits(rng, 1 + static_cast<int>(rng() % 24), false));
}

TEST_CASE("word path = general path: decimals, dyadic and not, and huge exponents", "[rational_text]") {
  const std::uint64_t seed = test_seed() ^ 0xdec1;
  INFO("seed " << seed << " (derived from FC_TEST_SEED)");
  std::mt19937_64 rng(seed);
  const long cap = fc::kMaxDecimalExponent;
  const std::vector<long> exponents{0, 1, -1, 19, -19, 27, -28, 308, -324, cap, -cap, cap - 1, 1 - cap};
  for (int i = 0; i < 4000; ++i) {
    const int whole = static_cast<int>(rng() % 22), fraction = static_cast<int>(rng() % 22);
    std::string t = sign(rng) + random_digits(rng, whole, false);
    if (fraction > 0 || whole == 0 || rng() % 4 == 0) t += "." + random_digits(rng, fraction, false);
    if (rng() % 3 == 0) {
      const long e = rng() % 4 ? static_cast<long>(rng() % 81) - 40 : exponents[rng() % exponents.size()];
      t += (rng() % 2 ? "e" : "E") + std::to_string(e);
    }
    same_on_both_paths(t);
  }
  // Dyadic decimals: k / 2^j written out exactly (j <= 60 keeps the
  // mantissa near the 19-digit edge), and the same times 10^e.
  for (int i = 0; i < 1500; ++i) {
    const unsigned j = static_cast<unsigned>(rng() % 61);
    const mpz_class k = mpz_class(static_cast<unsigned long>(rng() % 2000001)) - 1000000;
    mpz_class scaled = k;
    mpz_ui_pow_ui(scaled.get_mpz_t(), 5, j);
    scaled *= k;  // k/2^j = k*5^j / 10^j
    std::string digits = mpz_class(abs(scaled)).get_str(10);
    if (digits.size() <= j) digits.insert(0, j + 1 - digits.size(), '0');
    digits.insert(digits.size() - j, ".");
    std::string t = (sgn(scaled) < 0 ? "-" : "") + digits;
    if (i % 3 == 0) t += "e" + std::to_string(static_cast<long>(rng() % 61) - 30);
    same_on_both_paths(t);
  }
  for (const char* t : {"1e100000", "1e-100000", "1e100001", "9999999999999999999e-100000", "10000000000000000000e-3",
                        "0.0000000000000000000000000000000001", "1.", ".5", ".", "-.e5", "1e", "1e+", "5e-1x",
                        "0.1", "0.3333333333333333333333", "1/0", "0/5", "-0/0", "18446744073709551615/18446744073709551614",
                        "18446744073709551616/2", "00000000000000000000000000012/0000000000000000000000000018",
                        "1/-2", "1/+2", "/2", "2/", "nan", "-Infinity", "1_0", "0x1p1/2"})
    same_on_both_paths(t);
}

TEST_CASE("word path = general path: fractions of random lengths", "[rational_text]") {
  const std::uint64_t seed = test_seed() ^ 0xf7ac;
  INFO("seed " << seed << " (derived from FC_TEST_SEED)");
  std::mt19937_64 rng(seed);
  for (int i = 0; i < 3000; ++i) {
    const std::string t = sign(rng) + random_digits(rng, 1 + static_cast<int>(rng() % 22), false) + "/" +
                          random_digits(rng, 1 + static_cast<int>(rng() % 22), false);
    same_on_both_paths(t);
  }
}
