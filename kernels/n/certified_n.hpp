// The certified stage of ns-n's filtered policy: the semi-static build once
// more, but a predicate whose semi-static bound is uncertain is decided by
// itself, exactly, on fixed-width integers (kernels/n/fixed_width_n.hpp),
// instead of the whole grasp being redone exactly. Why: on N contacts the
// dual points of a grasp are N points whose hull the kernel builds; at large
// N some three of them are nearly collinear in almost every grasp (contacts
// on a circle: the dual points lie on a circle too), so one uncertain
// orientation among N log N certain ones sent nearly every grasp of 1024 or
// more contacts to the exact build.
//
// CertifiedDouble is a SemiStaticDouble that remembers which input
// coordinate it is: wrench `edge` (0 left, 1 right) of contact `contact`,
// component fx, fy or tau, perhaps negated; or the exact constant 0; or a
// computed value (no exact counterpart). Only the predicates of ns-n's
// points (orient, compare_xy, farther_left_sign, support_order_sign,
// cross_sign, dot_sign, and the sign of an input) are certified, each as the
// same generic predicate on the points' semi-static values and, if that is
// uncertain, on their exact integer wrenches. Mixing the two is sound:
// every one of those predicates is homogeneous of degree 1 in each point
// and invariant under the common diag(1, 1, L) map (kernels/n/
// dual_predicates_n.hpp), and the semi-static wrenches differ from the
// exact integer ones by exactly such maps (the unit-size rescale, the
// integer scaling of each wrench), so each certified sign is the exact sign
// of the same configuration. A sign of a computed value that the bound
// leaves uncertain still throws fc::Uncertain (the exact stages then
// decide), as does an integer wrench too wide for FixedInt.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "corpus/n/n_grasp.hpp"
#include "kernels/n/dual_hull.hpp"
#include "kernels/n/dual_predicates_n.hpp"
#include "kernels/n/fixed_width_n.hpp"
#include "kernels/n/n_cone_grasp.hpp"
#include "predicates/semi_static_double.hpp"

namespace fc {

class CertifiedDouble {
 public:
  enum class Source : std::uint8_t { Computed, Zero, Input };

  CertifiedDouble() = default;
  CertifiedDouble(int v) : fast_(v), source_(v == 0 ? Source::Zero : Source::Computed) {}  // NOLINT: NT(0)
  CertifiedDouble(SemiStaticDouble v) : fast_(v) {}                                        // NOLINT: results
  // Input coordinate `component` (0 fx, 1 fy, 2 tau) of the wrench `edge`
  // of contact `contact` of `grasp`.
  CertifiedDouble(SemiStaticDouble v, const NGrasp* grasp, std::uint32_t contact, int edge, int component)
      : fast_(v), grasp_(grasp), contact_(contact), edge_(static_cast<std::uint8_t>(edge)),
        component_(static_cast<std::uint8_t>(component)), source_(Source::Input) {}

  const SemiStaticDouble& fast() const { return fast_; }
  // The exact integer: the coordinate of the contact's integer wrench
  // (negated if this value is), or Uncertain if there is none.
  WideInt exact() const;
  bool has_exact() const { return source_ != Source::Computed; }

  friend CertifiedDouble operator+(const CertifiedDouble& a, const CertifiedDouble& b) { return a.fast_ + b.fast_; }
  friend CertifiedDouble operator-(const CertifiedDouble& a, const CertifiedDouble& b) { return a.fast_ - b.fast_; }
  friend CertifiedDouble operator*(const CertifiedDouble& a, const CertifiedDouble& b) { return a.fast_ * b.fast_; }
  friend CertifiedDouble operator-(CertifiedDouble a) {  // keeps the source: the exact value is negated too
    a.fast_ = -a.fast_;
    a.negated_ = !a.negated_;
    return a;
  }

