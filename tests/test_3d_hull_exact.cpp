// kernels/3d/hull_exact3d, the exact 3D reference: hand-built grasps whose
// verdicts are derived in the comments (never from the code under test),
// the sandwich's exact verifications, the one-sided argument, and the cost.
#include <catch2/catch.hpp>

#include <time.h>

#include <algorithm>
#include <iostream>
#include <random>

#include "kernels/3d/cone_sandwich.hpp"
#include "kernels/3d/hull_exact3d.hpp"
#include "kernels/3d/positive_span6.hpp"
#include "test_3d_hull_exact_cases.hpp"
#include "test_support.hpp"

using fc::Grasp3;
using fc::HullExact3Options;
using fc::HullExact3Stats;
using fc::Vec3Q;
using fc::Verdict;
using fc::test3::circular;
using fc::test3::grasp3;
using fc::test3::polyhedral;
using fc::test3::q;
using fc::test3::v;
using fc::test3::equator_edges;
using fc::test3::equator_grasp;
using fc::test3::equator_polyhedral;
using fc::test3::latitude_grasp;
using fc::test3::squeeze_grasp;

TEST_CASE("3d positive span: the theorem's two conditions", "[3d]") {
  using fc::Wrench6Q;
  // The 12 vectors +-e_k: rank 6 and sum 0 with all weights 1: spans.
  std::vector<Wrench6Q> pm;
  for (int k = 0; k < 6; ++k)
    for (int s : {1, -1}) {
      Wrench6Q w{0, 0, 0, 0, 0, 0};
      w[k] = s;
      pm.push_back(w);
    }
  CHECK(fc::exact_rank6(pm) == 6);
  CHECK(fc::positively_spans_r6(pm));
  // e_1..e_6 and -(e_1 + .. + e_6): the minimal positive basis (sum 0).
  std::vector<Wrench6Q> simplex(pm.begin(), pm.end());
  simplex.clear();
  for (int k = 0; k < 6; ++k) {
    Wrench6Q w{0, 0, 0, 0, 0, 0};
    w[k] = 1;
    simplex.push_back(w);
  }
  simplex.push_back({-1, -1, -1, -1, -1, -1});
  CHECK(fc::positively_spans_r6(simplex));
  // Drop one of them: 6 vectors never positively span R^6 (rank 6 but a
  // zero combination of independent vectors is trivial).
  std::vector<Wrench6Q> six(simplex.begin(), simplex.end() - 1);
  CHECK(fc::exact_rank6(six) == 6);
  CHECK_FALSE(fc::zero_is_strictly_positive_combination(six));
  // -(sum) replaced by -(e_1 + .. + e_5): sum 0 only with e_6's weight 0, so
  // (b) fails although the rank is 6: the boundary.
  std::vector<Wrench6Q> edge = six;
  edge.push_back({-1, -1, -1, -1, -1, 0});
  CHECK(fc::exact_rank6(edge) == 6);
  CHECK_FALSE(fc::positively_spans_r6(edge));
  // +-e_1..+-e_5: (b) holds, rank 5.
  std::vector<Wrench6Q> flat(pm.begin(), pm.end() - 2);
  CHECK(fc::exact_rank6(flat) == 5);
  CHECK(fc::zero_is_strictly_positive_combination(flat));
  CHECK_FALSE(fc::positively_spans_r6(flat));
  // Huge and tiny rationals: the same set scaled by 2^200 / 3^-100 per vector.
  std::vector<Wrench6Q> scaled = pm;
  mpq_class big = 1, tiny = 1;
  mpq_mul_2exp(big.get_mpq_t(), big.get_mpq_t(), 200);
  for (int i = 0; i < 100; ++i) tiny /= 3;
  for (std::size_t j = 0; j < scaled.size(); ++j)
    for (mpq_class& x : scaled[j]) x *= (j % 2 ? big : tiny);
  CHECK(fc::positively_spans_r6(scaled));
  // Integers beyond a double's 53 bits (the Gmpz path of the LP): e_1
  // replaced by (2^80, 1, 0, 0, 0, 0) in the minimal positive basis. Zero
  // combination a e_1' + b e_2 + .. + c (-1, .., -1): c = 2^80 a, b = c - a,
  // the others c: strictly positive. With -(e_2 + .. + e_6) as the last
  // vector instead, coordinate 1 forces a 2^80 = 0: not strictly positive.
  mpq_class two80 = 1;
  mpq_mul_2exp(two80.get_mpq_t(), two80.get_mpq_t(), 80);
  std::vector<Wrench6Q> wide = simplex;
  wide[0] = {two80, 1, 0, 0, 0, 0};
  CHECK(fc::exact_rank6(wide) == 6);
  CHECK(fc::positively_spans_r6(wide));
  wide.back() = {0, -1, -1, -1, -1, -1};
  CHECK(fc::exact_rank6(wide) == 6);
  CHECK_FALSE(fc::positively_spans_r6(wide));
}

