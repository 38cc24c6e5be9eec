// kernels/liu, Liu's ray-shooting test through GLPK: exit parameters of
// hand-built wrench sets (derivations beside each case), the paper's Fig. 8
// flat faces (what GLPK does with the degenerate LP, and the reading of it
// that reproduces the paper's errors), where the centroid of a flat hull
// lies, the co-punctual blind spot, the differential run against hull-exact
// with the allowed disagreements stated, and thread safety.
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
#include "kernels/liu/liu.hpp"
#include "kernels/wrenches.hpp"
#include "family_grasps.hpp"
#include "hand_built_grasps.hpp"
#include "shifted_tetrahedron.hpp"
#include "test_support.hpp"

using fc::Grasp;
using fc::GraspFamily;
using fc::liu_ray_shoot;
using fc::LiuForm;
using fc::LiuOptions;
using fc::LiuResult;
using fc::test::grasp;
using fc::test::normal;
using fc::test::q;
using fc::test::shifted_tetrahedron;
using WD = fc::Wrench<double>;
using WQ = fc::Wrench<mpq_class>;

namespace {

LiuOptions with_form(LiuForm form) {
  LiuOptions o;
  o.form = form;
  return o;
}

const LiuForm kForms[] = {LiuForm::Dual, LiuForm::Primal};
const char* form_name(LiuForm f) { return f == LiuForm::Dual ? "dual" : "primal"; }

// shifted_tetrahedron's wrenches exactly, for the reference.
bool tetrahedron_exact_fc(const mpq_class& cx, const mpq_class& cy, const mpq_class& cz) {
  std::vector<WQ> w;
  const int v[4][3] = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  for (const auto& s : v) w.push_back({s[0] + cx, s[1] + cy, s[2] + cz});
  return fc::hull_exact_force_closure(w);
}

// Exact wrenches of an exact grasp, torques about (0, 0).
std::array<WQ, 6> exact_wrenches(const Grasp& g) { return fc::primitive_wrenches(fc::to_cone_grasp<mpq_class>(g)); }

// Do the six force vectors (fx, fy) positively span the plane? Exactly, via
// the reference: lifted to (fx, fy, 0) together with (0, 0, +-1), the origin
// is strictly inside the double pyramid iff it is strictly inside the planar
// hull of the forces.
bool forces_span_plane(const Grasp& g) {
  std::vector<WQ> w;
  for (const WQ& x : exact_wrenches(g)) w.push_back({x.fx, x.fy, mpq_class(0)});
  w.push_back({mpq_class(0), mpq_class(0), mpq_class(1)});
  w.push_back({mpq_class(0), mpq_class(0), mpq_class(-1)});
  return fc::hull_exact_force_closure(w);
}

// Paper Fig. 8: contacts on one flat face with equal normals. Every wrench
// satisfies n.f = |n|^2 (f = n +- mu*rot90(n)), so the hull lies in a plane
// that misses the origin: not force closure.
struct FlatFace {
  const char* name;
  Grasp g;
};

std::vector<FlatFace> fig8_flat_faces() {
  const char* m = "1120/6351";
  return {
      {"y=0, x=0,1,3", fc::test::fig8_flat_face(m)},
      {"y=0, x=-50,10,90",
       grasp(normal("-50", "0", "0", "1", m), normal("10", "0", "0", "1", m), normal("90", "0", "0", "1", m))},
      {"y=0, x=-1,0,1",
       grasp(normal("-1", "0", "0", "1", m), normal("0", "0", "0", "1", m), normal("1", "0", "0", "1", m))},
      {"y=0, x=0,1,3, mu=3/4", fc::test::fig8_flat_face("3/4")},
      {"y=0, x=0,1,3, mu=1/20", fc::test::fig8_flat_face("1/20")},
      {"y=0, x=2,5,11, mu=1",
       grasp(normal("2", "0", "0", "1", "1"), normal("5", "0", "0", "1", "1"), normal("11", "0", "0", "1", "1"))},
      {"y=-100, x=-60,-10,80",
       grasp(normal("-60", "-100", "0", "1", m), normal("-10", "-100", "0", "1", m),
             normal("80", "-100", "0", "1", m))},
      {"y=7, normal down",
       grasp(normal("1/3", "7", "0", "-1", m), normal("2/3", "7", "0", "-1", m), normal("5", "7", "0", "-1", m))},
      {"x=100, normal (-1,0)",
       grasp(normal("100", "0", "-1", "0", m), normal("100", "30", "-1", "0", m), normal("100", "-45", "-1", "0", m))},
      {"slanted, direction (3,4)",
       grasp(normal("1", "2", "-4", "3", m), normal("4", "6", "-4", "3", m), normal("10", "14", "-4", "3", m))},
      {"slanted, direction (1,1)",
       grasp(normal("0", "0", "-1", "1", m), normal("1", "1", "-1", "1", m), normal("5", "5", "-1", "1", m))},
  };
}

}  // namespace

