// The N-contact precision policies stage by stage: filtered == the
// independent exact reference (hull-exact) on every N-contact family, with
// each stage counted; n-scaled grasps decided by the filter after the
// power-of-two rescale, not by the exact stages; the certified stage on
// exactly collinear dual points and large circle grasps; the fixed-width
// exact stage equal to GMP up to its widest wrenches and refused one bit
// past.
#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "corpus/circle_sampler.hpp"
#include "corpus/n/n_families.hpp"
#include "n_test_support.hpp"

using fc::FilterStage;
using fc::FilterStats;
using fc::NGrasp;

namespace {

std::uint64_t decided_sum(const FilterStats& s) {
  std::uint64_t n = 0;
  for (int k = 0; k < fc::kFilterStages; ++k) n += s.decided[k];
  return n;
}

std::string stage_line(const FilterStats& s) {
  std::string line;
  for (int k = 0; k < fc::kFilterStages; ++k)
    line += std::string(" ") + fc::filter_stage_name(static_cast<FilterStage>(k)) + " " + std::to_string(s.decided[k]);
  return line;
}

}  // namespace

TEST_CASE("ns-n filtered equals hull-exact on every N-contact family, every stage counted", "[n]") {
  const auto seed = fc::test::seed(4242);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  for (const fc::NFamilyInfo& f : fc::n_families()) {
    INFO("family " << f.name);
    FilterStats stats;
    const int count = 300;
    for (int i = 0; i < count; ++i) {
      const NGrasp g = fc::n_family_grasp(f.family, seed, static_cast<std::uint64_t>(i), 3, 40);
      INFO("grasp " << i << ", N = " << g.contacts.size());
      const bool want = fc::hull_exact_n_force_closure(g);
      REQUIRE(fc::evaluate_n<fc::precision::Filtered>(fc::NsNKernel{}, g, &stats) == fc::verdict(want));
    }
    WARN(f.name << ":" << stage_line(stats) << ", fallbacks " << stats.fallbacks);
    CHECK(stats.evaluations == static_cast<std::uint64_t>(count));
    CHECK(decided_sum(stats) == stats.evaluations);
    CHECK(stats.fallbacks == stats.decided_by(FilterStage::ExactFixed) + stats.decided_by(FilterStage::ExactGmp));
    const std::uint64_t filter = stats.decided_by(FilterStage::SemiStatic) + stats.decided_by(FilterStage::Certified);
    if (f.family == fc::NFamily::Scaled || f.family == fc::NFamily::Generic) {
      // Without the rescale every n-scaled grasp went to the exact stages;
      // the unit-size grasps they come from are decided by the semi-static
      // bound nearly always.
      CHECK(stats.decided_by(FilterStage::SemiStatic) >= static_cast<std::uint64_t>(count) * 3 / 4);
    }
    if (f.family == fc::NFamily::Line) {
      // Exactly collinear dual points: zero orientations the bound cannot
      // certify, decided one by one by the certified stage.
      CHECK(stats.decided_by(FilterStage::Certified) > 0);
    }
    // Every family: the exact stages decide only what no filter stage could.
    CHECK(filter + stats.decided_by(FilterStage::Bounded) + stats.fallbacks == stats.evaluations);
  }
}

TEST_CASE("ns-n exact counts its stage; n-scaled grasps take the fixed-width integers", "[n]") {
  const auto seed = fc::test::seed(17);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  FilterStats stats;
  for (std::uint64_t i = 0; i < 100; ++i) {
    const NGrasp g = fc::n_family_grasp(fc::NFamily::Scaled, seed, i, 3, 20);
    const bool gmp = fc::ns_n_trace_of_wrenches(fc::integer_n_wrenches(g)).force_closure;
    REQUIRE(fc::evaluate_n<fc::precision::Exact>(fc::NsNKernel{}, g, &stats) == fc::verdict(gmp));
  }
  CHECK(stats.evaluations == 100);
  CHECK(decided_sum(stats) == 100);
  WARN("n-scaled exact:" << stage_line(stats));
}

TEST_CASE("the certified stage decides large circle grasps as the exact stages do", "[n]") {
  // Contacts on a circle with inward normals: every torque is +-mu r^2, the
  // dual points lie on two circles, and at N >= 1024 nearly every grasp has
  // three nearly collinear ones.
  const auto seed = fc::test::seed(99);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  std::mt19937_64 rng(seed);
  const mpq_class r(100), mu(1120, 6351);
  for (const int n : {1024, 4096}) {
    FilterStats stats;
    int fc_count = 0;
    const int grasps = n == 1024 ? 4 : 2;
    for (int i = 0; i < grasps; ++i) {
      NGrasp g;
      for (int k = 0; k < n; ++k) {
        mpq_class x, y;
        fc::circle_point(rng, r, x, y);
        g.contacts.push_back(fc::Contact::with_normal(x, y, -x, -y, mu));
      }
      const bool gmp = fc::ns_n_trace_of_wrenches(fc::integer_n_wrenches(g)).force_closure;
      REQUIRE(fc::evaluate_n<fc::precision::Filtered>(fc::NsNKernel{}, g, &stats) == fc::verdict(gmp));
      fc_count += gmp;
    }
    WARN("circle N = " << n << ":" << stage_line(stats) << ", force closure " << fc_count << " of " << grasps);
    CHECK(stats.fallbacks == 0);
  }
}

