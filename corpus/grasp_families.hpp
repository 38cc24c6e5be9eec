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
// Everything is drawn from std::mt19937_64 (as corpus/seeded_twister.hpp,
// which seeds it lazily) through integer arithmetic only, each draw in a
// statement of its own (the order of a call's arguments is the compiler's),
// so a seed gives the same grasps on every platform. The numbers are worked
// out as SmallRational (corpus/small_rational.hpp), exact, and made GMP
// rationals once, in the grasp.
//
// With binary_inputs, every number is a dyadic rational of a few bits (no
// 1/3, no mu = 1120/6351): a precision of a few dozen bits then holds every
// input exactly, and an exact degeneracy survives rounding to it.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "corpus/grasp.hpp"
#include "corpus/small_rational.hpp"
#include "corpus/seeded_twister.hpp"

namespace fc {

enum class GraspFamily { Generic, SharedLine, ZeroTorque, Repeated, Concurrent, AtInfinity, OnBoundary };

class GraspGenerator {
 public:
  explicit GraspGenerator(std::uint64_t seed, bool binary_inputs = false)
      : rng_(seed), binary_inputs_(binary_inputs) {}

  Grasp next(GraspFamily family) {
    Grasp g;
    next(family, g);
    return g;
  }
  // The same grasp written into `out`, whose numbers' storage is reused (a
  // loop over many grasps then hardly allocates); out's other fields are reset.
  void next(GraspFamily family, Grasp& out) {
    switch (family) {
      case GraspFamily::Generic: return made(generic(), out);
      case GraspFamily::SharedLine: return made(shared_line(), out);
      case GraspFamily::ZeroTorque: return made(zero_torque(), out);
      case GraspFamily::Repeated: return made(repeated(), out);
      case GraspFamily::Concurrent: return made(concurrent(), out);
      case GraspFamily::AtInfinity: return made(at_infinity(), out);
      case GraspFamily::OnBoundary: return made(on_boundary(), out);
    }
    made(generic(), out);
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
  using Q = SmallRational;
  struct Point {
    Q x, y, nx, ny, mu;
  };
  using Points = std::array<Point, 3>;

  static void made(const Points& p, Grasp& g) {
    g.expected.reset();
    g.many.reset();
    for (int i = 0; i < 3; ++i) {
      Contact& c = g.contacts[i];
      c.form = Contact::Form::Normal;
      p[i].x.to(c.x);
      p[i].y.to(c.y);
      p[i].nx.to(c.nx);
      p[i].ny.to(c.ny);
      p[i].mu.to(c.mu);
      for (mpq_class* unused : {&c.lx, &c.ly, &c.rx, &c.ry})
        if (sgn(*unused) != 0) *unused = 0;
    }
  }

  // num / den in lowest terms; each draw is its own statement (see the top).
  Q draw_ratio(std::int64_t num_lo, std::int64_t num_hi, std::int64_t den_lo, std::int64_t den_hi, bool dyadic) {
    const std::int64_t den = integer(den_lo, den_hi);
    const std::int64_t num = integer(num_lo, num_hi);
    return Q::ratio(num, dyadic ? std::int64_t{1} << den : den);
  }
  Q small_rational() {  // a few bits: degeneracies stay exact and frequent
    return binary_inputs_ ? draw_ratio(-12, 12, 0, 2, true) : draw_ratio(-12, 12, 1, 4, false);
  }
  Q coordinate() {  // generic: 2^-16 grid in [-128, 128]
    return Q::ratio(integer(-(1 << 23), 1 << 23), std::int64_t{1} << 16);
  }
  Q mu() {
    static const std::int64_t table[][2] = {{1120, 6351}, {3, 4}, {1, 1}, {1, 2}, {1, 5}, {1, 20}, {7, 3}};
    static const std::int64_t binary[][2] = {{3, 4}, {1, 1}, {1, 2}, {1, 4}, {1, 8}, {3, 2}, {5, 2}};
    const auto& t = (binary_inputs_ ? binary : table)[integer(0, 6)];
    return Q::ratio(t[0], t[1]);
  }
  void normal(Q& nx, Q& ny) {
    std::int64_t x, y;
    do {
      x = integer(-4, 4);
      y = integer(-4, 4);
    } while (x == 0 && y == 0);
    nx = x;
    ny = y;
  }
  Point random_contact(bool generic_coords) {
    Point c;
    normal(c.nx, c.ny);
    if (generic_coords) {
      c.nx = coordinate();
      c.ny = coordinate();
      if (c.nx.sign() == 0 && c.ny.sign() == 0) c.nx = 1;
    }
    // The draws in the order the first generator's call made them in (its
    // compiler evaluated the arguments last to first): mu, then y, then x.
    c.mu = mu();
    c.y = generic_coords ? coordinate() : small_rational();
    c.x = generic_coords ? coordinate() : small_rational();
    return c;
  }
  static void edges(const Point& c, Q& lx, Q& ly, Q& rx, Q& ry) {
    lx = c.nx - c.mu * c.ny;
    ly = c.ny + c.mu * c.nx;
    rx = c.nx + c.mu * c.ny;
    ry = c.ny - c.mu * c.nx;
  }
  static Point with_normal(Q x, Q y, Q nx, Q ny, Q mu) { return Point{x, y, nx, ny, mu}; }
  // Shuffle so no family always puts its degeneracy on the same contacts.
  Points shuffled(Points g) {
    for (int i = 2; i > 0; --i) std::swap(g[i], g[integer(0, i)]);
    return g;
  }

  Points generic() {
    Points g;
    const Q m = mu();
    for (Point& c : g) {
      c = random_contact(true);
      c.mu = m;
    }
    return g;
  }

  Points shared_line() {
    Points g;
    const Q px = small_rational(), py = small_rational();
    Q dx, dy, nx, ny;
    normal(dx, dy);
    normal(nx, ny);
    if (integer(0, 1)) {  // the usual flat face: normal perpendicular to the line
      nx = -dy;
      ny = dx;
    }
    const Q m = mu();
    const int on_line = static_cast<int>(integer(2, 3));
    for (int i = 0; i < 3; ++i) {
      if (i < on_line) {
        const Q t = small_rational();
        g[i] = with_normal(px + t * dx, py + t * dy, nx, ny, m);
      } else {
        g[i] = random_contact(false);
        g[i].mu = m;
      }
    }
    // Parallel faces (a box, a hexagon): the third contact on a parallel line, opposite normal.
    if (on_line == 2 && integer(0, 1)) {
      const Q t = small_rational(), off = small_rational();
      g[2] = with_normal(px + t * dx + off * nx, py + t * dy + off * ny, -nx, -ny, m);
    }
    return shuffled(g);
  }

  Points zero_torque() {
    Points g;
    for (Point& c : g) c = random_contact(false);
    const int hits = static_cast<int>(integer(1, 3));
    for (int h = 0; h < hits; ++h) {
      const int i = static_cast<int>(integer(0, 2));
      const int j = (i + static_cast<int>(integer(1, 2))) % 3;
      Q lx, ly, rx, ry;
      edges(g[j], lx, ly, rx, ry);
      const bool left = integer(0, 1);
      const Q t = small_rational();
      g[j].x = g[i].x + t * (left ? lx : rx);
      g[j].y = g[i].y + t * (left ? ly : ry);
    }
    return g;
  }

  Points repeated() {
    Points g;
    for (Point& c : g) c = random_contact(false);
    const int i = static_cast<int>(integer(0, 2));
    const int j = (i + static_cast<int>(integer(1, 2))) % 3;
    if (integer(0, 1)) {
      g[j] = g[i];
    } else {
      g[j].x = g[i].x;
      g[j].y = g[i].y;
    }
    if (integer(0, 3) == 0) g[3 - i - j] = g[i];
    return g;
  }

  // t in [1, 12] / [1, 3] (binary inputs: / 2^[0, 1]), drawn denominator first.
  Q small_positive(std::int64_t num_hi) {
    return binary_inputs_ ? draw_ratio(1, num_hi, 0, 1, true) : draw_ratio(1, num_hi, 1, 3, false);
  }

  Points concurrent() {
    Points g;
    const Q xx = small_rational(), xy = small_rational();
    const Q m = mu();
    for (Point& c : g) {
      c = random_contact(false);
      c.mu = m;
      Q lx, ly, rx, ry;
      edges(c, lx, ly, rx, ry);
      const int which = static_cast<int>(integer(0, 2));  // left edge, right edge or normal
      const Q dx = which == 0 ? lx : which == 1 ? rx : c.nx;
      const Q dy = which == 0 ? ly : which == 1 ? ry : c.ny;
      const Q t = small_positive(12);
      c.x = xx - t * dx;  // the line of action of d through c passes through (xx, xy)
      c.y = xy - t * dy;
    }
    return g;
  }

  Points at_infinity() {
    Points g;
    for (Point& c : g) c = random_contact(false);
    const int hits = static_cast<int>(integer(1, 3));
    for (int h = 0; h < hits; ++h) {
      Point& c = g[integer(0, 2)];
      if (integer(0, 5) == 0) {  // every wrench of a contact at the origin has zero torque
        c.x = 0;
        c.y = 0;
        continue;
      }
      Q lx, ly, rx, ry;
      edges(c, lx, ly, rx, ry);
      const bool left = integer(0, 1);  // a cone edge: the normal is no primitive wrench
      const Q& dx = left ? lx : rx;
      const Q& dy = left ? ly : ry;
      const Q t = small_rational();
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
  Points on_boundary() {
    const Q xx = small_rational(), xy = small_rational();
    const Q m = mu();
    const int turn = integer(0, 1) ? 1 : -1;  // the planted edge is the right (1) or the left (-1) one
    Q dx[3], dy[3];
    do {
      normal(dx[0], dy[0]);
      normal(dx[1], dy[1]);
    } while ((dx[0] * dy[1] - dy[0] * dx[1]).sign() == 0);
    const Q a = small_positive(4), b = small_positive(4);
    dx[2] = -(a * dx[0] + b * dx[1]);  // d0, d1, d2 positively span the plane
    dy[2] = -(a * dy[0] + b * dy[1]);
    Points g;
    for (int i = 0; i < 3; ++i) {
      const Q t = small_positive(4);
      // n = d + turn mu rot90(d) makes n - turn mu rot90(n) = (1 + mu^2) d: the
      // planted edge; the other edge lies 2 atan(mu) beyond it, on the same side for all.
      g[i] = with_normal(xx - t * dx[i], xy - t * dy[i], dx[i] - Q(turn) * m * dy[i], dy[i] + Q(turn) * m * dx[i], m);
    }
    return shuffled(g);
  }

  SeededTwister rng_;
  bool binary_inputs_;
};

}  // namespace fc
