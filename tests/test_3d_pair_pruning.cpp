// Pair pruning (kernels/3d/pair_pruning.hpp): each named case on hand-built
// pairs whose answer follows from the geometry, the computed plane sets
// against planes sampled through the line (exact Pythagorean directions,
// crossing decided by the cone slices), the policies against the exact
// build, and the safety claim: on every triple of small contact sets (three
// stand-in objects, a degenerate set; circular and polyhedral cones), the
// pruned exact verdict equals the unpruned exact verdict, and no dropped
// triple is force closure by the independent hull-exact reference.
#include <catch2/catch.hpp>

#include <cstdio>
#include <vector>

#include "kernels/3d/evaluate3.hpp"
#include "kernels/3d/evaluate_pair3.hpp"
#include "kernels/3d/hull_exact3d.hpp"
#include "kernels/3d/ns3.hpp"
#include "kernels/3d/pair_pruning.hpp"
#include "reports/3d/object3.hpp"
#include "reports/3d/stand_in_objects3.hpp"
#include "support/triples.hpp"
#include "test_support.hpp"

namespace {

using fc::Contact3;
using fc::PairCase;
using fc::PlaneSetCase;
using fc::Vec3Q;
using fc::test::q;

Vec3Q v(const char* x, const char* y, const char* z) { return {q(x), q(y), q(z)}; }
Contact3 circ(Vec3Q p, Vec3Q n, const char* mu) { return Contact3::circular(std::move(p), std::move(n), q(mu)); }
Contact3 poly(Vec3Q p, std::vector<Vec3Q> e) { return Contact3::polyhedral(std::move(p), std::move(e)); }

PairCase exact_pair(const Contact3& a, const Contact3& b) {
  return fc::evaluate_pair3<fc::precision::Exact>(a, b);
}

PlaneSetCase exact_set(const Contact3& a, const Contact3& b) {
  const auto va = fc::to_contact3_view<fc::Rational>(a), vb = fc::to_contact3_view<fc::Rational>(b);
  return fc::plane_set(va, fc::Vector3<fc::Rational>(vb.p - va.p)).kase;
}

// Whether the plane through a and b with normal m crosses the cone of c
// (cone_slice's kinds: an implementation independent of the plane sets).
bool crosses(const Contact3& c, const fc::Vector3<fc::Rational>& m) {
  const auto vc = fc::to_contact3_view<fc::Rational>(c);
  if (c.form == Contact3::Form::Circular) return fc::crosses_plane(fc::circular_slice(vc.n, vc.mu, m, m.dot(m)).kind);
  return fc::crosses_plane(fc::polyhedral_slice(vc.edges, m).kind);
}

// Some of 720 planes through the line ab (normals (1 - t^2) e1 + 2t e2 over
// (1 + t^2), t = k/60 for |k| <= 360, and e2) crosses both cones.
bool sampled_plane_crosses_both(const Contact3& a, const Contact3& b) {
  using V = fc::Vector3<fc::Rational>;
  const V d = fc::to_vector3<fc::Rational>(b.p) - fc::to_vector3<fc::Rational>(a.p);
  V axis(1, 0, 0);
  if (d.cross(axis).squaredNorm() == 0) axis = V(0, 1, 0);
  const V e1 = d.cross(axis), e2 = d.cross(e1);
  if (crosses(a, e2) && crosses(b, e2)) return true;
  for (int k = -360; k <= 360; ++k) {
    const mpq_class t(k, 60);
    const V m = e1 * fc::Rational(1 - t * t) + e2 * fc::Rational(2 * t);
    if (crosses(a, m) && crosses(b, m)) return true;
  }
  return false;
}

const Vec3Q kOrigin = {0, 0, 0};

}  // namespace