 private:
  SemiStaticDouble fast_;
  const NGrasp* grasp_ = nullptr;
  std::uint32_t contact_ = 0;
  std::uint8_t edge_ = 0, component_ = 0;
  Source source_ = Source::Computed;
  bool negated_ = false;
};

// The integer wrenches of one contact (kernels/n/fixed_width_n.hpp).
inline WideInt CertifiedDouble::exact() const {
  if (source_ == Source::Zero) return WideInt(0);
  if (source_ != Source::Input) throw Uncertain();
  Wrench<WideInt> w[2];
  const int count = fixed_width_contact_wrenches(grasp_->contacts[contact_], w);
  if (edge_ >= count) throw Uncertain();
  const WideInt& v = component_ == 0 ? w[edge_].fx : component_ == 1 ? w[edge_].fy : w[edge_].tau;
  return negated_ ? -v : v;
}

inline int sign(const CertifiedDouble& x) {
  try {
    return sign(x.fast());
  } catch (const Uncertain&) {
    if (!x.has_exact()) throw;
  }
  return sign(x.exact());
}

namespace certified_detail {

inline HomogeneousPoint<SemiStaticDouble> fast(const HomogeneousPoint<CertifiedDouble>& p) {
  return {p.x.fast(), p.y.fast(), p.w.fast()};
}
inline Direction<SemiStaticDouble> fast(const Direction<CertifiedDouble>& d) { return {d.x.fast(), d.y.fast()}; }
inline HomogeneousPoint<WideInt> exact(const HomogeneousPoint<CertifiedDouble>& p) {
  return {p.x.exact(), p.y.exact(), p.w.exact()};
}
inline Direction<WideInt> exact(const Direction<CertifiedDouble>& d) { return {d.x.exact(), d.y.exact()}; }

// The predicate on the semi-static values, else on the exact integers.
template <class Predicate, class... Points>
int certified(Predicate predicate, const Points&... p) {
  try {
    return predicate(fast(p)...);
  } catch (const Uncertain&) {
  }
  return predicate(exact(p)...);
}

}  // namespace certified_detail

using CertifiedPoint = HomogeneousPoint<CertifiedDouble>;
using CertifiedDirection = Direction<CertifiedDouble>;

inline int orient(const CertifiedPoint& a, const CertifiedPoint& b, const CertifiedPoint& c) {
  return certified_detail::certified([](const auto&... p) { return orient(p...); }, a, b, c);
}
inline int compare_xy(const CertifiedPoint& a, const CertifiedPoint& b) {
  return certified_detail::certified([](const auto&... p) { return compare_xy(p...); }, a, b);
}
inline int farther_left_sign(const CertifiedPoint& a, const CertifiedPoint& b, const CertifiedPoint& q1,
                             const CertifiedPoint& q2) {
  return certified_detail::certified([](const auto&... p) { return farther_left_sign(p...); }, a, b, q1, q2);
}
inline int support_order_sign(const CertifiedDirection& n, const CertifiedPoint& p, const CertifiedPoint& q) {
  return certified_detail::certified([](const auto&... x) { return support_order_sign(x...); }, n, p, q);
}
inline int cross_sign(const CertifiedDirection& a, const CertifiedDirection& b) {
  return certified_detail::certified([](const auto&... d) { return cross_sign(d...); }, a, b);
}
inline int dot_sign(const CertifiedDirection& a, const CertifiedDirection& b) {
  return certified_detail::certified([](const auto&... d) { return dot_sign(d...); }, a, b);
}

// The primitive wrenches of the semi-static grasp `fast` (the rounding, or
// its unit-size rescale, of g), each coordinate knowing its exact source.
inline std::vector<Wrench<CertifiedDouble>> certified_wrenches(const NConeGrasp<SemiStaticDouble>& fast,
                                                                const NGrasp& g) {
  const std::vector<Wrench<SemiStaticDouble>> w = n_primitive_wrenches(fast);
  std::vector<Wrench<CertifiedDouble>> out;
  out.reserve(w.size());
  std::size_t k = 0;
  for (std::uint32_t i = 0; i < fast.c.size(); ++i)
    for (int edge = 0; edge < (fast.c[i].frictionless ? 1 : 2); ++edge, ++k)
      out.push_back({CertifiedDouble(w[k].fx, &g, i, edge, 0), CertifiedDouble(w[k].fy, &g, i, edge, 1),
                     CertifiedDouble(w[k].tau, &g, i, edge, 2)});
  return out;
}

// A kernel that declares `static constexpr bool certifies_predicates = true`
// takes signs only through the predicates above (ns-n), so it may run on
// CertifiedDouble wrenches.
template <class Kernel, class = void>
struct certifies_predicates : std::false_type {};
template <class Kernel>
struct certifies_predicates<Kernel, std::void_t<decltype(Kernel::certifies_predicates)>>
    : std::bool_constant<Kernel::certifies_predicates> {};

// The certified stage: the verdict, or nothing if some sign stayed
// uncertain.
template <class Kernel>
std::optional<bool> certified_force_closure(const Kernel& kernel, const NConeGrasp<SemiStaticDouble>& fast,
                                            const NGrasp& g) {
  try {
    return kernel(certified_wrenches(fast, g));
  } catch (const Uncertain&) {
  }
  return std::nullopt;
}

}  // namespace fc
