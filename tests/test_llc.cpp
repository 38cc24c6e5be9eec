// LLC (kernels/llc/llc.hpp), the disposition method of Li, Liu and Cai:
// its known wrong verdict on the paper's Fig. 7(b), hand-built grasps its
// proof covers, the trimming step, and every build against hull-exact on
// seeded generic, degenerate and circle grasps, where each disagreement must
// be one of the kinds the header documents. The classes used to explain the
// disagreements (no disposition possible, coincident contacts, boundary
// lines in special position) are computed here from the exact input,
// independently of the kernel. The seed is printed on failure and
// FC_TEST_SEED overrides it.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <utility>
#include <vector>

#include "corpus/circle_sampler.hpp"
#include "corpus/grasp_families.hpp"
#include "kernels/evaluate.hpp"
#include "kernels/hull_exact.hpp"
#include "kernels/llc/llc.hpp"
#include "family_grasps.hpp"
#include "test_support.hpp"

using fc::Grasp;
using fc::Rational;
using fc::test::contact;
using fc::test::grasp;

namespace {

using Cone = fc::ConeGrasp<Rational>;

// Sign of the torque about p_i of contact j's left (edge 0) or right (edge 1) edge.
int edge_torque(const Cone& g, int i, int j, int edge) {
  const Rational dx = g.c[j].x - g.c[i].x, dy = g.c[j].y - g.c[i].y;
  const Rational& ex = edge == 0 ? g.c[j].lx : g.c[j].rx;
  const Rational& ey = edge == 0 ? g.c[j].ly : g.c[j].ry;
  return sgn(Rational(dx * ey - dy * ex));
}

// No disposition can take place: every cone gives both torque signs about every other contact.
bool no_disposition_possible(const Cone& g) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (i != j && edge_torque(g, i, j, 0) * edge_torque(g, i, j, 1) >= 0) return false;
  return true;
}

bool coincident_contacts(const Cone& g) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < i; ++j)
      if (g.c[i].x == g.c[j].x && g.c[i].y == g.c[j].y) return true;
  return false;
}

// Some primitive wrench's line of action passes through another (distinct) contact.
bool line_of_action_through_other_contact(const Cone& g) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      if (i == j || (g.c[i].x == g.c[j].x && g.c[i].y == g.c[j].y)) continue;
      if (edge_torque(g, i, j, 0) == 0 || edge_torque(g, i, j, 1) == 0) return true;
    }
  return false;
}

// The lines step 2 can intersect: the six lines of action of the primitive
// wrenches (owned by their contact) and the lines joining two distinct
// contacts (owned by both; trimmed edges lie on them).
struct Line {
  Rational px, py, dx, dy;
  int owner1, owner2;
};

std::vector<Line> candidate_lines(const Cone& g) {
  std::vector<Line> lines;
  for (int i = 0; i < 3; ++i) {
    lines.push_back({g.c[i].x, g.c[i].y, g.c[i].lx, g.c[i].ly, i, i});
    lines.push_back({g.c[i].x, g.c[i].y, g.c[i].rx, g.c[i].ry, i, i});
  }
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) {
      const Rational dx = g.c[j].x - g.c[i].x, dy = g.c[j].y - g.c[i].y;
      if (sgn(dx) != 0 || sgn(dy) != 0) lines.push_back({g.c[i].x, g.c[i].y, dx, dy, i, j});
    }
  return lines;
}

bool parallel(const Line& a, const Line& b) { return sgn(Rational(a.dx * b.dy - a.dy * b.dx)) == 0; }
bool passes_through(const Line& a, const Rational& x, const Rational& y) {
  return sgn(Rational((x - a.px) * a.dy - (y - a.py) * a.dx)) == 0;
}

