// corpus/3d/degenerate_corpus3: every 3D family holds its defining relation
// exactly, grasp by grasp, checked here in rationals from the grasp alone
// (not from the generator's intermediate values); near and scaled grasps
// are checked against the grasp they start from; grasps are a pure function
// of (family, seed, index); and every generated grasp survives the .grasps3
// writer and reader unchanged.
#include <catch2/catch.hpp>
#include <gmpxx.h>

#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "corpus/3d/degenerate_corpus3.hpp"
#include "corpus/3d/grasps3_io.hpp"
#include "corpus/degenerate_corpus.hpp"  // ulp_of
#include "corpus/dyadic.hpp"
#include "test_support.hpp"

using fc::ConeChoice;
using fc::Contact3;
using fc::CorpusFamily3;
using fc::FamilySpec3;
using fc::Grasp3;
using fc::Vec3Q;

namespace {

constexpr std::uint64_t kPerForm = 250;

Vec3Q sub(const Vec3Q& a, const Vec3Q& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3Q add(const Vec3Q& a, const Vec3Q& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
mpq_class dot(const Vec3Q& a, const Vec3Q& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3Q cross(const Vec3Q& a, const Vec3Q& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
bool is_zero(const Vec3Q& v) { return sgn(v[0]) == 0 && sgn(v[1]) == 0 && sgn(v[2]) == 0; }
bool same(const Vec3Q& a, const Vec3Q& b) { return is_zero(sub(a, b)); }

// The contact plane's normal m = (p2 - p1) x (p3 - p1).
Vec3Q plane_normal(const Grasp3& g) {
  return cross(sub(g.contacts[1].p, g.contacts[0].p), sub(g.contacts[2].p, g.contacts[0].p));
}

// D = mu^2 |n|^2 |m|^2 - (1 + mu^2)(n . m)^2: > 0 crosses, = 0 touches, < 0 misses.
int crossing_sign(const Contact3& c, const Vec3Q& m) {
  const mpq_class mu2 = c.mu * c.mu, nm = dot(c.n, m);
  return sgn(mpq_class(mu2 * dot(c.n, c.n) * dot(m, m) - (1 + mu2) * nm * nm));
}

// The edges without repeats (the generator pads shorter lists by repeating).
std::vector<Vec3Q> distinct_edges(const Contact3& c) {
  std::vector<Vec3Q> out;
  for (const Vec3Q& e : c.edges) {
    bool seen = false;
    for (const Vec3Q& o : out) seen = seen || same(o, e);
    if (!seen) out.push_back(e);
  }
  return out;
}

// Counts of distinct edges with e . m < 0, = 0, > 0.
std::array<int, 3> sides(const Contact3& c, const Vec3Q& m) {
  std::array<int, 3> n{0, 0, 0};
  for (const Vec3Q& e : distinct_edges(c)) ++n[sgn(dot(e, m)) + 1];
  return n;
}

// The cone's axis as the grasp states it: n, or the sum of the distinct edges.
Vec3Q axis_of(const Contact3& c) {
  if (c.form == Contact3::Form::Circular) return c.n;
  Vec3Q s{0, 0, 0};
  for (const Vec3Q& e : distinct_edges(c)) s = add(s, e);
  return s;
}

bool touches(const Contact3& c, const Vec3Q& m) {
  if (c.form == Contact3::Form::Circular) return crossing_sign(c, m) == 0;
  const auto s = sides(c, m);
  return s[1] == 1 && (s[0] == 0 || s[2] == 0);
}

bool misses(const Contact3& c, const Vec3Q& m) {
  if (c.form == Contact3::Form::Circular) return crossing_sign(c, m) < 0;
  const auto s = sides(c, m);
  return s[1] == 0 && (s[0] == 0 || s[2] == 0);
}

// Mirror pairs through the plane (normal m): reflecting every edge gives the
// same set of edges; and the sum of the edges lies in the plane.
bool axis_in_plane(const Contact3& c, const Vec3Q& m) {
  if (c.form == Contact3::Form::Circular) return sgn(dot(c.n, m)) == 0;
  const std::vector<Vec3Q> e = distinct_edges(c);
  const mpq_class mm = dot(m, m);
  for (const Vec3Q& x : e) {
    const mpq_class t = 2 * dot(x, m) / mm;
    const Vec3Q r = sub(x, {t * m[0], t * m[1], t * m[2]});
    bool found = false;
    for (const Vec3Q& y : e) found = found || same(y, r);
    if (!found) return false;
  }
  return sgn(dot(axis_of(c), m)) == 0 && !is_zero(axis_of(c));
}

int nonzero_coordinates(const Vec3Q& v) { return (sgn(v[0]) != 0) + (sgn(v[1]) != 0) + (sgn(v[2]) != 0); }

bool opposite_box_faces(const Grasp3& g) {
  for (const Contact3& c : g.contacts)
    if (nonzero_coordinates(axis_of(c)) != 1) return false;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      if (i == j) continue;
      const Vec3Q a = axis_of(g.contacts[i]), b = axis_of(g.contacts[j]);
      if (is_zero(cross(a, b)) && sgn(dot(a, b)) < 0 &&
          sgn(dot(sub(g.contacts[j].p, g.contacts[i].p), a)) > 0)
        return true;
    }
  return false;
}

bool has_antipodal_pair(const Grasp3& g) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      if (i == j) continue;
      const Vec3Q d = sub(g.contacts[j].p, g.contacts[i].p);
      const Vec3Q a = axis_of(g.contacts[i]), b = axis_of(g.contacts[j]);
      if (!is_zero(d) && is_zero(cross(d, a)) && sgn(dot(d, a)) > 0 && is_zero(cross(d, b)) && sgn(dot(d, b)) < 0)
        return true;
    }
  return false;
}

FamilySpec3 spec(const char* name) {
  std::string why;
  const auto f = fc::parse_family3(name, &why);
  INFO(why);
  REQUIRE(f);
  return *f;
}

// Every grasp of a family in one cone form, with its form checked.
std::vector<Grasp3> grasps(const char* family, ConeChoice cones, std::uint64_t seed = 1,
                           std::uint64_t count = kPerForm) {
  FamilySpec3 f = spec(family);
  f.cones = cones;
  std::vector<Grasp3> out;
  for (std::uint64_t i = 0; i < count; ++i) {
    const fc::FamilyGrasp3 made = fc::make_corpus_grasp3(f, seed, i);
    REQUIRE(made.grasp.expected == made.known_verdict);
    for (const Contact3& c : made.grasp.contacts)
      REQUIRE(c.form == (cones == ConeChoice::Circular ? Contact3::Form::Circular : Contact3::Form::Polyhedral));
    out.push_back(made.grasp);
  }
  return out;
}

const ConeChoice kForms[] = {ConeChoice::Circular, ConeChoice::Polyhedral};

std::string line_of(const Grasp3& g) {
  std::ostringstream out;
  fc::write_grasp3_line(out, g);
  return out.str();
}

std::vector<const mpq_class*> numbers(const Grasp3& g) {
  std::vector<const mpq_class*> out;
  for (const Contact3& c : g.contacts) {
    for (const mpq_class& x : c.p) out.push_back(&x);
    for (const mpq_class& x : c.n) out.push_back(&x);
    out.push_back(&c.mu);
    for (const Vec3Q& e : c.edges)
      for (const mpq_class& x : e) out.push_back(&x);
  }
  return out;
}

}  // namespace

TEST_CASE("collinear, tangent and empty grasps hold their relation and are never force closure", "[3d][families]") {
  for (ConeChoice form : kForms) {
    INFO("form " << static_cast<int>(form));
    for (const Grasp3& g : grasps("collinear", form)) {
      REQUIRE(is_zero(plane_normal(g)));
      for (int i = 0; i < 3; ++i) REQUIRE_FALSE(same(g.contacts[i].p, g.contacts[(i + 1) % 3].p));
      REQUIRE(g.expected == false);
    }
    for (const char* family : {"tangent", "empty"}) {
      INFO(family);
      const bool tangent = std::string(family) == "tangent";
      for (const Grasp3& g : grasps(family, form)) {
        const Vec3Q m = plane_normal(g);
        REQUIRE_FALSE(is_zero(m));  // the three contacts span a plane
        int planted = 0;
        for (const Contact3& c : g.contacts) planted += tangent ? touches(c, m) : misses(c, m);
        REQUIRE(planted >= 1);
        REQUIRE(g.expected == false);
      }
    }
  }
}

TEST_CASE("tangent and empty pyramids: a wrench-space functional certifies no force closure", "[3d][families]") {
  // For the planted contact i and the line through the other two contacts
  // j, k, the torque about that line, phi(f at p) = ((p - p_j) x f) . (p_k - p_j),
  // is a linear functional of the wrench (f, p x f). It must vanish on every
  // wrench of contacts j and k and be >= 0 on every edge wrench of contact
  // i, or <= 0 on every one (phi itself is nonzero: its torque part is
  // p_k - p_j). Then every wrench lies in one closed half-space of R^6, and
  // the grasp is not force closure, whatever a kernel says.
  for (const char* family : {"tangent", "empty"})
    for (const Grasp3& g : grasps(family, ConeChoice::Polyhedral)) {
      const Vec3Q m = plane_normal(g);
      bool certified = false;
      for (int i = 0; i < 3 && !certified; ++i) {
        const Contact3 &ci = g.contacts[i], &cj = g.contacts[(i + 1) % 3], &ck = g.contacts[(i + 2) % 3];
        if (!(std::string(family) == "tangent" ? touches(ci, m) : misses(ci, m))) continue;
        const Vec3Q t = sub(ck.p, cj.p);
        auto phi = [&](const Vec3Q& p, const Vec3Q& f) { return dot(cross(sub(p, cj.p), f), t); };
        for (const Contact3* other : {&cj, &ck})
          for (const Vec3Q& e : other->edges) REQUIRE(sgn(phi(other->p, e)) == 0);
        int pos = 0, neg = 0;
        for (const Vec3Q& e : ci.edges) {
          const int s = sgn(phi(ci.p, e));
          pos += s > 0;
          neg += s < 0;
        }
        certified = pos == 0 || neg == 0;
      }
      INFO(family << "\n" << line_of(g));
      REQUIRE(certified);
    }
}

TEST_CASE("axis-in-plane, box and antipodal grasps hold their relation", "[3d][families]") {
  for (ConeChoice form : kForms) {
    INFO("form " << static_cast<int>(form));
    for (const Grasp3& g : grasps("axis-in-plane", form)) {
      const Vec3Q m = plane_normal(g);
      REQUIRE_FALSE(is_zero(m));
      bool any = false;
      for (const Contact3& c : g.contacts) any = any || axis_in_plane(c, m);
      REQUIRE(any);
      REQUIRE_FALSE(g.expected.has_value());
    }
    for (const Grasp3& g : grasps("box", form)) REQUIRE(opposite_box_faces(g));
    for (const Grasp3& g : grasps("antipodal", form)) REQUIRE(has_antipodal_pair(g));
  }
}

TEST_CASE("generic grasps lie on the sphere of radius 100 with inward normals", "[3d][families]") {
  for (const Grasp3& g : grasps("generic", ConeChoice::Circular)) {
    for (const Contact3& c : g.contacts) {
      REQUIRE(dot(c.p, c.p) == 10000);
      REQUIRE(same(c.n, {-c.p[0], -c.p[1], -c.p[2]}));
      REQUIRE(c.mu == mpq_class(1120, 6351));
    }
    REQUIRE_FALSE(g.expected.has_value());
  }
  for (const Grasp3& g : grasps("generic", ConeChoice::Polyhedral))
    for (const Contact3& c : g.contacts) {
      REQUIRE(dot(c.p, c.p) == 10000);
      for (const Vec3Q& e : c.edges) REQUIRE(sgn(dot(e, c.p)) < 0);
      const Vec3Q a = axis_of(c);
      REQUIRE(is_zero(cross(a, c.p)));
      REQUIRE(sgn(dot(a, c.p)) < 0);
    }
  // The benchmark's entry point is generic/circular.
  CHECK(line_of(fc::sphere_grasp3(7, 3)) == line_of(fc::family_grasp3("generic/circular", 7, 3)));
  // Points spread over both hemispheres.
  int upper = 0;
  for (std::uint64_t i = 0; i < 200; ++i) upper += sgn(fc::sphere_grasp3(1, i).contacts[0].p[2]) > 0;
  CHECK(upper > 60);
  CHECK(upper < 140);
}

TEST_CASE("plain families draw both cone forms", "[3d][families]") {
  for (const fc::FamilyInfo3& f : fc::families3()) {
    int circular = 0;
    for (std::uint64_t i = 0; i < 100; ++i)
      circular += fc::corpus_grasp3(FamilySpec3{f.family, 0, ConeChoice::Either}, 3, i).contacts[0].form ==
                  Contact3::Form::Circular;
    INFO(f.name);
    CHECK(circular > 20);
    CHECK(circular < 80);
  }
}

TEST_CASE("near:K moves exactly one number of an exact degeneracy by the relative 2^-K", "[3d][families]") {
  for (int k : {1, 20, 52, 300}) {
    FamilySpec3 f{CorpusFamily3::Near, k, ConeChoice::Either};
    for (std::uint64_t i = 0; i < 300; ++i) {
      const fc::FamilyGrasp3 made = fc::make_corpus_grasp3(f, 11, i);
      REQUIRE(made.source);
      REQUIRE(made.source->family != CorpusFamily3::Near);
      REQUIRE(made.source->family != CorpusFamily3::Scaled);
      REQUIRE(made.source->family != CorpusFamily3::Generic);
      const Grasp3 base = fc::corpus_grasp3(*made.source, made.source_seed, i);
      const auto a = numbers(base), b = numbers(made.grasp);
      REQUIRE(a.size() == b.size());
      int moved = 0;
      for (std::size_t j = 0; j < a.size(); ++j) {
        if (*a[j] == *b[j]) continue;
        ++moved;
        const mpq_class ratio = *b[j] / *a[j];
        INFO("k " << k << " grasp " << i << " ratio " << ratio);
        REQUIRE((ratio == 1 + fc::power_of_two(-k) || ratio == 1 - fc::power_of_two(-k)));
      }
      REQUIRE(moved == 1);
      REQUIRE_FALSE(made.grasp.expected.has_value());
    }
  }
}

TEST_CASE("near moves by one ulp or by a relative 2^-k, k in [8, 52]", "[3d][families]") {
  int ulps = 0, relative = 0;
  for (std::uint64_t i = 0; i < 400; ++i) {
    const fc::FamilyGrasp3 made = fc::make_corpus_grasp3(spec("near"), 2, i);
    const Grasp3 base = fc::corpus_grasp3(*made.source, made.source_seed, i);
    const auto a = numbers(base), b = numbers(made.grasp);
    int moved = 0;
    for (std::size_t j = 0; j < a.size(); ++j) {
      if (*a[j] == *b[j]) continue;
      ++moved;
      const mpq_class d = *b[j] - *a[j];
      if (abs(d) == fc::ulp_of(*a[j])) {
        ++ulps;
        continue;
      }
      REQUIRE(sgn(*a[j]) != 0);
      const mpq_class r = abs(d / *a[j]);
      bool power = false;
      for (int k = 8; k <= 52; ++k) power = power || r == fc::power_of_two(-k);
      REQUIRE(power);
      ++relative;
    }
    REQUIRE(moved == 1);
  }
  CHECK(ulps > 100);
  CHECK(relative > 100);
}

TEST_CASE("scaled grasps are their source times powers of two, with its verdict", "[3d][families]") {
  int out_of_double = 0;
  for (std::uint64_t i = 0; i < 400; ++i) {
    const fc::FamilyGrasp3 made = fc::make_corpus_grasp3(spec("scaled"), 4, i);
    REQUIRE(made.source);
    REQUIRE(made.source->family != CorpusFamily3::Scaled);
    const fc::FamilyGrasp3 base = fc::make_corpus_grasp3(*made.source, made.source_seed, i);
    REQUIRE(made.known_verdict == base.known_verdict);
    REQUIRE(made.grasp.expected == base.grasp.expected);
    // One ratio for every position coordinate, one for every direction one.
    std::optional<mpq_class> position, direction;
    auto check = [](std::optional<mpq_class>& ratio, const mpq_class& scaled, const mpq_class& orig) {
      if (sgn(orig) == 0) {
        REQUIRE(sgn(scaled) == 0);
        return;
      }
      const mpq_class r = scaled / orig;
      if (!ratio) ratio = r;
      REQUIRE(*ratio == r);
    };
    for (int c = 0; c < 3; ++c) {
      const Contact3 &s = made.grasp.contacts[c], &o = base.grasp.contacts[c];
      REQUIRE(s.form == o.form);
      REQUIRE(s.mu == o.mu);
      REQUIRE(s.edges.size() == o.edges.size());
      for (int k = 0; k < 3; ++k) {
        check(position, s.p[k], o.p[k]);
        if (s.form == Contact3::Form::Circular) check(direction, s.n[k], o.n[k]);
        for (std::size_t e = 0; e < s.edges.size(); ++e) check(direction, s.edges[e][k], o.edges[e][k]);
      }
    }
    REQUIRE(direction);
    long ep = 0;
    if (position) {
      REQUIRE(mpz_popcount(position->get_num_mpz_t()) == 1);  // a power of two
      REQUIRE(mpz_popcount(position->get_den_mpz_t()) == 1);
      ep = fc::floor_log2(*position);
      REQUIRE(std::abs(ep) <= 700);
    }
    REQUIRE(mpz_popcount(direction->get_num_mpz_t()) == 1);
    REQUIRE(mpz_popcount(direction->get_den_mpz_t()) == 1);
    const long ef = fc::floor_log2(*direction);
    REQUIRE(std::abs(ef) <= 700);
    out_of_double += std::abs(ep + ef) > 960;
  }
  // Uniform e, f in [-700, 700]: |e + f| > 960 about a twentieth of the time.
  CHECK(out_of_double > 4);
}

TEST_CASE("3D grasp i depends only on family, seed and i", "[3d][families]") {
  const auto all = fc::parse_family3_list("all", nullptr);
  REQUIRE(all);
  std::ostringstream run, other_seed;
  for (const FamilySpec3& f : *all)
    for (std::uint64_t i = 0; i < 40; ++i) {
      run << line_of(fc::corpus_grasp3(f, 9, i));
      other_seed << line_of(fc::corpus_grasp3(f, 10, i));
    }
  // The same indices as two shards, each backwards, the families interleaved.
  std::vector<std::vector<std::string>> lines(all->size(), std::vector<std::string>(40));
  for (std::uint64_t shard : {1, 0})
    for (std::uint64_t j = 20; j-- > 0;)
      for (std::size_t f = all->size(); f-- > 0;)
        lines[f][shard * 20 + j] = line_of(fc::corpus_grasp3((*all)[f], 9, shard * 20 + j));
  std::string sharded;
  for (const auto& family : lines)
    for (const std::string& l : family) sharded += l;
  CHECK(sharded == run.str());
  CHECK(run.str() != other_seed.str());
  CHECK(line_of(fc::corpus_grasp3(spec("generic"), 1, 41)) != line_of(fc::corpus_grasp3(spec("generic"), 1, 42)));
  // The form suffix makes a different stream, not a filtered one.
  CHECK(line_of(fc::corpus_grasp3(spec("tangent/circular"), 1, 5)) != line_of(fc::corpus_grasp3(spec("tangent"), 1, 5)));
}

TEST_CASE("every 3D family grasp is read back by the .grasps3 reader unchanged", "[3d][families]") {
  for (const fc::FamilyInfo3& f : fc::families3())
    for (ConeChoice form : {ConeChoice::Either, ConeChoice::Circular, ConeChoice::Polyhedral})
      for (std::uint64_t i = 0; i < 120; ++i) {
        const Grasp3 g = fc::corpus_grasp3(FamilySpec3{f.family, 0, form}, 5, i);
        std::string line = line_of(g);
        line.pop_back();
        std::string why;
        const std::optional<Grasp3> back = fc::parse_grasp3_line(line, &why);
        INFO(f.name << " form " << static_cast<int>(form) << " grasp " << i << ": " << why << "\n" << line.substr(0, 300));
        REQUIRE(back);
        REQUIRE(line_of(*back) == line + "\n");
        REQUIRE(back->expected == g.expected);
        const auto a = numbers(g), b = numbers(*back);
        REQUIRE(a.size() == b.size());
        for (std::size_t j = 0; j < a.size(); ++j) REQUIRE(*a[j] == *b[j]);
      }
}

TEST_CASE("3D family names parse and bad ones are refused with a reason", "[3d][families]") {
  std::string why;
  CHECK(fc::parse_family3("near:40", &why)->near_exponent == 40);
  CHECK(fc::parse_family3("near:40", &why)->name() == "near:40");
  CHECK(fc::parse_family3("axis-in-plane", &why)->family == CorpusFamily3::AxisInPlane);
  CHECK(fc::parse_family3("box/polyhedral", &why)->cones == ConeChoice::Polyhedral);
  CHECK(fc::parse_family3("near:7/circular", &why)->name() == "near:7/circular");
  for (const fc::FamilyInfo3& f : fc::families3()) CHECK(fc::parse_family3(f.name, &why)->name() == f.name);
  for (const char* bad : {"", "nope", "near:", "near:0", "near:1001", "near:-3", "near:+3", "near:4x", "near: 4",
                          "tangent/", "tangent/round", "/circular", "boundary"}) {
    why.clear();
    INFO(bad);
    CHECK_FALSE(fc::parse_family3(bad, &why));
    CHECK_FALSE(why.empty());
  }
  CHECK(fc::parse_family3_list("all", &why)->size() == fc::families3().size());
  const auto list = fc::parse_family3_list("tangent,near:20", &why);
  REQUIRE(list);
  REQUIRE(list->size() == 2);
  CHECK((*list)[1].near_exponent == 20);
  CHECK(fc::parse_family3_list("tangent,tangent/circular", &why)->size() == 2);
  CHECK_FALSE(fc::parse_family3_list("tangent,tangent", &why));
  CHECK_THAT(why, Catch::Matchers::Contains("twice"));
  CHECK_FALSE(fc::parse_family3_list("tangent,", &why));
  CHECK_THROWS_AS(fc::family_grasp3("nope", 1, 1), std::invalid_argument);
}
