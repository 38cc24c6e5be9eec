// kernels/zw, Zhu and Wang's Q distance with a regular-tetrahedron ruler
// through GLPK: Q+ and Q- of hand-built wrench sets (derivations beside each
// case), the Fig. 8 flat faces that Q+ separates, the co-punctual flat hull
// that Q- rejects, the differential run against hull-exact (no disagreement
// allowed anywhere, as the paper reports), the tolerance, and thread safety.
#include <catch2/catch.hpp>

#include <glpk.h>
#include <gmpxx.h>

#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <thread>
#include <vector>

#include "corpus/circle_sampler.hpp"
#include "corpus/grasp.hpp"
#include "corpus/grasp_families.hpp"
#include "kernels/cone_grasp.hpp"
#include "kernels/hull_exact.hpp"
#include "kernels/wrenches.hpp"
#include "kernels/zw/zw.hpp"
#include "family_grasps.hpp"
#include "hand_built_grasps.hpp"
#include "shifted_tetrahedron.hpp"
#include "test_support.hpp"

using fc::Grasp;
using fc::GraspFamily;
using fc::test::grasp;
using fc::test::normal;
using fc::test::shifted_tetrahedron;
using fc::zw_q_distance;
using fc::ZwOptions;
using fc::ZwResult;
using WD = fc::Wrench<double>;

// The ruler itself translated by c: T + c (shifted_tetrahedron), T the
// regular tetrahedron with vertices (1,1,1), (1,-1,-1), (-1,1,-1), (-1,-1,1),
// T = { x : s.x >= -1 for each vertex s }. Against the same T as ruler
// (s.q_j = 3 if s = q_j, else -1):
//   Q- = max { r : r*q_j - c in T for all j } = 1 - max_s s.c (when >= 0);
//   Q+ for c = (a, 0, 0), a > 1: x in rT and x - c in T give, adding the
//        facet inequalities of s = (-1,1,-1), (-1,-1,1) for rT and of
//        s = (1,1,1), (1,-1,-1) for T + c, x1 <= r and x1 >= a - 1; the
//        point x = (a - 1, 0, 0) attains it: Q+ = a - 1.
TEST_CASE("zw: Q+ and Q- of the translated ruler", "[zw]") {
  struct Case {
    double cx, cy, cz;
    bool equilibrium, fc;
    double q_plus, q_minus;  // derived above the test case
  };
  const Case cases[] = {
      {0.0, 0.0, 0.0, true, true, 0.0, 1.0},     // A = Q
      {0.5, 0.0, 0.0, true, true, 0.0, 0.5},     // max s.c = 1/2
      {0.0, -0.25, 0.5, true, true, 0.0, 0.25},  // max s.c = 3/4 at s = (-1,-1,1)
      {1.0, 0.0, 0.0, true, false, 0.0, 0.0},    // origin on an edge of A: equilibrium, not FC
      {1.5, 0.0, 0.0, false, false, 0.5, 0.0},   // origin outside: Q+ = a - 1
      {3.0, 0.0, 0.0, false, false, 2.0, 0.0},
  };
  for (const Case& c : cases) {
    INFO("shift (" << c.cx << ", " << c.cy << ", " << c.cz << ")");
    const auto w = shifted_tetrahedron(c.cx, c.cy, c.cz);
    // The derivation is in the given coordinates: no scaling. (The default
    // scaling halves or quarters the forces for c = (1|1.5|3, 0, 0), which
    // changes the values of Q+ and Q-, not their signs: checked below.)
    ZwOptions unscaled;
    unscaled.scaling = ZwOptions::Scaling::None;
    const ZwResult r = zw_q_distance(w.data(), w.size(), unscaled);
    CHECK_FALSE(r.library_error);
    CHECK(r.scale == Approx(1.0 + std::max({std::fabs(c.cx), std::fabs(c.cy), std::fabs(c.cz)})));
    CHECK(r.equilibrium == c.equilibrium);
    CHECK(r.force_closure == c.fc);
    CHECK(r.q_plus == Approx(c.q_plus).margin(1e-12));
    CHECK(r.q_minus_run == c.equilibrium);  // Q+ > 0 ends the test before Q-
    CHECK(r.q_minus == Approx(c.q_minus).margin(1e-12));

    const ZwResult d = zw_q_distance(w.data(), w.size());
    CHECK(d.equilibrium == c.equilibrium);
    CHECK(d.force_closure == c.fc);

    // Q- alone (no Q+ LP) reaches the same verdict: infeasible when outside.
    ZwOptions only_minus;
    only_minus.run_q_plus = false;
    const ZwResult m = zw_q_distance(w.data(), w.size(), only_minus);
    CHECK(m.q_minus_run);
    CHECK(m.equilibrium == c.equilibrium);
    CHECK(m.force_closure == c.fc);
    if (!c.equilibrium) CHECK(m.glpk_status == GLP_NOFEAS);
  }
}

