#include "corpus/n/n_families.hpp"

#include <random>
#include <stdexcept>

namespace fc {
namespace {

// One generator a grasp, seeded from (family, seed, index) by a fixed mix.
std::mt19937_64 grasp_rng(NFamily f, std::uint64_t seed, std::uint64_t index) {
  std::seed_seq s{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                  static_cast<std::uint32_t>(index), static_cast<std::uint32_t>(index >> 32),
                  static_cast<std::uint32_t>(f) + 0x6e00u};
  return std::mt19937_64(s);
}

long uniform(std::mt19937_64& rng, long lo, long hi) {  // [lo, hi], platform-independent
  const std::uint64_t span = static_cast<std::uint64_t>(hi - lo) + 1;
  return lo + static_cast<long>(rng() % span);
}

mpq_class grid(std::mt19937_64& rng, long range, unsigned bits) {  // k / 2^bits, |k| <= range 2^bits
  mpq_class v(mpz_class(uniform(rng, -(range << bits), range << bits)), mpz_class(1) << bits);
  v.canonicalize();
  return v;
}

mpq_class small_mu(std::mt19937_64& rng) {
  mpq_class v(uniform(rng, 0, 8), 16);
  v.canonicalize();
  return v;
}

void nonzero_normal(std::mt19937_64& rng, mpq_class& nx, mpq_class& ny) {
  do {
    nx = uniform(rng, -8, 8);
    ny = uniform(rng, -8, 8);
  } while (sgn(nx) == 0 && sgn(ny) == 0);
}

NGrasp generic(std::mt19937_64& rng, std::size_t n) {
  NGrasp g;
  const bool half_plane = rng() & 1;
  mpq_class ux, uy;
  nonzero_normal(rng, ux, uy);
  for (std::size_t i = 0; i < n; ++i) {
    mpq_class nx, ny;
    do nonzero_normal(rng, nx, ny);
    while (half_plane && sgn(mpq_class(ux * ny - uy * nx)) < 0);
    g.contacts.push_back(Contact::with_normal(grid(rng, 8, 8), grid(rng, 8, 8), nx, ny, small_mu(rng)));
  }
  return g;
}

}  // namespace

const std::vector<NFamilyInfo>& n_families() {
  static const std::vector<NFamilyInfo> all = {
      {NFamily::Generic, "n-generic", "the control: grid contacts, half of them with normals in a half-plane"},
      {NFamily::Line, "n-line", "many contacts on one line: collinear dual points, segment hulls"},
      {NFamily::ZeroTorque, "n-zero-torque", "many zero-torque wrenches: dual points at infinity"},
      {NFamily::Repeated, "n-repeated", "a few contacts repeated: repeated dual points"},
      {NFamily::Boundary, "n-boundary", "every force in fy >= 0, some fy = 0: exactly on the boundary"},
      {NFamily::Scaled, "n-scaled", "n-generic times 2^e (positions), 2^f (normals), |e|, |f| <= 600"},
  };
  return all;
}

std::string n_family_name(NFamily f) {
  for (const NFamilyInfo& i : n_families())
    if (i.family == f) return i.name;
  return "?";
}

std::optional<NFamily> parse_n_family(std::string_view name, std::string* why) {
  std::string names;
  for (const NFamilyInfo& i : n_families()) {
    if (i.name == name) return i.family;
    names += (names.empty() ? "" : ", ") + i.name;
  }
  if (why) *why = "unknown N-contact family '" + std::string(name) + "' (known: " + names + ")";
  return std::nullopt;
}

NGrasp n_family_grasp(NFamily family, std::uint64_t seed, std::uint64_t index, std::size_t min_n,
                      std::size_t max_n) {
  if (min_n < kMinContactsN || min_n > max_n || max_n > kMaxContactsN)
    throw std::invalid_argument("N range out of 1..100000");
  std::mt19937_64 rng = grasp_rng(family, seed, index);
  const std::size_t n = static_cast<std::size_t>(uniform(rng, static_cast<long>(min_n), static_cast<long>(max_n)));
  NGrasp g;
  switch (family) {
    case NFamily::Generic:
      return generic(rng, n);
    case NFamily::Line: {
      // All but up to two contacts on y = c, normals (a, +-b) across it.
      const mpq_class c = grid(rng, 4, 4);
      const std::size_t off = static_cast<std::size_t>(uniform(rng, 0, n > 2 ? 2 : 0));
      for (std::size_t i = 0; i < n; ++i) {
        if (i < off) {
          g.contacts.push_back(generic(rng, 1).contacts[0]);
          continue;
        }
        const mpq_class a = uniform(rng, -2, 2), b = (rng() & 1) ? 1 : -1;
        const mpq_class mu = (rng() % 3 == 0) ? mpq_class(0) : small_mu(rng);
        g.contacts.push_back(Contact::with_normal(grid(rng, 8, 4), c, a, b, mu));
      }
      return g;
    }
    case NFamily::ZeroTorque: {
      // Frictionless contacts at p pushing along +-p: torque p x p = 0. The
      // directions come from a few integer vectors, so wedges, lines and
      // half-planes of directions all occur.
      for (std::size_t i = 0; i < n; ++i) {
        if (rng() % 3 == 0) {
          g.contacts.push_back(generic(rng, 1).contacts[0]);
          continue;
        }
        const mpq_class dx = uniform(rng, -1, 1), dy = uniform(rng, 0, 1);
        const mpq_class x = dx == 0 && dy == 0 ? mpq_class(1) : dx, y = dy;
        const mpq_class t = uniform(rng, 1, 8), s = (rng() & 1) ? 1 : -1;
        g.contacts.push_back(Contact::with_normal(x * t, y * t, s * x, s * y, 0));
      }
      return g;
    }
    case NFamily::Repeated: {
      const NGrasp base = generic(rng, static_cast<std::size_t>(uniform(rng, 1, 4)));
      for (std::size_t i = 0; i < n; ++i) g.contacts.push_back(base.contacts[rng() % base.contacts.size()]);
      return g;
    }
    case NFamily::Boundary: {
      // Normals (a, b) with b > 0 and mu <= b / |a| keep both edges in fy >= 0
      // (fy = b -+ mu a); frictionless pushes (+-1, 0) put forces on fy = 0.
      for (std::size_t i = 0; i < n; ++i) {
        const mpq_class x = grid(rng, 8, 8), y = grid(rng, 8, 8);
        if (i < 2 || rng() % 4 == 0) {
          g.contacts.push_back(Contact::with_normal(x, y, (i % 2 == 0) ? 1 : -1, 0, 0));
          continue;
        }
        const mpq_class a = uniform(rng, -4, 4), b = uniform(rng, 1, 4);
        mpq_class mu(uniform(rng, 0, 4), 4);
        mu.canonicalize();
        if (sgn(a) != 0 && mu * abs(a) > b) mu = b / abs(a);
        g.contacts.push_back(Contact::with_normal(x, y, a, b, mu));
      }
      g.expected = false;
      return g;
    }
    case NFamily::Scaled: {
      g = generic(rng, n);
      const long e = uniform(rng, -600, 600), f = uniform(rng, -600, 600);
      auto times = [](mpq_class& v, long k) {
        if (k >= 0) mpq_mul_2exp(v.get_mpq_t(), v.get_mpq_t(), static_cast<mp_bitcnt_t>(k));
        else mpq_div_2exp(v.get_mpq_t(), v.get_mpq_t(), static_cast<mp_bitcnt_t>(-k));
      };
      for (Contact& c : g.contacts) {
        times(c.x, e);
        times(c.y, e);
        times(c.nx, f);
        times(c.ny, f);
      }
      return g;
    }
  }
  return g;
}

}  // namespace fc