TEST_CASE("pair pruning: each case on hand-built pairs", "[3d][pruning]") {
  const Vec3Q x1 = v("1", "0", "0");
  SECTION("coincident contacts") {
    CHECK(exact_pair(circ(x1, v("0", "0", "1"), "1/2"), circ(x1, v("0", "1", "0"), "1/2")) == PairCase::Coincident);
  }
  SECTION("frictionless, edges along the line, a flat cone projecting to a ray: no plane") {
    const Contact3 b = circ(x1, v("-1", "0", "0"), "1/2");
    CHECK(exact_pair(poly(kOrigin, {v("0", "0", "1")}), b) == PairCase::NoPlaneForA);
    CHECK(exact_pair(poly(kOrigin, {v("1", "0", "0"), v("3", "0", "0")}), b) == PairCase::NoPlaneForA);
    CHECK(exact_pair(poly(kOrigin, {v("1", "0", "1"), v("-1", "0", "1")}), b) == PairCase::NoPlaneForA);
    CHECK(exact_pair(b, poly(kOrigin, {v("1", "0", "1"), v("-1", "0", "1")})) == PairCase::NoPlaneForB);
  }
  SECTION("the line's direction (or its negative) in a circular cone: every plane") {
    const Contact3 b = circ(x1, v("0", "0", "1"), "1/100");
    CHECK(exact_set(circ(kOrigin, v("1", "0", "0"), "1/2"), b) == PlaneSetCase::EveryPlane);
    CHECK(exact_set(circ(kOrigin, v("-1", "0", "0"), "1/2"), b) == PlaneSetCase::EveryPlane);
    CHECK(exact_set(circ(kOrigin, v("1", "1", "0"), "1"), b) == PlaneSetCase::EveryPlane);  // d on the boundary
    CHECK(exact_set(circ(kOrigin, v("1", "1", "0"), "99/100"), b) == PlaneSetCase::BetweenPlanes);
    CHECK(exact_pair(circ(kOrigin, v("1", "0", "0"), "1/2"), b) == PairCase::SetsMeet);
  }
  SECTION("a polyhedral cone whose projection contains a line: every plane") {
    const Contact3 b = circ(x1, v("0", "0", "1"), "1/100");
    CHECK(exact_set(poly(kOrigin, {v("1", "1", "0"), v("1", "-1", "0")}), b) == PlaneSetCase::EveryPlane);
    CHECK(exact_set(poly(kOrigin, {v("1", "0", "1"), v("1", "1", "-1"), v("1", "-1", "-1")}), b) ==
          PlaneSetCase::EveryPlane);
    CHECK(exact_set(poly(kOrigin, {v("0", "0", "1"), v("0", "1", "1")}), b) == PlaneSetCase::BetweenPlanes);
  }
  SECTION("circular arcs: disjoint, touching (disjoint: the sets are open), overlapping") {
    // Cone a about z, cone b about y, the line along x: each arc is the
    // planes within atan(mu) of the axis; they touch at mu = 1.
    auto pair = [&](const char* mu) { return exact_pair(circ(kOrigin, v("0", "0", "1"), mu), circ(x1, v("0", "1", "0"), mu)); };
    CHECK(pair("1/2") == PairCase::SetsDisjoint);
    CHECK(pair("1") == PairCase::SetsDisjoint);
    CHECK(pair("1001/1000") == PairCase::SetsMeet);
    CHECK(pair("2") == PairCase::SetsMeet);
  }
  SECTION("polyhedral arcs: touching, overlapping, starting on one line (either direction)") {
    const Contact3 a = poly(kOrigin, {v("0", "-1", "1"), v("0", "1", "1"), v("1", "0", "1"), v("-1", "0", "1")});
    CHECK(exact_pair(a, poly(x1, {v("0", "1", "1"), v("0", "1", "-1")})) == PairCase::SetsDisjoint);
    CHECK(exact_pair(a, poly(x1, {v("0", "10", "11"), v("0", "1", "-1")})) == PairCase::SetsMeet);
    const Contact3 c = poly(kOrigin, {v("0", "0", "1"), v("0", "1", "1")});
    CHECK(exact_pair(c, poly(x1, {v("0", "1", "1"), v("0", "1", "2")})) == PairCase::SetsMeet);
    CHECK(exact_pair(c, poly(x1, {v("0", "-1", "-1"), v("0", "-1", "-2")})) == PairCase::SetsMeet);
    CHECK(exact_pair(c, poly(x1, {v("0", "1", "0"), v("0", "2", "1")})) == PairCase::SetsDisjoint);
  }
  SECTION("mixed: a circular arc against a polyhedral one") {
    const Contact3 a = circ(kOrigin, v("0", "0", "1"), "1");  // planes within 45 degrees of z
    CHECK(exact_pair(a, poly(x1, {v("0", "1", "1"), v("0", "1", "-1")})) == PairCase::SetsDisjoint);
    CHECK(exact_pair(a, poly(x1, {v("0", "9", "10"), v("0", "1", "-1")})) == PairCase::SetsMeet);
  }
}

