#include "fuzz/n/shrink_n.hpp"

#include <algorithm>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "corpus/grasps_io.hpp"
#include "corpus/n/n_grasp_line.hpp"
#include "fuzz/simpler_numbers.hpp"

namespace fc {

namespace {

std::vector<mpq_class*> numbers(Contact& c) { return {&c.x, &c.y, &c.nx, &c.ny, &c.mu}; }

// The grasp as the `.grasps` reader reads its `n` line back; nullopt if the
// line cannot be written (a cone-form contact) or the reader refuses it.
std::optional<NGrasp> read_back(const NGrasp& candidate) {
  std::ostringstream line;
  try {
    write_n_grasp_line(line, candidate);
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
  std::string text = line.str();
  if (!text.empty() && text.back() == '\n') text.pop_back();
  const std::optional<Grasp> g = parse_grasp_line(text);
  if (!g || !g->many) return std::nullopt;
  return *g->many;
}

// g without contacts [first, first + count).
NGrasp without(const NGrasp& g, std::size_t first, std::size_t count) {
  NGrasp d = g;
  d.contacts.erase(d.contacts.begin() + static_cast<long>(first),
                   d.contacts.begin() + static_cast<long>(std::min(first + count, g.contacts.size())));
  return d;
}

std::vector<NGrasp> whole_grasp_moves(const NGrasp& g) {
  std::vector<NGrasp> out;
  NGrasp directions = g;  // the verdict does not depend on a normal's length
  for (Contact& c : directions.contacts) to_coprime_integers({&c.nx, &c.ny});
  out.push_back(directions);
  NGrasp positions = g;  // a similarity: every position times one positive rational
  std::vector<mpq_class*> p;
  for (Contact& c : positions.contacts) p.insert(p.end(), {&c.x, &c.y});
  to_coprime_integers(p);
  out.push_back(positions);
  for (std::size_t k = 0; k < std::min<std::size_t>(3, g.contacts.size()); ++k) {  // contact k to the origin
    NGrasp t = g;
    for (Contact& c : t.contacts) {
      c.x -= g.contacts[k].x;
      c.y -= g.contacts[k].y;
    }
    out.push_back(t);
  }
  // The drops (the reference decides whether the grasp still disagrees):
  // coarse chunks first, so a large grasp loses half its contacts in one
  // evaluation; single contacts only once the grasp is small.
  const std::size_t n = g.contacts.size();
  for (std::size_t parts = 2; parts <= 8 && parts <= n; parts *= 2) {
    const std::size_t chunk = (n + parts - 1) / parts;
    for (std::size_t first = 0; first < n; first += chunk)
      if (chunk < n) out.push_back(without(g, first, chunk));
  }
  if (n <= kSingleDropContacts)
    for (std::size_t k = 0; n > 1 && k < n; ++k) out.push_back(without(g, k, 1));
  return out;
}

struct NShrinkOps {
  std::size_t size(const NGrasp& g) const { return n_grasp_size_bits(g); }
  std::optional<NGrasp> read_back(const NGrasp& g) const { return fc::read_back(g); }
  std::vector<NGrasp> moves(const NGrasp& g) const { return whole_grasp_moves(g); }
  std::vector<mpq_class*> slots(NGrasp& g) const {
    std::vector<mpq_class*> out;
    for (Contact& c : g.contacts)
      for (mpq_class* v : numbers(c)) out.push_back(v);
    return out;
  }
};

}  // namespace

std::size_t n_grasp_size_bits(const NGrasp& g) {
  std::size_t total = 0;
  NGrasp copy = g;
  for (Contact& c : copy.contacts)
    for (const mpq_class* v : numbers(c)) total += bit_length(*v);
  return total;
}

ShrinkResultN shrink_n_grasp(const NGrasp& g, const std::function<bool(const NGrasp&)>& still_disagrees,
                             int budget) {
  return greedy_shrink(g, still_disagrees, budget, NShrinkOps{});
}

}  // namespace fc