// The candidate lines are not in general position beyond what every grasp
// has (each contact's own lines meet at it): two of them coincide, three are
// parallel, three pass through one point, or one passes through a contact it
// does not belong to (a zero torque, or collinear contacts).
bool special_line_incidence(const Cone& g) {
  const std::vector<Line> lines = candidate_lines(g);
  const int n = static_cast<int>(lines.size());
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      if (parallel(lines[a], lines[b])) {
        if (passes_through(lines[a], lines[b].px, lines[b].py)) return true;  // the same line
        for (int c = b + 1; c < n; ++c)
          if (parallel(lines[a], lines[c])) return true;
        continue;
      }
      // X = the intersection of lines a and b.
      const Rational t = Rational((lines[b].px - lines[a].px) * lines[b].dy - (lines[b].py - lines[a].py) * lines[b].dx) /
                         Rational(lines[a].dx * lines[b].dy - lines[a].dy * lines[b].dx);
      const Rational x = lines[a].px + t * lines[a].dx, y = lines[a].py + t * lines[a].dy;
      int at_contact[3] = {0, 0, 0};
      bool any_contact = false;
      for (int i = 0; i < 3; ++i) {
        at_contact[i] = x == g.c[i].x && y == g.c[i].y;
        any_contact = any_contact || at_contact[i];
      }
      int through = 0;
      for (const Line& l : lines)
        if (passes_through(l, x, y) && !at_contact[l.owner1] && !at_contact[l.owner2]) ++through;
      if (any_contact ? through >= 1 : through >= 3) return true;
    }
  return false;
}

// +1 if p_j - p_k is strictly inside k's friction cone, -1 if strictly inside its negative, else 0.
int side_of_cone(const Cone& g, int k, int j) {
  const Rational dx = g.c[j].x - g.c[k].x, dy = g.c[j].y - g.c[k].y;
  const int from_right = sgn(Rational(g.c[k].rx * dy - g.c[k].ry * dx));  // r x d
  const int to_left = sgn(Rational(dx * g.c[k].ly - dy * g.c[k].lx));      // d x l
  if (from_right > 0 && to_left > 0) return 1;
  if (from_right < 0 && to_left < 0) return -1;
  return 0;
}

// Fig. 7(a): for every k the other two contacts on the same side of k's double cone.
bool fig7a_arrangement(const Cone& g) {
  for (int k = 0; k < 3; ++k)
    if (side_of_cone(g, k, (k + 1) % 3) != side_of_cone(g, k, (k + 2) % 3)) return false;
  return true;
}

fc::Verdict llc_exact(const Grasp& g) { return fc::evaluate<fc::precision::Exact>(fc::LlcKernel{}, g); }

const Rational kMu(1120, 6351);

}  // namespace

TEST_CASE("Fig. 7(b): LLC reports force closure for a grasp that is not (the known wrong verdict)",
          "[llc][cases][fig7]") {
  // C1 = (-8,3), C2 = (8,3), C3 = (0,0), all normals (-1,0), mu = 3/4.
  const Rational m(3, 4);
  const Grasp g = grasp(contact(-8, 3, -1, 0, m), contact(8, 3, -1, 0, m), contact(0, 0, -1, 0, m));
  const Cone cg = fc::to_cone_grasp<Rational>(g);
  // Every cone produces both torque signs about every other contact: no disposition can take place.
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (i != j) {
        INFO("origin " << i << ", cone " << j);
        REQUIRE(edge_torque(cg, i, j, 0) * edge_torque(cg, i, j, 1) < 0);
      }
  // C1 in the positive friction cone of C3, C2 in its negative one.
  REQUIRE(side_of_cone(cg, 2, 0) == 1);
  REQUIRE(side_of_cone(cg, 2, 1) == -1);
  // Every primitive force points left (fx = -1): all wrenches in the half-space fx < 0.
  for (const auto& c : cg.c) {
    REQUIRE(sgn(c.lx) < 0);
    REQUIRE(sgn(c.rx) < 0);
  }
  REQUIRE_FALSE(fc::hull_exact_force_closure(g));

  CHECK(fc::llc::classify(cg) == fc::llc::Outcome::NoDispositionClaim);
  CHECK(llc_exact(g) == fc::Verdict::ForceClosure);  // wrong, as the paper shows
  CHECK(fc::evaluate<fc::precision::Double>(fc::LlcKernel{}, g) == fc::Verdict::ForceClosure);
  CHECK(fc::evaluate<fc::precision::Filtered>(fc::LlcKernel{}, g) == fc::Verdict::ForceClosure);
  CHECK(fc::evaluate<fc::precision::Interval>(fc::LlcKernel{}, g) == fc::Verdict::ForceClosure);
  CHECK(fc::evaluate<fc::precision::Mpfr<200>>(fc::LlcKernel{}, g) == fc::Verdict::ForceClosure);
}