TEST_CASE("zw: scaling the wrenches scales Q+ and Q-, not the verdict", "[zw]") {
  // With the default ZwOptions::Scaling::ForceTorque the LPs see
  // bit-identical numbers for every power-of-two scale: Q+ and Q- (reported
  // in the scaled coordinates) and the verdict do not change at all.
  const auto in0 = shifted_tetrahedron(0.5, 0.0, 0.0), out0 = shifted_tetrahedron(1.5, 0.0, 0.0);
  const ZwResult a0 = zw_q_distance(in0.data(), in0.size()), b0 = zw_q_distance(out0.data(), out0.size());
  CHECK(a0.force_closure);
  CHECK_FALSE(b0.equilibrium);
  for (int e : {-300, -60, -40, -20, -3, 7, 25, 30, 60, 300}) {
    INFO("scale 2^" << e);
    auto in = in0, out = out0;
    for (WD& w : in) w = {std::ldexp(w.fx, e), std::ldexp(w.fy, e), std::ldexp(w.tau, e)};
    for (WD& w : out) w = {std::ldexp(w.fx, e), std::ldexp(w.fy, e), std::ldexp(w.tau, e)};
    const ZwResult a = zw_q_distance(in.data(), in.size()), b = zw_q_distance(out.data(), out.size());
    CHECK(a.force_closure);
    CHECK(a.q_minus == a0.q_minus);
    CHECK_FALSE(b.force_closure);
    CHECK_FALSE(b.equilibrium);
    CHECK(b.q_plus == b0.q_plus);
  }
  // Why the option exists: the ruler has a fixed size and GLPK's tolerances
  // are absolute; far from the ruler's size the raw LPs fail.
  ZwOptions raw;
  raw.scaling = ZwOptions::Scaling::None;
  auto big = in0;
  for (WD& w : big) w = {std::ldexp(w.fx, 30), std::ldexp(w.fy, 30), std::ldexp(w.tau, 30)};
  CHECK_FALSE(zw_q_distance(big.data(), big.size(), raw).force_closure);  // wrong, as documented
  CHECK(zw_q_distance(big.data(), big.size()).force_closure);
}

TEST_CASE("zw: hand-built grasps with obvious verdicts", "[zw]") {
  // As in tests/test_liu.cpp (derivations in tests/hand_built_grasps.hpp):
  // two force-closure grasps, and one whose cone edges all have fy > 0 (not
  // force closure).
  const Grasp circle = fc::test::circle_120("1");
  const Grasp antipodal = fc::test::antipodal_plus_third();
  const Grasp all_up = fc::test::all_forces_up();
  CHECK(fc::zw_force_closure(fc::to_cone_grasp<double>(circle)));
  CHECK(fc::zw_force_closure(fc::to_cone_grasp<double>(antipodal)));
  const ZwResult r = zw_q_distance(fc::to_cone_grasp<double>(all_up));
  CHECK_FALSE(r.force_closure);
  CHECK_FALSE(r.equilibrium);  // the origin is outside A: Q+ decides
  CHECK(r.q_plus > 0.0);
}

TEST_CASE("zw: Q+ separates the Fig. 8 flat faces", "[zw][fig8]") {
  // Contacts on y = 0 with normals (0, 1): every wrench is (-+mu, 1, x_i), so
  // A is the rectangle [-mu, mu] x [min x, max x] in the plane fy = 1. The
  // ruler rQ reaches fy = 1 only for r >= 1 (its vertices have fy = +-r),
  // and at r = 1 its edge from (1,1,1) to (-1,1,-1) contains (0, 1, 0),
  // which is in A when some contact has x = 0. So Q+ = 1 exactly: the origin
  // is outside A, and Q+ says so at once ("the problematic case of objects
  // (h) and (i) is easily detected", paper Sec. 4.2).
  const char* m = "1120/6351";
  const Grasp flat = fc::test::fig8_flat_face(m);
  REQUIRE_FALSE(fc::hull_exact_force_closure(flat));
  const ZwResult r = zw_q_distance(fc::to_cone_grasp<double>(flat));
  CHECK_FALSE(r.library_error);
  CHECK(r.q_plus == Approx(1.0).epsilon(1e-12));
  CHECK_FALSE(r.equilibrium);
  CHECK_FALSE(r.q_minus_run);
  CHECK_FALSE(r.force_closure);

  // Other spacings, mu and directions: Q+ > 0 on each (the plane misses the origin).
  const Grasp others[] = {
      grasp(normal("-50", "0", "0", "1", m), normal("10", "0", "0", "1", m), normal("90", "0", "0", "1", m)),
      grasp(normal("2", "0", "0", "1", "1"), normal("5", "0", "0", "1", "1"), normal("11", "0", "0", "1", "1")),
      grasp(normal("100", "0", "-1", "0", m), normal("100", "30", "-1", "0", m), normal("100", "-45", "-1", "0", m)),
      grasp(normal("1", "2", "-4", "3", m), normal("4", "6", "-4", "3", m), normal("10", "14", "-4", "3", m)),
  };
  for (const Grasp& g : others) {
    REQUIRE_FALSE(fc::hull_exact_force_closure(g));
    const ZwResult o = zw_q_distance(fc::to_cone_grasp<double>(g));
    CHECK(o.q_plus > 0.5);
    CHECK_FALSE(o.force_closure);
  }
}

