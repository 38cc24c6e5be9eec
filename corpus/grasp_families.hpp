// Seeded grasp generators, exact by construction: a generic family (random
// rational contacts, no planted degeneracy) and degenerate families in which
// the degeneracy holds in rationals, not approximately:
//
//   SharedLine   two or three contacts on one line with equal normals (paper
//                Fig. 8): collinear dual points, lower-dimensional hulls;
//   ZeroTorque   a contact j placed so that p_j - p_i is parallel to one of
//                j's own cone edges: that wrench has zero torque about
//                contact i (a dual point at infinity when i is the origin);
//   Repeated     a contact repeated, with the same or another normal
//                (co-punctual wrenches, identical dual points);
//   Concurrent   lines of action of one edge per contact through one point
//                (the force-closure boundary);
//   OnBoundary   exactly on the force-closure boundary: one edge per contact
//                with its line of action through one point X, the three
//                directions positively spanning the plane, every other edge
//                turning the same way about X (not force closure; force
//                closure for any larger friction);
//   AtInfinity   lines of action of one to three wrenches through the
//                coordinate origin, sometimes a contact at the origin itself:
//                wrenches of exactly zero torque, dual points at infinity.
//
// Everything is drawn from std::mt19937_64 through integer arithmetic only,
// so a seed gives the same grasps on every platform.
//
// With binary_inputs, every number is a dyadic rational of a few bits (no
// 1/3, no mu = 1120/6351): a precision of a few dozen bits then holds every
// input exactly, and an exact degeneracy survives rounding to it.
#pragma once

#include <gmpxx.h>

#include <cstdint>
#include <random>
#include <vector>

#include "corpus/grasp.hpp"

namespace fc {

enum class GraspFamily { Generic, SharedLine, ZeroTorque, Repeated, Concurrent, AtInfinity, OnBoundary };

class GraspGenerator {
 public:
  explicit GraspGenerator(std::uint64_t seed, bool binary_inputs = false)
      : rng_(seed), binary_inputs_(binary_inputs) {}

  Grasp next(GraspFamily family) {
    switch (family) {
      case GraspFamily::Generic: return generic();
      case GraspFamily::SharedLine: return shared_line();
      case GraspFamily::ZeroTorque: return zero_torque();
      case GraspFamily::Repeated: return repeated();
      case GraspFamily::Concurrent: return concurrent();
      case GraspFamily::AtInfinity: return at_infinity();
      case GraspFamily::OnBoundary: return on_boundary();
    }
    return generic();
  }

  // A uniform integer in [lo, hi], by rejection (no std:: distribution, whose
  // output differs between standard libraries).
  std::int64_t integer(std::int64_t lo, std::int64_t hi) {
    const std::uint64_t span = static_cast<std::uint64_t>(hi - lo) + 1;
    const std::uint64_t limit = span == 0 ? 0 : (~std::uint64_t{0} / span) * span;
    std::uint64_t x;
    do x = rng_(); while (limit != 0 && x >= limit);
    return lo + static_cast<std::int64_t>(span == 0 ? x : x % span);
  }

