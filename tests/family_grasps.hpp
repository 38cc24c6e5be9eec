// Seeded runs over the grasp families (corpus/grasp_families.hpp) that the
// differential tests share: the grasps themselves, or a check called on each
// with the family, the seed and the grasp's index in Catch's INFO.
#pragma once

#include <catch2/catch.hpp>

#include <cstdint>
#include <vector>

#include "corpus/grasp.hpp"
#include "corpus/grasp_families.hpp"
#include "test_support.hpp"

namespace fc::test {

// The first `count` grasps of `family` from `seed`, to run a kernel over.
inline std::vector<Grasp> family_grasps(GraspFamily family, int count, std::uint64_t seed) {
  GraspGenerator gen(seed);
  std::vector<Grasp> out;
  for (int i = 0; i < count; ++i) out.push_back(gen.next(family));
  return out;
}

// Calls check(grasp) on the first `count` grasps of `family`, seeded by
// FC_TEST_SEED or else default_seed; a failed assertion in check names the
// family, the seed to rerun with and the grasp.
template <class Check>
void for_each_family_grasp(GraspFamily family, const char* name, int count, std::uint64_t default_seed,
                           Check&& check) {
  const auto seed = fc::test::seed(default_seed);
  INFO("family " << name << ", seed " << seed << " (override with FC_TEST_SEED)");
  GraspGenerator gen(seed);
  for (int i = 0; i < count; ++i) {
    const Grasp g = gen.next(family);
    INFO("grasp " << i);
    check(g);
  }
}

}  // namespace fc::test
