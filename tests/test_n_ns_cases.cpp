// ns-n on hand-built grasps, one (or two: either verdict) for every
// degenerate hull case of kernels/n/ns_n.hpp. Each verdict is derived by hand
// in the comment (a positive combination for force closure, a supporting
// plane c . w >= 0 otherwise) and also checked against hull-exact; the trace
// checks that the grasp takes the case it was built for.
#include "n_test_support.hpp"

using fc::HullShape;
using fc::NsNCase;
using fc::test::n_grasp;

namespace {

struct Case {
  const char* name;
  fc::NGrasp grasp;
  bool force_closure;
  NsNCase path;
};

// Frictionless contact pushing along (nx, ny) at (x, y): the wrench
// (nx, ny, x ny - y nx).
std::vector<Case> cases() {
  return {
      // One wrench (1, 0, 0): nothing negative.
      {"one contact: an empty side", n_grasp({{"0", "0", "1", "0", "0"}}), false, NsNCase::EmptySide},
      // Torques 1, 1: c = (0, 0, 1) supports.
      {"all torques positive: an empty side",
       n_grasp({{"0", "-1", "1", "0", "0"}, {"0", "1", "-1", "0", "1/2"}, {"3", "-1", "1", "0", "0"}}), false,
       NsNCase::EmptySide},
      // (-1,0,1) (1,0,1) (0,1,-1) (0,-1,-1): sum 0 with all coefficients 1,
      // rank 3. Dual segments (-1,0)-(1,0) and (0,-1)-(0,1) cross.
      {"two crossing segments",
       n_grasp({{"0", "1", "-1", "0", "0"}, {"0", "-1", "1", "0", "0"}, {"-1", "0", "0", "1", "0"},
                {"1", "0", "0", "-1", "0"}}),
       true, NsNCase::NoZeroTorque},
      // The negative segment (1/2,0)-(0,1) ends on the positive one: every
      // fy <= 0, c = (0, -1, 0) supports.
      {"segments touching at an endpoint",
       n_grasp({{"0", "1", "-1", "0", "0"}, {"0", "-1", "1", "0", "0"}, {"0", "-2", "-1", "0", "0"},
                {"1", "0", "0", "-1", "0"}}),
       false, NsNCase::NoZeroTorque},
      // Forces all along +-(0,1): fx = 0 for every wrench, c = (1, 0, 0).
      {"all dual points collinear",
       n_grasp({{"1", "0", "0", "1", "0"}, {"2", "0", "0", "-1", "0"}, {"-1", "0", "0", "1", "0"},
                {"-3", "0", "0", "-1", "0"}, {"5", "0", "0", "1", "0"}}),
       false, NsNCase::NoZeroTorque},
      // (1,0,1) at (0,-1) and (1,0,-1) at (0,1), each twice: one positive
      // point (1,0), one negative (-1,0); every fy = 0, c = (0, 1, 0).
      {"single repeated points",
       n_grasp({{"0", "-1", "1", "0", "0"}, {"0", "-1", "1", "0", "0"}, {"0", "1", "1", "0", "0"},
                {"0", "1", "1", "0", "0"}}),
       false, NsNCase::SinglePoints},
      // A: (-1,-1,1) (1,-1,1) (0,1,1); B: (0,1,-1), whose dual point (0,-1)
      // is on A's edge: c = (0, 1, 1) gives 0, 0, 2, 0, so it supports.
      {"a negative point on a positive edge",
       n_grasp({{"0", "1", "-1", "-1", "0"}, {"0", "-1", "1", "-1", "0"}, {"1", "0", "0", "1", "0"},
                {"-1", "0", "0", "1", "0"}}),
       false, NsNCase::NoZeroTorque},
      // Its point moved inside, to (0,-1/2) (the wrench (0,1,-2)): the dual
      // triangle contains it strictly and the points span the plane.
      {"a negative point inside the positive triangle",
       n_grasp({{"0", "1", "-1", "-1", "0"}, {"0", "-1", "1", "-1", "0"}, {"1", "0", "0", "1", "0"},
                {"-2", "0", "0", "1", "0"}}),
       true, NsNCase::NoZeroTorque},
      // Z = {(1,0), (0,1), (-1,-1)} spans the plane; (1,0,-1) and (1,0,1) give
      // +-e3 with -e1: force closure.
      {"zero-torque directions span the plane",
       n_grasp({{"0", "0", "1", "0", "0"}, {"0", "0", "0", "1", "0"}, {"0", "0", "-1", "-1", "0"},
                {"0", "1", "1", "0", "0"}, {"0", "-1", "1", "0", "0"}}),
       true, NsNCase::ZeroTorqueSpan},
      // Z = {(1,0), (-1,0)}; (1,0,-1) (1,0,1): every fy = 0, c = (0,1,0).
      {"a hull containing a line, flat",
       n_grasp({{"0", "0", "1", "0", "0"}, {"0", "0", "-1", "0", "0"}, {"0", "1", "1", "0", "0"},
                {"0", "-1", "1", "0", "0"}}),
       false, NsNCase::ZeroTorqueLine},
      // The same and (0,1,1) at (1,0), (0,-1,1) at (-1,0): +-e1 from Z, e3 =
      // ((0,1,1)+(0,-1,1))/2, -e3 = (1,0,-1)+(-1,0,0), +-e2 = (0,+-1,1) - e3.
      {"a hull containing a line, force closure",
       n_grasp({{"0", "0", "1", "0", "0"}, {"0", "0", "-1", "0", "0"}, {"0", "1", "1", "0", "0"},
                {"0", "-1", "1", "0", "0"}, {"1", "0", "0", "1", "0"}, {"-1", "0", "0", "-1", "0"}}),
       true, NsNCase::ZeroTorqueLine},
      // Z = {(1,0), (-1,0), (0,1)}: a half-plane; (1,0,-1) (1,0,1): fy >= 0
      // everywhere, c = (0,1,0).
      {"a half-plane hull, not force closure",
       n_grasp({{"0", "0", "1", "0", "0"}, {"0", "0", "-1", "0", "0"}, {"0", "0", "0", "1", "0"},
                {"0", "1", "1", "0", "0"}, {"0", "-1", "1", "0", "0"}}),
       false, NsNCase::ZeroTorqueHalfPlane},
      // And (0,-1,-1) at (1,0): -e2 = (0,-1,-1) + e3, e3 = (1,0,1) - e1.
      {"a half-plane hull, force closure",
       n_grasp({{"0", "0", "1", "0", "0"}, {"0", "0", "-1", "0", "0"}, {"0", "0", "0", "1", "0"},
                {"0", "1", "1", "0", "0"}, {"0", "-1", "1", "0", "0"}, {"1", "0", "0", "-1", "0"}}),
       true, NsNCase::ZeroTorqueHalfPlane},
      // Z = {(1,0)}: (-1,0,1) (-1,0,-1) (0,1,1) (0,-1,1): e3 from the last
      // two, -e3 = (-1,0,-1) + e1, -e1 = sum of the first two, e2 = (0,1,1) - e3.
      {"one point at infinity, force closure",
       n_grasp({{"0", "0", "1", "0", "0"}, {"0", "1", "-1", "0", "0"}, {"0", "-1", "-1", "0", "0"},
                {"1", "0", "0", "1", "0"}, {"-1", "0", "0", "-1", "0"}}),
       true, NsNCase::ZeroTorqueWedge},
      // Without the last: every fy >= 0, c = (0,1,0).
      {"one point at infinity, not force closure",
       n_grasp({{"0", "0", "1", "0", "0"}, {"0", "1", "-1", "0", "0"}, {"0", "-1", "-1", "0", "0"},
                {"1", "0", "0", "1", "0"}}),
       false, NsNCase::ZeroTorqueWedge},
      // Two directions at infinity, a wedge (1,0)-(0,1), and the paper's
      // three-contact force-closure grasp as the rest.
      {"a wedge at infinity with frictional contacts",
       n_grasp({{"0", "0", "1", "0", "0"}, {"0", "0", "0", "1", "0"}, {"1", "0", "-1", "0", "1/2"},
                {"-1", "1", "1", "-1", "1/2"}, {"-1", "-1", "1", "1", "1/2"}}),
       true, NsNCase::ZeroTorqueWedge},
  };
}

}  // namespace

