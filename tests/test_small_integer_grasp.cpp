// The limb-reading exact stage of NS-hom (kernels/small_integer_grasp.hpp,
// predicates/small_int.hpp): SmallInt's arithmetic is GMP's and refuses to
// wrap; the stage's verdict is GMP's on the integer-scaled grasp
// (kernels/integer_cone_grasp.hpp, an independent scaling) on random doubles
// of every size (subnormals and the extreme exponents included), on
// degenerate ones, and on every corpus family; and it refuses exactly the
// inputs it must.
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "corpus/degenerate_corpus.hpp"
#include "corpus/dyadic.hpp"
#include "kernels/evaluate.hpp"
#include "kernels/ns/ns.hpp"
#include "kernels/small_integer_grasp.hpp"
#include "test_support.hpp"

namespace {

using fc::Grasp;
using fc::NsHomogeneousKernel;
using fc::SmallInt;

bool gmp_ns_hom(const Grasp& g) { return NsHomogeneousKernel{}(fc::to_integer_cone_grasp(g)); }

std::optional<bool> small_stage(const Grasp& g, int max_bits = 8 * 64) {
  return fc::small_integer_force_closure(NsHomogeneousKernel{}, g, max_bits);
}

mpz_class to_mpz(const SmallInt& x) {
  const SmallInt::Word v = x.value();
  const unsigned __int128 m = v < 0 ? -static_cast<unsigned __int128>(v) : static_cast<unsigned __int128>(v);
  mpz_class z(std::to_string(static_cast<unsigned long long>(m >> 64)));
  z <<= 64;
  z += mpz_class(std::to_string(static_cast<unsigned long long>(m)));
  return v < 0 ? mpz_class(-z) : z;
}

SmallInt from_bits(std::mt19937_64& rng, int bits) {  // a random integer below 2^bits, random sign
  unsigned __int128 m = (static_cast<unsigned __int128>(rng()) << 64) | rng();
  m = bits >= 128 ? m : m & ((static_cast<unsigned __int128>(1) << bits) - 1);
  const auto v = static_cast<SmallInt::Word>(m >> (bits >= 128 ? 1 : 0));
  return SmallInt::of((rng() & 1) ? -v : v);
}

// A random double: `bits` significant bits, binary exponent `exp`, random
// sign; ldexp rounds once when the result is subnormal, and the rational
// it yields is exact whatever it is.
double random_double(std::mt19937_64& rng, int bits, int exp) {
  const double m = static_cast<double>((rng() >> (64 - bits)) | 1);  // odd, `bits` bits at most
  const double d = std::ldexp(m, exp - bits);
  return (rng() & 1) ? -d : d;
}

// A cone-form grasp of doubles with exponents around pos_exp (positions)
// and edge_exp (each edge), spread by up to +-spread, of up to `bits`
// significant bits; degenerate: contact 1 lies on its own left edge's line
// through contact 0 (an exactly zero torque) and contact 2 repeats it.
Grasp double_grasp(std::mt19937_64& rng, int bits, int pos_exp, int edge_exp, int spread, bool degenerate) {
  auto r = [&](int e) {
    const int b = 1 + static_cast<int>(rng() % static_cast<unsigned>(bits));
    const int off = spread == 0 ? 0 : static_cast<int>(rng() % static_cast<unsigned>(2 * spread + 1)) - spread;
    return mpq_class(random_double(rng, b, e + off));
  };
  Grasp g;
  for (fc::Contact& c : g.contacts)
    c = fc::Contact::with_cone(r(pos_exp), r(pos_exp), r(edge_exp), r(edge_exp), r(edge_exp), r(edge_exp));
  if (degenerate) {
    fc::Contact& c1 = g.contacts[1];
    c1.lx = (c1.x - g.contacts[0].x) * fc::power_of_two(edge_exp - pos_exp);
    c1.ly = (c1.y - g.contacts[0].y) * fc::power_of_two(edge_exp - pos_exp);
    g.contacts[2].x = c1.x;
    g.contacts[2].y = c1.y;
  }
  return g;
}

}  // namespace

TEST_CASE("SmallInt computes what GMP computes and throws instead of wrapping", "[small-int]") {
  const auto seed = fc::test::seed(41);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  std::mt19937_64 rng(seed);
  for (int t = 0; t < 20000; ++t) {
    const SmallInt x = from_bits(rng, 1 + static_cast<int>(rng() % 63));
    const SmallInt y = from_bits(rng, 1 + static_cast<int>(rng() % 63));
    const mpz_class a = to_mpz(x), b = to_mpz(y);
    INFO(a << " " << b);
    REQUIRE(to_mpz(x + y) == a + b);
    REQUIRE(to_mpz(x - y) == a - b);
    REQUIRE(to_mpz(x * y) == a * b);
    REQUIRE(to_mpz(-x) == -a);
    REQUIRE(fc::sign(x - y) == sgn(a - b));
    REQUIRE((x * y).bit_length() == (sgn(a * b) == 0 ? 0 : static_cast<int>(mpz_sizeinbase(mpz_class(a * b).get_mpz_t(), 2))));
  }
  // 2^126 fits, 2^127 does not (nor does -2^127, the one negative word
  // without a positive partner).
  const SmallInt big = SmallInt::of(static_cast<SmallInt::Word>(1) << 126);
  CHECK_THROWS_AS(big + big, fc::Uncertain);
  CHECK_THROWS_AS(-big - big, fc::Uncertain);
  CHECK_THROWS_AS(big * SmallInt(2), fc::Uncertain);
  CHECK_THROWS_AS(big * SmallInt(-2), fc::Uncertain);
  const SmallInt top = big - SmallInt(1) + big;  // 2^127 - 1, the largest word
  CHECK(to_mpz(top) == (mpz_class(1) << 127) - 1);
  CHECK(to_mpz(-top) == 1 - (mpz_class(1) << 127));
  CHECK(top.bit_length() == 127);
  CHECK_THROWS_AS(top + SmallInt(1), fc::Uncertain);
  CHECK_THROWS_AS(-top - SmallInt(1), fc::Uncertain);
}

