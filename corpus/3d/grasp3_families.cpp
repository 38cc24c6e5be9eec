#include "corpus/3d/grasp3_families.hpp"

#include <array>
#include <utility>
#include <vector>

namespace fc {
namespace {

// Integer vectors: every construction is exact in integers, and only the
// positions of the box and sphere families are rationals.
using VZ = std::array<mpz_class, 3>;

VZ operator+(const VZ& a, const VZ& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
VZ operator*(const mpz_class& k, const VZ& a) { return {k * a[0], k * a[1], k * a[2]}; }
VZ operator-(const VZ& a) { return {-a[0], -a[1], -a[2]}; }
mpz_class dot(const VZ& a, const VZ& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
VZ cross(const VZ& a, const VZ& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
bool is_zero(const VZ& v) { return sgn(v[0]) == 0 && sgn(v[1]) == 0 && sgn(v[2]) == 0; }
Vec3Q to_q(const VZ& v) { return {mpq_class(v[0]), mpq_class(v[1]), mpq_class(v[2])}; }
VZ axis(int i) {
  VZ v{0, 0, 0};
  v[static_cast<std::size_t>(i)] = 1;
  return v;
}

mpz_class isqrt(const mpz_class& v) {
  mpz_class r;
  mpz_sqrt(r.get_mpz_t(), v.get_mpz_t());
  return r;
}

VZ random_vec(Rng3& rng, long range, bool nonzero) {
  for (;;) {
    VZ v{rng.integer(-range, range), rng.integer(-range, range), rng.integer(-range, range)};
    if (!nonzero || !is_zero(v)) return v;
  }
}

template <class T>
void shuffle(Rng3& rng, std::vector<T>& v) {
  for (std::size_t i = v.size(); i > 1; --i)
    std::swap(v[i - 1], v[static_cast<std::size_t>(rng.integer(0, static_cast<std::int64_t>(i) - 1))]);
}

void shuffle_contacts(Rng3& rng, Grasp3& g) {
  for (int i = 2; i > 0; --i) std::swap(g.contacts[i], g.contacts[rng.integer(0, i)]);
}

// Friction coefficients with a few bits, p/q with q a power of two: every
// input of these families is then exact at a few dozen bits of precision,
// so a rounded build still sees the planted degeneracy.
std::pair<long, long> dyadic_mu(Rng3& rng) {
  static const std::pair<long, long> table[] = {{1, 2}, {3, 4}, {1, 1}, {5, 4}, {1, 4}, {3, 8}, {2, 1}};
  return table[rng.integer(0, 6)];
}

// u1, u2, u3 orthogonal, each of length s = a^2 + b^2 + c^2 + d^2: the
// columns of s times the rotation matrix of the quaternion (a, b, c, d).
struct Frame {
  VZ u1, u2, u3;
  mpz_class s;
};

Frame random_frame(Rng3& rng) {
  long a, b, c, d;
  do {
    a = rng.integer(-3, 3), b = rng.integer(-3, 3), c = rng.integer(-3, 3), d = rng.integer(-3, 3);
  } while (a == 0 && b == 0 && c == 0 && d == 0);
  Frame f;
  f.s = a * a + b * b + c * c + d * d;
  f.u1 = {a * a + b * b - c * c - d * d, 2 * (b * c + a * d), 2 * (b * d - a * c)};
  f.u2 = {2 * (b * c - a * d), a * a - b * b + c * c - d * d, 2 * (c * d + a * b)};
  f.u3 = {2 * (b * d + a * c), 2 * (c * d - a * b), a * a - b * b - c * c + d * d};
  return f;
}

// x u1 + y u2 with x^2 + y^2 = z^2: an in-plane direction of length z s.
struct InPlane {
  VZ w;
  mpz_class z;
};

InPlane pythagorean_direction(Rng3& rng, const Frame& f) {
  const long m = rng.integer(1, 4), n = rng.integer(0, m - 1);
  long x = m * m - n * n, y = 2 * m * n;
  if (rng.coin()) std::swap(x, y);
  if (rng.coin()) x = -x;
  if (rng.coin()) y = -y;
  return {mpz_class(x) * f.u1 + mpz_class(y) * f.u2, mpz_class(m * m + n * n)};
}

VZ random_in_plane(Rng3& rng, const Frame& f, bool nonzero) {
  for (;;) {
    const mpz_class x = rng.integer(-3, 3), y = rng.integer(-3, 3);
    if (!nonzero || sgn(x) != 0 || sgn(y) != 0) return x * f.u1 + y * f.u2;
  }
}

// Three non-collinear points of the plane through a random p1 spanned by u1
// and u2; its normal (p2 - p1) x (p3 - p1) is (al de - be ga) s u3.
std::array<VZ, 3> plane_points(Rng3& rng, const Frame& f) {
  const VZ p1 = random_vec(rng, 8, false);
  for (;;) {
    const long al = rng.integer(-3, 3), be = rng.integer(-3, 3), ga = rng.integer(-3, 3), de = rng.integer(-3, 3);
    if (al * de - be * ga == 0) continue;
    return {p1, p1 + mpz_class(al) * f.u1 + mpz_class(be) * f.u2, p1 + mpz_class(ga) * f.u1 + mpz_class(de) * f.u2};
  }
}

// A pyramid about `a` with side directions u, v orthogonal to a: edges
// c a +- h u (and +- g v, and the four diagonals), so that every edge has
// e . a = c |a|^2 > 0 (pointed) and the edges sum to a positive multiple of
// a. The coefficients are scaled by integer square roots of the lengths so
// the half-angles are about atan(1/t), t from 1 to 6, whatever the sizes.
std::vector<Vec3Q> pyramid_about(Rng3& rng, const VZ& a, const VZ& u, const VZ& v) {
  const int shape = static_cast<int>(rng.integer(0, 3));  // 1, 2, 4 or 8 edges
  if (shape == 0) return {to_q(a)};
  const mpz_class la = isqrt(dot(a, a)) + 1, lu = isqrt(dot(u, u)) + 1, lv = isqrt(dot(v, v)) + 1;
  const mpz_class c = rng.integer(1, 6) * lu * lv, h = rng.integer(1, 2) * la * lv, g = rng.integer(1, 2) * la * lu;
  const VZ base = c * a, hu = h * u, gv = g * v;
  std::vector<VZ> e = {base + hu, base + -hu};
  if (shape >= 2) e.insert(e.end(), {base + gv, base + -gv});
  if (shape == 3)
    e.insert(e.end(), {base + hu + gv, base + hu + -gv, base + -hu + gv, base + -hu + -gv});
  std::vector<Vec3Q> out;
  for (const VZ& x : e) out.push_back(to_q(x));
  return out;
}

// Side directions for a pyramid about a != 0: a x k for the coordinate axis
// k least aligned with a, then a x (a x k).
std::vector<Vec3Q> pyramid_about(Rng3& rng, const VZ& a) {
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (abs(a[i]) < abs(a[k])) k = i;
  const VZ u = cross(a, axis(k));
  return pyramid_about(rng, a, u, cross(a, u));
}

// K edges c n + r with random r and the least c >= 1 that makes e . n > 0.
std::vector<Vec3Q> random_pointed_edges(Rng3& rng, const VZ& n) {
  const int k = static_cast<int>(rng.integer(1, 6));
  const mpz_class nn = dot(n, n);
  std::vector<Vec3Q> out;
  for (int i = 0; i < k; ++i) {
    const VZ r = random_vec(rng, 4, false);
    mpz_class c = 1;
    const mpz_class rn = dot(r, n);
    if (c * nn + rn <= 0) c = (-rn) / nn + 1;  // floor division of a nonnegative numerator
    out.push_back(to_q(c * n + r));
  }
  return out;
}

// A contact at p with the cone of the given form about direction n: the
// circular cone (n, mu), or a random pointed cone about n.
Contact3 cone_about(Rng3& rng, const Vec3Q& p, const VZ& n, ConeForm form, const mpq_class& mu) {
  if (form == ConeForm::Circular) return Contact3::circular(p, to_q(n), mu);
  return Contact3::polyhedral(p, rng.coin() ? random_pointed_edges(rng, n) : pyramid_about(rng, n));
}

mpq_class mu_of(const std::pair<long, long>& pq) {
  mpq_class mu(pq.first, pq.second);
  mu.canonicalize();
  return mu;
}

enum class Plant { Tangent, Empty, AxisInPlane };

// The contact-plane families: three points of a plane with normal along u3,
// one to three contacts given the planted cone, the others random cones.
Grasp3 planted_grasp(Rng3& rng, ConeForm form, Plant plant) {
  const Frame f = random_frame(rng);
  const std::array<VZ, 3> p = plane_points(rng, f);
  const auto pq = dyadic_mu(rng);
  const mpq_class mu = mu_of(pq);
  const int planted = rng.integer(0, 3) == 0 ? static_cast<int>(rng.integer(2, 3)) : 1;
  Grasp3 g;
  for (int c = 0; c < 3; ++c) {
    const Vec3Q at = to_q(p[c]);
    if (c >= planted) {
      g.contacts[c] = cone_about(rng, at, random_vec(rng, 6, true), form, mu);
      continue;
    }
    const mpz_class side = rng.coin() ? 1 : -1;  // which side of the plane the cone leans to
    if (form == ConeForm::Circular) {
      // n = a w + b u3 with |w| = z s, |u3| = s: D = |m|^2 s^2 (mu^2 a^2 z^2 - b^2).
      const InPlane w = pythagorean_direction(rng, f);
      const mpz_class k = rng.integer(1, 3);
      VZ n;
      if (plant == Plant::Tangent) {  // a = q k, |b| = p z k: mu a z = |b|, D = 0
        n = (pq.second * k) * w.w + (side * pq.first * w.z * k) * f.u3;
      } else if (plant == Plant::Empty) {  // |b| > mu a z: D < 0; a = 0 now and then
        const mpz_class a = rng.integer(0, 3) == 0 ? 0 : mpz_class(pq.second * k);
        n = a * w.w + (side * (pq.first * w.z * k + rng.integer(1, 3))) * f.u3;
      } else {  // b = 0: the axis in the plane, n . m = 0
        n = random_in_plane(rng, f, true);
      }
      g.contacts[c] = Contact3::circular(at, to_q(n), mu);
      continue;
    }
    std::vector<Vec3Q> edges;
    if (plant == Plant::AxisInPlane) {
      // Mirror pairs through the plane: the side direction u3 flips sign
      // under the reflection, the in-plane ones (a, a x u3) do not.
      const VZ a = random_in_plane(rng, f, true);
      edges = pyramid_about(rng, a, f.u3, cross(a, f.u3));
    } else {
      const int k = static_cast<int>(rng.integer(1, 6));
      const VZ t1 = random_in_plane(rng, f, true);
      for (int e = 0; e < k; ++e) {
        VZ t = random_in_plane(rng, f, false);
        if (plant == Plant::Tangent) {
          // e = t1 lies in the plane; every other edge t + c u3 with
          // t . t1 > 0 leans strictly to one side, and d = M side u3 + t1
          // has d . e > 0 for all (pointed).
          if (e == 0) {
            edges.push_back(to_q(t1));
            continue;
          }
          const int s = sgn(dot(t, t1));
          if (s == 0) t = t1;
          else if (s < 0) t = -t;
        }
        edges.push_back(to_q(t + (side * rng.integer(1, 4)) * f.u3));  // e . m has the sign of side
      }
      shuffle(rng, edges);
    }
    g.contacts[c] = Contact3::polyhedral(at, std::move(edges));
  }
  shuffle_contacts(rng, g);
  return g;
}

}  // namespace

Grasp3 collinear_grasp3(Rng3& rng, ConeForm form) {
  const VZ p1 = random_vec(rng, 8, false), t = random_vec(rng, 4, true);
  long a = 0, b = 0;
  while (a == 0 || b == 0 || a == b) a = rng.integer(-5, 5), b = rng.integer(-5, 5);
  const std::array<VZ, 3> p = {p1, p1 + mpz_class(a) * t, p1 + mpz_class(b) * t};
  const mpq_class mu = mu_of(dyadic_mu(rng));
  // Now and then one normal for all: the parallel faces of a slab.
  const bool shared = rng.integer(0, 2) == 0;
  const VZ n0 = random_vec(rng, 6, true);
  Grasp3 g;
  for (int c = 0; c < 3; ++c)
    g.contacts[c] = cone_about(rng, to_q(p[c]), shared ? n0 : random_vec(rng, 6, true), form, mu);
  shuffle_contacts(rng, g);
  return g;
}

Grasp3 tangent_grasp3(Rng3& rng, ConeForm form) { return planted_grasp(rng, form, Plant::Tangent); }
Grasp3 empty_grasp3(Rng3& rng, ConeForm form) { return planted_grasp(rng, form, Plant::Empty); }
Grasp3 axis_in_plane_grasp3(Rng3& rng, ConeForm form) { return planted_grasp(rng, form, Plant::AxisInPlane); }

Grasp3 box_grasp3(Rng3& rng, ConeForm form) {
  VZ lo = random_vec(rng, 6, false), hi;
  for (int i = 0; i < 3; ++i) hi[i] = lo[i] + rng.integer(1, 8);
  const mpq_class mu = mu_of(dyadic_mu(rng));
  // A point of face (i, high or low): coordinate i on the bound, the others
  // halves inside the box; the inward normal along +-e_i.
  auto on_face = [&](int i, bool high) {
    Vec3Q p;
    for (int j = 0; j < 3; ++j) {
      p[j] = mpq_class(rng.integer(2 * lo[j].get_si(), 2 * hi[j].get_si()), 2);
      p[j].canonicalize();
    }
    p[i] = high ? hi[i] : lo[i];
    const VZ n = mpz_class(high ? -rng.integer(1, 4) : rng.integer(1, 4)) * axis(i);
    if (form == ConeForm::Circular) return Contact3::circular(p, to_q(n), mu);
    return Contact3::polyhedral(p, pyramid_about(rng, n, axis((i + 1) % 3), axis((i + 2) % 3)));
  };
  const int i = static_cast<int>(rng.integer(0, 2));
  Grasp3 g;
  g.contacts[0] = on_face(i, false);
  g.contacts[1] = on_face(i, true);
  g.contacts[2] = on_face(static_cast<int>(rng.integer(0, 2)), rng.coin());
  shuffle_contacts(rng, g);
  return g;
}

Grasp3 antipodal_grasp3(Rng3& rng, ConeForm form) {
  const VZ p1 = random_vec(rng, 8, false), t = random_vec(rng, 5, true);
  const VZ p2 = p1 + mpz_class(rng.integer(1, 4)) * t;
  const mpq_class mu = mu_of(dyadic_mu(rng));
  const VZ n1 = mpz_class(rng.integer(1, 3)) * t, n2 = mpz_class(-rng.integer(1, 3)) * t;
  Grasp3 g;
  if (form == ConeForm::Circular) {
    g.contacts[0] = Contact3::circular(to_q(p1), to_q(n1), mu);
    g.contacts[1] = Contact3::circular(to_q(p2), to_q(n2), mu);
  } else {
    g.contacts[0] = Contact3::polyhedral(to_q(p1), pyramid_about(rng, n1));
    g.contacts[1] = Contact3::polyhedral(to_q(p2), pyramid_about(rng, n2));
  }
  g.contacts[2] = cone_about(rng, to_q(random_vec(rng, 8, false)), random_vec(rng, 6, true), form, mu);
  shuffle_contacts(rng, g);
  return g;
}

Grasp3 on_sphere_grasp3(Rng3& rng, ConeForm form) {
  // (s, t) on a 2^-12 grid of the unit disc maps to the lower hemisphere,
  // p = 100 (2s, 2t, s^2 + t^2 - 1) / (s^2 + t^2 + 1); a coin reflects it to
  // the upper one. |p| = 100 exactly. The density is not uniform on the
  // sphere (up to a factor 4 between the poles and the equator), which a
  // control family does not need.
  constexpr long kGrid = 4096;
  Grasp3 g;
  for (Contact3& c : g.contacts) {
    long i, j;
    do i = rng.integer(-kGrid, kGrid), j = rng.integer(-kGrid, kGrid);
    while (i * i + j * j > kGrid * kGrid);
    mpq_class s(i, kGrid), t(j, kGrid), r2(i * i + j * j, kGrid * kGrid);
    s.canonicalize();  // GMP's arithmetic assumes lowest terms
    t.canonicalize();
    r2.canonicalize();
    const mpq_class scale = 100 / (r2 + 1);
    Vec3Q p{2 * s * scale, 2 * t * scale, (r2 - 1) * scale};
    if (rng.coin()) p[2] = -p[2];
    for (mpq_class& x : p) x.canonicalize();
    const Vec3Q n{-p[0], -p[1], -p[2]};
    if (form == ConeForm::Circular) {
      c = Contact3::circular(p, n, mpq_class(1120, 6351));
      continue;
    }
    // The pyramid's axis: -p times the lcm of its denominators, an integer
    // vector in the same direction.
    mpz_class den = 1;
    for (const mpq_class& x : n) mpz_lcm(den.get_mpz_t(), den.get_mpz_t(), x.get_den_mpz_t());
    VZ a;
    for (int k = 0; k < 3; ++k) a[k] = n[k].get_num() * (den / n[k].get_den());
    c = Contact3::polyhedral(p, pyramid_about(rng, a));
  }
  return g;
}

}  // namespace fc