 private:
  // GMP requires canonical rationals; mpq_class(num, den) does not reduce.
  static mpq_class ratio(std::int64_t num, std::int64_t den) {
    mpq_class q(static_cast<long>(num), static_cast<long>(den));
    q.canonicalize();
    return q;
  }
  mpq_class small_rational() {  // a few bits: degeneracies stay exact and frequent
    return binary_inputs_ ? ratio(integer(-12, 12), 1 << integer(0, 2)) : ratio(integer(-12, 12), integer(1, 4));
  }
  mpq_class coordinate() {  // generic: 2^-16 grid in [-128, 128]
    mpq_class q(mpz_class(static_cast<long>(integer(-(1 << 23), 1 << 23))), mpz_class(1) << 16);
    q.canonicalize();
    return q;
  }
  mpq_class mu() {
    static const long table[][2] = {{1120, 6351}, {3, 4}, {1, 1}, {1, 2}, {1, 5}, {1, 20}, {7, 3}};
    static const long binary[][2] = {{3, 4}, {1, 1}, {1, 2}, {1, 4}, {1, 8}, {3, 2}, {5, 2}};
    const auto& t = (binary_inputs_ ? binary : table)[integer(0, 6)];
    return ratio(t[0], t[1]);
  }
  void normal(mpq_class& nx, mpq_class& ny) {
    do {
      nx = integer(-4, 4);
      ny = integer(-4, 4);
    } while (nx == 0 && ny == 0);
  }
  Contact random_contact(bool generic_coords) {
    mpq_class nx, ny;
    normal(nx, ny);
    if (generic_coords) {
      nx = coordinate();
      ny = coordinate();
      if (nx == 0 && ny == 0) nx = 1;
    }
    return Contact::with_normal(generic_coords ? coordinate() : small_rational(),
                                generic_coords ? coordinate() : small_rational(), nx, ny, mu());
  }
  static void edges(const Contact& c, mpq_class& lx, mpq_class& ly, mpq_class& rx, mpq_class& ry) {
    lx = c.nx - c.mu * c.ny;
    ly = c.ny + c.mu * c.nx;
    rx = c.nx + c.mu * c.ny;
    ry = c.ny - c.mu * c.nx;
  }
  // Shuffle so no family always puts its degeneracy on the same contacts.
  Grasp shuffled(Grasp g) {
    for (int i = 2; i > 0; --i) std::swap(g.contacts[i], g.contacts[integer(0, i)]);
    return g;
  }

  Grasp generic() {
    Grasp g;
    const mpq_class m = mu();
    for (Contact& c : g.contacts) {
      c = random_contact(true);
      c.mu = m;
    }
    return g;
  }

  Grasp shared_line() {
    Grasp g;
    const mpq_class px = small_rational(), py = small_rational();
    mpq_class dx, dy, nx, ny;
    normal(dx, dy);
    normal(nx, ny);
    if (integer(0, 1)) {  // the usual flat face: normal perpendicular to the line
      nx = -dy;
      ny = dx;
    }
    const mpq_class m = mu();
    const int on_line = static_cast<int>(integer(2, 3));
    for (int i = 0; i < 3; ++i) {
      if (i < on_line) {
        const mpq_class t = small_rational();
        g.contacts[i] = Contact::with_normal(px + t * dx, py + t * dy, nx, ny, m);
      } else {
        g.contacts[i] = random_contact(false);
        g.contacts[i].mu = m;
      }
    }
    // Parallel faces (a box, a hexagon): the third contact on a parallel line, opposite normal.
    if (on_line == 2 && integer(0, 1)) {
      const mpq_class t = small_rational(), off = small_rational();
      g.contacts[2] = Contact::with_normal(px + t * dx + off * nx, py + t * dy + off * ny, -nx, -ny, m);
    }
    return shuffled(g);
  }

  Grasp zero_torque() {
    Grasp g;
    for (Contact& c : g.contacts) c = random_contact(false);
    const int hits = static_cast<int>(integer(1, 3));
    for (int h = 0; h < hits; ++h) {
      const int i = static_cast<int>(integer(0, 2));
      const int j = (i + static_cast<int>(integer(1, 2))) % 3;
      mpq_class lx, ly, rx, ry;
      edges(g.contacts[j], lx, ly, rx, ry);
      const bool left = integer(0, 1);
      const mpq_class t = small_rational();
      g.contacts[j].x = g.contacts[i].x + t * (left ? lx : rx);
      g.contacts[j].y = g.contacts[i].y + t * (left ? ly : ry);
    }
    return g;
  }

