// corpus/rational_text: every accepted token form reads to the exact value,
// every rejection carries its reason, and format_rational is lossless.
// Oracles are independent of the code under test: GMP's own p/q parser,
// values built with mpz arithmetic, and C's %a / strtod for doubles.
#include <catch2/catch.hpp>

#include <gmpxx.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>

#include "corpus/dyadic.hpp"
#include "corpus/rational_text.hpp"
#include "test_support.hpp"

using Catch::Matchers::Contains;

namespace {

std::uint64_t test_seed() { return fc::test::seed(0x9e3779b97f4a7c15ULL); }

mpq_class must_parse(const std::string& token) {
  std::string why;
  std::optional<mpq_class> q = fc::parse_rational(token, &why);
  INFO("token '" << token << "' rejected: " << why);
  REQUIRE(q.has_value());
  return *q;
}

std::string rejection(const std::string& token) {
  std::string why;
  std::optional<mpq_class> q = fc::parse_rational(token, &why);
  INFO("token '" << token << "'");
  REQUIRE_FALSE(q.has_value());
  REQUIRE_FALSE(why.empty());
  return why;
}

mpz_class pow10(unsigned long e) {
  mpz_class z;
  mpz_ui_pow_ui(z.get_mpz_t(), 10, e);
  return z;
}

// GMP's own parser of "p/q" (base 10), independent of parse_rational.
mpq_class gmp(const char* text) {
  mpq_class q(text, 10);
  q.canonicalize();
  return q;
}

// num/den in lowest terms (gmpxx's two-argument constructor does not reduce).
mpq_class ratio(const mpz_class& num, const mpz_class& den) {
  mpq_class q(num, den);
  q.canonicalize();
  return q;
}

mpz_class random_bits(std::mt19937_64& rng, unsigned bits) {
  mpz_class z = 0;
  for (unsigned have = 0; have < bits; have += 64) z = (z << 64) + mpz_class(std::to_string(rng()));
  mpz_fdiv_r_2exp(z.get_mpz_t(), z.get_mpz_t(), bits);
  return z;
}

}  // namespace

TEST_CASE("parse_rational reads integers exactly", "[rational_text]") {
  CHECK(must_parse("0") == 0);
  CHECK(must_parse("-0") == 0);
  CHECK(must_parse("-3") == -3);
  CHECK(must_parse("+7") == 7);
  CHECK(must_parse("007") == 7);
  CHECK(must_parse("123456789012345678901234567890") == gmp("123456789012345678901234567890"));
}

TEST_CASE("parse_rational reads decimals exactly, not through a double", "[rational_text]") {
  CHECK(must_parse("0.1") == gmp("1/10"));
  CHECK(must_parse("0.125") == gmp("1/8"));
  CHECK(must_parse("-1.5e-3") == gmp("-3/2000"));
  CHECK(must_parse("1e-3") == gmp("1/1000"));
  CHECK(must_parse("1E10") == gmp("10000000000"));
  CHECK(must_parse(".5") == gmp("1/2"));
  CHECK(must_parse("5.") == 5);
  CHECK(must_parse("-.25E+2") == -25);
  CHECK(must_parse("1e0000005") == 100000);  // leading zeros in an exponent are harmless
  // 0.1 is not the double nearest to it.
  CHECK(must_parse("0.1") != mpq_class(0.1));
  SECTION("1e400 is an exact integer, far beyond double") {
    const mpq_class q = must_parse("1e400");
    CHECK(q.get_den() == 1);
    CHECK(q.get_num() == pow10(400));
  }
  SECTION("a tiny decimal keeps every digit") {
    CHECK(must_parse("-12.345e-400") == ratio(-12345, pow10(403)));
  }
  SECTION("the exponent limits themselves are accepted") {
    CHECK(must_parse("1e100000").get_num() == pow10(100000));
    CHECK(must_parse("1e-100000").get_den() == pow10(100000));
  }
}

