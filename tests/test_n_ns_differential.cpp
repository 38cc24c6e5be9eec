// ns-n against independent references: ns-hom on every three-contact
// corpus (N = 3), hull-exact on seeded grasps of N = 3..64 and on every
// N-contact family; filtered == exact, interval never contradicts; exact
// invariances (contact order, Pythagorean rotations, translations,
// power-of-two scaling).
#include <algorithm>
#include <filesystem>
#include <functional>
#include <random>

#include "corpus/degenerate_corpus.hpp"
#include "corpus/grasp_families.hpp"
#include "corpus/n/n_families.hpp"
#include "kernels/evaluate.hpp"
#include "kernels/ns/ns.hpp"
#include "n_test_support.hpp"

using fc::NGrasp;
using fc::Verdict;

namespace {

void check_ns_n_equals_ns_hom(const fc::Grasp& g) {
  const bool want = fc::evaluate<fc::precision::Exact>(fc::NsHomogeneousKernel{}, g) == Verdict::ForceClosure;
  const NGrasp n = fc::n_grasp_of(g);
  REQUIRE(fc::test::ns_n_exact(n) == want);
  CHECK(fc::evaluate_n<fc::precision::Filtered>(fc::NsNKernel{}, n) == fc::verdict(want));
}

}  // namespace

TEST_CASE("ns-n on three contacts equals ns-hom on every three-contact corpus", "[n]") {
  const auto seed = fc::test::seed(311);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  fc::GraspGenerator gen(seed);
  int count = 0;
  for (auto f : {fc::GraspFamily::Generic, fc::GraspFamily::SharedLine, fc::GraspFamily::ZeroTorque,
                 fc::GraspFamily::Repeated, fc::GraspFamily::Concurrent, fc::GraspFamily::AtInfinity,
                 fc::GraspFamily::OnBoundary})
    for (int i = 0; i < 300; ++i, ++count) check_ns_n_equals_ns_hom(gen.next(f));
  for (const fc::FamilyInfo& f : fc::corpus_families()) {
    fc::FamilySpec spec;
    spec.family = f.family;
    INFO("corpus family " << f.name);
    for (std::uint64_t i = 0; i < 300; ++i, ++count) check_ns_n_equals_ns_hom(fc::corpus_grasp(spec, seed, i));
  }
  for (const std::string& file : fc::test::regression_files(".grasps")) {
    const fc::ReadResult r = fc::read_grasps_file(file);
    INFO(file);
    REQUIRE(r.ok());
    for (const fc::GraspLine& l : r.grasps) {
      INFO("line " << l.line_number);
      check_ns_n_equals_ns_hom(l.grasp);
      if (l.grasp.expected) CHECK(fc::test::ns_n_exact(fc::n_grasp_of(l.grasp)) == *l.grasp.expected);
      ++count;
    }
  }
  CHECK(count > 4000);
}

TEST_CASE("ns-n exact equals hull-exact on 20,000 seeded grasps of 3 to 64 contacts", "[n]") {
  const auto seed = fc::test::seed(2024);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  int fc_count = 0, total = 0, undecided = 0;
  for (std::uint64_t i = 0; i < 20000; ++i) {
    // Mostly small N (the reference costs grow with N), all of 3..64 seen.
    const std::size_t hi = i % 10 == 0 ? 64 : 12;
    const NGrasp g = fc::n_family_grasp(fc::NFamily::Generic, seed, i, 3, hi);
    INFO("grasp " << i << ", N = " << g.contacts.size());
    const bool want = fc::hull_exact_n_force_closure(g);
    REQUIRE(fc::test::ns_n_exact(g) == want);
    REQUIRE(fc::evaluate_n<fc::precision::Filtered>(fc::NsNKernel{}, g) == fc::verdict(want));
    const Verdict iv = fc::evaluate_n<fc::precision::Interval>(fc::NsNKernel{}, g);
    REQUIRE((iv == Verdict::Undecided || iv == fc::verdict(want)));
    undecided += iv == Verdict::Undecided;
    fc_count += want;
    ++total;
  }
  // Both verdicts must be well represented for the comparison to mean much.
  CHECK(fc_count > total / 5);
  CHECK(fc_count < total * 4 / 5);
  WARN("force closure " << fc_count << " of " << total << ", interval undecided " << undecided);
}

