// The sized fixed-width exact stage of NS-hom (kernels/sized_integer_grasp.hpp)
// and the arithmetic under it (predicates/fixed_int.hpp): FixedInt's
// products and sums are GMP's at every limb count, the stage's verdict is
// GMP's on the integer-scaled grasp (kernels/integer_cone_grasp.hpp, an
// independent scaling), the rational build's and hull-exact's on every
// corpus family and on circle grasps, it decides at the largest sizes its
// bound admits and refuses just past them. And the allocation-free
// exactness test of from_rational<BoundedDouble> agrees with its definition
// (Rational(nearest_double(q)) == q).
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "corpus/circle_sampler.hpp"
#include "corpus/degenerate_corpus.hpp"
#include "corpus/dyadic.hpp"
#include "kernels/evaluate.hpp"
#include "kernels/hull_exact.hpp"
#include "kernels/ns/ns.hpp"
#include "kernels/sized_integer_grasp.hpp"
#include "fixed_int_support.hpp"
#include "test_support.hpp"

namespace {

using fc::Grasp;
using fc::NsHomogeneousKernel;
using fc::test::from_mpz;
using fc::test::random_integer;
using fc::test::to_mpz;

bool gmp_ns_hom(const Grasp& g) { return NsHomogeneousKernel{}(fc::to_integer_cone_grasp(g)); }
bool rational_ns_hom(const Grasp& g) { return NsHomogeneousKernel{}(fc::to_cone_grasp<fc::Rational>(g)); }

std::optional<bool> sized_stage(const Grasp& g) { return fc::sized_integer_force_closure(NsHomogeneousKernel{}, g); }

// An odd positive integer of exactly `bits` bits (>= 1).
mpz_class random_odd(std::mt19937_64& rng, int bits) {
  mpz_class z = abs(random_integer(rng, bits));
  if (bits > 1) z |= 1;
  return z;
}

// A grasp of rationals: positions num/den with numerators of `pn` bits and
// three distinct odd denominators of `pd` bits (one a contact, shared by x
// and y, as on the circle), normals of `nn`-bit numerators over one
// `nd`-bit odd denominator each, mu a ratio of `mb`-bit odd integers. The
// sizes the stage's bound reads are then exactly these: p = pn + 2 pd
// (the other two denominators), e = nn + mb + 1.
Grasp rational_grasp(std::mt19937_64& rng, int pn, int pd, int nn, int nd, int mb) {
  Grasp g;
  mpz_class dens[3];
  for (int i = 0; i < 3; ++i) {
    bool fresh;
    do {  // distinct magnitudes (and, for pd = 1, all of them 1)
      dens[i] = random_odd(rng, pd);
      fresh = true;
      for (int j = 0; j < i; ++j) fresh = fresh && dens[j] != dens[i];
    } while (!fresh && pd > 2);
  }
  for (int i = 0; i < 3; ++i) {
    auto ratio = [&](const mpz_class& num, const mpz_class& den) {
      mpq_class q(num, den);
      q.canonicalize();
      return q;
    };
    // Numerators odd too, so that canonical form keeps the chosen sizes
    // only when coprime: the test recomputes the bound from what GMP holds.
    const mpz_class nd_den = random_odd(rng, nd);
    const mpz_class mu_num = random_odd(rng, mb), mu_den = random_odd(rng, mb);
    g.contacts[i] = fc::Contact::with_normal(ratio(random_integer(rng, pn), dens[i]), ratio(random_integer(rng, pn), dens[i]),
                                             ratio(random_integer(rng, nn), nd_den), ratio(random_integer(rng, nn), nd_den),
                                             ratio(mu_num, mu_den));
  }
  return g;
}

// The stage's bound, recomputed here from the bit lengths of what GMP
// holds (the grasp's canonical numerators and denominators), independently
// of the stage's reading of them.
std::pair<int, int> bound_of(const Grasp& g) {
  auto bits = [](const mpz_class& z) { return sgn(z) == 0 ? 0 : static_cast<int>(mpz_sizeinbase(z.get_mpz_t(), 2)); };
  std::vector<mpz_class> dens;
  int den_bits = 0;
  for (const fc::Contact& c : g.contacts)
    for (const mpq_class* q : {&c.x, &c.y})
      if (std::find(dens.begin(), dens.end(), abs(q->get_den())) == dens.end()) {
        dens.push_back(abs(q->get_den()));
        den_bits += bits(q->get_den());
      }
  int p = 0, e = 0;
  for (const fc::Contact& c : g.contacts) {
    for (const mpq_class* q : {&c.x, &c.y}) p = std::max(p, bits(q->get_num()) + den_bits - bits(q->get_den()));
    const bool same = c.nx.get_den() == c.ny.get_den();
    const int a = bits(c.nx.get_num()) + (same ? 0 : bits(c.ny.get_den()));
    const int b = bits(c.ny.get_num()) + (same ? 0 : bits(c.nx.get_den()));
    e = std::max(e, std::max(a, b) + std::max(bits(c.mu.get_num()), bits(c.mu.get_den())) + 1);
  }
  return {p, e};
}

}  // namespace