// The exit parameter on the tetrahedron T + c (shifted_tetrahedron): the ray
// from its centroid c to the origin is c - t*c; it stays in T + c while
// t * s.c <= 1 for every vertex s, so t* = 1 / max_s s.c (infinite when
// c = 0, the centroid being the origin itself).
TEST_CASE("liu: exit parameter of a translated tetrahedron", "[liu]") {
  struct Case {
    double cx, cy, cz;
    const char *ex, *ey, *ez;  // the same shift, exactly
    double t;                  // 1 / max_s s.c (derived above)
    bool fc;
  };
  const double inf = std::numeric_limits<double>::infinity();
  const Case cases[] = {
      {0.0, 0.0, 0.0, "0", "0", "0", inf, true},               // centroid = origin: the ray never leaves
      {0.5, 0.0, 0.0, "1/2", "0", "0", 2.0, true},             // max s.c = 1/2
      {0.0, -0.25, 0.5, "0", "-1/4", "1/2", 4.0 / 3.0, true},  // max at s = (-1,-1,1): 3/4
      {1.0, 0.0, 0.0, "1", "0", "0", 1.0, false},              // origin on an edge of T + c: boundary
      {1.5, 0.0, 0.0, "3/2", "0", "0", 2.0 / 3.0, false},      // origin outside
  };
  for (const Case& c : cases) {
    INFO("shift (" << c.cx << ", " << c.cy << ", " << c.cz << ")");
    REQUIRE(tetrahedron_exact_fc(q(c.ex), q(c.ey), q(c.ez)) == c.fc);  // the construction, checked
    const auto w = shifted_tetrahedron(c.cx, c.cy, c.cz);
    for (LiuForm form : kForms) {
      INFO("form " << form_name(form));
      const LiuResult r = liu_ray_shoot(w.data(), w.size(), with_form(form));
      CHECK_FALSE(r.library_error);
      CHECK(r.force_closure == c.fc);
      if (std::isinf(c.t)) {
        CHECK(std::isinf(r.t));
      } else {
        CHECK(r.t == Approx(c.t).epsilon(1e-12));
      }
    }
  }
}

TEST_CASE("liu: the margin decides t* = 1, the strict test leaves it to rounding", "[liu]") {
  // Origin on an edge of T + (1, 0, 0): t* = 1 exactly, every number involved
  // is a small integer, so GLPK computes it exactly too.
  const auto w = shifted_tetrahedron(1.0, 0.0, 0.0);
  for (LiuForm form : kForms) {
    INFO("form " << form_name(form));
    LiuOptions strict = with_form(form);
    strict.margin = 0.0;
    const LiuResult r = liu_ray_shoot(w.data(), w.size(), strict);
    CHECK(fc::sign(r.t - 1.0) == 0);
    CHECK_FALSE(r.force_closure);  // t* > 1 is strict
  }
  // A force-closure hull whose exit parameter is within the margin: the
  // margin calls it not force closure (the documented price).
  // Shift a = 1 - 2^-36: t* = 1/a = 1 + 2^-36 + ... = 1 + 1.46e-11, inside the
  // default margin 1e-9. Every coordinate and the centroid are exact doubles.
  const double a = 1.0 - std::ldexp(1.0, -36);
  const auto near = shifted_tetrahedron(a, 0.0, 0.0);
  LiuOptions o;
  const LiuResult r = liu_ray_shoot(near.data(), near.size(), o);
  CHECK(r.t > 1.0);
  CHECK(r.t - 1.0 < o.margin);
  CHECK_FALSE(r.force_closure);
  o.margin = 0.0;
  CHECK(liu_ray_shoot(near.data(), near.size(), o).force_closure);
}