TEST_CASE("ns-n exact equals hull-exact on every N-contact family", "[n]") {
  const auto seed = fc::test::seed(77);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  for (const fc::NFamilyInfo& f : fc::n_families()) {
    INFO("family " << f.name);
    int fc_count = 0;
    for (std::uint64_t i = 0; i < 400; ++i) {
      const NGrasp g = fc::n_family_grasp(f.family, seed, i, 3, 40);
      INFO("grasp " << i << ", N = " << g.contacts.size());
      const bool want = fc::hull_exact_n_force_closure(g);
      if (g.expected) REQUIRE(*g.expected == want);
      REQUIRE(fc::test::ns_n_exact(g) == want);
      REQUIRE(fc::evaluate_n<fc::precision::Filtered>(fc::NsNKernel{}, g) == fc::verdict(want));
      const Verdict iv = fc::evaluate_n<fc::precision::Interval>(fc::NsNKernel{}, g);
      REQUIRE((iv == Verdict::Undecided || iv == fc::verdict(want)));
      // Double and MPFR run (their verdicts may differ on degenerate input).
      fc::evaluate_n<fc::precision::Double>(fc::NsNKernel{}, g);
      fc::MpfrNumber<0>::set_precision(80);
      fc::evaluate_n<fc::precision::Mpfr<0>>(fc::NsNKernel{}, g);
      fc_count += want;
    }
    WARN(f.name << ": force closure " << fc_count << " of 400");
  }
}

namespace {

using Map = std::function<void(mpq_class& x, mpq_class& y)>;

NGrasp mapped(const NGrasp& g, const Map& position, const Map& direction) {
  NGrasp r = g;
  for (fc::Contact& c : r.contacts) {
    position(c.x, c.y);
    direction(c.nx, c.ny);
  }
  return r;
}

}  // namespace

TEST_CASE("ns-n keeps its exact verdict under order, rotation, translation and scaling", "[n]") {
  const auto seed = fc::test::seed(5);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  std::mt19937_64 rng(seed);
  // Rotation by the Pythagorean angle with cos 3/5, sin 4/5, and 5/13, 12/13.
  auto rotation = [](const char* c, const char* s) {
    const mpq_class cs = fc::test::q(c), sn = fc::test::q(s);
    return Map([cs, sn](mpq_class& x, mpq_class& y) {
      const mpq_class nx = cs * x - sn * y, ny = sn * x + cs * y;
      x = nx;
      y = ny;
    });
  };
  const Map identity = [](mpq_class&, mpq_class&) {};
  const Map shift = [](mpq_class& x, mpq_class& y) {
    x += fc::test::q("7/3");
    y -= fc::test::q("-5/11");
  };
  auto power_of_two = [](long k) {
    return Map([k](mpq_class& x, mpq_class& y) {
      for (mpq_class* v : {&x, &y}) {
        if (k >= 0) mpq_mul_2exp(v->get_mpq_t(), v->get_mpq_t(), static_cast<mp_bitcnt_t>(k));
        else mpq_div_2exp(v->get_mpq_t(), v->get_mpq_t(), static_cast<mp_bitcnt_t>(-k));
      }
    });
  };
  for (const fc::NFamilyInfo& f : fc::n_families()) {
    if (f.family == fc::NFamily::Scaled) continue;
    INFO("family " << f.name);
    for (std::uint64_t i = 0; i < 60; ++i) {
      const NGrasp g = fc::n_family_grasp(f.family, seed, i, 3, 24);
      const bool want = fc::test::ns_n_exact(g);
      INFO("grasp " << i);
      NGrasp shuffled = g;
      std::shuffle(shuffled.contacts.begin(), shuffled.contacts.end(), rng);
      CHECK(fc::test::ns_n_exact(shuffled) == want);
      CHECK(fc::test::ns_n_exact(mapped(g, rotation("3/5", "4/5"), rotation("3/5", "4/5"))) == want);
      CHECK(fc::test::ns_n_exact(mapped(g, rotation("5/13", "-12/13"), rotation("5/13", "-12/13"))) == want);
      CHECK(fc::test::ns_n_exact(mapped(g, shift, identity)) == want);
      for (long k : {-600L, -3L, 5L, 600L}) {
        const NGrasp s = mapped(g, power_of_two(k), power_of_two(-k / 2));
        CHECK(fc::test::ns_n_exact(s) == want);
        CHECK(fc::evaluate_n<fc::precision::Filtered>(fc::NsNKernel{}, s) == fc::verdict(want));
      }
    }
  }
}

TEST_CASE("qhull and lp agree with the exact verdict on generic N-contact grasps", "[n]") {
  // Not a proof of either: a check that they are wired to the same wrenches
  // (n-generic grasps; both run in double, so a few may differ).
  const auto seed = fc::test::seed(9);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  int agree_qhull = 0, agree_lp = 0, total = 0;
  for (std::uint64_t i = 0; i < 300; ++i) {
    const NGrasp g = fc::n_family_grasp(fc::NFamily::Generic, seed, i, 4, 16);
    const bool want = fc::hull_exact_n_force_closure(g);
    const auto d = fc::to_n_cone_grasp<double>(g);
    agree_qhull += fc::qhull_n_force_closure(d).force_closure == want;
    agree_lp += fc::lp_n_force_closure(d).force_closure == want;
    ++total;
  }
  CHECK(agree_qhull > total * 9 / 10);
  CHECK(agree_lp > total * 9 / 10);
  WARN("qhull agrees on " << agree_qhull << ", lp on " << agree_lp << " of " << total);
}
