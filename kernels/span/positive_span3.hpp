// The positive-span test: a planar three-contact grasp is in force closure
// iff its six primitive wrenches w_1..w_6 = (fx, fy, p x f) (kernels/
// wrenches.hpp, torques about the coordinate origin) positively span R^3,
// decided by the signs of 3x3 determinants of wrench triples only. It is a
// reference for the fuzz campaigns that is independent of NS: no dual
// points, no dual plane, no torques about a contact, no hull; and every sign
// is that of a degree-4 polynomial of the input, so it has a cheap filter.
//
// The test. For a pair (a, b) let D_i = det[w_a; w_b; w_i] = w_i . (w_a x w_b).
// A pair is ONE-SIDED if some D_i != 0 and the D_i are either all >= 0 or
// all <= 0 (the plane through w_a, w_b has every wrench on one closed side).
//   force closure  <=>  no pair is one-sided, and some D_i != 0 at all.
//
// Proof. Let W be the six wrenches and C = { c : c . w_i >= 0 for all i }.
// (1) cone(W) = R^3 iff C = {0}: cone(W) is a finitely generated, hence
//     closed, convex cone, and equals its bidual C* (Farkas); C* = R^3 iff
//     C = {0}. cone(W) = R^3 is force closure (equivalently: the origin is
//     strictly inside conv(W), what hull-exact decides; a grasp on the
//     boundary is not in force closure, and then some nonzero c >= 0 exists).
// (2) If every D_i of every pair is 0, every triple is dependent: rank W < 3,
//     any c != 0 orthogonal to span W lies in C (both c and -c), no force
//     closure. The test says so: "some D_i != 0" fails.
// (3) A one-sided pair gives n = w_a x w_b != 0 (some D_i = w_i . n != 0)
//     with +n or -n in C: no force closure.
// (4) Conversely let rank W = 3 (some D_i != 0) and C != {0}; we find a
//     one-sided pair. C contains no line: if +-d are in C then d . w_i = 0
//     for all i, so d is orthogonal to span W = R^3, d = 0. A pointed
//     polyhedral cone other than {0} is the conical hull of its extreme rays
//     (Minkowski), so C has an extreme ray r. Let A = { i : w_i . r = 0 }.
//     If span{w_i : i in A} had dimension <= 1, its orthogonal complement
//     would have dimension >= 2 and contain some d not parallel to r; the
//     constraints outside A are strict at r, so r + e d and r - e d are in C
//     for small e > 0, and r is their midpoint: not extreme. So A holds two
//     independent wrenches w_a, w_b, and r, orthogonal to both, is
//     r = lambda (w_a x w_b) with lambda != 0. Then lambda D_i = r . w_i >= 0
//     for every i, and D_i != 0 for some i (else all of W lies in the plane
//     orthogonal to w_a x w_b, rank 2): the pair (a, b) is one-sided.
// Zero wrenches, repeated wrenches (mu = 0: the two edges of a contact
// coincide; coincident contacts) and rank 1 or 2 need no special case: the
// proof holds for any finite W, and a pair of dependent wrenches has all
// D_i = 0 and is never one-sided.
//
// Evaluation. The 20 determinants (one per triple i < j < k; D_i of a pair
// is one of them up to the permutation's sign) are computed when first
// needed and signed once. A pair stops as soon as it shows both signs, and
// the test stops at the first one-sided pair, so an uncertain sign (a filter
// stage throwing fc::Uncertain) is met only where the verdict needs it.
// Division-free: the products and sums below, nothing else.
#pragma once

#include <array>
#include <utility>

#include "kernels/cone_grasp.hpp"
#include "kernels/span/span_static_filter.hpp"
#include "kernels/wrenches.hpp"
#include "predicates/sign.hpp"