TEST_CASE("3d hull-exact: polyhedral hand-built grasps", "[3d]") {
  HullExact3Stats stats;
  // Equator grasp (derivation above), s = 1 and s = 1/1000: force closure.
  CHECK(fc::hull_exact3d(equator_polyhedral(1), &stats) == Verdict::ForceClosure);
  CHECK(fc::hull_exact3d(equator_polyhedral(q("1/1000")), &stats) == Verdict::ForceClosure);
  // s = 0: every edge is n_i, frictionless, all normals through the origin:
  // no torque at all about it. Not force closure (the edges repeat: rank 2).
  CHECK(fc::hull_exact3d(equator_polyhedral(0), &stats) == Verdict::NotForceClosure);
  CHECK(stats.polyhedral_lp == 3);

  // The equator grasp with contact 1 frictionless (its one edge n_1): not
  // force closure by the W_perp argument (a single edge is one-sided with
  // respect to any plane), although the other two keep their pyramids.
  Grasp3 frictionless = equator_polyhedral(1);
  frictionless.contacts[0].edges = {v("-1", "0", "0")};
  CHECK(fc::one_sided_cone(frictionless, 0));
  CHECK(fc::hull_exact3d(frictionless) == Verdict::NotForceClosure);

  // Squeeze plus a third square pyramid of friction 1: force closure.
  // (b): third-contact weights 1 on (+-1, -1, 0), (0, -1, +-1) give force
  // (0, -4, 0), torque 0; squeeze weights a = a' = 3 on the (.., 1, 0)
  // edges, 1 on every other: forces (0, 4, 0) in total, torques y: 0,
  // z: (3 - 1) - (3 - 1) = 0, x forces -6 + 6. (a): sums and differences of
  // the squeeze edges give f_x, f_y +- tau_z, f_z -+ tau_y, hence f_x..f_z,
  // tau_y, tau_z; the third contact's (0, -1, 1; 1, 0, 0) adds tau_x. Rank 6.
  const Grasp3 squeeze = squeeze_grasp({v("1", "-1", "0"), v("-1", "-1", "0"), v("0", "-1", "1"), v("0", "-1", "-1")});
  CHECK(fc::hull_exact3d(squeeze) == Verdict::ForceClosure);
  // The third contact frictionless along -y: its torque (f_z, 0, -f_x) is 0,
  // so tau_x is reached by no contact (rank 5): not force closure.
  CHECK(fc::hull_exact3d(squeeze_grasp({v("0", "-1", "0")})) == Verdict::NotForceClosure);
  CHECK(fc::exact_rank6(fc::polyhedral_wrenches6(squeeze_grasp({v("0", "-1", "0")}))) == 5);

  // On the boundary: the third contact's edges (+-1, -1, 0), (0, -1, 1),
  // (0, -1, 0) all have f_z >= 0, the contact plane is z = 0 and the cone
  // touches it along a face: one-sided, NOT force closure (rank is still 6).
  // Pushed inside: (0, -1, 0) -> (0, -1, -eps). Then f_z takes both signs;
  // (b): weights 1 on (+-1, -1, 0), eps on (0, -1, 1), 1 on (0, -1, -eps) give
  // force (0, -(3 + eps), 0) and torque (eps - eps, 0, 0) = 0, balanced by
  // squeeze weights a = a' = 1 + (3 + eps)/2, 1 on the others; rank 6 as
  // before: force closure for every eps > 0.
  const Grasp3 boundary = squeeze_grasp({v("1", "-1", "0"), v("-1", "-1", "0"), v("0", "-1", "1"), v("0", "-1", "0")});
  CHECK(fc::one_sided_cone(boundary, 2));
  CHECK(fc::exact_rank6(fc::polyhedral_wrenches6(boundary)) == 6);
  CHECK(fc::hull_exact3d(boundary) == Verdict::NotForceClosure);
  for (const char* eps : {"1/1000000000000", "1/3", "1"}) {
    Grasp3 inside = boundary;
    inside.contacts[2].edges[3] = v("0", "-1", "0");
    inside.contacts[2].edges[3][2] = -q(eps);
    CHECK_FALSE(fc::one_sided_cone(inside, 2));
    CHECK(fc::hull_exact3d(inside) == Verdict::ForceClosure);
    // Pushed outside (edge (0, -1, +eps)): still one-sided, not force closure.
    inside.contacts[2].edges[3][2] = q(eps);
    CHECK(fc::hull_exact3d(inside) == Verdict::NotForceClosure);
  }
}

