#include "corpus/3d/degenerate_corpus3.hpp"

#include <algorithm>
#include <charconv>
#include <stdexcept>

#include "corpus/3d/grasp3_families.hpp"
#include "corpus/3d/pointed_cone.hpp"
#include "corpus/degenerate_corpus.hpp"  // ulp_of
#include "corpus/dyadic.hpp"
#include "corpus/family_list.hpp"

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

std::uint64_t grasp_seed(const FamilySpec3& f, std::uint64_t seed, std::uint64_t index) {
  // 0x3d: a 3D grasp never shares its stream with a planar one of the same
  // seed and index.
  const std::uint64_t tag = (static_cast<std::uint64_t>(f.family) * 1009 +
                             static_cast<std::uint64_t>(f.near_exponent)) * 4 +
                            static_cast<std::uint64_t>(f.cones) + 0x3d000000ULL;
  return mix(mix(mix(seed) ^ tag) ^ index);
}

const CorpusFamily3 kExactDegeneracies[] = {CorpusFamily3::Collinear, CorpusFamily3::Tangent,
                                            CorpusFamily3::Empty,     CorpusFamily3::AxisInPlane,
                                            CorpusFamily3::Box,       CorpusFamily3::Antipodal};

std::optional<bool> construction_verdict(CorpusFamily3 f) {
  if (f == CorpusFamily3::Collinear || f == CorpusFamily3::Tangent || f == CorpusFamily3::Empty) return false;
  return std::nullopt;
}

Grasp3 base_grasp(CorpusFamily3 f, Rng3& rng, ConeForm form) {
  switch (f) {
    case CorpusFamily3::Collinear: return collinear_grasp3(rng, form);
    case CorpusFamily3::Tangent: return tangent_grasp3(rng, form);
    case CorpusFamily3::Empty: return empty_grasp3(rng, form);
    case CorpusFamily3::AxisInPlane: return axis_in_plane_grasp3(rng, form);
    case CorpusFamily3::Box: return box_grasp3(rng, form);
    case CorpusFamily3::Antipodal: return antipodal_grasp3(rng, form);
    default: return on_sphere_grasp3(rng, form);
  }
}

// The numbers a move may touch: every coordinate of a position, normal or
// edge (not mu: its degeneracies are the other family's business).
std::vector<mpq_class*> coordinates(Grasp3& g) {
  std::vector<mpq_class*> out;
  for (Contact3& c : g.contacts) {
    for (mpq_class& x : c.p) out.push_back(&x);
    if (c.form == Contact3::Form::Circular)
      for (mpq_class& x : c.n) out.push_back(&x);
    for (Vec3Q& e : c.edges)
      for (mpq_class& x : e) out.push_back(&x);
  }
  return out;
}

// What the .grasps3 reader requires of a contact beyond its numbers.
bool readable(const Grasp3& g) {
  for (const Contact3& c : g.contacts) {
    if (c.form == Contact3::Form::Circular) {
      if (sgn(c.n[0]) == 0 && sgn(c.n[1]) == 0 && sgn(c.n[2]) == 0) return false;
    } else if (!in_open_halfspace(c.edges)) {
      return false;
    }
  }
  return true;
}

FamilyGrasp3 near_grasp(const FamilySpec3& f, std::uint64_t seed, std::uint64_t index, Rng3& rng) {
  FamilySpec3 source{kExactDegeneracies[rng.integer(0, 5)], 0, f.cones};
  const std::uint64_t source_seed = mix(seed ^ 0x6e656172ULL);  // "near"
  const Grasp3 base = corpus_grasp3(source, source_seed, index);
  // A move that made an edge set leave its open half-space (possible only
  // for cones that were barely pointed) is drawn again.
  for (;;) {
    Grasp3 g = base;
    g.expected.reset();
    std::vector<mpq_class*> coords = coordinates(g);
    const bool by_ulp = f.near_exponent == 0 && rng.coin();
    const int k = f.near_exponent > 0 ? f.near_exponent : static_cast<int>(rng.integer(8, 52));
    const int sign = rng.coin() ? 1 : -1;
    if (by_ulp) {
      mpq_class& v = *coords[static_cast<std::size_t>(rng.integer(0, static_cast<std::int64_t>(coords.size()) - 1))];
      v += sign * ulp_of(v);
    } else {  // a relative move needs a nonzero number; every normal and edge has one
      std::vector<mpq_class*> nonzero;
      for (mpq_class* v : coords)
        if (sgn(*v) != 0) nonzero.push_back(v);
      mpq_class& v = *nonzero[static_cast<std::size_t>(rng.integer(0, static_cast<std::int64_t>(nonzero.size()) - 1))];
      v *= 1 + sign * power_of_two(-k);
    }
    if (readable(g)) return {std::move(g), std::nullopt, source, source_seed};
  }
}

