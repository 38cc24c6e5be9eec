// Grasps of three sampled contacts: every triple, or seeded random ones, with
// circular friction cones (the 3D study's `corpus3d triples`, and the
// triples the study tests).
#pragma once

#include <gmpxx.h>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "corpus/3d/grasp3.hpp"
#include "corpus/3d/triangle_mesh.hpp"

namespace fc {

// `count` triple numbers (support/triples.hpp: triple_at turns one into
// i < j < k), each uniform among the C(contacts, 3) triples, drawn with
// uniform_below from std::mt19937_64(seed): the same on every machine. Draws
// are independent, so a triple may repeat. contacts >= 3.
std::vector<std::uint64_t> random_triple_numbers(std::size_t contacts, std::uint64_t count, std::uint64_t seed);

// The grasp of contacts i, j, k, each a circular cone with friction mu
// around its inward normal.
Grasp3 contact_grasp3(const std::vector<SurfaceContact3>& contacts, std::size_t i, std::size_t j, std::size_t k,
                      const mpq_class& mu);

}  // namespace fc
