#include "corpus/test_objects.hpp"

#include <gmp.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace fc {
namespace {

// Piece index and local parameter: t in [0, 1) -> (i, s) with s in [0, 1),
// or, from the left, t in (0, 1] -> (i, s) with s in (0, 1].
struct Local {
  int piece;
  mpq_class s;
};

Local locate(const mpq_class& t, int m, bool from_left) {
  const mpq_class mt = t * m;
  mpz_class i;
  if (from_left)
    mpz_cdiv_q(i.get_mpz_t(), mt.get_num_mpz_t(), mt.get_den_mpz_t());
  else
    mpz_fdiv_q(i.get_mpz_t(), mt.get_num_mpz_t(), mt.get_den_mpz_t());
  long piece = i.get_si();
  if (from_left) --piece;
  return {static_cast<int>(piece), mt - piece};
}

void check_range(const mpq_class& t, bool from_left) {
  const bool ok = from_left ? (t > 0 && t <= 1) : (t >= 0 && t < 1);
  if (!ok)
    throw std::domain_error(std::string("test object parameter t outside ") +
                            (from_left ? "(0, 1]" : "[0, 1)"));
}

// The exact direction (nx, ny), reduced to its primitive integer vector and
// scaled by a power of two so that the larger |component| is in [1/2, 1).
void scale_normal(mpq_class& nx, mpq_class& ny) {
  if (nx == 0 && ny == 0) throw std::logic_error("test object: zero normal");
  mpz_class l;
  mpz_lcm(l.get_mpz_t(), nx.get_den_mpz_t(), ny.get_den_mpz_t());
  mpz_class a = nx.get_num() * (l / nx.get_den());
  mpz_class b = ny.get_num() * (l / ny.get_den());
  mpz_class g;
  mpz_gcd(g.get_mpz_t(), a.get_mpz_t(), b.get_mpz_t());
  a /= g;
  b /= g;
  const mpz_class big = std::max(abs(a), abs(b));
  const mp_bitcnt_t e = mpz_sizeinbase(big.get_mpz_t(), 2);  // 2^(e-1) <= big < 2^e
  mpz_class den = 1;
  den <<= e;
  nx = mpq_class(a, den);
  ny = mpq_class(b, den);
  nx.canonicalize();
  ny.canonicalize();
}

// Quarter arc u in [0, 1]: the unit-circle point ((1-u^2)/(1+u^2),
// 2u/(1+u^2)) and the inward direction -(1-u^2, 2u), both turned by q
// quarter turns (x, y) -> (-y, x).
void circle_piece(int q, const mpq_class& u, mpq_class& cx, mpq_class& cy, mpq_class& dx,
                  mpq_class& dy) {
  const mpq_class u2 = u * u;
  const mpq_class d = 1 + u2;
  cx = (1 - u2) / d;
  cy = 2 * u / d;
  dx = u2 - 1;
  dy = -2 * u;
  for (int k = 0; k < (q & 3); ++k) {
    mpq_class tmp = -cy;
    cy = cx;
    cx = std::move(tmp);
    tmp = -dy;
    dy = dx;
    dx = std::move(tmp);
  }
}

void evaluate(const TestObject& o, const Local& loc, mpq_class& x, mpq_class& y, mpq_class* nx,
              mpq_class* ny) {
  const int m = o.pieces();
  const int i = loc.piece;
  const mpq_class& s = loc.s;
  switch (o.kind) {
    case TestObject::Kind::Conic: {
      mpq_class cx, cy, dx, dy;
      circle_piece(i, s, cx, cy, dx, dy);
      x = o.semi_x * cx;
      y = o.semi_y * cy;
      // The ellipse is diag(a, b) applied to the unit circle; normals map by
      // the inverse transpose diag(1/a, 1/b), i.e. direction (b*dx, a*dy).
      if (nx) {
        *nx = o.semi_y * dx;
        *ny = o.semi_x * dy;
      }
      break;
    }
    case TestObject::Kind::QuadraticSpline: {
      // Segment i of the closed uniform quadratic B-spline, control points
      // P0, P1, P2 = P[i], P[i+1], P[i+2] (indices mod m):
      //   p(s)  = (1-s)^2/2 P0 + (1/2 + s - s^2) P1 + s^2/2 P2
      //   p'(s) = (P1 - P0) + s (P0 - 2 P1 + P2)
      // It runs from the midpoint of P0P1 to the midpoint of P1P2, tangent to
      // the control polygon there, so consecutive segments join with a common
      // tangent. Counterclockwise, so rot90(p') points inside.
      const RationalPoint& p0 = o.control_points[i];
      const RationalPoint& p1 = o.control_points[(i + 1) % m];
      const RationalPoint& p2 = o.control_points[(i + 2) % m];
      const mpq_class s2 = s * s;
      const mpq_class b0 = (1 - 2 * s + s2) / 2;
      const mpq_class b1 = mpq_class(1, 2) + s - s2;
      const mpq_class b2 = s2 / 2;
      x = b0 * p0.first + b1 * p1.first + b2 * p2.first;
      y = b0 * p0.second + b1 * p1.second + b2 * p2.second;
      if (nx) {
        const mpq_class tx = (p1.first - p0.first) + s * (p0.first - 2 * p1.first + p2.first);
        const mpq_class ty = (p1.second - p0.second) + s * (p0.second - 2 * p1.second + p2.second);
        *nx = -ty;
        *ny = tx;
      }
      break;
    }
    case TestObject::Kind::Polygon: {
      const RationalPoint& v0 = o.vertices[i];
      const RationalPoint& v1 = o.vertices[(i + 1) % m];
      const mpq_class ex = v1.first - v0.first, ey = v1.second - v0.second;
      x = v0.first + s * ex;
      y = v0.second + s * ey;
      if (nx) {  // counterclockwise: rot90 of the edge points inside
        *nx = -ey;
        *ny = ex;
      }
      break;
    }
  }
  if (nx) scale_normal(*nx, *ny);
}

std::vector<RationalPoint> points(std::initializer_list<std::pair<long, long>> xy) {
  std::vector<RationalPoint> out;
  out.reserve(xy.size());
  for (const auto& [x, y] : xy) out.emplace_back(mpq_class(x), mpq_class(y));
  return out;
}

TestObject conic(std::string name, std::string description, long a, long b) {
  TestObject o;
  o.name = std::move(name);
  o.description = std::move(description);
  o.kind = TestObject::Kind::Conic;
  o.is_convex = true;
  o.semi_x = a;
  o.semi_y = b;
  return o;
}

TestObject spline(std::string name, std::string description, bool convex,
                  std::vector<RationalPoint> control) {
  TestObject o;
  o.name = std::move(name);
  o.description = std::move(description);
  o.kind = TestObject::Kind::QuadraticSpline;
  o.is_convex = convex;
  o.control_points = std::move(control);
  return o;
}

TestObject polygon(std::string name, std::string description, std::vector<RationalPoint> v) {
  TestObject o;
  o.name = std::move(name);
  o.description = std::move(description);
  o.kind = TestObject::Kind::Polygon;
  o.is_polygon = true;
  o.is_convex = true;
  o.vertices = std::move(v);
  return o;
}

std::vector<TestObject> build_objects() {
  std::vector<TestObject> v;
  v.push_back(conic("a-circle",
                    "circle of radius 250 about the origin, four rational quarter arcs", 250, 250));
  v.push_back(conic("b-ellipse",
                    "ellipse with semi-axes 300 and 170, affine image of the rational circle",
                    300, 170));
  // Control points: the superellipse |x/280|^4 + |y/200|^4 = 1 at angles
  // 2*pi*j/16 (x = 280 sgn(c)|c|^(1/2), y = 200 sgn(s)|s|^(1/2)), rounded to
  // integers; the control polygon is strictly convex, so is the curve.
  v.push_back(spline("c-superellipse",
                     "convex rounded rectangle, quadratic B-spline on 16 superellipse points",
                     true,
                     points({{280, 0}, {269, 124}, {235, 168}, {173, 192},
                             {0, 200}, {-173, 192}, {-235, 168}, {-269, 124},
                             {-280, 0}, {-269, -124}, {-235, -168}, {-173, -192},
                             {0, -200}, {173, -192}, {235, -168}, {269, -124}})));
  // Drawn by hand: two lobes of half-height ~150 joined by a waist of
  // half-height 90 (the curve's point nearest the origin above is (0, 90)).
  v.push_back(spline("d-peanut",
                     "smooth non-convex peanut with a waist, quadratic B-spline on 16 points",
                     false,
                     points({{292, 0}, {282, 110}, {200, 170}, {80, 100},
                             {0, 80}, {-80, 100}, {-200, 170}, {-282, 110},
                             {-292, 0}, {-282, -110}, {-200, -170}, {-80, -100},
                             {0, -80}, {80, -100}, {200, -170}, {282, -110}})));
  // Control points: (1.1 r cos th, r sin th) at th = 2*pi*j/32, rounded, for
  // r(th) = 210 + 55 cos(2th+0.4) + 45 cos(3th+1.3) + 30 sin(5th+0.2) + 12 cos(7th).
  v.push_back(spline("e-blob",
                     "complex free-form blob, quadratic B-spline on 32 points of a Fourier curve",
                     false,
                     points({{320, 0}, {285, 52}, {212, 80}, {144, 88},
                             {103, 94}, {81, 110}, {65, 142}, {42, 190},
                             {0, 232}, {-51, 233}, {-86, 189}, {-106, 144},
                             {-143, 130}, {-208, 126}, {-261, 98}, {-269, 49},
                             {-254, 0}, {-251, -45}, {-256, -97}, {-239, -145},
                             {-190, -173}, {-128, -174}, {-69, -151}, {-25, -114},
                             {0, -87}, {23, -103}, {73, -161}, {151, -205},
                             {217, -197}, {248, -151}, {269, -101}, {302, -55}})));
  // Control points: an outer arc (radius ~260, a 3-lobed wobble), an end cap,
  // an inner arc (radius 115, off-centre) back, a second cap, the whole
  // turned by 25 degrees and rounded: a thick C whose mouth is ~60 wide.
  v.push_back(spline("f-hook",
                     "complex free-form C-shaped hook (not star-shaped), quadratic B-spline on 32 points",
                     false,
                     points({{-112, -206}, {-34, -235}, {57, -235}, {143, -195},
                             {202, -125}, {230, -47}, {241, 31}, {236, 110},
                             {198, 183}, {125, 229}, {34, 235}, {-51, 212},
                             {-129, 176}, {-202, 125}, {-255, 52}, {-201, 23},
                             {-92, 48}, {-75, 83}, {-46, 111}, {-10, 127},
                             {30, 131}, {68, 122}, {100, 101}, {122, 70},
                             {131, 33}, {127, -5}, {110, -40}, {81, -68},
                             {45, -85}, {5, -89}, {-33, -79}, {-99, -167}})));
  // Control points: radius 300 at angles 2*pi*j/8 and 140 half-way between,
  // rounded.
  v.push_back(spline("g-star", "smooth eight-armed star, quadratic B-spline on 16 points", false,
                     points({{300, 0}, {129, 54}, {212, 212}, {54, 129},
                             {0, 300}, {-54, 129}, {-212, 212}, {-129, 54},
                             {-300, 0}, {-129, -54}, {-212, -212}, {-54, -129},
                             {0, -300}, {54, -129}, {212, -212}, {129, -54}})));
  // Nearly regular (251/145 = 1.731 for sqrt 3), centrally symmetric, so
  // opposite edges are exactly parallel.
  v.push_back(polygon("h-hexagon", "centrally symmetric hexagon, three pairs of parallel edges",
                      points({{290, 0}, {145, 251}, {-145, 251},
                              {-290, 0}, {-145, -251}, {145, -251}})));
  v.push_back(polygon("i-rectangle", "500 x 300 rectangle about the origin",
                      points({{-250, -150}, {250, -150}, {250, 150}, {-250, 150}})));
  return v;
}

}  // namespace