TEST_CASE("parse_rational reads fractions in lowest terms", "[rational_text]") {
  const mpq_class q = must_parse("1120/6351");
  CHECK(q.get_num() == 1120);
  CHECK(q.get_den() == 6351);
  const mpq_class h = must_parse("-2/4");
  CHECK(h == gmp("-1/2"));
  // Canonical: the parts themselves are reduced, not only the value.
  CHECK(h.get_num() == -1);
  CHECK(h.get_den() == 2);
  CHECK(must_parse("+6/3") == 2);
  CHECK(must_parse("0/5") == 0);
  CHECK(must_parse("0/5").get_den() == 1);
}

TEST_CASE("parse_rational reads C99 hexfloats exactly", "[rational_text]") {
  CHECK(must_parse("0x1.8p-1") == gmp("3/4"));
  CHECK(must_parse("-0X.8P3") == -4);
  CHECK(must_parse("0x10") == 16);
  CHECK(must_parse("0x10p0") == 16);
  CHECK(must_parse("0x1.8") == gmp("3/2"));
  CHECK(must_parse("0x1e5") == 485);  // e is a hex digit, not an exponent
  CHECK(must_parse("0xAbC.dp+4") == gmp("43981"));
  CHECK(must_parse("0x1p-1100") == fc::power_of_two(-1100));
  CHECK(must_parse("0x1p+700") == fc::power_of_two(700));
  CHECK(must_parse("0x0.0000000000001p-1022") == fc::power_of_two(-1074));  // %a of the least subnormal
}

TEST_CASE("parse_rational rejects bad tokens with a reason", "[rational_text]") {
  SECTION("empty and junk") {
    CHECK_THAT(rejection(""), Contains("empty"));
    CHECK_THAT(rejection("abc"), Contains("not a number"));
    CHECK_THAT(rejection("-"), Contains("sign without digits"));
    CHECK_THAT(rejection("+-1"), Contains("unexpected character '-'"));
    CHECK_THAT(rejection("."), Contains("no digits"));
    CHECK_THAT(rejection("e5"), Contains("not a number"));
    CHECK_THAT(rejection("0x"), Contains("no digits"));
    CHECK_THAT(rejection("0x.p1"), Contains("no digits"));
    CHECK_THAT(rejection("1e"), Contains("exponent has no digits"));
    CHECK_THAT(rejection("0x1p"), Contains("exponent has no digits"));
    CHECK_THAT(rejection("1.2.3"), Contains("unexpected character '.'"));
    CHECK_THAT(rejection("\xc3\xa9"), Contains("byte 0xc3"));
  }
  SECTION("non-finite spellings, any case") {
    for (const char* t : {"nan", "NaN", "-nan", "NAN(0x1)", "inf", "-Inf", "+INF", "infinity",
                          "-Infinity", "snan"})
      CHECK_THAT(rejection(t), Contains("not a finite number"));
  }
  SECTION("trailing garbage and the position it starts at") {
    CHECK_THAT(rejection("1.5x"), Contains("unexpected character 'x' at position 4"));
    CHECK_THAT(rejection("12abc"), Contains("position 3"));
    CHECK_THAT(rejection("0x1.8p-1q"), Contains("'q'"));
    CHECK_THAT(rejection("1e5.0"), Contains("unexpected character '.'"));
  }
  SECTION("fractions") {
    CHECK_THAT(rejection("1/0"), Contains("zero denominator"));
    CHECK_THAT(rejection("-5/000"), Contains("zero denominator"));
    CHECK_THAT(rejection("1/-2"), Contains("denominator must be unsigned"));
    CHECK_THAT(rejection("1.5/2"), Contains("integers"));
    CHECK_THAT(rejection("1/2.5"), Contains("integers"));
    CHECK_THAT(rejection("1/2/3"), Contains("unexpected character '/'"));
    CHECK_THAT(rejection("/2"), Contains("no numerator"));
    CHECK_THAT(rejection("2/"), Contains("no denominator"));
    CHECK_THAT(rejection("0x10/3"), Contains("unexpected character '/'"));
  }
  SECTION("whitespace and NUL inside a token") {
    CHECK_THAT(rejection("1 2"), Contains("whitespace"));
    CHECK_THAT(rejection("1\t"), Contains("whitespace"));
    CHECK_THAT(rejection(std::string("1\0" "2", 3)), Contains("NUL"));
  }
  SECTION("absurd exponents") {
    CHECK_THAT(rejection("1e100001"), Contains("exponent out of range"));
    CHECK_THAT(rejection("1e-999999999999999999999999"), Contains("exponent out of range"));
    CHECK_THAT(rejection("0x1p400001"), Contains("exponent out of range"));
    CHECK_THAT(rejection("0x1p-99999999999"), Contains("exponent out of range"));
  }
  SECTION("overlong token") {
    CHECK_THAT(rejection(std::string(fc::kMaxRationalTokenLength + 1, '1')), Contains("too long"));
    CHECK(must_parse(std::string(fc::kMaxRationalTokenLength, '9')) + 1 ==
          mpq_class(pow10(fc::kMaxRationalTokenLength)));
  }
  SECTION("the reason pointer may be null") {
    CHECK_FALSE(fc::parse_rational("nan").has_value());
    CHECK(fc::parse_rational("2/4") == mpq_class(1, 2));
  }
}

