#include "kernels/3d/cone_sandwich.hpp"

#include <gmp.h>

#include <cmath>
#include <cstddef>

#include "kernels/3d/wrenches6.hpp"
#include "predicates/number_types.hpp"

namespace fc {

double sandwich_margin(int facets) { return (1 - std::cos(std::acos(-1.0) / facets)) / 8; }

namespace {

mpq_class dot(const Vec3Q& a, const Vec3Q& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

Vec3Q cross(const Vec3Q& a, const Vec3Q& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// n times a power of two that brings its largest coordinate near 1, so that
// its double approximation neither overflows nor underflows (the cone does
// not depend on |n|). Exact; only its doubles are used.
Vec3d unit_size_axis(const Vec3Q& n) {
  long top = 0;
  bool any = false;
  for (const mpq_class& v : n) {
    if (sign(v) == 0) continue;
    const long e = static_cast<long>(mpz_sizeinbase(v.get_num_mpz_t(), 2)) -
                   static_cast<long>(mpz_sizeinbase(v.get_den_mpz_t(), 2));
    if (!any || e > top) top = e;
    any = true;
  }
  Vec3Q s = n;
  for (mpq_class& v : s) {
    if (top > 0) mpq_div_2exp(v.get_mpq_t(), v.get_mpq_t(), static_cast<mp_bitcnt_t>(top));
    if (top < 0) mpq_mul_2exp(v.get_mpq_t(), v.get_mpq_t(), static_cast<mp_bitcnt_t>(-top));
  }
  return to_vec3d(s);
}

// The pyramid of kernels/3d/wrenches6.hpp for friction mu * factor, read
// back exactly; nothing if a double is not finite. When `shorten`, every
// coordinate is first rounded to a multiple of a power of two 2^-12 times
// the margin mu * sandwich_margin(facets) that the pyramid keeps from the
// cone's boundary (the edges are unit axis + radial part, so that margin is
// absolute): shorter rationals,
// hence smaller integers in the exact LP, while the rounding moves an edge
// by far less than the margin (the verification decides in any case).
std::optional<std::vector<Vec3Q>> placed_edges(const Vec3Q& n, const mpq_class& mu, double factor, int facets,
                                               bool shorten) {
  const double mu_d = nearest_double(mu) * factor;
  if (!std::isfinite(mu_d) || sign(mu_d) <= 0 || facets < 3) return std::nullopt;
  const Vec3d axis = unit_size_axis(n);
  const double margin = nearest_double(mu) * sandwich_margin(facets);
  // (No rounding for a margin beyond double range: a grid finer than the
  // doubles' own changes nothing, and 2^-quantum could overflow.)
  const bool grid = shorten && std::isnormal(margin) && std::ilogb(margin) > -900;
  const int quantum = grid ? std::ilogb(margin) - 12 : 0;
  std::vector<Vec3Q> edges;
  edges.reserve(static_cast<std::size_t>(facets));
  for (Vec3d e : inscribed_pyramid_edges(axis, mu_d, facets)) {
    if (grid)
      for (int i = 0; i < 3; ++i) e[i] = std::ldexp(std::nearbyint(std::ldexp(e[i], -quantum)), quantum);
    if (!e.allFinite()) return std::nullopt;
    edges.push_back({mpq_class(e[0]), mpq_class(e[1]), mpq_class(e[2])});
  }
  return edges;
}

}  // namespace

bool in_circular_cone(const Vec3Q& e, const Vec3Q& n, const mpq_class& mu) {
  const mpq_class d = dot(e, n);
  if (sign(d) <= 0) return false;
  const Vec3Q c = cross(e, n);
  return sign(mu * mu * d * d - dot(c, c)) >= 0;
}

bool surrounds_circular_cone(const std::vector<Vec3Q>& edges, const Vec3Q& n, const mpq_class& mu) {
  const std::size_t K = edges.size();
  if (K < 3) return false;
  // Division-free form of (i), (ii): with d_k = e_k . n > 0 and
  // u_k = |n|^2 e_k - d_k n we have t_k = u_k / d_k, so
  //   (i)  sign (t_k x t_k+1) . n = sign (u_k x u_k+1) . n,
  //   (ii) |u_k x u_k+1|^2 >= r^2 |d_k u_k+1 - d_k+1 u_k|^2, r^2 = mu^2 |n|^2
  // (both sides of (ii) multiplied by (d_k d_k+1)^2 > 0).
  const mpq_class n2 = dot(n, n);
  const mpq_class r2 = mu * mu * n2;
  std::vector<mpq_class> d(K);
  std::vector<Vec3Q> u(K);
  for (std::size_t k = 0; k < K; ++k) {
    d[k] = dot(edges[k], n);
    if (sign(d[k]) <= 0) return false;
    for (int i = 0; i < 3; ++i) u[k][i] = n2 * edges[k][i] - d[k] * n[i];
  }
  for (std::size_t k = 0; k < K; ++k) {
    const std::size_t l = (k + 1) % K;
    const Vec3Q c = cross(u[k], u[l]);
    if (sign(dot(c, n)) <= 0) return false;
    Vec3Q chord;
    for (int i = 0; i < 3; ++i) chord[i] = d[k] * u[l][i] - d[l] * u[k][i];
    if (sign(dot(c, c) - r2 * dot(chord, chord)) < 0) return false;
  }
  return true;
}

std::optional<std::vector<Vec3Q>> inscribed_pyramid_q(const Vec3Q& n, const mpq_class& mu, int facets) {
  for (bool shorten : {true, false}) {
    std::optional<std::vector<Vec3Q>> edges = placed_edges(n, mu, 1 - sandwich_margin(facets), facets, shorten);
    if (!edges) return std::nullopt;
    bool inside = true;
    for (const Vec3Q& e : *edges) inside = inside && in_circular_cone(e, n, mu);
    if (inside) return edges;
  }
  return std::nullopt;
}

std::optional<std::vector<Vec3Q>> circumscribed_pyramid_q(const Vec3Q& n, const mpq_class& mu, int facets) {
  const double grow = (1 + sandwich_margin(facets)) / std::cos(std::acos(-1.0) / facets);
  for (bool shorten : {true, false}) {
    std::optional<std::vector<Vec3Q>> edges = placed_edges(n, mu, grow, facets, shorten);
    if (!edges) return std::nullopt;
    if (surrounds_circular_cone(*edges, n, mu)) return edges;
  }
  return std::nullopt;
}

}  // namespace fc