TEST_CASE("Fig. 7(a): no disposition possible, pairs on one side: the claim is right", "[llc][cases][fig7]") {
  // Near-equilateral contacts with inward normals and wide cones (mu = 7/3,
  // half-angle 66.8 degrees): each chord makes about 30 degrees with the
  // normals at both ends, so each contact lies inside both other cones and
  // every pair is a two-finger squeeze.
  const Rational m(7, 3);
  const Grasp g = grasp(contact(100, 0, -100, 0, m), contact(-50, 87, 50, -87, m), contact(-50, -87, 50, 87, m));
  const Cone cg = fc::to_cone_grasp<Rational>(g);
  REQUIRE(no_disposition_possible(cg));
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      if (j != k) REQUIRE(side_of_cone(cg, k, j) == 1);
  REQUIRE(fc::hull_exact_force_closure(g));
  CHECK(fc::llc::classify(cg) == fc::llc::Outcome::NoDispositionClaim);
  CHECK(llc_exact(g) == fc::Verdict::ForceClosure);
}

TEST_CASE("LLC's documented wrong verdicts on degenerate input (kinds 2 and 3)", "[llc][cases][regression]") {
  auto q = fc::test::q;
  SECTION("kind 3, apex: the edge line of (27,-22) passes through (-7,12)") {
    // Truth from the reference: force closure (vertical forces balance, and
    // the cones are 90 degrees wide). After disposition the admissible region
    // is the trimmed wedge at (-7,12), whose only vertex is its apex.
    const Grasp g = grasp(contact(q("-1/2"), q("2/3"), 0, 4, 1), contact(-7, 12, 0, -2, 1), contact(27, -22, 0, -2, 1));
    const Cone cg = fc::to_cone_grasp<Rational>(g);
    REQUIRE(fc::hull_exact_force_closure(g));
    REQUIRE(line_of_action_through_other_contact(cg));
    REQUIRE(special_line_incidence(cg));
    CHECK(fc::llc::classify(cg) == fc::llc::Outcome::NoIntersection);
  }
  SECTION("kind 3, three lines through a point: mirror-image contacts on a flat face") {
    // (89/4,-3/2) and (-1/4,-3/2), normals (0,3), are mirror images in x = 11,
    // the line of the vertical edge of the cone at (11,1): their edges meet on
    // it, at (11,39/4) and (11,-51/4).
    const Grasp g = grasp(contact(11, 1, -4, -4, 1), contact(q("89/4"), q("-3/2"), 0, 3, 1),
                          contact(q("-1/4"), q("-3/2"), 0, 3, 1));
    const Cone cg = fc::to_cone_grasp<Rational>(g);
    REQUIRE(fc::hull_exact_force_closure(g));
    REQUIRE_FALSE(line_of_action_through_other_contact(cg));
    REQUIRE(special_line_incidence(cg));
    CHECK(fc::llc::classify(cg) == fc::llc::Outcome::NoIntersection);
  }
  SECTION("kind 2: two coincident contacts") {
    const Grasp g = grasp(contact(-2, q("8/3"), 2, 2, 1), contact(-2, q("8/3"), 2, 2, 1),
                          contact(-4, q("-5/2"), 0, 3, q("1/2")));
    const Cone cg = fc::to_cone_grasp<Rational>(g);
    REQUIRE_FALSE(fc::hull_exact_force_closure(g));
    REQUIRE(coincident_contacts(cg));
    CHECK(fc::llc::classify(cg) == fc::llc::Outcome::IntersectionFound);
  }
}