TEST_CASE("zw: a flat hull through the origin is equilibrium, not force closure", "[zw]") {
  // All three contacts at the origin with normals (1,0), (-1,0), (0,1): zero
  // torques, the forces positively span the plane tau = 0, so the origin is
  // in the relative interior of a flat A. Q+ = 0 (equilibrium) and Q- = 0
  // (no tetrahedron of positive size fits in a plane): not force closure.
  // Liu's ray shooting calls this grasp force closure (tests/test_liu.cpp).
  const Grasp g = fc::test::copunctual_at_origin();
  REQUIRE_FALSE(fc::hull_exact_force_closure(g));
  const ZwResult r = zw_q_distance(fc::to_cone_grasp<double>(g));
  CHECK_FALSE(r.library_error);
  CHECK(r.equilibrium);
  CHECK(r.q_minus_run);
  CHECK(std::fabs(r.q_minus) <= 1e-12 * r.scale);
  CHECK_FALSE(r.force_closure);
}

namespace {

struct Tally {
  int grasps = 0, force_closure = 0, disagreements = 0, library_errors = 0;
  int q_minus_runs = 0, decided_by_q_plus = 0;
  int disagreements_without_q_plus = 0, disagreements_tolerance_0 = 0;
  int co_punctual = 0;
};

Tally differential(const std::vector<Grasp>& grasps) {
  ZwOptions no_q_plus, tolerance_0;
  no_q_plus.run_q_plus = false;
  tolerance_0.tolerance = 0.0;
  Tally t;
  for (const Grasp& g : grasps) {
    const bool exact = fc::hull_exact_force_closure(g);
    ++t.grasps;
    t.force_closure += exact;
    t.co_punctual += fc::test::co_punctual(g);
    const fc::ConeGrasp<double> d = fc::to_cone_grasp<double>(g);
    const ZwResult r = zw_q_distance(d);
    t.disagreements += r.force_closure != exact;
    t.library_errors += r.library_error;
    t.q_minus_runs += r.q_minus_run;
    t.decided_by_q_plus += !r.q_minus_run;
    t.disagreements_without_q_plus += zw_q_distance(d, no_q_plus).force_closure != exact;
    t.disagreements_tolerance_0 += zw_q_distance(d, tolerance_0).force_closure != exact;
  }
  return t;
}

}  // namespace

TEST_CASE("zw agrees with hull-exact on 20,000 circle grasps", "[zw][differential]") {
  const auto seed = fc::test::seed(1);
  INFO("circle grasps, radius 100, mu 1120/6351, seed " << seed << " (override with FC_TEST_SEED)");
  const Tally t = differential(fc::circle_grasps(20000, seed, 100, fc::test::q("1120/6351")));
  CHECK(t.force_closure > 2000);
  CHECK(t.force_closure < 18000);
  CHECK(t.disagreements == 0);  // allowed: none (paper Table II; margins >= 1e-7 here)
  CHECK(t.library_errors == 0);
  CHECK(t.disagreements_without_q_plus == 0);
  CHECK(t.decided_by_q_plus > 0);  // both branches of the method are exercised
  CHECK(t.q_minus_runs >= t.force_closure);
}

TEST_CASE("zw agrees with hull-exact on each grasp family", "[zw][differential]") {
  // Allowed disagreements: none, in every family, degenerate ones included
  // (flat faces, zero torques, co-punctual contacts, boundary grasps): in
  // exact arithmetic the Q distance has no blind spot, and the tolerance
  // (1e-12 relative) absorbs GLPK's rounding on the exact boundary grasps.
  // Without the tolerance those boundary grasps get coin-flip verdicts:
  // asserted below for the families that contain them.
  struct Run {
    GraspFamily family;
    const char* name;
    std::uint64_t seed;
    bool boundary_family;  // contains grasps exactly on the boundary
  };
  const Run runs[] = {{GraspFamily::Generic, "generic", 11, false},
                      {GraspFamily::SharedLine, "shared-line", 12, false},
                      {GraspFamily::ZeroTorque, "zero-torque", 13, true},
                      {GraspFamily::Repeated, "repeated", 14, true},
                      {GraspFamily::Concurrent, "concurrent", 15, true}};
  for (const Run& run : runs) {
    const auto seed = fc::test::seed(run.seed);
    INFO("family " << run.name << ", 10,000 grasps, seed " << seed << " (override with FC_TEST_SEED)");
    const Tally t = differential(fc::test::family_grasps(run.family, 10000, seed));
    INFO(t.disagreements_tolerance_0 << " disagreements with tolerance 0; " << t.co_punctual << " co-punctual");
    CHECK(t.force_closure > 100);
    CHECK(t.force_closure < 9900);
    CHECK(t.disagreements == 0);
    CHECK(t.library_errors == 0);
    CHECK(t.disagreements_without_q_plus == 0);
    if (run.boundary_family) CHECK(t.disagreements_tolerance_0 > 0);
    if (run.family == GraspFamily::Repeated) CHECK(t.co_punctual > 1000);  // Liu's blind spot is in here
  }
}