namespace fc {

// det[a; b; c] of three wrenches, expanded along the torque column.
template <class NT>
NT wrench_det(const Wrench<NT>& a, const Wrench<NT>& b, const Wrench<NT>& c) {
  return a.tau * (b.fx * c.fy - b.fy * c.fx) - b.tau * (a.fx * c.fy - a.fy * c.fx) +
         c.tau * (a.fx * b.fy - a.fy * b.fx);
}

// How the positive-span test ended (for tests and diagnostics).
enum class SpanOutcome {
  OneSidedPair,   // a pair (a, b) with all D_i of one sign, some nonzero: not force closure
  RankDeficient,  // every determinant zero: rank < 3, not force closure
  PositiveSpan,   // no pair one-sided and rank 3: force closure
};

// The determinant signs of the wrenches of one grasp, each computed once.
template <class NT>
class WrenchTripleSigns {
 public:
  explicit WrenchTripleSigns(const std::array<Wrench<NT>, 6>& w) : w_(w) { known_.fill(false); }

  // sign(det[w_a; w_b; w_c]) for distinct a, b, c in 0..5.
  int operator()(int a, int b, int c) {
    // Sort (a, b, c), counting transpositions: each flips the sign.
    int flip = 1;
    if (a > b) { std::swap(a, b); flip = -flip; }
    if (b > c) { std::swap(b, c); flip = -flip; }
    if (a > b) { std::swap(a, b); flip = -flip; }
    const int k = index(a, b, c);
    if (!known_[k]) {
      sign_[k] = sign(wrench_det(w_[a], w_[b], w_[c]));
      known_[k] = true;
    }
    return flip * sign_[k];
  }

 private:
  // The rank of the triple a < b < c among the 20, lexicographically.
  static constexpr std::array<signed char, 216> index_table() {
    std::array<signed char, 216> t{};
    int k = 0;
    for (int i = 0; i < 6; ++i)
      for (int j = i + 1; j < 6; ++j)
        for (int l = j + 1; l < 6; ++l) t[36 * i + 6 * j + l] = static_cast<signed char>(k++);
    return t;
  }
  static int index(int a, int b, int c) {
    static constexpr std::array<signed char, 216> kIndex = index_table();
    return kIndex[36 * a + 6 * b + c];
  }
  const std::array<Wrench<NT>, 6>& w_;
  std::array<int, 20> sign_{};
  std::array<bool, 20> known_{};
};

template <class NT>
SpanOutcome positive_span_outcome(const std::array<Wrench<NT>, 6>& w) {
  WrenchTripleSigns<NT> det(w);
  bool rank3 = false;
  for (int a = 0; a < 6; ++a)
    for (int b = a + 1; b < 6; ++b) {
      bool positive = false, negative = false;
      for (int i = 0; i < 6 && !(positive && negative); ++i) {
        if (i == a || i == b) continue;
        const int s = det(a, b, i);
        positive |= s > 0;
        negative |= s < 0;
      }
      if (positive != negative) return SpanOutcome::OneSidedPair;
      rank3 |= positive;  // both signs seen: some D_i != 0
    }
  return rank3 ? SpanOutcome::PositiveSpan : SpanOutcome::RankDeficient;
}

template <class NT>
bool positive_span_force_closure(const ConeGrasp<NT>& g) {
  return positive_span_outcome(primitive_wrenches(g)) == SpanOutcome::PositiveSpan;
}

// The kernel as a function object, for evaluate<Policy>(kernel, grasp).
struct SpanKernel {
  static constexpr bool division_free = true;  // determinants of products of the input
  // Positions scaled by one L > 0 map every wrench by diag(1, 1, L), and an
  // edge scaled by k > 0 scales its wrench by k: each determinant is
  // multiplied by a positive number, so every sign, and the verdict, is the
  // same on the integer-scaled grasp (kernels/integer_cone_grasp.hpp). Its
  // determinants are far below the fixed-width bound of
  // kernels/fixed_width_grasp.hpp (|tau| < 2^(p+e+1), |det| < 2^(p+3e+4)
  // against 2^(2p+4e+8)), and FixedInt throws on any overflow anyway.
  static constexpr bool exact_on_integers = true;
  // The filtered policy's first stage hands the unit-size grasp in
  // StaticFilterDouble; the overload below runs it in SpanStaticDouble,
  // whose bound is the determinant's (span_static_filter.hpp).
  static constexpr bool static_filter = true;
  template <class NT>
  bool operator()(const ConeGrasp<NT>& g) const { return positive_span_force_closure(g); }
  bool operator()(const ConeGrasp<StaticFilterDouble>& g) const {
    return positive_span_force_closure(span_static_grasp(g));
  }
};

}  // namespace fc