FamilyGrasp3 scaled_grasp(const FamilySpec3& f, std::uint64_t seed, std::uint64_t index, Rng3& rng) {
  static const CorpusFamily3 bases[] = {CorpusFamily3::Collinear, CorpusFamily3::Tangent, CorpusFamily3::Empty,
                                        CorpusFamily3::AxisInPlane, CorpusFamily3::Box,   CorpusFamily3::Antipodal,
                                        CorpusFamily3::Near,      CorpusFamily3::Generic};
  const FamilySpec3 source{bases[rng.integer(0, 7)], 0, f.cones};
  const std::uint64_t source_seed = seed ^ 0x5ca1edULL;
  FamilyGrasp3 made = make_corpus_grasp3(source, source_seed, index);
  const mpq_class position_scale = power_of_two(static_cast<long>(rng.integer(-700, 700)));
  const mpq_class direction_scale = power_of_two(static_cast<long>(rng.integer(-700, 700)));
  for (Contact3& c : made.grasp.contacts) {
    for (mpq_class& x : c.p) x *= position_scale;
    for (mpq_class& x : c.n) x *= direction_scale;
    for (Vec3Q& e : c.edges)
      for (mpq_class& x : e) x *= direction_scale;
  }
  // A positive scale of the positions is the linear map (f, t) -> (f, 2^e t)
  // of wrench space, of the directions a positive scale of each wrench:
  // positive spanning, and so the verdict, is unchanged.
  return {std::move(made.grasp), made.known_verdict, source, source_seed};
}

// The .grasps3 edges line has one K for all three contacts: shorter edge
// lists get their last edge repeated (the same cone), so that a generated
// grasp is exactly the grasp its written line reads back to.
void pad_edges(Grasp3& g) {
  std::size_t k = 0;
  for (const Contact3& c : g.contacts) k = std::max(k, c.edges.size());
  for (Contact3& c : g.contacts)
    if (c.form == Contact3::Form::Polyhedral && !c.edges.empty())
      while (c.edges.size() < k) c.edges.push_back(c.edges.back());
}

}  // namespace

std::string FamilySpec3::name() const {
  std::string out = "?";
  for (const FamilyInfo3& f : families3())
    if (f.family == family)
      out = family == CorpusFamily3::Near && near_exponent > 0 ? kNearPrefix + std::to_string(near_exponent) : f.name;
  if (cones == ConeChoice::Circular) out += "/circular";
  if (cones == ConeChoice::Polyhedral) out += "/polyhedral";
  return out;
}

const std::vector<FamilyInfo3>& families3() {
  static const std::vector<FamilyInfo3> families = {
      {CorpusFamily3::Collinear, "collinear", "contacts on one line: never force closure"},
      {CorpusFamily3::Tangent, "tangent",
       "cones touching the contact plane without crossing it (D = 0, or one edge in it): never force closure"},
      {CorpusFamily3::Empty, "empty", "cones missing the contact plane (D < 0, or all edges on one side): never force closure"},
      {CorpusFamily3::AxisInPlane, "axis-in-plane",
       "cone axes in the contact plane (n . m = 0, or edges mirrored through it)"},
      {CorpusFamily3::Box, "box", "contacts on faces of an axis-aligned box, two on opposite faces: parallel normals"},
      {CorpusFamily3::Antipodal, "antipodal", "two contacts antipodal: p2 - p1 along both normals"},
      {CorpusFamily3::Near, "near",
       "an exact degeneracy with one coordinate moved by one ulp or by 2^-k (near:K fixes k)"},
      {CorpusFamily3::Scaled, "scaled",
       "any family with positions x 2^e and normals, edges x 2^f, e, f in [-700, 700]: double over- and underflow"},
      {CorpusFamily3::Generic, "generic",
       "the control and benchmark: points on the sphere of radius 100, normals -p, mu = 1120/6351"},
  };
  return families;
}

