// The constructions behind the 3D corpus families (corpus/3d/
// degenerate_corpus3.hpp): seeded grasps whose degeneracy holds exactly, in
// integers and dyadic rationals, by construction. Each takes the generator
// and the cone form to build; each planted relation is stated where it is
// built, in grasp3_families.cpp.
//
// Tools the constructions share (exact, integer):
//   - a rational orthogonal frame u1, u2, u3 with |u_i| = s, from an integer
//     quaternion (a, b, c, d), s = a^2 + b^2 + c^2 + d^2: the contact plane
//     is spanned by u1 and u2, so its normal m is parallel to u3;
//   - in-plane directions w = x u1 + y u2 with x^2 + y^2 = z^2 (a
//     Pythagorean triple), so |w| = z s is an integer: a circular cone
//     n = a w + b u3 then has D = mu^2 |n|^2 |m|^2 - (1 + mu^2)(n . m)^2
//     = |m|^2 s^2 (mu^2 a^2 z^2 - b^2), whose sign is chosen exactly;
//   - symmetric pyramids about an axis: edges c*axis + h*u and c*axis - h*u
//     (and the same with a second side direction v), whose sum is a positive
//     multiple of the axis and every edge of which has e . axis > 0.
//
// Everything is drawn from std::mt19937_64 through integer arithmetic only,
// so a seed gives the same grasps on every platform.
#pragma once

#include <cstdint>
#include <random>

#include "corpus/3d/grasp3.hpp"

namespace fc {

class Rng3 {
 public:
  explicit Rng3(std::uint64_t seed) : rng_(seed) {}
  // A uniform integer in [lo, hi], by rejection (no std:: distribution, whose
  // output differs between standard libraries).
  std::int64_t integer(std::int64_t lo, std::int64_t hi) {
    const std::uint64_t span = static_cast<std::uint64_t>(hi - lo) + 1;
    const std::uint64_t limit = span == 0 ? 0 : (~std::uint64_t{0} / span) * span;
    std::uint64_t x;
    do x = rng_(); while (limit != 0 && x >= limit);
    return lo + static_cast<std::int64_t>(span == 0 ? x : x % span);
  }
  bool coin() { return integer(0, 1) == 1; }

 private:
  std::mt19937_64 rng_;
};

enum class ConeForm { Circular, Polyhedral };

// Contacts on one line. Never force closure: no contact force has a torque
// about that line.
Grasp3 collinear_grasp3(Rng3& rng, ConeForm form);

// One to three contacts whose cone the contact plane touches without
// crossing: D = 0 (circular), or exactly one edge in the plane and every
// other strictly on one side (polyhedral). Never force closure (see the .cpp).
Grasp3 tangent_grasp3(Rng3& rng, ConeForm form);

// One to three contacts whose cone misses the contact plane: D < 0, or every
// edge strictly on one side. Never force closure.
Grasp3 empty_grasp3(Rng3& rng, ConeForm form);

// One to three contacts whose cone axis lies in the contact plane: n . m = 0,
// or edges in mirror pairs through the plane (and possibly the in-plane axis
// itself), so the plane is a symmetry plane of the cone.
Grasp3 axis_in_plane_grasp3(Rng3& rng, ConeForm form);

// Contacts on faces of an axis-aligned box, two of them on opposite faces:
// axis-aligned inward normals (pyramid axes), two of them opposite.
Grasp3 box_grasp3(Rng3& rng, ConeForm form);

// Two contacts antipodal: p2 - p1 is a positive multiple of n1 and a negative
// one of n2 (for pyramids: of the sums of their edges).
Grasp3 antipodal_grasp3(Rng3& rng, ConeForm form);

// Three rational points on the sphere of radius 100 (inverse stereographic
// projection of rational parameters), inward normals -p, mu = 1120/6351; or
// pyramids of a few edges about -p.
Grasp3 on_sphere_grasp3(Rng3& rng, ConeForm form);

}  // namespace fc
