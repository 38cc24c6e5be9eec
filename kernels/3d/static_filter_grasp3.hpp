// The static stage of the spatial three-contact test: the reduction's
// necessary condition (kernels/3d/reduction3.hpp, (a)) decided in plain
// double on the input brought to unit size, against the constant bounds of
// predicates/3d/static_filter3_double.hpp. On generic grasps with narrow
// cones most grasps have a cone that misses the contact plane, and that
// settles them as not force closure without the planar test; the semi-static
// reduction plus the BoundedDouble planar test cost some 2.4 times the
// double build, this stage the double reduction plus a few comparisons.
//
// Why a reduction of its own instead of reduce3 in a number type: the
// reduction's signs have different degrees (m, D, e.m), hence different
// constant bounds, and a plain double number type cannot tell its signs
// apart (predicates/3d/static_filter3_double.hpp). The cases returned are
// the paper's cases of reduce3; what this stage cannot certify (a sign
// within its bound, an input outside the contract) it leaves to the next
// stage.
//
// Unit size: positions by one common power of two, each normal and each
// polyhedral edge by its own (detail::unit_scale, the planar static
// filter's), which keeps the verdict (a similarity of the positions, a
// positive factor per normal or edge) and is exact on doubles but for the
// subnormal terms the predicates' contract covers. mu is not scaled; above
// StaticFilter3::kMaxFriction the stage declines.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <type_traits>

#include "kernels/3d/grasp3_view.hpp"
#include "kernels/3d/reduction3.hpp"
#include "kernels/static_filter_grasp.hpp"
#include "predicates/3d/static_filter3_double.hpp"

namespace fc {

// A kernel that declares `static constexpr bool reduces_to_planar = true`
// decides by the reduction of reduction3.hpp (its verdict is false in every
// case but Planar), so the static stage below may settle its non-planar
// grasps.
template <class Kernel, class = void>
struct is_reduction3_kernel : std::false_type {};
template <class Kernel>
struct is_reduction3_kernel<Kernel, std::void_t<decltype(Kernel::reduces_to_planar)>>
    : std::bool_constant<Kernel::reduces_to_planar> {};

namespace detail {

// The group x scaled so that its largest |coordinate| lies in [1, 2); ok and
// finite as in to_static_filter_grasp (ok false: out of the contract's range;
// finite != 0: some value is inf or NaN).
template <class NT>
StaticVector3 unit_vector3(const Vector3<NT>& x, bool& ok, double& finite) {
  const double a = plain_value(x[0]), b = plain_value(x[1]), c = plain_value(x[2]);
  finite += a * 0.0 + b * 0.0 + c * 0.0;
  const double s = unit_scale(std::max({magnitude_bits(a), magnitude_bits(b), magnitude_bits(c)}), ok);
  return {a * s, b * s, c * s};
}

// The slice case of one contact the static bounds certify about m; nullopt
// when a sign is within its bound or the contact is outside the contract.
template <class NT>
std::optional<Reduction3Case> static_contact_case(const Contact3View<NT>& c, const StaticVector3& m) {
  bool ok = true;
  double finite = 0;
  if (c.form == Contact3::Form::Circular) {
    const StaticVector3 n = unit_vector3(c.n, ok, finite);
    const double mu = plain_value(c.mu);
    // !(a && b) also refuses a NaN mu.
    if (!ok || finite != 0.0 || !(mu >= 0.0 && mu <= StaticFilter3::kMaxFriction)) return std::nullopt;
    switch (static_sign(cone_crossing3(n, mu, m), StaticFilter3::kCrossing)) {
      case 1: return Reduction3Case::Planar;  // CircularWedge: the cone crosses P
      case -1: return Reduction3Case::ConeMissesPlane;  // CircularEmpty
      default: return std::nullopt;  // near tangent (or tangent): the next stage
    }
  }
  // One edge: a frictionless contact, on one closed side of P whatever m.
  if (c.edges.size() == 1) return Reduction3Case::ConeTouchesPlane;
  int above = 0, below = 0;
  for (const Vector3<NT>& edge : c.edges) {
    const StaticVector3 e = unit_vector3(edge, ok, finite);
    const int s = static_sign(edge_height3(e, m), StaticFilter3::kEdgeHeight);
    above += s > 0;
    below += s < 0;
  }
  if (!ok || finite != 0.0) return std::nullopt;
  if (above > 0 && below > 0) return Reduction3Case::Planar;  // PolyhedralWedge or PolyhedralRay
  // Every edge strictly on one side: PolyhedralEmpty. An edge within its
  // bound may be in P (an edge or a face touching P, or a crossing): the
  // next stage.
  if (above + below == static_cast<int>(c.edges.size())) return Reduction3Case::ConeMissesPlane;
  return std::nullopt;
}

}  // namespace detail

// The reduction's case as the static bounds certify it: CollinearContacts is
// never certified (a zero); a non-crossing case is that of some contact
// whose cone certainly does not cross P (not necessarily the first, which
// does not change the verdict: (a) holds contact by contact); Planar when
// every cone certainly crosses P; nullopt otherwise.
template <class NT>
std::optional<Reduction3Case> static_reduction3(const Grasp3View<NT>& g) {
  using detail::plain_value;
  std::uint64_t largest = 0;  // magnitude bits (detail::magnitude_bits)
  double finite = 0;
  for (const Contact3View<NT>& c : g.c)
    for (int k = 0; k < 3; ++k) {
      const double x = plain_value(c.p[k]);
      largest = std::max(largest, detail::magnitude_bits(x));
      finite += x * 0.0;
    }
  bool ok = true;
  const double s = detail::unit_scale(largest, ok);
  if (!ok || finite != 0.0) return std::nullopt;
  std::array<StaticVector3, 3> p;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) p[i][k] = plain_value(g.c[i].p[k]) * s;
  const StaticVector3 m = plane_normal3(p[0], p[1], p[2]);
  if (!certified_plane(m)) return std::nullopt;
  bool every_cone_crosses = true;
  for (const Contact3View<NT>& c : g.c) {
    const std::optional<Reduction3Case> kase = detail::static_contact_case(c, m);
    if (kase && *kase != Reduction3Case::Planar) return kase;
    every_cone_crosses &= kase.has_value();
  }
  if (every_cone_crosses) return Reduction3Case::Planar;
  return std::nullopt;
}

// The static stage of a reduction kernel: the verdict when the static
// reduction certifies a cone that does not cross P (not force closure);
// nullopt (the next stage) for the planar test and for what it cannot
// certify. It throws nothing.
template <class NT>
std::optional<bool> static_reduction3_verdict(const Grasp3View<NT>& g) {
  const std::optional<Reduction3Case> kase = static_reduction3(g);
  if (!kase || *kase == Reduction3Case::Planar) return std::nullopt;
  return false;
}

}  // namespace fc
