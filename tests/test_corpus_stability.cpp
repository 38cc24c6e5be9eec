// Grasp `index` of a family for a seed must never change: checkpoints,
// resumes, shards and their merge all rely on it. The expectations below
// are fingerprints of the grasps the generator made before it was sped up
// (std::mt19937_64 state built in full for every grasp), taken from that
// code; any change of even one number of one grasp changes them.
//
// And the lazily seeded twister behind the generator gives exactly the
// output of std::mt19937_64, checked against the standard engine itself
// (an independent implementation) past its first state regeneration.
#include <cstdint>
#include <random>
#include <string>

#include "corpus/degenerate_corpus.hpp"
#include "corpus/grasp_families.hpp"
#include "corpus/seeded_twister.hpp"
#include "test_support.hpp"

namespace {

// FNV-1a over the exact text of every number (GMP's canonical "num/den"),
// independent of the grasp file writer's format.
struct Fingerprint {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  void add(const std::string& s) {
    for (const unsigned char ch : s) {
      h ^= ch;
      h *= 0x100000001b3ULL;
    }
    h ^= ' ';
    h *= 0x100000001b3ULL;
  }
  void add(const fc::Grasp& g) {
    for (const fc::Contact& c : g.contacts) {
      add(c.form == fc::Contact::Form::Normal ? "n" : "c");
      for (const mpq_class* v : {&c.x, &c.y, &c.nx, &c.ny, &c.mu, &c.lx, &c.ly, &c.rx, &c.ry}) add(v->get_str());
    }
  }
};

std::uint64_t family_fingerprint(const std::string& family, std::uint64_t seed) {
  std::string why;
  const auto spec = fc::parse_family(family, &why);
  REQUIRE(spec);
  // Both forms: a new grasp, and one written into a grasp that held the
  // previous one (of this family, or of the family tested before).
  static fc::Grasp reused;
  Fingerprint f, into;
  auto add = [&](std::uint64_t i) {
    f.add(fc::corpus_grasp(*spec, seed, i));
    fc::corpus_grasp(*spec, seed, i, reused);
    into.add(reused);
  };
  for (std::uint64_t i = 0; i < 600; ++i) add(i);
  // Far indices too: a 10^8 campaign's, and one past 2^32.
  for (std::uint64_t i : {99999999ULL, 100000000ULL, 4294967296ULL + 17, 1000000000000ULL}) add(i);
  CHECK(into.h == f.h);
  return f.h;
}

}  // namespace

TEST_CASE("every family's grasps are those of the generator before it was sped up", "[corpus][fuzz]") {
  struct Expected {
    const char* family;
    std::uint64_t seed, fingerprint;
  };
  const Expected expected[] = {
#include "corpus_stability_expected.inc"
  };
  for (const Expected& e : expected) {
    INFO("family " << e.family << ", seed " << e.seed);
    CHECK(family_fingerprint(e.family, e.seed) == e.fingerprint);
  }
}

TEST_CASE("every generator family's grasps are those before the speed-up", "[corpus][fuzz]") {
  // The tests' own families (ZeroTorque, Concurrent) too, in both number modes.
  struct Expected {
    int family;
    bool binary_inputs;
    std::uint64_t fingerprint;
  };
  const Expected expected[] = {
#include "generator_stability_expected.inc"
  };
  for (const Expected& e : expected) {
    INFO("GraspFamily " << e.family << (e.binary_inputs ? ", binary inputs" : ""));
    fc::GraspGenerator gen(77 + static_cast<std::uint64_t>(e.family), e.binary_inputs);
    Fingerprint f;
    for (int i = 0; i < 3000; ++i) f.add(gen.next(static_cast<fc::GraspFamily>(e.family)));
    CHECK(f.h == e.fingerprint);
  }
}

TEST_CASE("the lazily seeded twister is std::mt19937_64", "[corpus][fuzz]") {
  const std::uint64_t base = fc::test::seed(20261216);
  INFO("seed " << base << " (FC_TEST_SEED overrides)");
  std::mt19937_64 mix(base);
  for (int trial = 0; trial < 200; ++trial) {
    const std::uint64_t s = trial < 3 ? std::uint64_t(trial) : mix();
    std::mt19937_64 standard(s);
    fc::SeededTwister lazy(s);
    // Short draws (the generator's) and long ones, past two regenerations.
    const int draws = trial % 4 == 0 ? 1000 : 1 + trial % 97;
    for (int i = 0; i < draws; ++i) {
      const std::uint64_t a = standard(), b = lazy();
      if (a != b) {
        INFO("seed " << s << ", draw " << i);
        REQUIRE(a == b);
      }
    }
  }
}
