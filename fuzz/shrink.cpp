#include "fuzz/shrink.hpp"

#include <algorithm>
#include <sstream>
#include <vector>

#include "corpus/dyadic.hpp"
#include "corpus/grasps_io.hpp"

namespace fc {

namespace {

std::size_t bits(const mpz_class& z) { return sgn(z) == 0 ? 1 : mpz_sizeinbase(z.get_mpz_t(), 2); }
std::size_t bits(const mpq_class& q) { return bits(q.get_num()) + bits(q.get_den()); }

std::vector<mpq_class*> numbers(Contact& c) {
  if (c.form == Contact::Form::Cone) return {&c.x, &c.y, &c.lx, &c.ly, &c.rx, &c.ry};
  return {&c.x, &c.y, &c.nx, &c.ny, &c.mu};
}

mpz_class floor_of(const mpq_class& q) {
  mpz_class f;
  mpz_fdiv_q(f.get_mpz_t(), q.get_num_mpz_t(), q.get_den_mpz_t());
  return f;
}

// The values a number may be replaced by, simplest first, each strictly
// smaller than v in bits.
std::vector<mpq_class> simpler_values(const mpq_class& v) {
  std::vector<mpq_class> out = {mpq_class(0), mpq_class(1), mpq_class(-1)};
  if (sgn(v) != 0) {
    const mpz_class f = floor_of(v);
    out.emplace_back(f);
    out.emplace_back(f + 1);
    out.push_back(sgn(v) * power_of_two(floor_log2(v)));
    // Continued-fraction convergents p/q: the best approximations with small integers.
    mpz_class p0 = 1, q0 = 0, p1 = f, q1 = 1;
    mpq_class rest = v - f;
    for (int k = 0; k < 64 && sgn(rest) != 0; ++k) {
      const mpq_class inv = 1 / rest;
      const mpz_class a = floor_of(inv);
      rest = inv - a;
      const mpz_class p2 = a * p1 + p0, q2 = a * q1 + q0;
      mpq_class c(p2, q2);
      c.canonicalize();
      out.push_back(c);
      p0 = p1; q0 = q1; p1 = p2; q1 = q2;
    }
    // Roundings to 1, 2, ... significant bits.
    const long e = floor_log2(v);
    for (long k = 1; k <= 60; ++k) {
      const mpq_class scale = power_of_two(k - 1 - e);
      mpq_class r(floor_of(v * scale + mpq_class(1, 2)));
      r /= scale;
      out.push_back(r);
    }
  }
  const std::size_t limit = bits(v);
  out.erase(std::remove_if(out.begin(), out.end(), [&](const mpq_class& c) { return bits(c) >= limit; }),
            out.end());
  std::stable_sort(out.begin(), out.end(),
                   [](const mpq_class& a, const mpq_class& b) { return bits(a) < bits(b); });
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// Multiplies the numbers by the positive rational that makes them coprime
// integers (a direction's length does not matter to a cone or a normal).
void to_coprime_integers(std::vector<mpq_class*> v) {
  mpz_class l = 1, g = 0;
  for (mpq_class* q : v) {
    mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), q->get_den_mpz_t());
    mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), q->get_num_mpz_t());
  }
  if (sgn(g) == 0) return;
  for (mpq_class* q : v) {
    *q *= l;
    *q /= g;
  }
}

// The moves on the whole grasp that keep its exact verdict.
std::vector<Grasp> verdict_preserving_moves(const Grasp& g) {
  std::vector<Grasp> out;
  Grasp directions = g;
  for (Contact& c : directions.contacts) {
    if (c.form == Contact::Form::Cone) {
      to_coprime_integers({&c.lx, &c.ly});
      to_coprime_integers({&c.rx, &c.ry});
    } else {
      to_coprime_integers({&c.nx, &c.ny});
    }
  }
  out.push_back(directions);
  Grasp positions = g;  // a similarity: positions times one positive rational
  std::vector<mpq_class*> p;
  for (Contact& c : positions.contacts) p.insert(p.end(), {&c.x, &c.y});
  to_coprime_integers(p);
  out.push_back(positions);
  for (int k = 0; k < 3; ++k) {  // a translation that puts contact k at the origin
    Grasp t = g;
    const mpq_class ox = g.contacts[k].x, oy = g.contacts[k].y;
    for (Contact& c : t.contacts) {
      c.x -= ox;
      c.y -= oy;
    }
    out.push_back(t);
  }
  return out;
}

bool reader_accepts(const Grasp& g) {
  std::ostringstream line;
  write_grasp_line(line, g);
  std::string text = line.str();
  if (!text.empty() && text.back() == '\n') text.pop_back();
  return parse_grasp_line(text).has_value();
}

}  // namespace

std::size_t grasp_size_bits(const Grasp& g) {
  std::size_t total = 0;
  Grasp copy = g;
  for (Contact& c : copy.contacts)
    for (const mpq_class* v : numbers(c)) total += bits(*v);
  return total;
}

ShrinkResult shrink_grasp(const Grasp& g, const std::function<bool(const Grasp&)>& still_disagrees, int budget) {
  ShrinkResult r{g, false, 0};
  std::size_t size = grasp_size_bits(g);
  auto try_candidate = [&](const Grasp& candidate) {
    if (r.evaluations >= budget) return false;
    const std::size_t s = grasp_size_bits(candidate);
    if (s >= size || !reader_accepts(candidate)) return false;
    ++r.evaluations;
    if (!still_disagrees(candidate)) return false;
    r.grasp = candidate;
    size = s;
    return true;
  };
  for (bool improved = true; improved && r.evaluations < budget;) {
    improved = false;
    for (const Grasp& m : verdict_preserving_moves(r.grasp)) improved |= try_candidate(m);
    for (int c = 0; c < 3; ++c) {
      const std::size_t slots = numbers(r.grasp.contacts[c]).size();
      for (std::size_t k = 0; k < slots; ++k) {
        const mpq_class current = *numbers(r.grasp.contacts[c])[k];
        for (const mpq_class& v : simpler_values(current)) {
          Grasp candidate = r.grasp;
          *numbers(candidate.contacts[c])[k] = v;
          if (try_candidate(candidate)) {
            improved = true;
            break;
          }
          if (r.evaluations >= budget) break;
        }
      }
    }
  }
  r.simplified = size < grasp_size_bits(g);
  return r;
}

}  // namespace fc
