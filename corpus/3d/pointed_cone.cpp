#include "corpus/3d/pointed_cone.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <stdexcept>

namespace fc {
namespace {

// Only directions matter (every condition is a sign of a dot product), so
// every vector is scaled by a positive integer to an integer vector with
// coprime entries: integer arithmetic, and sizes that stay small.
using Vec3Z = std::array<mpz_class, 3>;

mpz_class dot(const Vec3Z& a, const Vec3Z& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

Vec3Z cross(const Vec3Z& a, const Vec3Z& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

bool is_zero(const Vec3Z& v) { return sgn(v[0]) == 0 && sgn(v[1]) == 0 && sgn(v[2]) == 0; }

// v divided by the gcd of its entries (a positive factor: same direction).
Vec3Z primitive(Vec3Z v) {
  mpz_class g = 0;
  for (const mpz_class& c : v) mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), c.get_mpz_t());
  if (sgn(g) == 0 || g == 1) return v;
  for (mpz_class& c : v) mpz_divexact(c.get_mpz_t(), c.get_mpz_t(), g.get_mpz_t());
  return v;
}

// The positive multiple of a rational vector by the lcm of its denominators.
Vec3Z integer_direction(const Vec3Q& q) {
  mpz_class l = 1;
  for (const mpq_class& c : q) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), c.get_den_mpz_t());
  Vec3Z v;
  for (int i = 0; i < 3; ++i) v[i] = q[i].get_num() * (l / q[i].get_den());
  return primitive(v);
}

// x satisfies x . c > 0 for every c in `kept` and x . e = 0; returns
// x + eps e with eps > 0 small enough that every kept constraint still holds
// and now x . e > 0 too: eps = min over c with c . e < 0 of
// (x . c) / (2 |c . e|), or 1 if there is none. Then
// (x + eps e) . c >= (x . c) / 2 > 0, and (x + eps e) . e = eps |e|^2 > 0.
Vec3Z lift(const Vec3Z& x, const Vec3Z& e, const std::vector<Vec3Z>& kept) {
  mpz_class p = 1, q = 1;  // eps = p / q
  for (const Vec3Z& c : kept) {
    const mpz_class ce = dot(c, e);
    if (sgn(ce) >= 0) continue;
    const mpz_class num = dot(x, c), den = -2 * ce;  // both > 0
    if (num * q < p * den) {
      p = num;
      q = den;
    }
  }
  Vec3Z d;
  for (int i = 0; i < 3; ++i) d[i] = q * x[i] + p * e[i];
  return primitive(d);
}

// A point of the plane h^perp strictly on the positive side of every c in
// `constraints` (h != 0), or nullopt. Inside the plane, x . c = x . f for f
// the projection of c, scaled here to |h|^2 c - (c . h) h; the search is the
// one of open_halfspace_direction one dimension down, and its reduction step
// lands on a line of the plane, where the question is a sign pattern.
std::optional<Vec3Z> in_plane(const std::vector<Vec3Z>& constraints, const Vec3Z& h) {
  const mpz_class hh = dot(h, h);
  std::vector<Vec3Z> f;
  f.reserve(constraints.size());
  Vec3Z x;
  for (const Vec3Z& c : constraints) {
    const mpz_class ch = dot(c, h);
    Vec3Z fj = primitive({hh * c[0] - ch * h[0], hh * c[1] - ch * h[1], hh * c[2] - ch * h[2]});
    // c parallel to h: x . c = 0 for every x of the plane.
    if (is_zero(fj)) return std::nullopt;
    if (f.empty()) {
      x = fj;
    } else if (sgn(dot(x, fj)) <= 0) {
      // The line of the plane orthogonal to fj is spanned by g = h x fj;
      // t g is on the positive side of every earlier f iff t has the strict
      // sign of every g . f, so they must all share one.
      Vec3Z g = primitive(cross(h, fj));
      int s = 0;
      for (const Vec3Z& fi : f) {
        const int si = sgn(dot(g, fi));
        if (si == 0 || (s != 0 && si != s)) return std::nullopt;
        s = si;
      }
      if (s < 0)
        for (mpz_class& gi : g) gi = -gi;
      x = lift(g, fj, f);
    }
    f.push_back(std::move(fj));
  }
  return x;
}

}  // namespace

// Seidel's reduction, for open half-space feasibility. Let S_k be the set of
// d with d . c_i > 0 for i <= k, and let d be in S_{k-1} with d . c_k <= 0.
// If S_k has a point d*, the segment from d to d* stays in the convex set
// S_{k-1}, and d(t) . c_k goes from <= 0 at d to > 0 at d*, so it is zero
// somewhere on the segment: S_{k-1} meets the plane c_k^perp. Contrapositive:
// when no point of that plane is in S_{k-1} (in_plane says so exactly),
// S_k, and with it the whole problem, is empty. When there is one, lift
// turns it into a point of S_k. The same argument one dimension down is
// in_plane's step, and on a line the question is a sign pattern. Exact
// integer arithmetic throughout, so every "no" is a proof and every "yes"
// is checked below against every constraint.
std::optional<Vec3Q> open_halfspace_direction(const std::vector<Vec3Q>& directions) {
  if (directions.empty()) return Vec3Q{0, 0, 1};
  std::vector<Vec3Z> all;
  all.reserve(directions.size());
  Vec3Z sum{0, 0, 0};
  for (const Vec3Q& q : directions) {
    all.push_back(integer_direction(q));
    if (is_zero(all.back())) return std::nullopt;  // 0 . d = 0 for every d
    for (int i = 0; i < 3; ++i) sum[i] += all.back()[i];
  }
  // Speed only, never the answer: the constraints in a fixed pseudo-random
  // order (edges listed around a circle would otherwise violate the current
  // d one after the other), and the start at the sum of the directions,
  // which already serves most friction cones.
  std::uint64_t state = 0x9e3779b97f4a7c15ULL;
  for (std::size_t i = all.size(); i > 1; --i) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    std::swap(all[i - 1], all[static_cast<std::size_t>((state >> 33) % i)]);
  }
  Vec3Z d = is_zero(sum) ? all[0] : primitive(sum);
  std::vector<Vec3Z> c;
  c.reserve(all.size());
  for (Vec3Z& ck : all) {
    if (sgn(dot(d, ck)) <= 0) {
      if (c.empty()) {
        d = ck;
      } else {
        const std::optional<Vec3Z> x = in_plane(c, ck);
        if (!x) return std::nullopt;
        d = lift(*x, ck, c);
      }
    }
    c.push_back(std::move(ck));
  }
  for (const Vec3Z& ck : c)
    if (sgn(dot(d, ck)) <= 0) throw std::logic_error("open_halfspace_direction: certificate check failed");
  return Vec3Q{mpq_class(d[0]), mpq_class(d[1]), mpq_class(d[2])};
}

}  // namespace fc