TEST_CASE("grasps the disposition proof covers: LLC is right", "[llc][cases]") {
  auto check = [](const Grasp& g, bool expected, fc::llc::Outcome outcome) {
    REQUIRE(fc::hull_exact_force_closure(g) == expected);
    const Cone cg = fc::to_cone_grasp<Rational>(g);
    CHECK(fc::llc::classify(cg) == outcome);
    const fc::Verdict want = fc::verdict(expected);
    CHECK(llc_exact(g) == want);
    CHECK(fc::evaluate<fc::precision::Double>(fc::LlcKernel{}, g) == want);
    CHECK(fc::evaluate<fc::precision::Filtered>(fc::LlcKernel{}, g) == want);
    const fc::Verdict iv = fc::evaluate<fc::precision::Interval>(fc::LlcKernel{}, g);
    CHECK((iv == want || iv == fc::Verdict::Undecided));
  };
  SECTION("concurrent normals 120 degrees apart, narrow cones: force closure") {
    // Each narrow cone's lines pass close to the centre, far from the other
    // contacts, so every cone is one-signed about the others; the three
    // normal lines meet at the centre, inside every trimmed double cone.
    check(grasp(contact(100, 0, -100, 0, kMu), contact(-50, 87, 50, -87, kMu), contact(-50, -87, 50, 87, kMu)),
          true, fc::llc::Outcome::IntersectionFound);
  }
  SECTION("Fig. 8: one flat face, equal normals: a cone is disposed of entirely") {
    // About (-5,0), the cone at (1,0) gives torque 6*fy > 0 only (fy = 1 on
    // both edges), so the cone at (7,0) must give negative torque about
    // (-5,0); but its torque is 12*fy > 0 throughout: nothing of it is left.
    check(grasp(contact(-5, 0, 0, 1, kMu), contact(1, 0, 0, 1, kMu), contact(7, 0, 0, 1, kMu)), false,
          fc::llc::Outcome::ConeDisposed);
  }
  SECTION("a two-finger squeeze inside both cones, plus a third contact: force closure") {
    const Rational m(1, 2);
    check(grasp(contact(0, 0, 1, 0, m), contact(10, 0, -1, 0, m), contact(5, 7, 0, -1, m)), true,
          fc::llc::Outcome::IntersectionFound);
  }
  SECTION("three contacts pushing the same way from a triangle: not force closure") {
    // All normals (0,1) from non-collinear points: every force has fy > 0.
    // About (0,0) the cone at (10,3) gives torques 10 -+ 3 mu > 0 only, and
    // the cone at (20,-1), which must then give negative ones, gives 20 -+ mu > 0.
    check(grasp(contact(0, 0, 0, 1, kMu), contact(10, 3, 0, 1, kMu), contact(20, -1, 0, 1, kMu)), false,
          fc::llc::Outcome::ConeDisposed);
  }
}

TEST_CASE("LLC trimming keeps the part of a cone on the required torque side", "[llc][trim]") {
  // Contact k = 0 at the origin with cone edges (1,-1), (1,1); origin contact
  // i = 1 at (-1,0), so d = p_k - p_i = (1,0) and the torque of f is d x f = fy.
  std::array<fc::llc::Point2<Rational>, 3> p;
  p[0] = {Rational(0), Rational(0)};
  p[1] = {Rational(-1), Rational(0)};
  p[2] = {Rational(5), Rational(5)};
  fc::llc::Cone<Rational> c;
  c.a = {Rational(1), Rational(-1), -1};
  c.b = {Rational(1), Rational(1), -1};
  SECTION("keep positive torque: the upper half, new edge (1,0) on the line p_k p_i") {
    REQUIRE(fc::llc::trim(p, c, 0, 1, +1));
    CHECK_FALSE(c.empty);
    CHECK((c.a.x == 1 && c.a.y == 0 && c.a.along == 1));
    CHECK((c.b.x == 1 && c.b.y == 1));
    CHECK(fc::llc::one_signed(p, c, 0, 1) == 1);
    CHECK_FALSE(fc::llc::trim(p, c, 0, 1, +1));  // nothing more to remove
  }
  SECTION("keep negative torque: the lower half") {
    REQUIRE(fc::llc::trim(p, c, 0, 1, -1));
    CHECK((c.a.x == 1 && c.a.y == -1));
    CHECK((c.b.x == 1 && c.b.y == 0 && c.b.along == 1));
    CHECK(fc::llc::one_signed(p, c, 0, 1) == -1);
  }
  SECTION("a cone entirely on the wrong side is disposed of") {
    c.a = {Rational(1), Rational(1), -1};
    c.b = {Rational(0), Rational(1), -1};
    REQUIRE(fc::llc::trim(p, c, 0, 1, -1));
    CHECK(c.empty);
  }
  SECTION("an edge on the line itself: the open cone is already on one side") {
    c.a = {Rational(1), Rational(0), -1};  // zero torque, computed
    REQUIRE(fc::llc::one_signed(p, c, 0, 1) == 1);
    CHECK_FALSE(fc::llc::trim(p, c, 0, 1, +1));
    REQUIRE(fc::llc::trim(p, c, 0, 1, -1));
    CHECK(c.empty);
  }
}

