#include "corpus/degenerate_corpus.hpp"

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "corpus/dyadic.hpp"
#include "corpus/family_list.hpp"
#include "support/integer_text.hpp"
#include "corpus/grasp_families.hpp"

namespace fc {

namespace {

const char* const kNearPrefix = "near:";

// splitmix64's finalizer: decorrelates neighbouring (seed, family, index)
// triples before they seed the Mersenne twister.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t grasp_seed(const FamilySpec& f, std::uint64_t seed, std::uint64_t index) {
  const std::uint64_t family_tag =
      static_cast<std::uint64_t>(f.family) * 1009 + static_cast<std::uint64_t>(f.near_exponent);
  return mix(mix(mix(seed) ^ family_tag) ^ index);
}

GraspFamily generator_family(CorpusFamily f) {
  switch (f) {
    case CorpusFamily::Infinity: return GraspFamily::AtInfinity;
    case CorpusFamily::Collinear: return GraspFamily::SharedLine;
    case CorpusFamily::Copunctual: return GraspFamily::Repeated;
    case CorpusFamily::Boundary: return GraspFamily::OnBoundary;
    default: return GraspFamily::Generic;
  }
}

const CorpusFamily kExactDegeneracies[] = {CorpusFamily::Infinity, CorpusFamily::Collinear,
                                           CorpusFamily::Copunctual, CorpusFamily::Boundary};

// The twelve coordinates of a normal-form grasp a move may touch.
std::vector<mpq_class*> coordinates(Grasp& g) {
  std::vector<mpq_class*> out;
  for (Contact& c : g.contacts)
    for (mpq_class* v : {&c.x, &c.y, &c.nx, &c.ny}) out.push_back(v);
  return out;
}

void near_grasp(const FamilySpec& f, GraspGenerator& gen, Grasp& g) {
  gen.next(generator_family(kExactDegeneracies[gen.integer(0, 3)]), g);
  std::vector<mpq_class*> coords = coordinates(g);
  const bool by_ulp = f.near_exponent == 0 && gen.integer(0, 1) == 0;
  const int k = f.near_exponent > 0 ? f.near_exponent : static_cast<int>(gen.integer(8, 52));
  const int sign = gen.integer(0, 1) ? 1 : -1;
  if (by_ulp) {
    mpq_class& v = *coords[gen.integer(0, 11)];
    v += sign * ulp_of(v);
  } else {  // a relative move needs a nonzero number; every normal has one
    std::vector<mpq_class*> nonzero;
    for (mpq_class* v : coords)
      if (sgn(*v) != 0) nonzero.push_back(v);
    mpq_class& v = *nonzero[gen.integer(0, static_cast<std::int64_t>(nonzero.size()) - 1)];
    v *= 1 + sign * power_of_two(-k);
  }
}

void scaled_grasp(std::uint64_t seed, std::uint64_t index, GraspGenerator& gen, Grasp& g) {
  static const CorpusFamily bases[] = {CorpusFamily::Infinity, CorpusFamily::Collinear, CorpusFamily::Copunctual,
                                       CorpusFamily::Boundary, CorpusFamily::Near,      CorpusFamily::Generic};
  FamilySpec base;
  base.family = bases[gen.integer(0, 5)];
  corpus_grasp(base, seed ^ 0x5ca1edULL, index, g);
  const long position_exponent = static_cast<long>(gen.integer(-700, 700));
  const long normal_exponent = static_cast<long>(gen.integer(-700, 700));
  // Times 2^e by shifts (GMP keeps the result canonical): the same rational
  // as a product by power_of_two(e), without its gcd.
  auto scale = [](mpq_class& v, long e) {
    if (e >= 0)
      mpq_mul_2exp(v.get_mpq_t(), v.get_mpq_t(), static_cast<mp_bitcnt_t>(e));
    else
      mpq_div_2exp(v.get_mpq_t(), v.get_mpq_t(), static_cast<mp_bitcnt_t>(-e));
  };
  for (Contact& c : g.contacts) {
    scale(c.x, position_exponent);
    scale(c.y, position_exponent);
    scale(c.nx, normal_exponent);
    scale(c.ny, normal_exponent);
  }
}

}  // namespace