int TestObject::pieces() const {
  switch (kind) {
    case Kind::Conic: return 4;
    case Kind::QuadraticSpline: return static_cast<int>(control_points.size());
    case Kind::Polygon: return static_cast<int>(vertices.size());
  }
  return 0;
}

bool TestObject::on_vertex(const mpq_class& t) const {
  if (!is_polygon) return false;
  const mpq_class mt = t * pieces();
  return mt.get_den() == 1;
}

void TestObject::position(const mpq_class& t, mpq_class& x, mpq_class& y) const {
  check_range(t, false);
  evaluate(*this, locate(t, pieces(), false), x, y, nullptr, nullptr);
}

void TestObject::point(const mpq_class& t, mpq_class& x, mpq_class& y, mpq_class& nx,
                       mpq_class& ny) const {
  check_range(t, false);
  if (on_vertex(t)) throw std::domain_error("test object: no normal at polygon vertex " + name);
  evaluate(*this, locate(t, pieces(), false), x, y, &nx, &ny);
}

void TestObject::left_limit(const mpq_class& t, mpq_class& x, mpq_class& y, mpq_class& nx,
                            mpq_class& ny) const {
  check_range(t, true);
  evaluate(*this, locate(t, pieces(), true), x, y, &nx, &ny);
}

const std::vector<TestObject>& test_objects() {
  static const std::vector<TestObject> objects = build_objects();
  return objects;
}