TEST_CASE("format_rational picks integer, hexfloat or p/q", "[rational_text]") {
  CHECK(fc::format_rational(mpq_class(0)) == "0");
  CHECK(fc::format_rational(mpq_class(-3)) == "-3");
  CHECK(fc::format_rational(mpq_class(1024)) == "1024");  // an integer even if a power of two
  CHECK(fc::format_rational(gmp("3/4")) == "0x1.8p-1");
  CHECK(fc::format_rational(gmp("-1/2")) == "-0x1p-1");
  CHECK(fc::format_rational(gmp("3/2")) == "0x1.8p+0");
  CHECK(fc::format_rational(gmp("1/3")) == "1/3");
  CHECK(fc::format_rational(gmp("-1120/6351")) == "-1120/6351");
  CHECK(fc::format_rational(fc::power_of_two(-1100)) == "0x1p-1100");
  CHECK(fc::format_rational(fc::power_of_two(-1100) * 3) == "0x1.8p-1099");
  // Leading zeros after the point are kept: 1 + 2^-8 is 0x1.01p+0.
  CHECK(fc::format_rational(1 + fc::power_of_two(-8)) == "0x1.01p+0");
  CHECK(fc::format_rational(mpq_class(1) / 10) == "1/10");
}

TEST_CASE("format_rational round-trips fixed values", "[rational_text]") {
  std::vector<mpq_class> values = {
      0, 1, -1, gmp("1/3"), gmp("-1/3"), gmp("1120/6351"), gmp("-7/8"), fc::power_of_two(-1100), fc::power_of_two(700),
      -fc::power_of_two(-1100), fc::power_of_two(-1074), fc::power_of_two(-1075), fc::power_of_two(1024), fc::power_of_two(700) + fc::power_of_two(-5),
      mpq_class(pow10(400)), ratio(1, pow10(400)), mpq_class(0.1),
      mpq_class(1) - fc::power_of_two(-200), gmp("123456789123456789123456789/1024")};
  for (const mpq_class& q : values) {
    const std::string text = fc::format_rational(q);
    INFO("value " << q << " formatted as " << text);
    CHECK(must_parse(text) == q);
  }
}

TEST_CASE("format_rational round-trips seeded random rationals", "[rational_text]") {
  const std::uint64_t seed = test_seed();
  INFO("seed " << seed << " (set FC_TEST_SEED to override)");
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<unsigned> bits(0, 300), shift(1, 2000);
  for (int i = 0; i < 3000; ++i) {
    mpq_class q;
    const int kind = i % 3;
    if (kind == 0) {  // general
      q = ratio(random_bits(rng, bits(rng)), random_bits(rng, bits(rng)) + 1);
    } else if (kind == 1) {  // dyadic: odd / 2^k, huge and tiny
      q = mpq_class(2 * random_bits(rng, bits(rng)) + 1) * fc::power_of_two(-static_cast<long>(shift(rng)));
    } else {  // integer
      q = random_bits(rng, bits(rng));
    }
    if (rng() & 1) q = -q;
    const std::string text = fc::format_rational(q);
    INFO("case " << i << ": value " << q << " formatted as " << text);
    CHECK(must_parse(text) == q);
    // The form is the one the contract names.
    if (q.get_den() == 1) CHECK(text.find_first_of("x/") == std::string::npos);
    else if (mpz_popcount(q.get_den().get_mpz_t()) == 1) CHECK_THAT(text, Contains("0x1"));
    else CHECK_THAT(text, Contains("/"));
  }
}