TEST_CASE("liu: power-of-two scaling of the wrenches changes nothing", "[liu]") {
  // t* is scale-invariant; with the default LiuOptions::Scaling::ForceTorque
  // the LP sees bit-identical numbers for every power-of-two scale, so t*
  // must be bit-identical too.
  for (LiuForm form : kForms) {
    INFO("form " << form_name(form));
    for (double shift : {0.5, 1.5}) {
      const auto base = shifted_tetrahedron(shift, 0.0, 0.0);
      const LiuResult r0 = liu_ray_shoot(base.data(), base.size(), with_form(form));
      for (int e : {-300, -60, -40, -20, -1, 1, 20, 30, 60, 300}) {
        INFO("shift " << shift << ", scale 2^" << e);
        auto w = base;
        for (WD& x : w) x = {std::ldexp(x.fx, e), std::ldexp(x.fy, e), std::ldexp(x.tau, e)};
        const LiuResult r = liu_ray_shoot(w.data(), w.size(), with_form(form));
        CHECK(r.t == r0.t);
        CHECK(r.force_closure == r0.force_closure);
      }
    }
  }
  // Why the option exists: GLPK's tolerances are absolute, and without the
  // scaling the dual LP of a tiny hull looks degenerate (t* = inf, "force
  // closure") although the origin is outside (t* = 2/3).
  LiuOptions raw;
  raw.scaling = LiuOptions::Scaling::None;
  auto tiny = shifted_tetrahedron(1.5, 0.0, 0.0);
  for (WD& x : tiny) x = {std::ldexp(x.fx, -60), std::ldexp(x.fy, -60), std::ldexp(x.tau, -60)};
  CHECK(liu_ray_shoot(tiny.data(), tiny.size(), raw).force_closure);  // wrong, as documented
  CHECK_FALSE(liu_ray_shoot(tiny.data(), tiny.size()).force_closure);
  // Grasp level: scaling the contact points and normals by 2^k is a change of
  // length unit (and of force unit): forces scale by 2^k, torques by 4^k,
  // exactly in double. With one power of two for forces and one for torques
  // the LP is unchanged, so t* is bit-identical; a single power of two
  // (Scaling::Uniform) squeezes the forces below GLPK's tolerances once the
  // torque/force ratio reaches about 1e8 (k = 20 on this radius-100 corpus).
  const auto seed = fc::test::seed(31);
  INFO("circle grasps, seed " << seed);
  LiuOptions uniform;
  uniform.scaling = LiuOptions::Scaling::Uniform;
  int identical = 0, total = 0, uniform_wrong = 0;
  for (const Grasp& g : fc::circle_grasps(500, seed, 100, q("1120/6351"))) {
    const double t = liu_ray_shoot(fc::to_cone_grasp<double>(g)).t;
    const bool exact = fc::hull_exact_force_closure(g);
    for (int k : {-40, -7, 9, 20, 40}) {
      Grasp s = g;
      for (fc::Contact& c : s.contacts) {
        mpq_class f = 1;
        if (k > 0)
          mpq_mul_2exp(f.get_mpq_t(), f.get_mpq_t(), k);
        else
          mpq_div_2exp(f.get_mpq_t(), f.get_mpq_t(), -k);
        c.x *= f;
        c.y *= f;
        c.nx *= f;
        c.ny *= f;
      }
      const fc::ConeGrasp<double> d = fc::to_cone_grasp<double>(s);
      identical += liu_ray_shoot(d).t == t;
      ++total;
      if (k == 20) uniform_wrong += liu_ray_shoot(d, uniform).force_closure != exact;
    }
  }
  CHECK(identical == total);
  CHECK(uniform_wrong > 100);  // about 58% (every non-force-closure grasp)
}

TEST_CASE("liu: hand-built grasps with obvious verdicts", "[liu]") {
  // Derivations in tests/hand_built_grasps.hpp: circle_120 at mu = 1 and the
  // antipodal pair plus a third finger are force closure with a wide margin;
  // every cone edge of all_forces_up has fy > 0, not force closure.
  const Grasp circle = fc::test::circle_120("1");
  const Grasp antipodal = fc::test::antipodal_plus_third();
  const Grasp all_up = fc::test::all_forces_up();
  for (LiuForm form : kForms) {
    INFO("form " << form_name(form));
    CHECK(liu_ray_shoot(fc::to_cone_grasp<double>(circle), with_form(form)).force_closure);
    CHECK(liu_ray_shoot(fc::to_cone_grasp<double>(antipodal), with_form(form)).force_closure);
    CHECK_FALSE(liu_ray_shoot(fc::to_cone_grasp<double>(all_up), with_form(form)).force_closure);
  }
  CHECK(fc::liu_force_closure(fc::to_cone_grasp<double>(circle)));
  CHECK_FALSE(fc::liu_force_closure(fc::to_cone_grasp<double>(all_up)));
}

