// Exact invariances of the force-closure verdict, which NS must keep in exact
// and filtered builds: the order of the contacts, the choice of origin
// contact, exact rigid motions (quarter turns, Pythagorean rotations,
// rational translations) and power-of-two scaling of positions and normals,
// the latter into double's overflow and underflow ranges (2^+-600), where the
// double build is allowed to fail and the filtered build is not.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <functional>

#include "corpus/dyadic.hpp"
#include "corpus/grasp_families.hpp"
#include "kernels/evaluate.hpp"
#include "kernels/hull_exact.hpp"
#include "kernels/ns/ns.hpp"
#include "test_support.hpp"

using fc::Grasp;
using fc::Rational;
using fc::Verdict;

namespace {

using Transform = std::function<void(Rational& x, Rational& y)>;

// Applies a linear map to positions and to normals (a rotation keeps mu).
Grasp transformed(const Grasp& g, const Transform& position, const Transform& direction) {
  Grasp r = g;
  for (fc::Contact& c : r.contacts) {
    position(c.x, c.y);
    direction(c.nx, c.ny);
  }
  return r;
}

// Exact verdicts of both NS variants for every origin contact.
std::array<bool, 6> exact_verdicts(const Grasp& g) {
  const auto cg = fc::to_cone_grasp<Rational>(g);
  std::array<bool, 6> v{};
  for (int o = 0; o < 3; ++o) {
    v[o] = fc::ns_force_closure<fc::PaperDualPlane>(cg, o);
    v[3 + o] = fc::ns_force_closure<fc::HomogeneousDualPlane>(cg, o);
  }
  return v;
}

std::vector<Grasp> sample(std::uint64_t seed, int per_family) {
  fc::GraspGenerator gen(seed);
  std::vector<Grasp> out;
  for (auto f : {fc::GraspFamily::Generic, fc::GraspFamily::SharedLine, fc::GraspFamily::ZeroTorque,
                 fc::GraspFamily::Repeated, fc::GraspFamily::Concurrent})
    for (int i = 0; i < per_family; ++i) out.push_back(gen.next(f));
  return out;
}

}  // namespace

TEST_CASE("NS verdict is the same for every contact order and every origin contact", "[ns][invariance]") {
  const auto seed = fc::test::seed(21);
  INFO("seed " << seed);
  for (const Grasp& g : sample(seed, 1000)) {
    const bool reference = fc::hull_exact_force_closure(g);
    std::array<int, 3> perm = {0, 1, 2};
    do {
      Grasp p = g;
      for (int i = 0; i < 3; ++i) p.contacts[i] = g.contacts[perm[i]];
      for (bool v : exact_verdicts(p)) REQUIRE(v == reference);
    } while (std::next_permutation(perm.begin(), perm.end()));
  }
}

TEST_CASE("NS verdict is invariant under exact rigid motions", "[ns][invariance]") {
  const auto seed = fc::test::seed(22);
  INFO("seed " << seed);
  const Transform quarter = [](Rational& x, Rational& y) { Rational t = -y; y = x; x = t; };
  const Transform pythagorean = [](Rational& x, Rational& y) {  // rotation by (3/5, 4/5)
    Rational nx = (3 * x - 4 * y) / 5, ny = (4 * x + 3 * y) / 5;
    x = nx;
    y = ny;
  };
  const Transform shift = [](Rational& x, Rational& y) { x += Rational(7, 3); y -= Rational(-11, 5); };
  const Transform keep = [](Rational&, Rational&) {};
  for (const Grasp& g : sample(seed, 400)) {
    const bool reference = fc::hull_exact_force_closure(g);
    for (const Grasp& t : {transformed(g, quarter, quarter), transformed(g, pythagorean, pythagorean),
                           transformed(g, shift, keep)}) {
      for (bool v : exact_verdicts(t)) REQUIRE(v == reference);
      REQUIRE(fc::evaluate<fc::precision::Filtered>(fc::NsHomogeneousKernel{}, t) == fc::verdict(reference));
    }
  }
}

TEST_CASE("NS verdict is invariant under power-of-two scaling up to 2^+-600", "[ns][invariance]") {
  const auto seed = fc::test::seed(23);
  INFO("seed " << seed);
  long double_failures = 0, checked = 0;
  for (const Grasp& g : sample(seed, 200)) {
    const bool reference = fc::hull_exact_force_closure(g);
    for (int e : {-600, -300, -1, 1, 300, 600}) {
      const Rational s = fc::power_of_two(e), sn = fc::power_of_two(-e / 3);
      const Grasp t = transformed(
          g, [&](Rational& x, Rational& y) { x *= s; y *= s; }, [&](Rational& x, Rational& y) { x *= sn; y *= sn; });
      INFO("scale 2^" << e);
      for (bool v : exact_verdicts(t)) REQUIRE(v == reference);
      REQUIRE(fc::evaluate<fc::precision::Filtered>(fc::NsKernel{}, t) == fc::verdict(reference));
      REQUIRE(fc::evaluate<fc::precision::Filtered>(fc::NsHomogeneousKernel{}, t) == fc::verdict(reference));
      const Verdict iv = fc::evaluate<fc::precision::Interval>(fc::NsHomogeneousKernel{}, t);
      if (iv != Verdict::Undecided) REQUIRE(iv == fc::verdict(reference));
      double_failures += fc::evaluate<fc::precision::Double>(fc::NsKernel{}, t) != fc::verdict(reference);
      ++checked;
    }
  }
  // Not asserted either way: the double build is allowed to fail here. The
  // count is printed so a change in it is visible.
  WARN("double NS disagreed with the exact verdict on " << double_failures << " of " << checked
                                                        << " scaled grasps");
}

// Beyond double's range a position rounds to 0 or to infinity: the filtered
// build must notice (a nonzero number rounded to 0 is no exact zero) and
// decide exactly. Before the fix in from_rational<SemiStaticDouble>, ns-hom
// filtered took every underflowed torque for an exact zero (found by the
// verdict-agreement fuzzer).
TEST_CASE("filtered NS stays exact when positions leave double's range", "[ns][invariance]") {
  const auto seed = fc::test::seed(24);
  INFO("seed " << seed);
  long force_closure = 0;
  for (const Grasp& g : sample(seed, 40)) {
    const bool reference = fc::hull_exact_force_closure(g);
    force_closure += reference;
    for (int e : {-1200, -1080, 1030, 1200}) {
      const Rational s = fc::power_of_two(e);
      const Grasp t = transformed(g, [&](Rational& x, Rational& y) { x *= s; y *= s; }, [](Rational&, Rational&) {});
      INFO("positions times 2^" << e);
      REQUIRE(fc::evaluate<fc::precision::Filtered>(fc::NsHomogeneousKernel{}, t) == fc::verdict(reference));
      REQUIRE(fc::evaluate<fc::precision::Filtered>(fc::NsKernel{}, t) == fc::verdict(reference));
      const Verdict iv = fc::evaluate<fc::precision::Interval>(fc::NsHomogeneousKernel{}, t);
      if (iv != Verdict::Undecided) REQUIRE(iv == fc::verdict(reference));
    }
  }
  CHECK(force_closure > 20);  // the samples include grasps the underflow would turn into "not FC"
}