TEST_CASE("3d hull-exact: collinear and coincident contacts", "[3d]") {
  // On the x axis: no torque about it is reachable, whatever the cones.
  HullExact3Stats stats;
  const Grasp3 line = grasp3(circular(v("0", "0", "0"), v("0", "1", "0"), "2"),
                             circular(v("1", "0", "0"), v("0", "0", "1"), "2"),
                             circular(v("5/2", "0", "0"), v("0", "-1", "-1"), "2"));
  CHECK(fc::contacts_collinear(line));
  CHECK(fc::hull_exact3d(line, &stats) == Verdict::NotForceClosure);
  const Grasp3 point = grasp3(circular(v("1/3", "1/3", "1/3"), v("0", "1", "0"), "2"),
                              circular(v("1/3", "1/3", "1/3"), v("0", "0", "1"), "2"),
                              circular(v("1/3", "1/3", "1/3"), v("-1", "-1", "-1"), "2"));
  CHECK(fc::hull_exact3d(point, &stats) == Verdict::NotForceClosure);
  CHECK(stats.collinear == 2);
  // Off the line by 2^-100: no longer collinear (the exact test sees it).
  Grasp3 off = line;
  mpq_class eps = 1;
  mpq_div_2exp(eps.get_mpq_t(), eps.get_mpq_t(), 100);
  off.contacts[2].p[2] = eps;
  CHECK_FALSE(fc::contacts_collinear(off));
}

TEST_CASE("3d sandwich: exact verification of the pyramids", "[3d]") {
  const Vec3Q n = v("1", "2", "-2");  // |n| = 3
  const mpq_class mu = q("3/4");
  for (int facets : {3, 8, 16, 128}) {
    const auto in = fc::inscribed_pyramid_q(n, mu, facets);
    const auto out = fc::circumscribed_pyramid_q(n, mu, facets);
    REQUIRE(in);
    REQUIRE(out);
    CHECK(in->size() == static_cast<std::size_t>(facets));
    CHECK_FALSE(fc::surrounds_circular_cone(*in, n, mu));  // inside: surrounds nothing
    for (const Vec3Q& e : *out) CHECK_FALSE(fc::in_circular_cone(e, n, mu));
  }
  // By hand: n = z, mu = 1, the square of edges (+-1, +-1, 1) circumscribes
  // (its sides at distance 1 = mu |n| from the axis: exactly tangent, which
  // the check accepts), and (+-1, 0, 1), (0, +-1, 1) is inscribed (on the
  // boundary) but does not circumscribe (its sides at distance 1/sqrt 2).
  const Vec3Q z = v("0", "0", "1");
  const std::vector<Vec3Q> square = {v("1", "1", "1"), v("-1", "1", "1"), v("-1", "-1", "1"), v("1", "-1", "1")};
  CHECK(fc::surrounds_circular_cone(square, z, 1));
  CHECK_FALSE(fc::surrounds_circular_cone(square, z, q("10001/10000")));
  const std::vector<Vec3Q> diamond = {v("1", "0", "1"), v("0", "1", "1"), v("-1", "0", "1"), v("0", "-1", "1")};
  CHECK_FALSE(fc::surrounds_circular_cone(diamond, z, 1));
  for (const Vec3Q& e : diamond) CHECK(fc::in_circular_cone(e, z, 1));
  // Clockwise order: rejected by the orientation check (i).
  const std::vector<Vec3Q> clockwise(square.rbegin(), square.rend());
  CHECK_FALSE(fc::surrounds_circular_cone(clockwise, z, 1));
  // Going twice around (winding 2) still surrounds: the proof allows it.
  std::vector<Vec3Q> twice = {v("1", "1", "1"),   v("-1", "1", "1"),  v("-1", "-1", "1"), v("1", "-1", "1"),
                              v("1", "1", "1"),   v("-1", "1", "1"),  v("-1", "-1", "1"), v("1", "-1", "1")};
  CHECK(fc::surrounds_circular_cone(twice, z, 1));
}