TEST_CASE("ns-n on a hand-built grasp for every degenerate hull case", "[n]") {
  for (const Case& c : cases()) {
    INFO(c.name);
    const fc::NsNTrace t = fc::test::ns_n_exact_trace(c.grasp);
    CHECK(t.path == c.path);
    CHECK(t.force_closure == c.force_closure);
    CHECK(fc::hull_exact_n_force_closure(c.grasp) == c.force_closure);
    CHECK(fc::evaluate_n<fc::precision::Filtered>(fc::NsNKernel{}, c.grasp) == fc::verdict(c.force_closure));
    CHECK(fc::evaluate_n<fc::precision::Double>(fc::NsNKernel{}, c.grasp) == fc::verdict(c.force_closure));
    const fc::Verdict iv = fc::evaluate_n<fc::precision::Interval>(fc::NsNKernel{}, c.grasp);
    CHECK((iv == fc::Verdict::Undecided || iv == fc::verdict(c.force_closure)));
  }
}

TEST_CASE("ns-n's hulls merge repeated points and drop collinear ones", "[n]") {
  // Every contact of a force-closure grasp three times, and a contact in the
  // middle of two others on a line: same verdict, same hull sizes.
  fc::NGrasp g = fc::test::n_grasp({{"0", "1", "-1", "0", "0"}, {"0", "-1", "1", "0", "0"},
                                    {"-1", "0", "0", "1", "0"}, {"1", "0", "0", "-1", "0"}});
  const fc::NsNTrace once = fc::test::ns_n_exact_trace(g);
  CHECK(once.positive == HullShape::Segment);
  CHECK(once.negative == HullShape::Segment);
  fc::NGrasp thrice = g;
  for (int k = 0; k < 2; ++k) thrice.contacts.insert(thrice.contacts.end(), g.contacts.begin(), g.contacts.end());
  // A frictionless push (1,0) at (0,-2) is the wrench (1,0,2): the dual
  // point (1/2,0), strictly between the positive points (-1,0) and (1,0).
  thrice.contacts.push_back(fc::test::normal("0", "-2", "1", "0", "0"));
  const fc::NsNTrace t = fc::test::ns_n_exact_trace(thrice);
  CHECK(t.positive_vertices == 2);
  CHECK(t.negative_vertices == 2);
  CHECK(t.force_closure);
  CHECK(fc::hull_exact_n_force_closure(thrice));
}
