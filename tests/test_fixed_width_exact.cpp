// The fixed-width exact stage of NS-hom (kernels/fixed_width_grasp.hpp):
// FixedInt's arithmetic is GMP's, an overflow throws instead of wrapping,
// and the stage's verdict is GMP's on every corpus family, on random grasps
// at the largest bit lengths its width allows, and it refuses just past them.
#include <random>

#include "corpus/circle_sampler.hpp"
#include "corpus/degenerate_corpus.hpp"
#include "corpus/dyadic.hpp"
#include "kernels/evaluate.hpp"
#include "kernels/fixed_width_grasp.hpp"
#include "kernels/ns/ns.hpp"
#include "fixed_int_support.hpp"
#include "test_support.hpp"

namespace {

using fc::Grasp;
using fc::NsHomogeneousKernel;
using fc::test::from_mpz;
using fc::test::random_integer;
using fc::test::to_mpz;

bool gmp_ns_hom(const Grasp& g) { return NsHomogeneousKernel{}(fc::to_integer_cone_grasp(g)); }

// A cone-form grasp of integers: positions of p bits, edges of e bits (so the
// integer scaling is the identity and the bit lengths are exactly p and e).
// degenerate: contact 2 repeats contact 1's point and contact 1's left edge
// points along p_1 - p_0 (zero torque), which sends NS-hom down its slow paths.
Grasp integer_grasp(std::mt19937_64& rng, int p, int e, bool degenerate) {
  Grasp g;
  for (fc::Contact& c : g.contacts)
    c = fc::Contact::with_cone(mpq_class(random_integer(rng, p)), mpq_class(random_integer(rng, p)),
                               mpq_class(random_integer(rng, e)), mpq_class(random_integer(rng, e)),
                               mpq_class(random_integer(rng, e)), mpq_class(random_integer(rng, e)));
  if (degenerate) {
    // Contact 0 at the origin and p_1 along contact 1's left edge (a zero
    // torque), each at its full bit length; contact 2 repeats p_1.
    fc::Contact& c1 = g.contacts[1];
    g.contacts[0].x = 0;
    g.contacts[0].y = 0;
    if (p <= e) {
      c1.lx = c1.x;
      c1.ly = c1.y;
    } else {
      c1.x = c1.lx * fc::power_of_two(p - e);
      c1.y = c1.ly * fc::power_of_two(p - e);
    }
    g.contacts[2].x = c1.x;
    g.contacts[2].y = c1.y;
  }
  return g;
}

}  // namespace

TEST_CASE("FixedInt computes what GMP computes and throws on overflow", "[fixed-width]") {
  const auto seed = fc::test::seed(21);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  std::mt19937_64 rng(seed);
  using I = fc::FixedInt<4>;
  for (int t = 0; t < 20000; ++t) {
    const mpz_class a = random_integer(rng, 1 + static_cast<int>(rng() % 127));
    const mpz_class b = random_integer(rng, 1 + static_cast<int>(rng() % 127));
    const I x = from_mpz<4>(a), y = from_mpz<4>(b);
    INFO(a << " " << b);
    REQUIRE(to_mpz(x + y) == a + b);
    REQUIRE(to_mpz(x - y) == a - b);
    REQUIRE(to_mpz(y - x) == b - a);
    REQUIRE(to_mpz(x * y) == a * b);
    REQUIRE(to_mpz(-x) == -a);
    REQUIRE(fc::sign(x - x) == 0);
    REQUIRE((x * y).bit_length() == static_cast<int>(mpz_sizeinbase(mpz_class(a * b).get_mpz_t(), 2)));
  }
  // 2^255 fits four limbs, 2^256 does not.
  const I big = from_mpz<4>(mpz_class(1) << 255);
  CHECK(to_mpz(big) == mpz_class(1) << 255);
  CHECK_THROWS_AS(big + big, fc::Uncertain);
  CHECK_THROWS_AS(big * I(2), fc::Uncertain);
  CHECK_THROWS_AS(from_mpz<4>(mpz_class(1) << 256), fc::Uncertain);
  CHECK(to_mpz(big - big + big) == mpz_class(1) << 255);
}