TEST_CASE("liu: Fig. 8 flat faces are judged correctly by GLPK, and misjudged by reading an unbounded LP",
          "[liu][fig8]") {
  // Why GLPK no longer errs here (the paper's Sec. 4.2 says a floating-point
  // LP "could overlook" the indeterminate case): equal normals and mu give
  // bit-identical cone edges at every contact in double, so the six double
  // wrenches lie on two lines parallel to the torque axis and are EXACTLY
  // coplanar, whatever the rounding. The dual LP is then exactly unbounded
  // (x can run along the plane's normal), GLPK's primal simplex reports
  // GLP_UNBND, and an unbounded dual means the ray leaves the hull at P:
  // t* = 0, not force closure. The primal LP returns t* = 0 (the points
  // (1 - t)P leave the plane for any t != 0). What misjudges is an
  // implementation that ignores the status and reads glp_get_obj_val of the
  // unbounded basis as z* (LiuOptions::unbounded_as_optimal): t* = 1/z* is
  // then an arbitrary number, often > 1. That matches the paper's errors
  // appearing only on the hexagon and rectangle (faces parallel to the axes,
  // whose normals are exact in double).
  int naive_wrong = 0;
  for (const FlatFace& f : fig8_flat_faces()) {
    INFO(f.name);
    REQUIRE_FALSE(fc::hull_exact_force_closure(f.g));
    const fc::ConeGrasp<double> g = fc::to_cone_grasp<double>(f.g);
    // The double wrenches have exactly two distinct forces: exactly coplanar.
    const auto w = fc::primitive_wrenches(g);
    for (int i = 2; i < 6; ++i) {
      CHECK(fc::sign(w[i].fx - w[i % 2].fx) == 0);
      CHECK(fc::sign(w[i].fy - w[i % 2].fy) == 0);
    }

    const LiuResult dual = liu_ray_shoot(g, with_form(LiuForm::Dual));
    CHECK_FALSE(dual.library_error);
    CHECK(dual.glpk_status == GLP_UNBND);
    CHECK(dual.unbounded);
    CHECK(dual.t == 0.0);
    CHECK_FALSE(dual.force_closure);
    CHECK_FALSE(fc::liu_force_closure(g));

    const LiuResult primal = liu_ray_shoot(g, with_form(LiuForm::Primal));
    CHECK(primal.glpk_status == GLP_OPT);
    CHECK(std::fabs(primal.t) < 1e-12);
    CHECK_FALSE(primal.force_closure);

    LiuOptions naive;
    naive.unbounded_as_optimal = true;
    const LiuResult n = liu_ray_shoot(g, naive);
    INFO("naive t* = " << n.t);
    CHECK(n.glpk_status == GLP_UNBND);
    if (n.force_closure) ++naive_wrong;
  }
  // The naive reading calls flat faces force closure (with Debian's GLPK 5.0:
  // all but the two slanted faces, each with z* = 0, t* = inf).
  CHECK(naive_wrong >= 1);
}

TEST_CASE("liu: the centroid of a flat hull is only in its relative interior", "[liu][fig8]") {
  // Liu needs P strictly inside the hull. For the Fig. 8 face the hull has no
  // interior: the exact centroid P is in the relative interior of the flat
  // hull (the double pyramid over it with apexes P +- e_y contains P
  // strictly) but not in its interior (the hull of w_i - P does not contain
  // the origin strictly). The ray from P towards O has a component along the
  // plane's normal, so it leaves the hull at once: t* = 0. Compare a
  // full-dimensional grasp, whose centroid is an interior point.
  const Grasp flat = fig8_flat_faces()[0].g;  // y = 0, normals (0, 1): plane fy = 1
  const Grasp full = fc::test::antipodal_plus_third();
  auto centred = [](const Grasp& g) {
    const auto w = exact_wrenches(g);
    WQ p{mpq_class(0), mpq_class(0), mpq_class(0)};
    for (const WQ& x : w) {
      p.fx += x.fx;
      p.fy += x.fy;
      p.tau += x.tau;
    }
    p.fx /= 6;
    p.fy /= 6;
    p.tau /= 6;
    std::vector<WQ> out;
    for (const WQ& x : w) out.push_back({x.fx - p.fx, x.fy - p.fy, x.tau - p.tau});
    return std::make_pair(out, p);
  };
  const auto [flat_w, flat_p] = centred(flat);
  CHECK(flat_p.fy == 1);                              // P lies in the hull's plane fy = 1
  CHECK_FALSE(fc::hull_exact_force_closure(flat_w));  // P is not an interior point
  std::vector<WQ> bipyramid = flat_w;
  bipyramid.push_back({mpq_class(0), mpq_class(1), mpq_class(0)});
  bipyramid.push_back({mpq_class(0), mpq_class(-1), mpq_class(0)});
  CHECK(fc::hull_exact_force_closure(bipyramid));  // ... but in the relative interior

  const auto full_w = centred(full).first;
  CHECK(fc::hull_exact_force_closure(full_w));  // a full hull: P is interior

  // What Liu's method then does: the ray leaves at P.
  const LiuResult r = liu_ray_shoot(fc::to_cone_grasp<double>(flat), with_form(LiuForm::Primal));
  CHECK(std::fabs(r.t) < 1e-12);
}