TEST_CASE("FixedInt<8> products and sums are GMP's at every limb count", "[small-int][sized]") {
  const auto seed = fc::test::seed(55);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  std::mt19937_64 rng(seed);
  using I = fc::FixedInt<8>;
  for (int t = 0; t < 20000; ++t) {
    // Up to 8 limbs each; a product of more than 8 limbs must throw, one of
    // 8 limbs from operands of 9 limbs together (the n = K + 1 path) must not.
    const mpz_class a = random_integer(rng, static_cast<int>(rng() % 513));
    const mpz_class b = random_integer(rng, static_cast<int>(rng() % 513));
    const I x = from_mpz<8>(a), y = from_mpz<8>(b);
    INFO(a << " " << b);
    REQUIRE(to_mpz(x - y) == a - b);
    REQUIRE(to_mpz(y - x) == b - a);
    REQUIRE(to_mpz(x - x) == 0);
    if (mpz_sizeinbase(mpz_class(abs(a) + abs(b)).get_mpz_t(), 2) <= 512) REQUIRE(to_mpz(x + y) == a + b);
    const mpz_class ab = a * b;
    if (sgn(ab) == 0 || mpz_sizeinbase(mpz_class(abs(ab)).get_mpz_t(), 2) <= 512) {
      REQUIRE(to_mpz(x * y) == ab);
      REQUIRE(to_mpz(y * x) == ab);
    } else {
      REQUIRE_THROWS_AS(x * y, fc::Uncertain);
    }
  }
  // Five limbs times four whose product fits eight: the spare-limb path.
  const mpz_class a = (mpz_class(1) << 256) + 1, b = (mpz_class(1) << 255) - 1;
  CHECK(to_mpz(from_mpz<8>(a) * from_mpz<8>(b)) == a * b);
  CHECK_THROWS_AS(from_mpz<8>(a) * from_mpz<8>(mpz_class(1) << 256), fc::Uncertain);
  const I top = from_mpz<8>((mpz_class(1) << 512) - 1);
  CHECK_THROWS_AS(top + I(1), fc::Uncertain);
  CHECK_THROWS_AS(top - I(-1), fc::Uncertain);
  CHECK(to_mpz(top - I(1) - top) == -1);
}

TEST_CASE("the sized stage equals GMP, rationals and hull-exact on every corpus family and circle grasps",
          "[small-int][sized][exact]") {
  const auto seed = fc::test::seed(89);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  int decided = 0, total = 0;
  for (const fc::FamilyInfo& f : fc::corpus_families())
    for (std::uint64_t i = 0; i < 300; ++i) {
      const Grasp g = fc::corpus_grasp(fc::FamilySpec{f.family, 0}, seed, i);
      INFO(f.name << " grasp " << i);
      const bool reference = gmp_ns_hom(g);
      REQUIRE(rational_ns_hom(g) == reference);
      REQUIRE(fc::hull_exact_force_closure(g) == reference);
      REQUIRE(fc::evaluate<fc::precision::Exact>(NsHomogeneousKernel{}, g) ==
              (reference ? fc::Verdict::ForceClosure : fc::Verdict::NotForceClosure));
      ++total;
      if (const std::optional<bool> v = sized_stage(g)) {
        ++decided;
        REQUIRE(*v == reference);
      }
    }
  WARN("the sized stage decided " << decided << " of " << total << " family grasps");
  CHECK(decided >= total * 6 / 7 - 50);  // all but the scaled family (2^+-700)
  fc::FilterStats stats;
  for (const Grasp& g : fc::circle_grasps(400, seed, mpq_class(100), mpq_class(1120, 6351))) {
    const std::optional<bool> v = sized_stage(g);
    REQUIRE(v);  // circle grasps always fit
    REQUIRE(*v == gmp_ns_hom(g));
    REQUIRE(*v == fc::hull_exact_force_closure(g));
    fc::evaluate<fc::precision::Exact>(NsHomogeneousKernel{}, g, &stats);
  }
  CHECK(stats.decided_by(fc::FilterStage::ExactFixed) == 400);
}

