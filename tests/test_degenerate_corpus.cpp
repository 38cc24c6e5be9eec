// The corpus families hold their degeneracy exactly, by construction: each
// test checks the defining relation in rationals on every grasp, and that
// the control family has none of them.
#include <cmath>
#include <limits>

#include "corpus/degenerate_corpus.hpp"
#include "corpus/grasps_io.hpp"
#include "kernels/hull_exact.hpp"
#include "predicates/number_types.hpp"
#include "test_support.hpp"

using fc::CorpusFamily;
using fc::FamilySpec;
using fc::Grasp;

namespace {

constexpr std::uint64_t kGrasps = 2000;

struct Direction {
  mpq_class x, y;
};

// A contact's cone edges and its normal: the directions the generators plant
// lines of action along.
std::vector<Direction> directions(const fc::Contact& c) {
  return {{c.nx - c.mu * c.ny, c.ny + c.mu * c.nx}, {c.nx + c.mu * c.ny, c.ny - c.mu * c.nx}, {c.nx, c.ny}};
}

mpq_class torque(const fc::Contact& c, const Direction& d) { return c.x * d.y - c.y * d.x; }

bool has_zero_torque_edge(const Grasp& g) {
  for (const fc::Contact& c : g.contacts)
    for (int e = 0; e < 2; ++e)  // edges only: the normal is no primitive wrench
      if (sgn(torque(c, directions(c)[e])) == 0) return true;
  return false;
}

bool has_parallel_normals(const Grasp& g) {
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) {
      const fc::Contact &a = g.contacts[i], &b = g.contacts[j];
      if (sgn(mpq_class(a.nx * b.ny - a.ny * b.nx)) == 0) return true;
    }
  return false;
}

bool has_repeated_point(const Grasp& g) {
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j)
      if (g.contacts[i].x == g.contacts[j].x && g.contacts[i].y == g.contacts[j].y) return true;
  return false;
}

// One direction per contact whose three wrenches (d, p x d) are linearly
// dependent: concurrent (or parallel) lines of action.
bool has_dependent_triple(const Grasp& g) {
  const auto d0 = directions(g.contacts[0]), d1 = directions(g.contacts[1]), d2 = directions(g.contacts[2]);
  for (const Direction& a : d0)
    for (const Direction& b : d1)
      for (const Direction& c : d2) {
        const mpq_class ta = torque(g.contacts[0], a), tb = torque(g.contacts[1], b), tc = torque(g.contacts[2], c);
        const mpq_class det = a.x * (b.y * tc - tb * c.y) - a.y * (b.x * tc - tb * c.x) + ta * (b.x * c.y - b.y * c.x);
        if (sgn(det) == 0) return true;
      }
  return false;
}

std::vector<Grasp> family(const char* name, std::uint64_t seed = 1) {
  std::string why;
  const auto f = fc::parse_family(name, &why);
  REQUIRE(f);
  std::vector<Grasp> out;
  for (std::uint64_t i = 0; i < kGrasps; ++i) out.push_back(fc::corpus_grasp(*f, seed, i));
  return out;
}

}  // namespace

TEST_CASE("each degenerate family holds its relation exactly in every grasp", "[corpus][families]") {
  for (const Grasp& g : family("infinity")) REQUIRE(has_zero_torque_edge(g));
  for (const Grasp& g : family("collinear")) REQUIRE(has_parallel_normals(g));
  for (const Grasp& g : family("copunctual")) REQUIRE(has_repeated_point(g));
  for (const Grasp& g : family("boundary")) REQUIRE(has_dependent_triple(g));
}

TEST_CASE("the generic control family plants none of the degeneracies", "[corpus][families]") {
  int degenerate = 0;
  for (const Grasp& g : family("generic"))
    degenerate += has_zero_torque_edge(g) || has_repeated_point(g) || has_dependent_triple(g);
  CHECK(degenerate == 0);
}

TEST_CASE("every generated grasp is one the .grasps reader accepts", "[corpus][families]") {
  for (const fc::FamilyInfo& f : fc::corpus_families())
    for (std::uint64_t i = 0; i < 300; ++i) {
      const Grasp g = fc::corpus_grasp(FamilySpec{f.family, 0}, 5, i);
      INFO(f.name << " " << i);
      REQUIRE(fc::test::reader_accepts(g));
    }
}

TEST_CASE("grasp i depends only on family, seed and i", "[corpus][families]") {
  std::ostringstream a, b, c;
  for (const fc::FamilyInfo& f : fc::corpus_families()) {
    const FamilySpec s{f.family, 0};
    for (std::uint64_t i : {0, 17, 1000003}) {
      fc::write_grasp_line(a, fc::corpus_grasp(s, 9, i));
      fc::write_grasp_line(b, fc::corpus_grasp(s, 9, i));
      fc::write_grasp_line(c, fc::corpus_grasp(s, 10, i));
    }
  }
  CHECK(a.str() == b.str());
  CHECK(a.str() != c.str());
  // Neighbouring indices are different grasps.
  std::ostringstream g0, g1;
  fc::write_grasp_line(g0, fc::corpus_grasp(FamilySpec{CorpusFamily::Generic, 0}, 1, 41));
  fc::write_grasp_line(g1, fc::corpus_grasp(FamilySpec{CorpusFamily::Generic, 0}, 1, 42));
  CHECK(g0.str() != g1.str());
}