namespace {

std::vector<Contact3> degenerate_set() {
  // Box faces' centres (antipodal along each axis), a duplicate, three
  // collinear contacts on one face, pyramids beside circles.
  std::vector<Contact3> s = {
      circ(v("0", "1/2", "1/2"), v("1", "0", "0"), "1/2"),  circ(v("2", "1/2", "1/2"), v("-1", "0", "0"), "1/2"),
      circ(v("1", "0", "1/2"), v("0", "1", "0"), "1/2"),    circ(v("1", "1", "1/2"), v("0", "-1", "0"), "1/2"),
      circ(v("1", "1/2", "0"), v("0", "0", "1"), "1/2"),    circ(v("1", "1/2", "1"), v("0", "0", "-1"), "1/2"),
      circ(v("0", "1/2", "1/2"), v("1", "0", "0"), "1/2"),  circ(v("1/2", "0", "1/2"), v("0", "1", "0"), "1"),
      circ(v("3/2", "0", "1/2"), v("0", "1", "0"), "1"),
      poly(v("1", "1", "1/4"), {v("1", "-2", "0"), v("-1", "-2", "0"), v("0", "-2", "1"), v("0", "-2", "-1")}),
      poly(v("2", "1/4", "1/4"), {v("-2", "1", "0"), v("-2", "-1", "0"), v("-2", "0", "1"), v("-2", "0", "-1")}),
      poly(v("1/2", "1/2", "1"), {v("0", "0", "-1")}),
  };
  return s;
}

struct ContactSet3 {
  std::string name;
  std::vector<Contact3> contacts;
};

std::vector<ContactSet3> safety_sets(std::uint64_t seed) {
  std::vector<ContactSet3> sets;
  const char* const mus[] = {"1120/6351", "1", "3/2"};
  const std::vector<std::string> names = fc::stand_in_object3_names();
  for (const fc::Object3Input& o : fc::study_objects3(names, 13, seed))
    for (const char* mu : mus) sets.push_back({o.name + " mu=" + mu, fc::circular_contacts(o, q(mu))});
  sets.push_back({"degenerate", degenerate_set()});
  return sets;
}

fc::Grasp3 grasp_of(const std::vector<Contact3>& c, std::size_t i, std::size_t j, std::size_t k) {
  fc::Grasp3 g;
  g.contacts = {c[i], c[j], c[k]};
  return g;
}

}  // namespace

TEST_CASE("pair pruning: the computed sets against sampled planes", "[3d][pruning]") {
  const std::uint64_t seed = fc::test::seed(7);
  INFO("seed " << seed);
  std::uint64_t pairs = 0, pruned = 0;
  for (const ContactSet3& s : safety_sets(seed)) {
    INFO(s.name);
    const auto& c = s.contacts;
    for (std::size_t i = 0; i < c.size(); ++i)
      for (std::size_t j = i + 1; j < c.size(); ++j) {
        const PairCase pc = exact_pair(c[i], c[j]);
        ++pairs;
        if (fc::pair_kept(pc) || pc == PairCase::Coincident) continue;
        ++pruned;
        INFO("pair " << i << " " << j);
        CHECK_FALSE(sampled_plane_crosses_both(c[i], c[j]));
      }
  }
  std::printf("pair pruning vs sampled planes: %llu pairs, %llu pruned\n", static_cast<unsigned long long>(pairs),
              static_cast<unsigned long long>(pruned));
  CHECK(pruned > 0);
}

TEST_CASE("pair pruning: filtered equals exact, interval never prunes a kept pair", "[3d][pruning]") {
  const std::uint64_t seed = fc::test::seed(7);
  INFO("seed " << seed);
  for (const ContactSet3& s : safety_sets(seed)) {
    INFO(s.name);
    const auto& c = s.contacts;
    for (std::size_t i = 0; i < c.size(); ++i)
      for (std::size_t j = 0; j < c.size(); ++j) {
        if (i == j) continue;
        const PairCase exact = exact_pair(c[i], c[j]);
        INFO("pair " << i << " " << j);
        CHECK(fc::evaluate_pair3<fc::precision::Filtered>(c[i], c[j]) == exact);
        if (fc::pair_kept(exact)) CHECK(fc::pair_kept(fc::evaluate_pair3<fc::precision::Interval>(c[i], c[j])));
      }
  }
}