TEST_CASE("hexfloats agree with C's %a and strtod on seeded random doubles", "[rational_text]") {
  const std::uint64_t seed = test_seed() ^ 0xd0b1e;
  INFO("seed " << seed << " (derived from FC_TEST_SEED)");
  std::mt19937_64 rng(seed);
  int checked = 0;
  for (int i = 0; i < 5000; ++i) {
    const std::uint64_t bits = rng();
    double d;
    std::memcpy(&d, &bits, sizeof d);
    if (!std::isfinite(d)) continue;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%a", d);
    INFO("double " << buf);
    // %a prints subnormals as 0x0.xxxp-1022: another hex form to read exactly.
    CHECK(must_parse(buf) == mpq_class(d));
    const std::string ours = fc::format_rational(mpq_class(d));
    INFO("formatted as " << ours);
    const double back = std::strtod(ours.c_str(), nullptr);
    CHECK(back == d);
    ++checked;
  }
  CHECK(checked > 4000);
}

TEST_CASE("decimals agree with GMP's p/q parser on seeded random digit strings", "[rational_text]") {
  const std::uint64_t seed = test_seed() ^ 0xdec;
  INFO("seed " << seed << " (derived from FC_TEST_SEED)");
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> length(1, 60), exponent(-500, 500), digit(0, 9);
  for (int i = 0; i < 2000; ++i) {
    std::string digits;
    const int n = length(rng);
    for (int k = 0; k < n; ++k) digits += static_cast<char>('0' + digit(rng));
    const int point = std::uniform_int_distribution<int>(0, n)(rng);
    const int e = exponent(rng);
    const bool negative = rng() & 1;
    std::string text = (negative ? "-" : "") + digits.substr(0, static_cast<std::size_t>(point)) +
                       "." + digits.substr(static_cast<std::size_t>(point));
    if (i % 2) text += (rng() & 1 ? "e" : "E") + std::to_string(e);
    // value = digits * 10^(e - fraction digits), built as a p/q string for GMP.
    const long scale = (i % 2 ? e : 0) - (n - point);
    std::string oracle = (negative ? "-" : "") + digits;
    if (scale >= 0) oracle += std::string(static_cast<std::size_t>(scale), '0');
    else oracle += "/1" + std::string(static_cast<std::size_t>(-scale), '0');
    INFO("token " << text << " oracle " << oracle);
    CHECK(must_parse(text) == gmp(oracle.c_str()));
  }
}

// Found by the .grasps reader fuzzer: the reader took 0x1p400000, 1e100000
// and 1e-100000 (short tokens within the limits), but their canonical forms
// (120,000 decimal digits; a 100,001-digit denominator) are longer than a
// token may be, so the written line did not read back; and 0x3p400000 and
// 100e99999 were normalized to exponents past the reader's caps.
TEST_CASE("format_rational keeps every number the reader accepts readable", "[rational_text]") {
  for (const char* token : {"0x1p400000", "-0x1.8p399999", "1e100000", "1e-100000", "-3e-99999", "12345e99990",
                            "0x1p-400000", "7e-100000",
                            // normalizing would move these exponents past the caps
                            "0x3p400000", "-0x0.8p-400000", "0x0.0003p-400000", "100e99999", "0.01e-99999",
                            "-0.0123e-99999"}) {
    INFO(token);
    const auto q = fc::parse_rational(token);
    REQUIRE(q);
    const std::string text = fc::format_rational(*q);
    CHECK(text.size() <= fc::kMaxRationalTokenLength);
    const auto back = fc::parse_rational(text);
    REQUIRE(back);
    CHECK(*back == *q);
  }
  // Ordinary numbers keep their canonical forms.
  CHECK(fc::format_rational(mpq_class(1, 3)) == "1/3");
  CHECK(fc::format_rational(mpq_class(1000)) == "1000");
}