const TestObject* find_test_object(std::string_view name) {
  for (const TestObject& o : test_objects()) {
    const std::string_view full = o.name;
    if (name == full || name == full.substr(0, 1) || name == full.substr(2)) return &o;
  }
  return nullptr;
}

mpq_class t_from_bits(std::uint64_t bits) {
  mpz_class k(static_cast<unsigned long>(bits >> 32));
  mpz_class den = 1;
  den <<= 32;
  mpq_class t(k, den);
  t.canonicalize();
  return t;
}

std::vector<mpq_class> sample_parameters_from(const TestObject& object, int n,
                                              const std::function<std::uint64_t()>& next_bits,
                                              SampleStats* stats) {
  if (n < 0) throw std::invalid_argument("sample_parameters: n < 0");
  std::vector<mpq_class> ts;
  ts.reserve(static_cast<std::size_t>(n));
  SampleStats local;
  int in_a_row = 0;
  while (static_cast<int>(ts.size()) < n) {
    mpq_class t = t_from_bits(next_bits());
    ++local.draws;
    if (object.on_vertex(t)) {
      ++local.rejected_vertices;
      if (++in_a_row >= 1000)
        throw std::runtime_error("sample_parameters: 1000 vertex draws in a row on " + object.name);
      continue;
    }
    in_a_row = 0;
    ts.push_back(std::move(t));
  }
  if (stats) {
    stats->draws += local.draws;
    stats->rejected_vertices += local.rejected_vertices;
  }
  return ts;
}