TEST_CASE("pair pruning drops no force-closure triple (all triples, exact)", "[3d][pruning]") {
  const std::uint64_t seed = fc::test::seed(7);
  INFO("seed " << seed);
  std::uint64_t triples = 0, force_closure = 0, dropped = 0, dropped_checked = 0;
  for (const ContactSet3& s : safety_sets(seed)) {
    INFO(s.name);
    const auto& c = s.contacts;
    const std::size_t n = c.size();
    std::vector<std::vector<bool>> kept(n, std::vector<bool>(n, false));
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) kept[i][j] = kept[j][i] = fc::pair_kept(exact_pair(c[i], c[j]));
    fc::for_each_triple(n, [&](std::size_t i, std::size_t j, std::size_t k) {
      const fc::Grasp3 g = grasp_of(c, i, j, k);
      const bool unpruned = fc::evaluate3<fc::precision::Exact>(fc::Ns3Kernel{}, g) == fc::Verdict::ForceClosure;
      const bool reaches = kept[i][j] && kept[i][k] && kept[j][k] &&
                           fc::evaluate3<fc::precision::Exact>(fc::ThirdConeCrossesPlane{}, g) ==
                               fc::Verdict::ForceClosure;
      const bool pruned_verdict = reaches && unpruned;
      INFO("triple " << i << " " << j << " " << k);
      CHECK(pruned_verdict == unpruned);
      ++triples;
      force_closure += unpruned;
      if (!reaches) {
        ++dropped;
        // The independent reference on a share of the dropped triples (it
        // costs about half a millisecond a grasp).
        if (dropped % 3 == 0) {
          ++dropped_checked;
          CHECK(fc::hull_exact3d(g) != fc::Verdict::ForceClosure);
        }
      }
    });
  }
  std::printf("pruning safety: %llu triples, %llu force closure, %llu dropped (%llu checked by hull-exact)\n",
              static_cast<unsigned long long>(triples), static_cast<unsigned long long>(force_closure),
              static_cast<unsigned long long>(dropped), static_cast<unsigned long long>(dropped_checked));
  CHECK(force_closure > 100);
  CHECK(dropped > 0);
}

TEST_CASE("pair pruning drops no force-closure triple on the quick study's sets (all triples, filtered)",
          "[3d][pruning]") {
  // The sets `reproduce3d --quick` runs Table VI on: the six built-in meshes,
  // 80 contacts each sampled with seed 1, mu = 1120/6351. The filtered
  // build's verdicts are exact (certified, exact fallback), so this is the
  // pruned test against the unpruned exact verdict on every one of the
  // 6 x C(80, 3) triples.
  const mpq_class mu(1120, 6351);
  std::uint64_t triples = 0, force_closure = 0, dropped = 0;
  for (const fc::Object3Input& o : fc::study_objects3({}, 80, 1)) {
    INFO(o.name);
    const std::vector<Contact3> c = fc::circular_contacts(o, mu);
    const std::size_t n = c.size();
    std::vector<std::vector<bool>> kept(n, std::vector<bool>(n, false));
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j)
        kept[i][j] = kept[j][i] = fc::pair_kept(fc::evaluate_pair3<fc::precision::Filtered>(c[i], c[j]));
    std::uint64_t object_fc = 0;
    fc::for_each_triple(n, [&](std::size_t i, std::size_t j, std::size_t k) {
      const fc::Grasp3 g = grasp_of(c, i, j, k);
      const bool unpruned = fc::evaluate3<fc::precision::Filtered>(fc::Ns3Kernel{}, g) == fc::Verdict::ForceClosure;
      ++triples;
      if (!unpruned) return;
      ++object_fc;
      const bool reaches = kept[i][j] && kept[i][k] && kept[j][k] &&
                           fc::evaluate3<fc::precision::Filtered>(fc::ThirdConeCrossesPlane{}, g) ==
                               fc::Verdict::ForceClosure;
      INFO("triple " << i << " " << j << " " << k);
      CHECK(reaches);
      dropped += !reaches;
    });
    CHECK(object_fc > 0);
    force_closure += object_fc;
  }
  std::printf("pruning safety on the quick sets: %llu triples, %llu force closure, %llu dropped\n",
              static_cast<unsigned long long>(triples), static_cast<unsigned long long>(force_closure),
              static_cast<unsigned long long>(dropped));
  CHECK(triples == 6 * 82160);
}