TEST_CASE("liu: co-punctual contacts are misjudged (the method's blind spot)", "[liu]") {
  // All three contacts at one point: every wrench has zero torque about it,
  // so the six wrenches span only a plane THROUGH the origin (rank 2). With
  // normals (1,0), (-1,0), (0,1) the forces positively span that plane: the
  // origin is in the relative interior of a flat hull. Not force closure
  // (a hull of lower dimension), but Liu's ray stays in the plane and exits
  // beyond the origin: Liu reports force closure in exact arithmetic too.
  // Liu's original makes no rank check; Zheng and Qian's enhanced version
  // (paper ref. [37]) adds one.
  const Grasp at_origin = fc::test::copunctual_at_origin();
  REQUIRE_FALSE(fc::hull_exact_force_closure(at_origin));
  REQUIRE(forces_span_plane(at_origin));
  for (LiuForm form : kForms) {
    INFO("form " << form_name(form));
    const LiuResult r = liu_ray_shoot(fc::to_cone_grasp<double>(at_origin), with_form(form));
    CHECK(r.t > 1.0);
    CHECK(r.force_closure);  // the wrong verdict, as the method states it
  }
  // Forces that do not span the plane (all normals with ny > 0): both agree.
  const char* m = "1120/6351";
  const Grasp one_side =
      grasp(normal("0", "0", "1", "1", m), normal("0", "0", "-1", "1", m), normal("0", "0", "0", "1", m));
  REQUIRE_FALSE(forces_span_plane(one_side));
  CHECK_FALSE(fc::liu_force_closure(fc::to_cone_grasp<double>(one_side)));
}

namespace {

struct Tally {
  int grasps = 0, force_closure = 0;
  int disagreements[2] = {0, 0};  // per form
  int blind_spot[2] = {0, 0};     // of which co-punctual with spanning forces, Liu FC, exact not
  int library_errors[2] = {0, 0};
};

// Runs both forms on each grasp and classifies the disagreements.
Tally differential(const std::vector<Grasp>& grasps) {
  Tally t;
  for (std::size_t i = 0; i < grasps.size(); ++i) {
    const Grasp& g = grasps[i];
    const bool exact = fc::hull_exact_force_closure(g);
    ++t.grasps;
    t.force_closure += exact;
    const fc::ConeGrasp<double> d = fc::to_cone_grasp<double>(g);
    for (int f = 0; f < 2; ++f) {
      const LiuResult r = liu_ray_shoot(d, with_form(kForms[f]));
      t.library_errors[f] += r.library_error;
      if (r.force_closure == exact) continue;
      ++t.disagreements[f];
      if (!exact && r.force_closure && fc::test::co_punctual(g) && forces_span_plane(g)) ++t.blind_spot[f];
    }
  }
  return t;
}

}  // namespace

TEST_CASE("liu agrees with hull-exact on 20,000 circle grasps", "[liu][differential]") {
  const auto seed = fc::test::seed(1);
  INFO("circle grasps, radius 100, mu 1120/6351, seed " << seed << " (override with FC_TEST_SEED)");
  const Tally t = differential(fc::circle_grasps(20000, seed, 100, q("1120/6351")));
  CHECK(t.force_closure > 2000);  // both verdicts occur (about 41% are force closure)
  CHECK(t.force_closure < 18000);
  for (int f = 0; f < 2; ++f) {
    INFO("form " << form_name(kForms[f]));
    CHECK(t.disagreements[f] == 0);  // generic input, margins >= 1e-5: no disagreement allowed
    CHECK(t.library_errors[f] == 0);
  }
}