TEST_CASE("ulp_of is the spacing of doubles at the number's magnitude", "[corpus][families]") {
  auto check = [](double v) {
    const mpq_class exact(v);
    const mpq_class up = exact + fc::ulp_of(exact);
    CHECK(fc::nearest_double(up) == std::nextafter(v, std::numeric_limits<double>::infinity()));
    CHECK(mpq_class(std::nextafter(v, std::numeric_limits<double>::infinity())) == up);
  };
  for (double v : {1.0, 1.5, 3.0, 0.1, 1e300, 1e-300, 4.9e-324, 2.2250738585072014e-308, 123456.789}) check(v);
  CHECK(fc::ulp_of(mpq_class(0)) == mpq_class(mpz_class(1), mpz_class(1) << 1074));
  CHECK(fc::ulp_of(mpq_class(1, 3)) == mpq_class(mpz_class(1), mpz_class(1) << 54));  // 1/4 <= 1/3 < 1/2
  CHECK(fc::ulp_of(mpq_class(-8)) == mpq_class(mpz_class(1), mpz_class(1) << 49));
}

TEST_CASE("near:K moves exactly one number of an exact degeneracy by 2^-K", "[corpus][families]") {
  // The moved number is w (1 +- 2^-30) = w (2^30 +- 1) / 2^30 with w a small
  // rational: its denominator holds 2^k with k at least 30 less the few
  // factors of two in w's numerator. No unmoved number has a denominator
  // with more than a few factors of two.
  int moved = 0;
  for (const Grasp& g : family("near:30")) {
    int with_factor = 0;
    for (const fc::Contact& c : g.contacts)
      for (const mpq_class* v : {&c.x, &c.y, &c.nx, &c.ny}) {
        if (sgn(*v) == 0) continue;
        with_factor += mpz_scan1(v->get_den_mpz_t(), 0) >= 20;
      }
    moved += with_factor == 1;
  }
  CHECK(moved == static_cast<int>(kGrasps));
}

TEST_CASE("scaled grasps reach beyond double and keep the exact verdict of their unscaled form",
          "[corpus][families]") {
  int out_of_double = 0;
  int checked = 0;
  for (const Grasp& g : family("scaled")) {
    if (checked >= 300) break;
    // Undo a power-of-two scale of the positions and of the normals: the
    // largest magnitude of each group brought into [1, 2).
    Grasp unscaled = g;
    auto rescale = [](std::vector<mpq_class*> v) {
      long top = std::numeric_limits<long>::min();
      for (mpq_class* q : v)
        if (sgn(*q) != 0) {
          const mpq_class a = abs(*q);
          top = std::max(top, static_cast<long>(mpz_sizeinbase(a.get_num_mpz_t(), 2)) -
                                  static_cast<long>(mpz_sizeinbase(a.get_den_mpz_t(), 2)));
        }
      if (top == std::numeric_limits<long>::min()) return top;
      for (mpq_class* q : v) {
        if (top > 0) mpz_mul_2exp(q->get_den_mpz_t(), q->get_den_mpz_t(), static_cast<mp_bitcnt_t>(top));
        else mpz_mul_2exp(q->get_num_mpz_t(), q->get_num_mpz_t(), static_cast<mp_bitcnt_t>(-top));
        q->canonicalize();
      }
      return top;
    };
    std::vector<mpq_class*> positions, normals;
    for (fc::Contact& c : unscaled.contacts) {
      positions.insert(positions.end(), {&c.x, &c.y});
      normals.insert(normals.end(), {&c.nx, &c.ny});
    }
    const long p = rescale(positions), n = rescale(normals);
    out_of_double += (p != std::numeric_limits<long>::min() && std::abs(p + n) > 1024 - 64);
    INFO(checked);
    REQUIRE(fc::hull_exact_force_closure(g) == fc::hull_exact_force_closure(unscaled));
    ++checked;
  }
  // Torques are position x normal products: |e + f| beyond ~960 overflows or
  // underflows double. Uniform e, f in [-700, 700] give that about a tenth of
  // the time (((1400 - 960) / 1400)^2), some 30 of these 300.
  CHECK(out_of_double > 10);
}

TEST_CASE("family names parse and bad ones are refused with a reason", "[corpus][families]") {
  std::string why;
  CHECK(fc::parse_family("near:40", &why)->near_exponent == 40);
  CHECK(fc::parse_family("near:40", &why)->name() == "near:40");
  CHECK(fc::parse_family("boundary", &why)->family == CorpusFamily::Boundary);
  for (const char* bad : {"", "nope", "near:", "near:0", "near:1001", "near:-3", "near:4x"}) {
    why.clear();
    CHECK_FALSE(fc::parse_family(bad, &why));
    CHECK_FALSE(why.empty());
  }
  CHECK(fc::parse_family_list("all", &why)->size() == fc::corpus_families().size());
  CHECK(fc::parse_family_list("infinity,near:8", &why)->size() == 2);
  CHECK_FALSE(fc::parse_family_list("infinity,infinity", &why));
  CHECK_FALSE(fc::parse_family_list("infinity,", &why));
}

TEST_CASE("boundary grasps are exactly on the force-closure boundary", "[corpus][families]") {
  // By construction (corpus/grasp_families.hpp, on_boundary): not force
  // closure, and force closure once every cone is widened a little.
  int checked = 0;
  for (const Grasp& g : family("boundary")) {
    if (++checked > 400) break;
    INFO(checked);
    REQUIRE_FALSE(fc::hull_exact_force_closure(g));
    Grasp wider = g;
    for (fc::Contact& c : wider.contacts) c.mu *= mpq_class(1025, 1024);
    REQUIRE(fc::hull_exact_force_closure(wider));
  }
}
