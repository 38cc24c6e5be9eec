// Triples of sampled contacts as grasps (corpus/3d/contact_triples3.hpp).
#include "corpus/3d/contact_triples3.hpp"

#include <random>
#include <stdexcept>

#include "support/triples.hpp"
#include "support/uniform_integer.hpp"

namespace fc {

std::vector<std::uint64_t> random_triple_numbers(std::size_t contacts, std::uint64_t count, std::uint64_t seed) {
  if (contacts < 3) throw std::invalid_argument("a triple needs at least 3 contacts");
  const std::uint64_t total = choose3(contacts);
  std::mt19937_64 rng(seed);
  std::vector<std::uint64_t> numbers(count);
  for (std::uint64_t& x : numbers) x = uniform_below(rng, total);
  return numbers;
}

Grasp3 contact_grasp3(const std::vector<SurfaceContact3>& contacts, std::size_t i, std::size_t j, std::size_t k,
                      const mpq_class& mu) {
  Grasp3 g;
  const std::size_t idx[3] = {i, j, k};
  for (int c = 0; c < 3; ++c) g.contacts[c] = Contact3::circular(contacts[idx[c]].p, contacts[idx[c]].n, mu);
  return g;
}

}  // namespace fc