namespace {

struct Tally {
  long grasps = 0, force_closure = 0;
  long exact_errors = 0, claim_errors = 0, coincident_errors = 0, incidence_errors = 0;
  long claims = 0, fig7a_claims = 0;
  long double_errors = 0, double_vs_exact = 0, interval_undecided = 0;
};

// One grasp: every exact disagreement must be of a documented kind; filtered
// equals the exact build; interval, when it decides, too.
void check_grasp(const Grasp& g, Tally& t) {
  const bool truth = fc::hull_exact_force_closure(g);
  const Cone cg = fc::to_cone_grasp<Rational>(g);
  const bool llc = llc_exact(g) == fc::Verdict::ForceClosure;
  const bool claim = no_disposition_possible(cg);
  ++t.grasps;
  t.force_closure += truth;
  t.claims += claim;
  if (claim && fig7a_arrangement(cg)) {
    ++t.fig7a_claims;
    CHECK(truth);  // the case the proof covers
  }
  if (llc != truth) {
    ++t.exact_errors;
    const bool coincident = coincident_contacts(cg);
    const bool incidence = special_line_incidence(cg);
    INFO("claim " << claim << ", coincident " << coincident << ", incidence " << incidence << ", truth " << truth);
    if (claim) {
      CHECK(!truth);                     // kind 1: the claim says FC wrongly,
      CHECK_FALSE(fig7a_arrangement(cg));  // and only off the Fig. 7(a) arrangement
      ++t.claim_errors;
    } else if (coincident) {
      CHECK(!truth);  // kind 2
      ++t.coincident_errors;
    } else {
      CHECK(incidence);  // kind 3
      CHECK(truth);
      ++t.incidence_errors;
    }
  }
  const fc::Verdict exact = fc::verdict(llc);
  CHECK(fc::evaluate<fc::precision::Filtered>(fc::LlcKernel{}, g) == exact);
  const fc::Verdict iv = fc::evaluate<fc::precision::Interval>(fc::LlcKernel{}, g);
  if (iv == fc::Verdict::Undecided) ++t.interval_undecided; else CHECK(iv == exact);
  const fc::Verdict dv = fc::evaluate<fc::precision::Double>(fc::LlcKernel{}, g);
  t.double_errors += dv != fc::verdict(truth);
  t.double_vs_exact += dv != exact;
}

Tally run_family(fc::GraspFamily family, const char* name, int count, std::uint64_t default_seed) {
  Tally t;
  fc::test::for_each_family_grasp(family, name, count, default_seed, [&](const Grasp& g) { check_grasp(g, t); });
  return t;
}

}  // namespace