TEST_CASE("liu against hull-exact on each grasp family", "[liu][differential]") {
  // Allowed disagreements: only Liu's blind spot, co-punctual contacts whose
  // forces positively span the plane (hull flat through the origin, exact
  // verdict not force closure, Liu force closure). They occur in the
  // Repeated family (a contact repeated twice) and, rarely, in ZeroTorque
  // (a contact moved onto another with t = 0). Everything else, including
  // the flat faces of SharedLine and the boundary grasps of Concurrent,
  // must agree.
  struct Run {
    GraspFamily family;
    const char* name;
    std::uint64_t seed;
    bool blind_spot_expected;
  };
  const Run runs[] = {{GraspFamily::Generic, "generic", 11, false},
                      {GraspFamily::SharedLine, "shared-line", 12, false},
                      {GraspFamily::ZeroTorque, "zero-torque", 13, false},
                      {GraspFamily::Repeated, "repeated", 14, true},
                      {GraspFamily::Concurrent, "concurrent", 15, false}};
  for (const Run& run : runs) {
    const auto seed = fc::test::seed(run.seed);
    INFO("family " << run.name << ", 10,000 grasps, seed " << seed << " (override with FC_TEST_SEED)");
    const Tally t = differential(fc::test::family_grasps(run.family, 10000, seed));
    CHECK(t.force_closure > 100);
    CHECK(t.force_closure < 9900);
    for (int f = 0; f < 2; ++f) {
      INFO("form " << form_name(kForms[f]) << ": " << t.disagreements[f] << " disagreements, " << t.blind_spot[f]
                   << " of them the co-punctual blind spot");
      CHECK(t.library_errors[f] == 0);
      CHECK(t.disagreements[f] == t.blind_spot[f]);               // no disagreement outside the blind spot
      if (run.blind_spot_expected) CHECK(t.blind_spot[f] > 100);  // about 4% of the Repeated family
    }
  }
}

TEST_CASE("liu: reading an unbounded dual LP as optimal errs on flat faces only", "[liu][fig8]") {
  const auto seed = fc::test::seed(12);
  INFO("shared-line family, 10,000 grasps, seed " << seed << " (override with FC_TEST_SEED)");
  fc::GraspGenerator gen(seed);
  LiuOptions naive;
  naive.unbounded_as_optimal = true;
  int unbounded = 0, naive_wrong = 0, naive_wrong_bounded = 0, naive_wrong_fc = 0, default_wrong = 0;
  for (int i = 0; i < 10000; ++i) {
    const Grasp g = gen.next(GraspFamily::SharedLine);
    const bool exact = fc::hull_exact_force_closure(g);
    const fc::ConeGrasp<double> d = fc::to_cone_grasp<double>(g);
    const LiuResult r = liu_ray_shoot(d, naive);
    unbounded += r.unbounded;
    if (r.force_closure != exact) {
      ++naive_wrong;
      if (!r.unbounded) ++naive_wrong_bounded;
      if (r.force_closure) ++naive_wrong_fc;
    }
    if (fc::liu_force_closure(d) != exact) ++default_wrong;
  }
  INFO(unbounded << " unbounded dual LPs, " << naive_wrong << " naive errors");
  CHECK(unbounded > 2000);               // about half the family: three contacts on the line
  CHECK(naive_wrong > 500);              // the paper's kind of error, about a third of the flat faces
  CHECK(naive_wrong_bounded == 0);       // ... only where the LP was unbounded
  CHECK(naive_wrong_fc == naive_wrong);  // ... always "force closure" for a flat hull
  CHECK(default_wrong == 0);             // reading the status fixes all of them
}