std::vector<mpq_class> sample_parameters(const TestObject& object, int n, std::uint64_t seed,
                                         SampleStats* stats) {
  std::mt19937_64 rng(seed);
  return sample_parameters_from(object, n, [&rng] { return static_cast<std::uint64_t>(rng()); },
                                stats);
}

std::vector<Contact> contacts_at(const TestObject& object, const std::vector<mpq_class>& ts,
                                 const mpq_class& mu) {
  if (mu <= 0) throw std::invalid_argument("sample_contacts: mu must be > 0");
  std::vector<Contact> out;
  out.reserve(ts.size());
  for (const mpq_class& t : ts) {
    mpq_class x, y, nx, ny;
    object.point(t, x, y, nx, ny);
    out.push_back(Contact::with_normal(std::move(x), std::move(y), std::move(nx), std::move(ny), mu));
  }
  return out;
}

std::vector<Contact> sample_contacts(const TestObject& object, int n, std::uint64_t seed,
                                     const mpq_class& mu, SampleStats* stats) {
  if (mu <= 0) throw std::invalid_argument("sample_contacts: mu must be > 0");
  return contacts_at(object, sample_parameters(object, n, seed, stats), mu);
}

std::vector<Grasp> all_triples(const std::vector<Contact>& contacts) {
  // Sized up front and filled by copy-assignment: about twice as fast as
  // building each Grasp and moving it in (every Contact holds nine mpq).
  std::vector<Grasp> out(triple_count(contacts.size()));
  std::size_t r = 0;
  for_each_triple(contacts.size(), [&](std::size_t i, std::size_t j, std::size_t k) {
    std::array<Contact, 3>& g = out[r++].contacts;
    g[0] = contacts[i];
    g[1] = contacts[j];
    g[2] = contacts[k];
  });
  return out;
}

Grasp triple_grasp(const std::vector<Contact>& contacts, std::size_t i, std::size_t j, std::size_t k) {
  Grasp g;
  g.contacts = {contacts.at(i), contacts.at(j), contacts.at(k)};
  return g;
}

std::vector<std::pair<double, double>> outline(const TestObject& object, int n) {
  std::vector<std::pair<double, double>> out;
  if (object.is_polygon) {
    for (const RationalPoint& v : object.vertices)
      out.emplace_back(v.first.get_d(), v.second.get_d());
    return out;
  }
  if (n < 3) throw std::invalid_argument("outline: n < 3");
  out.reserve(static_cast<std::size_t>(n));
  mpq_class x, y;
  for (int j = 0; j < n; ++j) {
    mpq_class t(j, n);
    t.canonicalize();
    object.position(t, x, y);
    out.emplace_back(x.get_d(), y.get_d());
  }
  return out;
}

Extent extent(const TestObject& object) {
  const std::vector<std::pair<double, double>> pts = outline(object, 2048);
  Extent e{pts[0].first, pts[0].first, pts[0].second, pts[0].second, 0.0};
  for (const auto& [x, y] : pts) {
    e.xmin = std::min(e.xmin, x);
    e.xmax = std::max(e.xmax, x);
    e.ymin = std::min(e.ymin, y);
    e.ymax = std::max(e.ymax, y);
  }
  double d2 = 0;
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (std::size_t j = i + 1; j < pts.size(); ++j) {
      const double dx = pts[i].first - pts[j].first, dy = pts[i].second - pts[j].second;
      d2 = std::max(d2, dx * dx + dy * dy);
    }
  e.diameter = std::sqrt(d2);
  return e;
}

}  // namespace fc
