// Area-uniform exact contacts on a mesh (the scheme and why it is
// platform-independent: corpus/3d/surface_sampler3.hpp).
#include "corpus/3d/surface_sampler3.hpp"

#include <gmpxx.h>

#include <algorithm>
#include <limits>
#include <random>
#include <stdexcept>

#include "support/uniform_integer.hpp"

namespace fc {

namespace {

Vec3Q sub(const Vec3Q& a, const Vec3Q& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

Vec3Q cross(const Vec3Q& a, const Vec3Q& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

Vec3Q face_cross(const TriangleMesh3& mesh, std::size_t t) {
  const auto& tr = mesh.triangles[t];
  const Vec3Q& a = mesh.vertices[tr[0]];
  return cross(sub(mesh.vertices[tr[1]], a), sub(mesh.vertices[tr[2]], a));
}

// The primitive integer vector of the direction of v (v nonzero): the same
// exact normal, in the fewest digits a file can state it with.
Vec3Q primitive_direction(const Vec3Q& v) {
  mpz_class l = 1, g = 0;
  for (const mpq_class& c : v) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), c.get_den_mpz_t());
  Vec3Q r;
  for (int k = 0; k < 3; ++k) {
    r[k] = v[k] * l;
    mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), r[k].get_num_mpz_t());
  }
  for (mpq_class& c : r) c /= g;
  return r;
}

std::uint64_t to_u64(const mpz_class& z) {
  // mpz_get_ui is unsigned long, 64 bits on the platforms we build for; go
  // through two 32-bit halves so that it does not matter.
  const mpz_class hi = z >> 32, lo = z - (hi << 32);
  return (std::uint64_t(hi.get_ui()) << 32) | std::uint64_t(lo.get_ui());
}

}  // namespace

std::vector<std::uint64_t> area_weights(const TriangleMesh3& mesh) {
  if (mesh.triangles.size() > (std::size_t(1) << 23))
    throw std::invalid_argument("more than 2^23 triangles: the area weights would overflow 64 bits");
  std::vector<mpq_class> squared(mesh.triangles.size());
  mpq_class largest = 0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Vec3Q c = face_cross(mesh, t);
    squared[t] = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
    if (squared[t] > largest) largest = squared[t];
  }
  if (sgn(largest) == 0) throw std::invalid_argument("every triangle has zero area");
  const mpq_class scale = mpq_class(mpz_class(1) << 80) / largest;
  std::vector<std::uint64_t> w(squared.size());
  for (std::size_t t = 0; t < squared.size(); ++t) {
    const mpq_class s = squared[t] * scale;
    mpz_class z = s.get_num() / s.get_den();  // floor: s >= 0
    mpz_sqrt(z.get_mpz_t(), z.get_mpz_t());
    w[t] = to_u64(z);
  }
  return w;
}

std::vector<SurfaceContact3> sample_contacts(const TriangleMesh3& mesh, std::size_t n, std::uint64_t seed) {
  const std::vector<std::uint64_t> w = area_weights(mesh);
  std::vector<std::uint64_t> cumulative(w.size());
  std::uint64_t total = 0;
  for (std::size_t t = 0; t < w.size(); ++t) cumulative[t] = total += w[t];

  std::mt19937_64 rng(seed);
  const mpq_class grid(mpz_class(1), mpz_class(1) << 32);
  std::vector<SurfaceContact3> contacts;
  contacts.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint64_t r = uniform_below(rng, total);
    // The face whose block [cumulative[t] - w[t], cumulative[t]) holds r;
    // a zero-weight face has an empty block and is never chosen.
    const std::size_t t = std::size_t(std::upper_bound(cumulative.begin(), cumulative.end(), r) - cumulative.begin());
    const std::uint64_t bits = rng();
    std::uint64_t s = bits >> 32, u32 = bits & 0xffffffffu;
    if (s + u32 > (std::uint64_t(1) << 32)) {
      s = (std::uint64_t(1) << 32) - s;
      u32 = (std::uint64_t(1) << 32) - u32;
    }
    const mpq_class u = mpq_class(mpz_class(std::to_string(s))) * grid;
    const mpq_class v = mpq_class(mpz_class(std::to_string(u32))) * grid;
    const auto& tr = mesh.triangles[t];
    const Vec3Q& a = mesh.vertices[tr[0]];
    const Vec3Q& b = mesh.vertices[tr[1]];
    const Vec3Q& c = mesh.vertices[tr[2]];
    SurfaceContact3 contact;
    for (int k = 0; k < 3; ++k) contact.p[k] = a[k] + u * (b[k] - a[k]) + v * (c[k] - a[k]);
    const Vec3Q out = face_cross(mesh, t);
    contact.n = primitive_direction({-out[0], -out[1], -out[2]});
    contact.face = std::uint32_t(t);
    contacts.push_back(std::move(contact));
  }
  return contacts;
}

}  // namespace fc