TEST_CASE("the sized stage is exact at the largest sizes its bound admits and refuses past them",
          "[small-int][sized]") {
  const auto seed = fc::test::seed(144);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  std::mt19937_64 rng(seed);
  // (pn, pd, nn, nd, mb): positions, normals, mu; every one a full 16 limbs
  // (2p + 4e + 8 = 1024) by the bound, or up to it where coprimality trims.
  const int shapes[][5] = {{80, 60, 140, 40, 13}, {200, 1, 140, 1, 13}, {2, 1, 242, 1, 10}, {500, 1, 2, 1, 1}};
  int at_limit = 0;
  for (const auto& s : shapes)
    for (int t = 0; t < 60; ++t) {
      const Grasp g = rational_grasp(rng, s[0], s[1], s[2], s[3], s[4]);
      const auto [p, e] = bound_of(g);
      INFO("shape " << s[0] << " " << s[1] << " " << s[2] << " " << s[3] << " " << s[4] << ", p " << p << " e " << e);
      const std::optional<bool> v = sized_stage(g);
      if (2 * p + 4 * e + 8 <= 1024) {
        at_limit += 2 * p + 4 * e + 8 >= 1024 - 16;
        REQUIRE(v);
        REQUIRE(*v == gmp_ns_hom(g));
        REQUIRE(*v == rational_ns_hom(g));
      } else if (p + 3 * e + 8 > 1024) {
        REQUIRE_FALSE(v);
      } else if (v) {
        REQUIRE(*v == gmp_ns_hom(g));
      }
    }
  CHECK(at_limit > 60);  // the shapes do reach the limit
  // Past the generic path's bound: refused, and the exact policy still
  // decides (through GMP).
  for (int t = 0; t < 20; ++t) {
    const Grasp g = rational_grasp(rng, 80, 60, 265, 50, 13);
    const auto [p, e] = bound_of(g);
    INFO("p " << p << " e " << e);
    REQUIRE(p + 3 * e + 8 > 1024);
    CHECK_FALSE(sized_stage(g));
    CHECK((fc::evaluate<fc::precision::Exact>(NsHomogeneousKernel{}, g) == fc::Verdict::ForceClosure) ==
          gmp_ns_hom(g));
  }
}

TEST_CASE("is_exactly_double agrees with Rational(nearest_double(q)) == q", "[small-int][bounded_double]") {
  const auto seed = fc::test::seed(233);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  std::mt19937_64 rng(seed);
  auto definition = [](const mpq_class& q) {
    const double d = fc::nearest_double(q);
    return std::isfinite(d) && mpq_class(d) == q;
  };
  auto check = [&](const mpq_class& q) {
    INFO(q);
    if (std::isfinite(fc::nearest_double(q))) REQUIRE(fc::is_exactly_double(q) == definition(q));
  };
  // Edges: odd parts of 52, 53, 54 bits at every exponent around the range's
  // ends (subnormals, 2^-1074, 2^-1075, 2^1023, just below 2^1024).
  for (int odd_bits : {1, 2, 52, 53, 54, 60}) {
    const mpz_class odd = random_odd(rng, odd_bits);
    for (long exp : {-1140L, -1076L, -1075L, -1074L, -1073L, -1030L, -1023L, -1022L, -1000L, -60L, -1L, 0L, 1L, 60L,
                     900L, 969L, 970L, 971L, 1000L, 1022L, 1023L}) {
      for (int s : {1, -1}) {
        const mpq_class q = mpq_class(s * odd) * fc::power_of_two(exp);
        check(q);
        check(q + fc::power_of_two(exp - 80));
        check(q / 3);
      }
    }
  }
  CHECK(fc::is_exactly_double(mpq_class(0)));
  CHECK(fc::is_exactly_double(fc::power_of_two(-1074)));
  CHECK_FALSE(fc::is_exactly_double(fc::power_of_two(-1075)));
  CHECK(fc::is_exactly_double(mpq_class(std::numeric_limits<double>::max())));
  CHECK(fc::is_exactly_double(mpq_class((mpz_class(1) << 53) - 1)));
  CHECK_FALSE(fc::is_exactly_double(mpq_class((mpz_class(1) << 54) - 1)));
  CHECK(fc::is_exactly_double(mpq_class(mpz_class(1), mpz_class(1) << 1074)));
  // Random doubles (exact), and random rationals near them.
  for (int t = 0; t < 20000; ++t) {
    const int bits = 1 + static_cast<int>(rng() % 60);
    const long exp = static_cast<long>(rng() % 2200) - 1100;
    mpq_class q = mpq_class(random_odd(rng, bits)) * fc::power_of_two(exp);
    if (rng() & 1) q = -q;
    check(q);
    mpq_class r(random_integer(rng, 1 + static_cast<int>(rng() % 70)), random_odd(rng, 1 + static_cast<int>(rng() % 8)));
    r.canonicalize();
    check(r);
  }
}