TEST_CASE("3d hull-exact: circular grasps, sandwich and one-sided", "[3d]") {
  // The equator grasp: force closure for every mu > 0 (derivation above),
  // decided by the sandwich (no cone is one-sided: n_i . m = 0).
  for (const char* mu : {"1", "1/10", "3"}) {
    HullExact3Stats stats;
    CHECK(fc::hull_exact3d(equator_grasp(mu), &stats) == Verdict::ForceClosure);
    std::uint64_t sandwiched = 0;
    for (auto s : stats.sandwich) sandwiched += s;
    CHECK(sandwiched == 1);
  }
  // The latitude grasp: mu = 1 force closure (sandwich); mu = 1/2 misses the
  // contact plane, mu = 3/4 is tangent to it: not force closure.
  {
    HullExact3Stats stats;
    CHECK(fc::hull_exact3d(latitude_grasp("1"), &stats) == Verdict::ForceClosure);
    CHECK(stats.one_sided == 0);
    CHECK(fc::hull_exact3d(latitude_grasp("1/2"), &stats) == Verdict::NotForceClosure);
    CHECK(fc::hull_exact3d(latitude_grasp("3/4"), &stats) == Verdict::NotForceClosure);
    CHECK(stats.one_sided == 2);
  }
  // Without the one-sided shortcut: mu = 1/2 is decided by the sandwich
  // (the circumscribed pyramid, friction about 0.546 < 3/4, still misses the
  // plane), the tangent mu = 3/4 never is (inscribed pyramids never reach
  // the plane, circumscribed ones always cross it) and falls to the
  // one-sided argument after all levels.
  HullExact3Options sandwich_first;
  sandwich_first.one_sided_first = false;
  {
    HullExact3Stats stats;
    CHECK(fc::hull_exact3d(latitude_grasp("1/2"), sandwich_first, &stats) == Verdict::NotForceClosure);
    CHECK(stats.sandwich[0] == 1);
    CHECK(fc::hull_exact3d(latitude_grasp("3/4"), sandwich_first, &stats) == Verdict::NotForceClosure);
    CHECK(stats.one_sided == 1);
    CHECK(stats.sandwich[0] == 1);
  }
  // A circular grasp that no one-sided argument decides: every normal along
  // +x (in the contact plane z = 0, n . m = 0), friction 1/2: every force has
  // f_x > 0, so -x is not reachable. The sandwich's circumscribed pyramids
  // (friction about 0.55) keep f_x > 0: not force closure at 8 edges.
  {
    HullExact3Stats stats;
    const Grasp3 g = grasp3(circular(v("1", "0", "0"), v("1", "0", "0"), "1/2"),
                            circular(v("-3/5", "4/5", "0"), v("1", "0", "0"), "1/2"),
                            circular(v("-3/5", "-4/5", "0"), v("1", "0", "0"), "1/2"));
    CHECK_FALSE(fc::one_sided_cone(g, 0));
    CHECK(fc::hull_exact3d(g, &stats) == Verdict::NotForceClosure);
    CHECK(stats.sandwich[0] == 1);
  }
  // Tiny friction: the equator grasp is force closure for every mu > 0.
  // At mu = 2^-40 the 30-bit pyramids fail their exact check and the
  // full-precision ones pass; at mu = 2^-70 the double construction cannot
  // keep the margin (mu * delta is below the rounding of the unit axis), no
  // pyramid verifies, no cone is one-sided: the reference answers Undecided
  // (a known limitation, counted in the stats).
  {
    HullExact3Stats stats;
    CHECK(fc::hull_exact3d(equator_grasp("1/1099511627776"), &stats) == Verdict::ForceClosure);  // 2^-40
    CHECK(stats.unverified_pyramids == 0);
    CHECK(fc::hull_exact3d(equator_grasp("1/1180591620717411303424"), &stats) == Verdict::Undecided);  // 2^-70
    CHECK(stats.undecided == 1);
    CHECK(stats.unverified_pyramids > 0);
  }
  // Mixed forms: the equator grasp with contact 1 polyhedral (its four
  // edges at s = 1/10): force closure as derived.
  {
    Grasp3 g = equator_grasp("1");
    g.contacts[0] = polyhedral(v("1", "0", "0"), equator_edges(1, 0, q("1/10")));
    CHECK(fc::hull_exact3d(g) == Verdict::ForceClosure);
    // ... and that contact frictionless: not force closure (W_perp).
    g.contacts[0] = polyhedral(v("1", "0", "0"), {v("-1", "0", "0")});
    CHECK(fc::hull_exact3d(g) == Verdict::NotForceClosure);
  }
}

