// The N-contact corpus families: grasps of N contacts (N drawn from a range)
// that are exact by construction, their degeneracy holding in rationals.
// Grasp `index` of a family for a seed is a pure function of (family, seed,
// index, range), like the three-contact families (corpus/degenerate_corpus.hpp).
//
//   n-generic      contacts on a 2^-8 grid, integer normals, mu = k/16 with
//                  k in 0..8 (0: frictionless); half the grasps have every
//                  normal in one closed half-plane, so both verdicts occur
//   n-line         many contacts on one line with normals across it:
//                  collinear dual points, hulls that are segments
//   n-zero-torque  many frictionless contacts pushing through the origin:
//                  wrenches of zero torque, dual points at infinity (wedges,
//                  lines, half-planes and spanning sets of directions)
//   n-repeated     a few distinct contacts, each repeated: repeated points
//   n-boundary     every force in the closed half-plane fy >= 0, some with
//                  fy = 0 exactly: the origin on the hull's boundary, never
//                  force closure (expected 0 by construction)
//   n-scaled       an n-generic grasp with positions times 2^e and normals
//                  times 2^f, e, f in [-600, 600]: the verdict is the
//                  unscaled grasp's, the doubles overflow and underflow
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "corpus/n/n_grasp.hpp"

namespace fc {

enum class NFamily { Generic, Line, ZeroTorque, Repeated, Boundary, Scaled };

struct NFamilyInfo {
  NFamily family;
  std::string name;
  std::string stresses;
};

const std::vector<NFamilyInfo>& n_families();
std::optional<NFamily> parse_n_family(std::string_view name, std::string* why);
std::string n_family_name(NFamily f);

// Grasp `index` of the family for `seed`, with N uniform in [min_n, max_n]
// (1 <= min_n <= max_n <= kMaxContactsN). n-boundary states expected = 0.
NGrasp n_family_grasp(NFamily family, std::uint64_t seed, std::uint64_t index, std::size_t min_n = 3,
                      std::size_t max_n = 64);

}  // namespace fc
