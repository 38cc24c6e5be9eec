// hull-exact for spatial grasps: the exact reference verdict of a
// three-contact 3D grasp (docs/input.md, "3D grasps"), straight from the
// definition: force closure iff the primitive wrenches (f, p x f) of the
// three friction cones positively span R^6. It shares nothing with the
// Prop. 5 reduction (no slicing by the contact plane, no planar test, no
// dual points): it works in R^6 with exact rationals throughout.
//
// The cases, each a named step (HullExact3Step):
//   Collinear     the three contact points are collinear or coincide
//                 (exact cross product): never force closure. Proof: let L be
//                 a line through q with direction d containing every p_i (any
//                 d if the points coincide). The functional
//                 (f, tau) -> d . (tau - q x f), the torque about L, is
//                 d . ((p_i - q) x f) = 0 on every wrench, as p_i - q is
//                 parallel to d; so all wrenches lie in a hyperplane.
//   PolyhedralLp  every cone is polyhedral: the wrenches of the edges are a
//                 finite set, decided exactly by kernels/3d/positive_span6.hpp
//                 (rank 6 and a strictly positive zero combination).
//   OneSided      a cone lies in a closed half-space bounded by the contact
//                 plane (tangent to it, or missing it): never force closure,
//                 see one_sided_cone() below for the proof.
//   Sandwich      every circular cone replaced by a verified rational
//                 inscribed pyramid (force closure of that grasp implies
//                 force closure) and by a circumscribed one (non force
//                 closure of that grasp implies non force closure),
//                 kernels/3d/cone_sandwich.hpp, refined through 8, 16, 32,
//                 64, 128 edges until one of the two implications fires.
//   Undecided     none of the above settled it (the sandwich never closed and
//                 no cone is one-sided): the reference prints `?`. These are
//                 grasps on (or within the last pyramid's gap of) the
//                 boundary with a curved cone where it matters, and grasps
//                 whose friction is so small (about mu < 1e-14) that the
//                 double-placed pyramids cannot keep their margin and fail
//                 their exact checks (HullExact3Stats::unverified_pyramids).
//
// Cost (thread CPU time a grasp, g++ 12 -O2, the seeded generic grasps of
// tests/test_3d_hull_exact.cpp "time per grasp", spread of a few runs on a
// shared machine): polyhedral K = 4 0.16-0.21 ms, K = 16 0.32-0.44 ms;
// circular 0.32-0.47 ms (0.47-0.68 ms on the two thirds that the sandwich
// decides, nearly all at 8 edges; the rest are one-sided). For scale, lp6
// takes about 0.03 ms, qhull6 0.2 ms (12 points) to 12 ms (48 points).
//
// Thread safe: no state outside the call (stats are the caller's).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "corpus/3d/grasp3.hpp"
#include "kernels/3d/positive_span6.hpp"
#include "kernels/evaluate.hpp"

namespace fc {

enum class HullExact3Step : std::uint8_t { Collinear, PolyhedralLp, OneSided, Sandwich, Undecided };

// The sandwich's refinement levels, in order.
inline constexpr std::array<int, 5> kSandwichFacets = {8, 16, 32, 64, 128};

struct HullExact3Stats {
  std::uint64_t grasps = 0;
  std::uint64_t collinear = 0;
  std::uint64_t polyhedral_lp = 0;
  std::uint64_t one_sided = 0;
  std::array<std::uint64_t, kSandwichFacets.size()> sandwich{};  // decided at level i
  std::uint64_t undecided = 0;
  // Pyramids whose exact verification failed (that side unusable at that
  // level); a diagnostic, not a verdict.
  std::uint64_t unverified_pyramids = 0;
};

struct HullExact3Options {
  // Try the one-sided argument before the sandwich (it is exact and cheap,
  // and a tangent cone would otherwise run every level in vain). Off: only
  // after the sandwich failed, which lets the tests see the sandwich alone.
  bool one_sided_first = true;
  // The last sandwich level used (a prefix of kSandwichFacets).
  int max_facets = 128;
};

Verdict hull_exact3d(const Grasp3& g, HullExact3Stats* stats = nullptr);
Verdict hull_exact3d(const Grasp3& g, const HullExact3Options& options, HullExact3Stats* stats = nullptr);

// The pieces, for the tests.
bool contacts_collinear(const Grasp3& g);
// Contact `i`'s cone lies in a closed half-space bounded by the plane of the
// (non-collinear) contacts.
bool one_sided_cone(const Grasp3& g, int i);
// The exact wrenches (e, p x e) of a grasp whose cones are all polyhedral
// (a circular contact contributes nothing).
std::vector<Wrench6Q> polyhedral_wrenches6(const Grasp3& g);

}  // namespace fc
