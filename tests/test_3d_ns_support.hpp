// Helpers for the 3D reduction tests: exact spatial grasps from rational
// text, and every build of both reduced kernels on one grasp.
#pragma once

#include <catch2/catch.hpp>
#include <gmpxx.h>

#include <string>
#include <vector>

#include "corpus/3d/grasp3.hpp"
#include "kernels/3d/evaluate3.hpp"
#include "kernels/3d/ns3.hpp"

namespace fc::test3 {

inline mpq_class q(const std::string& text) {
  mpq_class r(text);
  r.canonicalize();
  return r;
}

inline Vec3Q v(const std::string& x, const std::string& y, const std::string& z) { return {q(x), q(y), q(z)}; }

inline Contact3 circular(Vec3Q p, Vec3Q n, const std::string& mu) { return Contact3::circular(p, n, q(mu)); }
inline Contact3 polyhedral(Vec3Q p, std::vector<Vec3Q> edges) { return Contact3::polyhedral(p, std::move(edges)); }

inline Grasp3 grasp3(Contact3 a, Contact3 b, Contact3 c) {
  Grasp3 g;
  g.contacts = {std::move(a), std::move(b), std::move(c)};
  return g;
}

inline Reduction3<Rational> exact_reduction(const Grasp3& g) { return reduce3(to_grasp3_view<Rational>(g)); }

inline Verdict expect_verdict(bool fc) { return fc ? Verdict::ForceClosure : Verdict::NotForceClosure; }

// Exact and filtered of both kernels must give `expected`; interval must
// give it or Undecided. Double and MPFR are not asserted here (a hand-built
// case may be degenerate, where rounding may legitimately err).
inline void check_certified_builds(const Grasp3& g, bool expected) {
  const Verdict want = expect_verdict(expected);
  CHECK(evaluate3<precision::Exact>(Ns3Kernel(), g) == want);
  CHECK(evaluate3<precision::Exact>(Ns3HomogeneousKernel(), g) == want);
  CHECK(evaluate3<precision::Filtered>(Ns3Kernel(), g) == want);
  CHECK(evaluate3<precision::Filtered>(Ns3HomogeneousKernel(), g) == want);
  for (Verdict got : {evaluate3<precision::Interval>(Ns3Kernel(), g),
                      evaluate3<precision::Interval>(Ns3HomogeneousKernel(), g)})
    CHECK((got == want || got == Verdict::Undecided));
}

}  // namespace fc::test3