TEST_CASE("liu: margin 0 leaves the boundary grasps to GLPK's rounding", "[liu]") {
  const auto seed = fc::test::seed(15);
  INFO("concurrent family, 5,000 grasps, seed " << seed << " (override with FC_TEST_SEED)");
  fc::GraspGenerator gen(seed);
  LiuOptions strict;
  strict.margin = 0.0;
  int strict_wrong = 0, default_wrong = 0;
  for (int i = 0; i < 5000; ++i) {
    const Grasp g = gen.next(GraspFamily::Concurrent);
    const bool exact = fc::hull_exact_force_closure(g);
    const fc::ConeGrasp<double> d = fc::to_cone_grasp<double>(g);
    strict_wrong += liu_ray_shoot(d, strict).force_closure != exact;
    default_wrong += fc::liu_force_closure(d) != exact;
  }
  INFO(strict_wrong << " errors with margin 0");
  CHECK(strict_wrong > 0);  // boundary grasps whose t* rounded above 1
  CHECK(default_wrong == 0);
}

TEST_CASE("liu: thread safety, workspaces, shapes and bad input", "[liu]") {
  const auto seed = fc::test::seed(21);
  INFO("circle grasps, seed " << seed);
  std::vector<fc::ConeGrasp<double>> grasps;
  for (const Grasp& g : fc::circle_grasps(3000, seed, 100, q("1120/6351")))
    grasps.push_back(fc::to_cone_grasp<double>(g));
  std::vector<double> reference;
  for (const auto& g : grasps) reference.push_back(liu_ray_shoot(g).t);

  SECTION("two threads, each with its own thread-local GLPK problem") {
    std::vector<double> a(grasps.size()), b(grasps.size());
    auto work = [&](std::vector<double>& out, LiuForm form, bool reverse) {
      for (std::size_t k = 0; k < grasps.size(); ++k) {
        const std::size_t i = reverse ? grasps.size() - 1 - k : k;
        out[i] = liu_ray_shoot(grasps[i], with_form(form)).t;
      }
    };
    std::thread t1(work, std::ref(a), LiuForm::Dual, false);
    std::thread t2(work, std::ref(b), LiuForm::Dual, true);
    t1.join();
    t2.join();
    int same = 0;
    for (std::size_t i = 0; i < grasps.size(); ++i) same += a[i] == reference[i] && b[i] == reference[i];
    CHECK(same == static_cast<int>(grasps.size()));  // bit-identical: the simplex is deterministic
  }

  SECTION("an explicit workspace gives the same results") {
    fc::LiuWorkspace ws;
    int same = 0;
    for (std::size_t i = 0; i < grasps.size(); ++i) {
      const auto w = fc::primitive_wrenches(grasps[i]);
      same += liu_ray_shoot(w.data(), w.size(), LiuOptions{}, ws).t == reference[i];
    }
    CHECK(same == static_cast<int>(grasps.size()));
  }

  SECTION("warm starts and the presolver do not change verdicts") {
    LiuOptions warm, pre;
    warm.warm_start = true;
    pre.presolve = true;
    int same = 0;
    for (std::size_t i = 0; i < grasps.size(); ++i) {
      const bool v = reference[i] > 1.0 + LiuOptions{}.margin;
      same += liu_ray_shoot(grasps[i], warm).force_closure == v && liu_ray_shoot(grasps[i], pre).force_closure == v;
    }
    CHECK(same == static_cast<int>(grasps.size()));
  }

  SECTION("the number of wrenches may change between calls") {
    const auto t4 = shifted_tetrahedron(0.5, 0.0, 0.0);
    const auto w6 = fc::primitive_wrenches(grasps[0]);
    for (int round = 0; round < 3; ++round) {
      CHECK(liu_ray_shoot(t4.data(), t4.size()).t == Approx(2.0).epsilon(1e-12));
      CHECK(liu_ray_shoot(w6.data(), w6.size()).t == reference[0]);
      // Eight wrenches: the tetrahedron twice, the same hull.
      std::vector<WD> w8(t4.begin(), t4.end());
      w8.insert(w8.end(), t4.begin(), t4.end());
      CHECK(liu_ray_shoot(w8.data(), w8.size()).t == Approx(2.0).epsilon(1e-12));
    }
  }

  SECTION("non-finite wrenches are a library error, not force closure") {
    auto w = shifted_tetrahedron(0.5, 0.0, 0.0);
    w[2].tau = std::numeric_limits<double>::infinity();
    LiuResult r = liu_ray_shoot(w.data(), w.size());
    CHECK(r.library_error);
    CHECK_FALSE(r.force_closure);
    w[2].tau = std::numeric_limits<double>::quiet_NaN();
    r = liu_ray_shoot(w.data(), w.size());
    CHECK(r.library_error);
    CHECK_FALSE(r.force_closure);
    CHECK(liu_ray_shoot(w.data(), 0).library_error);
  }
}
