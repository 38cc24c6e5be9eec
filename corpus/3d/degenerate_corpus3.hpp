// The named corpus families of 3D grasps, as corpus/degenerate_corpus.hpp
// names the planar ones. Each family is exact by construction: its
// degeneracy holds in rationals, not approximately. Grasp `index` of a
// family for a seed is a pure function of (family, seed, index), so a
// campaign can be split into shards, stopped and resumed anywhere, and still
// see exactly the grasps of one uninterrupted run.
//
// The contact plane P is the plane through the three contacts, with normal
// m = (p2 - p1) x (p3 - p1). A circular cone (n, mu) crosses P iff
// D = mu^2 |n|^2 |m|^2 - (1 + mu^2)(n . m)^2 > 0, touches it iff D = 0 and
// misses it iff D < 0; a polyhedral cone crosses P iff it has edges on both
// sides of it.
//
//   collinear      contacts on one line (sometimes one normal for all):
//                  never force closure
//   tangent        one to three cones touching P without crossing it: D = 0,
//                  or exactly one edge in P and every other strictly on one
//                  side: never force closure
//   empty          one to three cones missing P: D < 0, or every edge
//                  strictly on one side: never force closure
//   axis-in-plane  one to three cone axes in P: n . m = 0, or edges in
//                  mirror pairs through P (P a symmetry plane of the cone)
//   box            contacts on faces of an axis-aligned box, two on opposite
//                  faces: axis-aligned inward normals, two of them opposite
//   antipodal      two contacts antipodal: p2 - p1 along n1 and along -n2
//   near           one of the six above with one number (a coordinate of a
//                  position, normal or edge) moved by one ulp or by the
//                  relative amount 2^-k, k in [8, 52]; near:K moves every
//                  grasp by exactly the relative amount 2^-K
//   scaled         any other family with positions times 2^e and normals and
//                  edges times 2^f, e and f in [-700, 700]: products overflow
//                  and underflow double; the exact verdict is the unscaled one
//   generic        the control, and the benchmark's input (sphere_grasp3):
//                  rational points on the sphere of radius 100, inward
//                  normals -p, mu = 1120/6351 (or pyramids about -p)
//
// "Never force closure" is a fact of the construction, not of a kernel: for
// collinear contacts no force has a torque about their line; for a cone on
// one closed side of P at contact i, the torque about the line through the
// two other contacts is a fixed multiple of f . m for every force f at
// contact i and zero for every force at the others, so every wrench lies in
// one closed half-space. Those grasps carry expected = 0.
//
// The first six families use integers and dyadic rationals of a few bits
// only (mu from 1/4 to 2 in steps of powers of two), so a precision of a few
// dozen bits holds every input exactly; near:K then plants the only
// degeneracy of any size. Each family comes in a circular-cone and a
// polyhedral-cone form; FAMILY/circular or FAMILY/polyhedral fixes the form,
// plain FAMILY draws it per grasp.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "corpus/3d/grasp3.hpp"

namespace fc {

enum class CorpusFamily3 { Collinear, Tangent, Empty, AxisInPlane, Box, Antipodal, Near, Scaled, Generic };

// Which cone form a family builds: one of the two, or either, drawn per grasp.
enum class ConeChoice { Either, Circular, Polyhedral };

struct FamilySpec3 {
  CorpusFamily3 family = CorpusFamily3::Generic;
  // near only: 0 mixes one-ulp moves with relative moves 2^-k, k in [8, 52];
  // K > 0 moves every grasp by exactly the relative amount 2^-K.
  int near_exponent = 0;
  ConeChoice cones = ConeChoice::Either;
  std::string name() const;  // "tangent", "near:40", "box/polyhedral"
  bool operator==(const FamilySpec3& o) const {
    return family == o.family && near_exponent == o.near_exponent && cones == o.cones;
  }
};

struct FamilyInfo3 {
  CorpusFamily3 family;
  std::string name;
  std::string stresses;  // one line: what the family exercises
};

// Every family, in the order above.
const std::vector<FamilyInfo3>& families3();

// Parses "tangent", "near:K" (K from 1 to 1000), each optionally followed by
// "/circular" or "/polyhedral".
std::optional<FamilySpec3> parse_family3(std::string_view text, std::string* why);

// Parses a comma-separated list of families; "all" is every family.
std::optional<std::vector<FamilySpec3>> parse_family3_list(std::string_view text, std::string* why);

// One generated grasp and what its construction fixes.
struct FamilyGrasp3 {
  Grasp3 grasp;  // grasp.expected is known_verdict
  // The exact verdict where the construction fixes it (collinear, tangent,
  // empty: false; scaled: that of the grasp it scales), else nullopt.
  std::optional<bool> known_verdict;
  // near and scaled start from grasp `index` of family `source` for seed
  // `source_seed` (corpus_grasp3(*source, source_seed, index)).
  std::optional<FamilySpec3> source;
  std::uint64_t source_seed = 0;
};

// Grasp `index` of the family for `seed`. Deterministic on every platform
// (integer arithmetic from std::mt19937_64 only).
FamilyGrasp3 make_corpus_grasp3(const FamilySpec3& family, std::uint64_t seed, std::uint64_t index);

inline Grasp3 corpus_grasp3(const FamilySpec3& family, std::uint64_t seed, std::uint64_t index) {
  return make_corpus_grasp3(family, seed, index).grasp;
}

// As corpus_grasp3, the family named as parse_family3 reads it; throws
// std::invalid_argument with parse_family3's reason for a bad name.
Grasp3 family_grasp3(std::string_view family, std::uint64_t seed, std::uint64_t index);

// The benchmark's input: grasp `index` of generic/circular for `seed`.
Grasp3 sphere_grasp3(std::uint64_t seed, std::uint64_t index);

}  // namespace fc
