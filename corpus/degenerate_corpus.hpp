// The named corpus families of the fuzz campaigns (`fcstudy corpus gen`,
// `fcstudy fuzz`, `fcstudy sweep`). Each family is exact by construction:
// its degeneracy holds in rationals, not approximately. Grasp `index` of a
// family for a seed is a pure function of (family, seed, index), so a
// campaign can be split into shards, stopped and resumed anywhere, and still
// see exactly the grasps of one uninterrupted run.
//
//   infinity    wrenches of exactly zero torque: dual points at infinity
//   collinear   contacts on one line with equal normals, parallel faces:
//               three or more collinear dual points (paper Fig. 8)
//   copunctual  a contact repeated: identical dual points
//   boundary    exactly on the force-closure boundary: one edge per contact
//               with its line of action through one point (three dependent
//               wrenches, a dual point on a hull edge), their directions
//               positively spanning, every other edge turning the same way
//               about that point; never force closure, force closure as soon
//               as the friction grows
//   near        one of the four above with one number moved by one ulp, or
//               by the relative amount 2^-k (near:K fixes k for every grasp);
//               near:K starts from grasps whose numbers are all dyadic with a
//               few bits, so that at a few dozen bits every input but the
//               moved one is exact and the planted 2^-K is the degeneracy's
//               only size (an input like 1/3 would keep a second, exact
//               degeneracy that no precision resolves)
//   scaled      any other family with positions times 2^e and normals times
//               2^f, e and f in [-700, 700]: products overflow and underflow
//               double; the exact verdict is that of the unscaled grasp
//   generic     the control: random contacts on a 2^-16 grid
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "corpus/grasp.hpp"

namespace fc {

enum class CorpusFamily { Infinity, Collinear, Copunctual, Boundary, Near, Scaled, Generic };

struct FamilySpec {
  CorpusFamily family = CorpusFamily::Generic;
  // near only: 0 mixes one-ulp moves with relative moves 2^-k, k in [8, 52];
  // K > 0 moves every grasp by exactly the relative amount 2^-K.
  int near_exponent = 0;
  std::string name() const;  // "infinity", ..., "near", "near:40"
  bool operator==(const FamilySpec& o) const {
    return family == o.family && near_exponent == o.near_exponent;
  }
};

struct FamilyInfo {
  CorpusFamily family;
  std::string name;
  std::string stresses;  // one line: what the family exercises
};

// Every family, in the order above.
const std::vector<FamilyInfo>& corpus_families();

// Parses a family name, "near:K" (K from 1 to 1000) included.
std::optional<FamilySpec> parse_family(std::string_view text, std::string* why);

// Parses a comma-separated list of families; "all" is every family.
std::optional<std::vector<FamilySpec>> parse_family_list(std::string_view text, std::string* why);

// Grasp `index` of the family for `seed`. Deterministic on every platform
// (integer arithmetic from std::mt19937_64 only).
Grasp corpus_grasp(const FamilySpec& family, std::uint64_t seed, std::uint64_t index);
// The same grasp written into `out`, whose numbers' storage is reused: a
// campaign's thread generating grasp after grasp into the same ones hardly
// allocates.
void corpus_grasp(const FamilySpec& family, std::uint64_t seed, std::uint64_t index, Grasp& out);

// The exact amounts the near family moves by, exposed for its tests:
// one unit in the last place of a double of v's magnitude (2^(e-52) for
// 2^e <= |v| < 2^(e+1), never below 2^-1074; 2^-1074 for v = 0).
mpq_class ulp_of(const mpq_class& v);

}  // namespace fc