// Cost of one reference verdict, printed (thread CPU ms a grasp: the
// machine is shared, wall time is not a measure): polyhedral K = 4 and
// K = 16 (one exact LP), circular generic (sandwich; the one-sided grasps,
// decided without any LP, reported apart).
TEST_CASE("3d hull-exact: time per grasp", "[3d]") {
  const std::uint64_t seed = fc::test::seed(20240613);
  std::cout << "3d hull-exact timing, seed " << seed << "\n";
  auto cpu_ms = [] {
    timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
  };
  struct Kind {
    const char* name;
    bool polyhedral;
    int edges;
    int count;
  };
  for (const Kind& k : {Kind{"polyhedral K=4", true, 4, 200}, Kind{"polyhedral K=16", true, 16, 100},
                        Kind{"circular", false, 0, 100}}) {
    std::mt19937_64 rng(seed);
    std::vector<Grasp3> grasps;
    for (int i = 0; i < k.count; ++i) grasps.push_back(fc::test3::random_grasp3(rng, k.polyhedral, k.edges));
    HullExact3Stats stats;
    int fc_count = 0;
    double total = 0, lp_total = 0;  // lp_total: the grasps not decided by the one-sided argument
    int lp_grasps = 0;
    for (const Grasp3& g : grasps) {
      const std::uint64_t one_sided_before = stats.one_sided;
      const double t0 = cpu_ms();
      fc_count += fc::hull_exact3d(g, &stats) == Verdict::ForceClosure;
      const double t = cpu_ms() - t0;
      total += t;
      if (stats.one_sided == one_sided_before) {
        lp_total += t;
        ++lp_grasps;
      }
    }
    std::cout << "  " << k.name << ": " << total / k.count << " ms/grasp (" << lp_total / std::max(lp_grasps, 1)
              << " ms on the " << lp_grasps << " not one-sided), " << fc_count << "/" << k.count
              << " FC; sandwich by level";
    for (auto s : stats.sandwich) std::cout << " " << s;
    std::cout << ", one-sided " << stats.one_sided << ", collinear " << stats.collinear << ", undecided "
              << stats.undecided << ", unverified pyramids " << stats.unverified_pyramids << "\n";
    CHECK(stats.undecided == 0);  // generic grasps: the sandwich closes
    CHECK(fc_count > 0);
    CHECK(fc_count < k.count);
  }
}