  Grasp repeated() {
    Grasp g;
    for (Contact& c : g.contacts) c = random_contact(false);
    const int i = static_cast<int>(integer(0, 2));
    const int j = (i + static_cast<int>(integer(1, 2))) % 3;
    if (integer(0, 1)) {
      g.contacts[j] = g.contacts[i];
    } else {
      g.contacts[j].x = g.contacts[i].x;
      g.contacts[j].y = g.contacts[i].y;
    }
    if (integer(0, 3) == 0) g.contacts[3 - i - j] = g.contacts[i];
    return g;
  }

  Grasp concurrent() {
    Grasp g;
    const mpq_class xx = small_rational(), xy = small_rational();
    const mpq_class m = mu();
    for (Contact& c : g.contacts) {
      c = random_contact(false);
      c.mu = m;
      mpq_class lx, ly, rx, ry;
      edges(c, lx, ly, rx, ry);
      const int which = static_cast<int>(integer(0, 2));  // left edge, right edge or normal
      const mpq_class& dx = which == 0 ? lx : which == 1 ? rx : c.nx;
      const mpq_class& dy = which == 0 ? ly : which == 1 ? ry : c.ny;
      const mpq_class t = ratio(integer(1, 12), binary_inputs_ ? 1 << integer(0, 1) : integer(1, 3));
      c.x = xx - t * dx;  // the line of action of d through c passes through (xx, xy)
      c.y = xy - t * dy;
    }
    return g;
  }

  Grasp at_infinity() {
    Grasp g;
    for (Contact& c : g.contacts) c = random_contact(false);
    const int hits = static_cast<int>(integer(1, 3));
    for (int h = 0; h < hits; ++h) {
      Contact& c = g.contacts[integer(0, 2)];
      if (integer(0, 5) == 0) {  // every wrench of a contact at the origin has zero torque
        c.x = 0;
        c.y = 0;
        continue;
      }
      mpq_class lx, ly, rx, ry;
      edges(c, lx, ly, rx, ry);
      const bool left = integer(0, 1);  // a cone edge: the normal is no primitive wrench
      const mpq_class& dx = left ? lx : rx;
      const mpq_class& dy = left ? ly : ry;
      const mpq_class t = small_rational();
      c.x = t * dx;  // p parallel to d: torque p x d = 0
      c.y = t * dy;
    }
    return g;
  }

  // The wrenches with no torque about X form a plane through the origin that
  // holds the three planted edges' wrenches, whose forces positively span
  // the plane: the origin is in the relative interior of their triangle.
  // Every other edge has torque of one sign about X, so that plane supports
  // the hull of all six: the origin is on its boundary.
  Grasp on_boundary() {
    const mpq_class xx = small_rational(), xy = small_rational();
    const mpq_class m = mu();
    const int turn = integer(0, 1) ? 1 : -1;  // the planted edge is the right (1) or the left (-1) one
    mpq_class dx[3], dy[3];
    do {
      normal(dx[0], dy[0]);
      normal(dx[1], dy[1]);
    } while (sgn(mpq_class(dx[0] * dy[1] - dy[0] * dx[1])) == 0);
    auto small_positive = [&] { return ratio(integer(1, 4), binary_inputs_ ? 1 << integer(0, 1) : integer(1, 3)); };
    const mpq_class a = small_positive(), b = small_positive();
    dx[2] = -(a * dx[0] + b * dx[1]);  // d0, d1, d2 positively span the plane
    dy[2] = -(a * dy[0] + b * dy[1]);
    Grasp g;
    for (int i = 0; i < 3; ++i) {
      const mpq_class t = small_positive();
      // n = d + turn mu rot90(d) makes n - turn mu rot90(n) = (1 + mu^2) d: the
      // planted edge; the other edge lies 2 atan(mu) beyond it, on the same side for all.
      g.contacts[i] = Contact::with_normal(xx - t * dx[i], xy - t * dy[i], dx[i] - turn * m * dy[i],
                                           dy[i] + turn * m * dx[i], m);
    }
    return shuffled(g);
  }

  std::mt19937_64 rng_;
  bool binary_inputs_;
};

}  // namespace fc
