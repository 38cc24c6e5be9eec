// The NS three-contact force-closure test (paper Sec. 3, steps 1-5), written
// once over the number type NT and the dual-plane model (dual_plane.hpp):
//   ns_force_closure<PaperDualPlane>(g)        the paper's implementation
//   ns_force_closure<HomogeneousDualPlane>(g)  the division-free variant
// A grasp on the force-closure boundary is not in force closure. Any contact
// may serve as the origin (`origin`); the verdict does not depend on it, which
// the tests check exactly.
#pragma once

#include <array>

#include "kernels/cone_grasp.hpp"
#include "kernels/ns/dual_plane.hpp"
#include "kernels/ns/four_point_hull.hpp"
#include "kernels/ns/segment_meets_hull.hpp"
#include "predicates/static_filter_double.hpp"

namespace fc {

// How steps 2 and 4 grouped the dual points about the origin contact.
enum class NsGrouping {
  OneSided,  // step 2: all four torques >= 0 or all <= 0; not force closure
  TwoTwo,    // two non-negative, two negative: u, v join the non-negative ones
  ThreeOne,  // three non-negative, one negative: u non-negative, -v negative
  OneThree,  // one non-negative, three negative: likewise, hull of the negatives
};

// Steps 1-4: the four dual points whose hull step 5 builds, and the segment.
template <class P>
struct NsDualConfiguration {
  NsGrouping grouping = NsGrouping::OneSided;
  std::array<P, 4> hull;
  std::array<P, 2> segment;
};

template <class Plane, class NT>
NsDualConfiguration<typename Plane::template Point<NT>> ns_dual_configuration(const ConeGrasp<NT>& g,
                                                                               int origin) {
  using P = typename Plane::template Point<NT>;
  NsDualConfiguration<P> out;
  const ConeContact<NT>& o = g.c[origin];
  const ConeContact<NT>& c1 = g.c[(origin + 1) % 3];
  const ConeContact<NT>& c2 = g.c[(origin + 2) % 3];

  // Step 1: the origin contact's wrenches u, v have zero torque.
  // Step 2: torques of the other four primitive wrenches about it.
  const NT d1x = c1.x - o.x, d1y = c1.y - o.y;
  const NT d2x = c2.x - o.x, d2y = c2.y - o.y;
  const NT* fx[4] = {&c1.lx, &c1.rx, &c2.lx, &c2.rx};
  const NT* fy[4] = {&c1.ly, &c1.ry, &c2.ly, &c2.ry};
  const NT tau[4] = {cross2(d1x, d1y, c1.lx, c1.ly), cross2(d1x, d1y, c1.rx, c1.ry),
                     cross2(d2x, d2y, c2.lx, c2.ly), cross2(d2x, d2y, c2.rx, c2.ry)};
  int s[4];
  int positive = 0, negative = 0;
  for (int i = 0; i < 4; ++i) {
    s[i] = sign(tau[i]);
    positive += s[i] > 0;
    negative += s[i] < 0;
  }
  // All torques of one sign (zero allowed): all six wrenches lie in a closed
  // half-space tau >= 0 or tau <= 0.
  if (positive == 0 || negative == 0) return out;

  // Step 3: dual points; a zero torque gives a positive point at infinity.
  // Step 4: label u, v so that four points share a sign.
  const int non_negative = 4 - negative;
  int nh = 0, ns = 0;
  if (non_negative == 2) {
    out.grouping = NsGrouping::TwoTwo;
    out.hull[nh++] = Plane::at_infinity(o.lx, o.ly);  // u positive
    out.hull[nh++] = Plane::at_infinity(o.rx, o.ry);  // v positive
    for (int i = 0; i < 4; ++i) {
      P d = Plane::dual_point(*fx[i], *fy[i], tau[i], s[i]);
      if (s[i] >= 0) out.hull[nh++] = d; else out.segment[ns++] = d;
    }
  } else {
    const bool hull_is_negative = non_negative == 1;
    out.grouping = hull_is_negative ? NsGrouping::OneThree : NsGrouping::ThreeOne;
    P u = Plane::at_infinity(o.lx, o.ly);
    P minus_v = Plane::at_infinity(NT(-o.rx), NT(-o.ry));
    out.hull[nh++] = hull_is_negative ? minus_v : u;
    out.segment[ns++] = hull_is_negative ? u : minus_v;
    for (int i = 0; i < 4; ++i) {
      P d = Plane::dual_point(*fx[i], *fy[i], tau[i], s[i]);
      if ((s[i] < 0) == hull_is_negative) out.hull[nh++] = d; else out.segment[ns++] = d;
    }
  }
  return out;
}

template <class Plane, class NT>
bool ns_force_closure(const ConeGrasp<NT>& g, int origin = 0) {
  const auto config = ns_dual_configuration<Plane>(g, origin);
  if (config.grouping == NsGrouping::OneSided) return false;
  // Step 5: does the segment meet the four-point hull's relative interior?
  const DualHull h = four_point_hull(config.hull);
  return segment_meets_hull<Plane>(config.hull, h, config.segment[0], config.segment[1]);
}

}  // namespace fc

namespace fc {

// The kernels as function objects, for evaluate<Policy>(kernel, grasp).
struct NsKernel {
  template <class NT>
  bool operator()(const ConeGrasp<NT>& g) const { return ns_force_closure<PaperDualPlane>(g); }
};
struct NsHomogeneousKernel {
  static constexpr bool division_free = true;  // every sign is a polynomial's
  // Its generic path takes only torque and orientation signs, the ones
  // predicates/static_filter_double.hpp bounds.
  static constexpr bool static_filter = true;
  // Finite, in-range control flow for any sign sequence (argued in
  // predicates/static_filter_double.hpp): the static stage runs it no-throw.
  static constexpr bool static_filter_no_throw = true;
  // Every predicate is homogeneous in each dual point and survives the map
  // diag(1, 1, L); the interior point s1 + s2 may move within ri(s), which
  // Algorithm 2 allows: the verdict is the same on integer-scaled input.
  static constexpr bool exact_on_integers = true;
  template <class NT>
  bool operator()(const ConeGrasp<NT>& g) const { return ns_force_closure<HomogeneousDualPlane>(g); }
};

}  // namespace fc