TEST_CASE("zw: thread safety, workspaces, shapes and bad input", "[zw]") {
  const auto seed = fc::test::seed(21);
  INFO("circle grasps, seed " << seed);
  std::vector<fc::ConeGrasp<double>> grasps;
  for (const Grasp& g : fc::circle_grasps(2000, seed, 100, fc::test::q("1120/6351")))
    grasps.push_back(fc::to_cone_grasp<double>(g));
  std::vector<ZwResult> reference;
  for (const auto& g : grasps) reference.push_back(zw_q_distance(g));
  auto same = [](const ZwResult& a, const ZwResult& b) {
    return a.force_closure == b.force_closure && a.q_plus == b.q_plus && a.q_minus == b.q_minus;
  };

  SECTION("two threads, each with its own thread-local GLPK problems") {
    std::vector<ZwResult> a(grasps.size()), b(grasps.size());
    auto work = [&](std::vector<ZwResult>& out, bool reverse) {
      for (std::size_t k = 0; k < grasps.size(); ++k) {
        const std::size_t i = reverse ? grasps.size() - 1 - k : k;
        out[i] = zw_q_distance(grasps[i]);
      }
    };
    std::thread t1(work, std::ref(a), false);
    std::thread t2(work, std::ref(b), true);
    t1.join();
    t2.join();
    int agree = 0;
    for (std::size_t i = 0; i < grasps.size(); ++i) agree += same(a[i], reference[i]) && same(b[i], reference[i]);
    CHECK(agree == static_cast<int>(grasps.size()));
  }

  SECTION("an explicit workspace gives the same results") {
    fc::ZwWorkspace ws;
    int agree = 0;
    for (std::size_t i = 0; i < grasps.size(); ++i) {
      const auto w = fc::primitive_wrenches(grasps[i]);
      agree += same(zw_q_distance(w.data(), w.size(), ZwOptions{}, ws), reference[i]);
    }
    CHECK(agree == static_cast<int>(grasps.size()));
  }

  SECTION("warm starts and the presolver do not change verdicts") {
    ZwOptions warm, pre;
    warm.warm_start = true;
    pre.presolve = true;
    int agree = 0;
    for (std::size_t i = 0; i < grasps.size(); ++i) {
      const bool v = reference[i].force_closure;
      agree += zw_q_distance(grasps[i], warm).force_closure == v && zw_q_distance(grasps[i], pre).force_closure == v;
    }
    CHECK(agree == static_cast<int>(grasps.size()));
  }

  SECTION("the number of wrenches may change between calls") {
    const auto t4 = shifted_tetrahedron(0.5, 0.0, 0.0);
    const auto w6 = fc::primitive_wrenches(grasps[0]);
    std::vector<WD> w8(t4.begin(), t4.end());
    w8.insert(w8.end(), t4.begin(), t4.end());
    for (int round = 0; round < 3; ++round) {
      CHECK(zw_q_distance(t4.data(), t4.size()).q_minus == Approx(0.5).epsilon(1e-12));
      CHECK(same(zw_q_distance(w6.data(), w6.size()), reference[0]));
      CHECK(zw_q_distance(w8.data(), w8.size()).q_minus == Approx(0.5).epsilon(1e-12));
    }
  }

  SECTION("non-finite wrenches are a library error, not force closure") {
    auto w = shifted_tetrahedron(0.5, 0.0, 0.0);
    w[1].fx = -std::numeric_limits<double>::infinity();
    ZwResult r = zw_q_distance(w.data(), w.size());
    CHECK(r.library_error);
    CHECK_FALSE(r.force_closure);
    w[1].fx = std::numeric_limits<double>::quiet_NaN();
    r = zw_q_distance(w.data(), w.size());
    CHECK(r.library_error);
    CHECK_FALSE(r.force_closure);
    CHECK(zw_q_distance(w.data(), 0).library_error);
  }
}