std::optional<FamilySpec3> parse_family3(std::string_view text, std::string* why) {
  FamilySpec3 spec;
  if (const std::size_t slash = text.find('/'); slash != std::string_view::npos) {
    const std::string_view form = text.substr(slash + 1);
    if (form == "circular") spec.cones = ConeChoice::Circular;
    else if (form == "polyhedral") spec.cones = ConeChoice::Polyhedral;
    else {
      if (why) *why = "unknown cone form '" + std::string(form) + "' in '" + std::string(text) +
                      "' (FAMILY/circular or FAMILY/polyhedral)";
      return std::nullopt;
    }
    text = text.substr(0, slash);
  }
  const std::string_view prefix = kNearPrefix;
  if (text.substr(0, prefix.size()) == prefix) {
    const std::string_view digits = text.substr(prefix.size());
    int k = 0;
    const char* end = digits.data() + digits.size();
    const bool digits_only = !digits.empty() && digits[0] >= '0' && digits[0] <= '9';
    const auto res = std::from_chars(digits.data(), end, k);
    if (!digits_only || res.ec != std::errc() || res.ptr != end || k < 1 || k > 1000) {
      if (why) *why = "near:K needs an integer K from 1 to 1000 (the move is 2^-K, relative)";
      return std::nullopt;
    }
    spec.family = CorpusFamily3::Near;
    spec.near_exponent = k;
    return spec;
  }
  std::string known;
  for (const FamilyInfo3& f : families3()) {
    if (f.name == text) {
      spec.family = f.family;
      return spec;
    }
    known += (known.empty() ? "" : ", ") + f.name;
  }
  if (why) *why = "unknown family '" + std::string(text) + "' (known: " + known + ", near:K; each may end in /circular or /polyhedral)";
  return std::nullopt;
}

std::optional<std::vector<FamilySpec3>> parse_family3_list(std::string_view text, std::string* why) {
  std::vector<FamilySpec3> all;
  for (const FamilyInfo3& f : families3()) all.push_back(FamilySpec3{f.family, 0, ConeChoice::Either});
  return parse_family_list_of(text, why, all, parse_family3);
}

FamilyGrasp3 make_corpus_grasp3(const FamilySpec3& family, std::uint64_t seed, std::uint64_t index) {
  Rng3 rng(grasp_seed(family, seed, index));
  FamilyGrasp3 made;
  if (family.family == CorpusFamily3::Near) {
    made = near_grasp(family, seed, index, rng);
  } else if (family.family == CorpusFamily3::Scaled) {
    made = scaled_grasp(family, seed, index, rng);
  } else {
    const ConeForm form = family.cones == ConeChoice::Circular     ? ConeForm::Circular
                          : family.cones == ConeChoice::Polyhedral ? ConeForm::Polyhedral
                          : rng.coin()                             ? ConeForm::Polyhedral
                                                                   : ConeForm::Circular;
    made.grasp = base_grasp(family.family, rng, form);
    pad_edges(made.grasp);
    made.known_verdict = construction_verdict(family.family);
  }
  made.grasp.expected = made.known_verdict;
  return made;
}

Grasp3 family_grasp3(std::string_view family, std::uint64_t seed, std::uint64_t index) {
  std::string why;
  const std::optional<FamilySpec3> spec = parse_family3(family, &why);
  if (!spec) throw std::invalid_argument(why);
  return corpus_grasp3(*spec, seed, index);
}

Grasp3 sphere_grasp3(std::uint64_t seed, std::uint64_t index) {
  return corpus_grasp3(FamilySpec3{CorpusFamily3::Generic, 0, ConeChoice::Circular}, seed, index);
}

}  // namespace fc