TEST_CASE("the fixed-width stage equals GMP on every corpus family and on circle grasps", "[fixed-width]") {
  const auto seed = fc::test::seed(13);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  int fixed = 0, total = 0;
  for (const fc::FamilyInfo& f : fc::corpus_families())
    for (std::uint64_t i = 0; i < 800; ++i) {
      const Grasp g = fc::corpus_grasp(fc::FamilySpec{f.family, 0}, seed, i);
      INFO(f.name << " grasp " << i);
      const std::optional<bool> v = fc::fixed_width_force_closure(NsHomogeneousKernel{}, g);
      ++total;
      if (!v) continue;
      ++fixed;
      REQUIRE(*v == gmp_ns_hom(g));
    }
  for (const Grasp& g : fc::circle_grasps(500, seed, mpq_class(100), mpq_class(1120, 6351))) {
    const std::optional<bool> v = fc::fixed_width_force_closure(NsHomogeneousKernel{}, g);
    REQUIRE(v);  // circle grasps always fit
    REQUIRE(*v == gmp_ns_hom(g));
  }
  // Only the scaled family (2^+-700) is too wide.
  WARN("fixed width decided " << fixed << " of " << total << " family grasps");
  CHECK(fixed >= total * 6 / 7 - 50);
}

TEST_CASE("the fixed-width stage is exact at its largest bit lengths and refuses past them", "[fixed-width]") {
  const auto seed = fc::test::seed(34);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  std::mt19937_64 rng(seed);
  // 2p + 4e + 8 = 64 * 16: the widest width exactly.
  const std::pair<int, int> limits[] = {{200, 154}, {504, 2}, {8, 250}};
  for (const auto& [p, e] : limits) {
    REQUIRE(2 * p + 4 * e + 8 == 64 * fc::kFixedWidthMaxLimbs);
    for (int t = 0; t < 300; ++t) {
      const bool degenerate = t % 3 == 0;
      const Grasp g = integer_grasp(rng, p, e, degenerate);
      INFO("p " << p << " e " << e << " trial " << t);
      const std::optional<bool> v = fc::fixed_width_force_closure(NsHomogeneousKernel{}, g);
      REQUIRE(v);
      REQUIRE(*v == gmp_ns_hom(g));
      // One more bit of position, or of edge: past the full bound, the
      // stage decides only when the generic path's bound (p + 3e + 8 bits)
      // suffices, and then it must still be right.
      for (const Grasp& h : {integer_grasp(rng, p + 1, e, degenerate), integer_grasp(rng, p, e + 1, degenerate)})
        if (const std::optional<bool> w = fc::fixed_width_force_closure(NsHomogeneousKernel{}, h)) REQUIRE(*w == gmp_ns_hom(h));
    }
  }
  // Past the generic path's bound too: refused, GMP decides.
  const std::pair<int, int> generic_limits[] = {{200, 272}, {1016, 0}};
  for (const auto& [p, e] : generic_limits) {
    REQUIRE(p + 3 * (e + 1) + 8 > 64 * fc::kFixedWidthMaxLimbs);
    for (int t = 0; t < 20; ++t)
      CHECK_FALSE(fc::fixed_width_force_closure(NsHomogeneousKernel{}, integer_grasp(rng, p + 1, e + 1, t % 2 == 0)));
  }
  // And the exact policy counts which exact stage decided.
  fc::FilterStats stats;
  fc::evaluate<fc::precision::Exact>(NsHomogeneousKernel{}, integer_grasp(rng, 200, 154, false), &stats);
  fc::evaluate<fc::precision::Exact>(NsHomogeneousKernel{}, integer_grasp(rng, 201, 273, false), &stats);
  CHECK(stats.decided_by(fc::FilterStage::ExactFixed) == 1);
  CHECK(stats.decided_by(fc::FilterStage::ExactGmp) == 1);
}
