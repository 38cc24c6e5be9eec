// Exact invariances of the 3D reduction on seeded random grasps, and every
// build against the exact one. The exact verdict is unchanged by
//   reordering the contacts, translating, rotating exactly (R from an integer
//   quaternion q: rational entries over |q|^2), scaling each normal or edge
//   by its own positive rational, and scaling all positions by 2^k;
// the test checks that both exact kernels keep it (they share no sign
// with the transformed input), that filtered equals exact on every variant,
// that interval never contradicts exact, that mpfr:200 equals exact on the
// generic base grasps, and that ns and ns-hom agree. Double's failures are
// counted and printed, not asserted.
#include <algorithm>
#include <array>
#include <random>

#include "test_3d_ns_random.hpp"
#include "test_3d_ns_support.hpp"
#include "test_support.hpp"

using namespace fc;
using namespace fc::test3;

namespace {

using Transform = Vec3Q (*)(const Vec3Q&);

Grasp3 map_grasp(const Grasp3& g, const std::function<Vec3Q(const Vec3Q&)>& position,
                 const std::function<Vec3Q(const Vec3Q&, int)>& direction) {
  Grasp3 out = g;
  int index = 0;
  for (Contact3& c : out.contacts) {
    c.p = position(c.p);
    if (c.form == Contact3::Form::Circular) {
      c.n = direction(c.n, index++);
    } else {
      for (Vec3Q& e : c.edges) e = direction(e, index++);
    }
  }
  return out;
}

Vec3Q times(const mpq_class& s, const Vec3Q& a) { return {s * a[0], s * a[1], s * a[2]}; }

struct Rotation {
  std::array<std::array<mpq_class, 3>, 3> r;
  Vec3Q operator()(const Vec3Q& a) const {
    Vec3Q out;
    for (int i = 0; i < 3; ++i) out[i] = r[i][0] * a[0] + r[i][1] * a[1] + r[i][2] * a[2];
    return out;
  }
};

// The rotation of the unit quaternion q / |q|, exactly: entries over |q|^2.
Rotation quaternion_rotation(long a, long b, long c, long d) {
  const mpq_class s = a * a + b * b + c * c + d * d;
  Rotation R;
  const long m[3][3] = {{a * a + b * b - c * c - d * d, 2 * (b * c - a * d), 2 * (b * d + a * c)},
                        {2 * (b * c + a * d), a * a - b * b + c * c - d * d, 2 * (c * d - a * b)},
                        {2 * (b * d - a * c), 2 * (c * d + a * b), a * a - b * b - c * c + d * d}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      R.r[i][j] = mpq_class(m[i][j]) / s;
      R.r[i][j].canonicalize();
    }
  return R;
}

mpq_class power_of_two(int k) {
  mpq_class x(1);
  if (k >= 0) mpz_mul_2exp(x.get_num_mpz_t(), x.get_num_mpz_t(), k);
  else mpz_mul_2exp(x.get_den_mpz_t(), x.get_den_mpz_t(), -k);
  return x;
}

struct Tally {
  int grasps = 0, force_closure = 0, variants = 0, double_wrong = 0;
  std::array<int, 10> double_wrong_by_variant{};  // base, 5 orders, shift, rotation, scales, 2^k
  std::array<FilterStats, 10> filtered_by_variant{};
};

template <class Kernel>
void check_variant(const Kernel& kernel, const Grasp3& g, Verdict truth, Tally& tally, int which) {
  ++tally.variants;
  CHECK(evaluate3<precision::Exact>(kernel, g) == truth);
  CHECK(evaluate3<precision::Filtered>(kernel, g, &tally.filtered_by_variant[which]) == truth);
  const Verdict interval = evaluate3<precision::Interval>(kernel, g);
  CHECK((interval == truth || interval == Verdict::Undecided));
  const bool wrong = evaluate3<precision::Double>(kernel, g) != truth;
  tally.double_wrong += wrong;
  tally.double_wrong_by_variant[which] += wrong;
}

}  // namespace

