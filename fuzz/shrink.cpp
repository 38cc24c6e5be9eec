#include "fuzz/shrink.hpp"

#include <algorithm>
#include <sstream>
#include <vector>

#include "corpus/grasps_io.hpp"
#include "fuzz/greedy_shrink.hpp"
#include "fuzz/simpler_numbers.hpp"

namespace fc {

namespace {

std::vector<mpq_class*> numbers(Contact& c) {
  if (c.form == Contact::Form::Cone) return {&c.x, &c.y, &c.lx, &c.ly, &c.rx, &c.ry};
  return {&c.x, &c.y, &c.nx, &c.ny, &c.mu};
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

// The planar grasp's parts for greedy_shrink.
struct PlanarShrinkOps {
  std::size_t size(const Grasp& g) const { return grasp_size_bits(g); }
  // The writer is lossless, so an accepted line reads back as the grasp itself.
  std::optional<Grasp> read_back(const Grasp& g) const {
    std::ostringstream line;
    write_grasp_line(line, g);
    std::string text = line.str();
    if (!text.empty() && text.back() == '\n') text.pop_back();
    if (!parse_grasp_line(text)) return std::nullopt;
    return g;
  }
  std::vector<Grasp> moves(const Grasp& g) const { return verdict_preserving_moves(g); }
  std::vector<mpq_class*> slots(Grasp& g) const {
    std::vector<mpq_class*> out;
    for (Contact& c : g.contacts)
      for (mpq_class* v : numbers(c)) out.push_back(v);
    return out;
  }
};

}  // namespace

std::size_t grasp_size_bits(const Grasp& g) {
  std::size_t total = 0;
  Grasp copy = g;
  for (Contact& c : copy.contacts)
    for (const mpq_class* v : numbers(c)) total += bit_length(*v);
  return total;
}

ShrinkResult shrink_grasp(const Grasp& g, const std::function<bool(const Grasp&)>& still_disagrees, int budget) {
  return greedy_shrink(g, still_disagrees, budget, PlanarShrinkOps{});
}

}  // namespace fc