TEST_CASE("LLC against hull-exact on generic grasps: only the Fig. 7(b) flaw", "[llc][differential]") {
  const Tally t = run_family(fc::GraspFamily::Generic, "generic", 8000, 21);
  INFO("exact errors " << t.exact_errors << " (claim " << t.claim_errors << "), claims " << t.claims
                       << " (Fig. 7a " << t.fig7a_claims << "), double errors " << t.double_errors);
  // Allowed in exact: exactly the claimed grasps that are not force closure
  // (the method's own flaw); generic input has no coincident contacts and its
  // lines are in general position, so nothing else. Seen: 118 of 20,000.
  CHECK(t.exact_errors == t.claim_errors);
  CHECK(t.claim_errors > 0);     // the flaw is exercised
  CHECK(t.fig7a_claims > 0);     // and so is the case the proof covers
  // Allowed in double beyond exact: 0. Rounding could only matter within
  // rounding of the boundary; none of 20,000 generic grasps were.
  CHECK(t.double_vs_exact == 0);
  CHECK(t.double_errors == t.exact_errors);
  CHECK(t.force_closure > t.grasps / 50);
  CHECK(t.force_closure < t.grasps - t.grasps / 50);
}

TEST_CASE("LLC against hull-exact on the circle corpus: no errors at either mu", "[llc][differential][circle]") {
  // On a circle with inward normals a chord never points into a negative
  // cone, so a grasp without possible disposition has all pairs inside each
  // other's positive cones (Fig. 7a): two-finger squeezes. Allowed: 0 in
  // exact (by that argument) and 0 in double (none in 100,000 per mu).
  const auto seed = fc::test::seed(1);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  for (const Rational& mu : {Rational(1120, 6351), Rational(3, 4)}) {
    INFO("mu " << mu.get_str());
    Tally t;
    for (const Grasp& g : fc::circle_grasps(5000, seed, Rational(100), mu)) check_grasp(g, t);
    CHECK(t.exact_errors == 0);
    CHECK(t.double_errors == 0);
    CHECK(t.claims == t.fig7a_claims);
    if (mu == Rational(3, 4)) CHECK(t.claims > 0);  // the claim is used, and right
  }
}

TEST_CASE("LLC against hull-exact on the degenerate families: only the documented kinds",
          "[llc][differential]") {
  // Every exact disagreement must be kind 1 (the claim), kind 2 (coincident
  // contacts, says FC wrongly) or kind 3 (candidate lines in special position,
  // misses FC); check_grasp asserts it grasp by grasp. The double
  // build decides exact degeneracies by rounded signs; it is not held to
  // anything here (counts printed on failure).
  const std::pair<fc::GraspFamily, const char*> families[] = {{fc::GraspFamily::SharedLine, "shared-line"},
                                                              {fc::GraspFamily::ZeroTorque, "zero-torque"},
                                                              {fc::GraspFamily::Repeated, "repeated"},
                                                              {fc::GraspFamily::Concurrent, "concurrent"}};
  std::uint64_t seed = 22;
  long coincident = 0, incidence = 0;
  for (const auto& [family, name] : families) {
    const Tally t = run_family(family, name, 5000, seed++);
    INFO(name << ": exact errors " << t.exact_errors << " (claim " << t.claim_errors << ", coincident "
              << t.coincident_errors << ", incidence " << t.incidence_errors << "), double errors " << t.double_errors
              << ", interval undecided " << t.interval_undecided);
    CHECK(t.exact_errors == t.claim_errors + t.coincident_errors + t.incidence_errors);
    coincident += t.coincident_errors;
    incidence += t.incidence_errors;
  }
  // Both degenerate kinds do occur (so the header's list is not hypothetical).
  CHECK(coincident > 0);
  CHECK(incidence > 0);
}

TEST_CASE("LLC in exact arithmetic does not depend on the order of the contacts", "[llc][invariance]") {
  const auto seed = fc::test::seed(23);
  INFO("seed " << seed << " (override with FC_TEST_SEED)");
  fc::GraspGenerator gen(seed);
  for (int i = 0; i < 2500; ++i) {
    const Grasp g = gen.next(static_cast<fc::GraspFamily>(i % 5));
    const fc::Verdict v = llc_exact(g);
    std::array<int, 3> perm = {0, 1, 2};
    while (std::next_permutation(perm.begin(), perm.end())) {
      const Grasp h = grasp(g.contacts[perm[0]], g.contacts[perm[1]], g.contacts[perm[2]]);
      INFO("grasp " << i << ", permutation " << perm[0] << perm[1] << perm[2]);
      REQUIRE(llc_exact(h) == v);
    }
  }
}