TEST_CASE("3d: exact invariances and every build on random grasps", "[3d]") {
  const std::uint64_t seed = fc::test::seed(20261216);
  INFO("seed " << seed << " (FC_TEST_SEED overrides)");
  WARN("3d invariance seed " << seed);
  std::mt19937_64 rng(seed);
  MpfrNumber<0>::set_precision(200);
  Tally tally;
  const int n = 240;
  for (int i = 0; i < n; ++i) {
    const Grasp3 g = random_grasp3(rng, i % 3);
    const Verdict truth = evaluate3<precision::Exact>(Ns3Kernel(), g);
    INFO("grasp " << i);
    ++tally.grasps;
    tally.force_closure += truth == Verdict::ForceClosure;
    // ns and ns-hom agree exactly; mpfr:200 on the generic base grasp.
    CHECK(evaluate3<precision::Exact>(Ns3HomogeneousKernel(), g) == truth);
    CHECK(evaluate3<precision::Mpfr<0>>(Ns3Kernel(), g) == truth);
    CHECK(evaluate3<precision::Mpfr<0>>(Ns3HomogeneousKernel(), g) == truth);

    std::vector<Grasp3> variants;
    std::array<int, 3> order = {0, 1, 2};
    while (std::next_permutation(order.begin(), order.end())) {
      Grasp3 h = g;
      for (int k = 0; k < 3; ++k) h.contacts[k] = g.contacts[order[k]];
      variants.push_back(h);
    }
    const Vec3Q shift = integer_vector(rng, 1000);
    variants.push_back(map_grasp(
        g, [&](const Vec3Q& p) { return Vec3Q{p[0] + shift[0], p[1] + shift[1], p[2] + shift[2]}; },
        [](const Vec3Q& d, int) { return d; }));
    const Rotation R = quaternion_rotation(uniform(rng, -9, 9), uniform(rng, -9, 9), uniform(rng, -9, 9),
                                           uniform(rng, 1, 9));
    variants.push_back(map_grasp(g, R, [&](const Vec3Q& d, int) { return R(d); }));
    std::vector<mpq_class> scales;
    for (int k = 0; k < 64 * 3; ++k) {
      mpq_class s(uniform(rng, 1, 1000), uniform(rng, 1, 1000));
      s.canonicalize();
      scales.push_back(s);
    }
    variants.push_back(map_grasp(
        g, [](const Vec3Q& p) { return p; }, [&](const Vec3Q& d, int k) { return times(scales[k], d); }));
    const mpq_class big = power_of_two(static_cast<int>(uniform(rng, -600, 600)));
    variants.push_back(map_grasp(
        g, [&](const Vec3Q& p) { return times(big, p); }, [](const Vec3Q& d, int) { return d; }));

    check_variant(Ns3Kernel(), g, truth, tally, 0);
    check_variant(Ns3HomogeneousKernel(), g, truth, tally, 0);
    for (std::size_t k = 0; k < variants.size(); ++k) {
      check_variant(Ns3Kernel(), variants[k], truth, tally, static_cast<int>(k) + 1);
      check_variant(Ns3HomogeneousKernel(), variants[k], truth, tally, static_cast<int>(k) + 1);
    }
  }
  FilterStats filtered;
  std::string fallbacks;
  for (const FilterStats& f : tally.filtered_by_variant) {
    filtered.evaluations += f.evaluations;
    filtered.fallbacks += f.fallbacks;
    fallbacks += " " + std::to_string(f.fallbacks);
  }
  // Both verdicts must occur, or the invariances say little.
  CHECK(tally.force_closure > n / 10);
  CHECK(tally.force_closure < n - n / 10);
  std::string double_wrong;
  for (int w : tally.double_wrong_by_variant) double_wrong += " " + std::to_string(w);
  WARN("3d random: " << tally.grasps << " grasps, " << tally.force_closure << " FC; " << tally.variants
                     << " evaluations per build (variants: base, 5 orders, shift, rotation, scales, 2^k); "
                     << "double wrong on " << tally.double_wrong << " (by variant:" << double_wrong
                     << "); filtered fell back on " << filtered.fallbacks << " of " << filtered.evaluations
                     << " (by variant:" << fallbacks << ")");
}