TEST_CASE("the small-integer stage equals GMP on doubles of every size and refuses what it must", "[small-int]") {
  const auto seed = fc::test::seed(42);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  std::mt19937_64 rng(seed);
  int decided = 0, in_word = 0, trials = 0;
  // Short significands around random exponents, the extremes included:
  // positions and edges each near their own exponent (which costs nothing),
  // spread within a group by a few bits.
  const int exps[] = {-1074, -1060, -1022, -950, -700, -1, 0, 1, 60, 700, 950, 1000};
  for (int t = 0; t < 3000; ++t) {
    const int pe = exps[rng() % 12], ee = exps[rng() % 12];
    const int bits = 1 + static_cast<int>(rng() % 53);
    const int spread = static_cast<int>(rng() % 12);
    const Grasp g = double_grasp(rng, bits, pe, ee, spread, t % 3 == 0);
    INFO("trial " << t << " bits " << bits << " exponents " << pe << " " << ee << " spread " << spread);
    ++trials;
    const std::optional<bool> v = small_stage(g);
    if (!v) continue;
    ++decided;
    REQUIRE(*v == gmp_ns_hom(g));
    if (small_stage(g, 127)) ++in_word;
  }
  WARN("small-integer stage decided " << decided << " of " << trials << ", " << in_word << " in one word");
  CHECK(decided > trials / 2);
  CHECK(in_word > trials / 10);

  // Full doubles: every bit pattern that is finite, subnormals included.
  for (int t = 0; t < 3000; ++t) {
    auto any = [&] {
      double d;
      do {
        const std::uint64_t b = rng();
        std::memcpy(&d, &b, sizeof d);
      } while (!std::isfinite(d));
      return mpq_class(d);
    };
    Grasp g;
    for (fc::Contact& c : g.contacts) c = fc::Contact::with_cone(any(), any(), any(), any(), any(), any());
    if (const std::optional<bool> v = small_stage(g)) REQUIRE(*v == gmp_ns_hom(g));
  }

  // Refused: a group 2^-1074 .. 1 apart (the integers would pass 120 bits);
  // an odd part of 63 bits; a bound past 8 limbs; and max_bits is honoured.
  const Grasp unit = double_grasp(rng, 8, 0, 0, 0, false);
  Grasp spread_out = unit;
  spread_out.contacts[2].x = mpq_class(std::numeric_limits<double>::denorm_min());
  CHECK(small_stage(unit));
  CHECK_FALSE(small_stage(spread_out));
  Grasp long_odd = unit;
  long_odd.contacts[1].ly = mpq_class(mpz_class((mpz_class(1) << 62) + 1));
  CHECK_FALSE(small_stage(long_odd));
  long_odd.contacts[1].ly = mpq_class(mpz_class((mpz_class(1) << 61) + 1));
  CHECK(small_stage(long_odd));
  CHECK_FALSE(small_stage(long_odd, 127));  // e = 70: p + 3 e + 8 > 127
  Grasp long_den = unit;
  long_den.contacts[0].y = mpq_class(1, mpz_class((mpz_class(1) << 62) + 1));
  CHECK_FALSE(small_stage(long_den));
}

TEST_CASE("the small-integer stage equals GMP on every corpus family", "[small-int]") {
  const auto seed = fc::test::seed(43);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  for (const fc::FamilyInfo& f : fc::corpus_families()) {
    int decided = 0, in_word = 0;
    const int n = 600;
    for (int i = 0; i < n; ++i) {
      const Grasp g = fc::corpus_grasp(fc::FamilySpec{f.family, 0}, seed, static_cast<std::uint64_t>(i));
      INFO(f.name << " grasp " << i);
      const std::optional<bool> v = small_stage(g);
      if (!v) continue;
      ++decided;
      in_word += small_stage(g, 127).has_value();
      REQUIRE(*v == gmp_ns_hom(g));
    }
    WARN(f.name << ": small-integer stage decided " << decided << " of " << n << ", " << in_word << " in one word");
    // Every family but near (a move by 2^-k lengthens an odd part) is of
    // small integers, the scaled one included: its powers of two are free.
    // One word holds most of them; not the generic grasps with mu =
    // 1120/6351 (one in seven), whose 23-bit normals make 36-bit edges and
    // a bound of 23 + 3 * 36 + 8 = 139 bits.
    if (f.family != fc::CorpusFamily::Near) {
      CHECK(decided > n * 95 / 100);
      CHECK(in_word > n * 3 / 4);
    }
  }
}