std::string FamilySpec::name() const {
  for (const FamilyInfo& f : corpus_families())
    if (f.family == family)
      return family == CorpusFamily::Near && near_exponent > 0 ? kNearPrefix + std::to_string(near_exponent)
                                                               : f.name;
  return "?";
}

const std::vector<FamilyInfo>& corpus_families() {
  static const std::vector<FamilyInfo> families = {
      {CorpusFamily::Infinity, "infinity",
       "wrenches of exactly zero torque about the origin: dual points at infinity"},
      {CorpusFamily::Collinear, "collinear",
       "contacts on one line with equal normals, parallel faces: collinear dual points (Fig. 8)"},
      {CorpusFamily::Copunctual, "copunctual", "a contact repeated: identical dual points"},
      {CorpusFamily::Boundary, "boundary",
       "exactly on the force-closure boundary: one edge per contact through one point, the others turning alike"},
      {CorpusFamily::Near, "near",
       "an exact degeneracy with one coordinate moved by one ulp or by 2^-k (near:K fixes k)"},
      {CorpusFamily::Scaled, "scaled",
       "any family with positions x 2^e and normals x 2^f, e, f in [-700, 700]: double over- and underflow"},
      {CorpusFamily::Generic, "generic", "the control: random contacts on a 2^-16 grid"},
  };
  return families;
}

std::optional<FamilySpec> parse_family(std::string_view text, std::string* why) {
  const std::string_view prefix = kNearPrefix;
  if (text.substr(0, prefix.size()) == prefix) {
    const std::optional<int> parsed = parse_integer<int>(text.substr(prefix.size()));
    const int k = parsed.value_or(0);
    if (k < 1 || k > 1000) {
      if (why) *why = "near:K needs an integer K from 1 to 1000 (the move is 2^-K, relative)";
      return std::nullopt;
    }
    return FamilySpec{CorpusFamily::Near, static_cast<int>(k)};
  }
  std::string known;
  for (const FamilyInfo& f : corpus_families()) {
    if (f.name == text) return FamilySpec{f.family, 0};
    known += (known.empty() ? "" : ", ") + f.name;
  }
  if (why) *why = "unknown family '" + std::string(text) + "' (known: " + known + ", near:K)";
  return std::nullopt;
}

std::optional<std::vector<FamilySpec>> parse_family_list(std::string_view text, std::string* why) {
  std::vector<FamilySpec> all;
  for (const FamilyInfo& f : corpus_families()) all.push_back(FamilySpec{f.family, 0});
  return parse_family_list_of(text, why, all, parse_family);
}

mpq_class ulp_of(const mpq_class& v) {
  constexpr long kMinExponent = -1074;  // the least subnormal
  if (sgn(v) == 0) return power_of_two(kMinExponent);
  const long e = floor_log2(v);
  return power_of_two(std::max(e - 52, kMinExponent));
}

Grasp corpus_grasp(const FamilySpec& family, std::uint64_t seed, std::uint64_t index) {
  Grasp g;
  corpus_grasp(family, seed, index, g);
  return g;
}

void corpus_grasp(const FamilySpec& family, std::uint64_t seed, std::uint64_t index, Grasp& out) {
  // near:K moves off binary-input degeneracies, so that its only degeneracy
  // of any size is the planted 2^-K (see the header).
  const bool binary_inputs = family.family == CorpusFamily::Near && family.near_exponent > 0;
  GraspGenerator gen(grasp_seed(family, seed, index), binary_inputs);
  switch (family.family) {
    case CorpusFamily::Near: return near_grasp(family, gen, out);
    case CorpusFamily::Scaled: return scaled_grasp(seed, index, gen, out);
    default: return gen.next(generator_family(family.family), out);
  }
}

}  // namespace fc