namespace {

// n frictionless contacts at small integer positions with random integer
// normals of about `bits` bits, then the normals shifted so that the widest
// integer wrench coordinate has exactly `bits` bits.
NGrasp wide_grasp(std::mt19937_64& rng, int n, int bits) {
  auto random_integer = [&](int b) {
    mpz_class z = 0;
    for (int k = 0; k < b; k += 32) z = (z << 32) + static_cast<unsigned long>(rng() & 0xffffffffu);
    z >>= static_cast<mp_bitcnt_t>((b + 31) / 32 * 32 - b);
    return (rng() & 1) ? z : mpz_class(-z);
  };
  NGrasp g;
  for (int i = 0; i < n; ++i) {
    const mpq_class x(static_cast<long>(rng() % 15) - 7), y(static_cast<long>(rng() % 15) - 7);
    g.contacts.push_back(fc::Contact::with_normal(x, y, mpq_class(random_integer(bits - 5)),
                                                  mpq_class(random_integer(bits - 5)), 0));
  }
  const auto w = fc::fixed_width_n_wrenches(g);
  REQUIRE(w);
  const int have = fc::wrench_bits(*w);
  for (fc::Contact& c : g.contacts) {
    mpq_mul_2exp(c.nx.get_mpq_t(), c.nx.get_mpq_t(), static_cast<mp_bitcnt_t>(bits - have));
    mpq_mul_2exp(c.ny.get_mpq_t(), c.ny.get_mpq_t(), static_cast<mp_bitcnt_t>(bits - have));
  }
  return g;
}

}  // namespace

TEST_CASE("fixed-width ns-n equals GMP at its widest wrenches and refuses one bit past", "[n]") {
  const auto seed = fc::test::seed(255);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  std::mt19937_64 rng(seed);
  STATIC_REQUIRE(fc::kFixedWidthNMaxBits == 255);
  int fc_count = 0;
  for (int i = 0; i < 60; ++i) {
    const int n = 3 + i % 10;
    const NGrasp g = wide_grasp(rng, n, fc::kFixedWidthNMaxBits);
    INFO("grasp " << i << ", N = " << n);
    REQUIRE(fc::wrench_bits(*fc::fixed_width_n_wrenches(g)) == fc::kFixedWidthNMaxBits);
    const bool want = fc::hull_exact_n_force_closure(g);
    const bool gmp = fc::ns_n_trace_of_wrenches(fc::integer_n_wrenches(g)).force_closure;
    REQUIRE(gmp == want);
    const std::optional<bool> fixed = fc::fixed_width_n_force_closure(fc::NsNKernel{}, g);
    REQUIRE(fixed);  // no overflow at the bound
    CHECK(*fixed == want);
    // One bit wider: the stage refuses (GMP decides), the verdict is kept.
    NGrasp wider = g;
    for (fc::Contact& c : wider.contacts) {
      mpq_mul_2exp(c.nx.get_mpq_t(), c.nx.get_mpq_t(), 1);
      mpq_mul_2exp(c.ny.get_mpq_t(), c.ny.get_mpq_t(), 1);
    }
    REQUIRE(fc::wrench_bits(*fc::fixed_width_n_wrenches(wider)) == fc::kFixedWidthNMaxBits + 1);
    CHECK_FALSE(fc::fixed_width_n_force_closure(fc::NsNKernel{}, wider));
    FilterStats stats;
    CHECK(fc::evaluate_n<fc::precision::Exact>(fc::NsNKernel{}, wider, &stats) == fc::verdict(want));
    CHECK(stats.decided_by(FilterStage::ExactGmp) == 1);
    fc_count += want;
  }
  // Both verdicts occur, so the comparison means something.
  CHECK(fc_count > 0);
  CHECK(fc_count < 60);
}

TEST_CASE("the N-contact rescale takes n-scaled grasps into the semi-static range", "[n]") {
  const auto seed = fc::test::seed(3);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  int out_of_range = 0;
  for (std::uint64_t i = 0; i < 200; ++i) {
    const NGrasp g = fc::n_family_grasp(fc::NFamily::Scaled, seed, i, 3, 30);
    auto fast = fc::to_n_cone_grasp<fc::SemiStaticDouble>(g);
    if (fc::semi_static_range_ok(fast)) continue;
    ++out_of_range;
    REQUIRE(fc::rescale_to_unit_size(fast));
    CHECK(fc::semi_static_range_ok(fast));
    double largest = 0;
    for (const auto& k : fast.c) largest = std::max({largest, std::fabs(k.cone.x.value()), std::fabs(k.cone.y.value())});
    CHECK(largest >= 1.0);
    CHECK(largest < 2.0);
  }
  CHECK(out_of_range > 100);
}
