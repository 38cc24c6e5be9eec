#include "fuzz/3d/shrink3.hpp"

#include <algorithm>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "corpus/3d/grasps3_io.hpp"
#include "fuzz/simpler_numbers.hpp"

namespace fc {

namespace {

using Form = Contact3::Form;

std::vector<mpq_class*> pointers(Vec3Q& v) { return {&v[0], &v[1], &v[2]}; }

// Every number of the line, each once: a circular line's one mu is contact
// 0's (read_back copies it to the others, as the line shares it).
std::vector<mpq_class*> line_numbers(Grasp3& g) {
  std::vector<mpq_class*> out;
  for (Contact3& c : g.contacts) {
    for (mpq_class* x : pointers(c.p)) out.push_back(x);
    if (c.form == Form::Circular)
      for (mpq_class* x : pointers(c.n)) out.push_back(x);
    else
      for (Vec3Q& e : c.edges)
        for (mpq_class* x : pointers(e)) out.push_back(x);
  }
  if (g.contacts[0].form == Form::Circular) out.push_back(&g.contacts[0].mu);
  return out;
}

std::optional<Grasp3> read_back(const Grasp3& candidate) {
  Grasp3 g = candidate;
  for (Contact3& c : g.contacts)
    if (c.form == Form::Circular) c.mu = g.contacts[0].mu;
  std::ostringstream line;
  try {
    write_grasp3_line(line, g);
  } catch (const std::invalid_argument&) {  // a mix of cone forms: no line holds it
    return std::nullopt;
  }
  std::string text = line.str();
  if (!text.empty() && text.back() == '\n') text.pop_back();
  return parse_grasp3_line(text);
}

std::vector<Grasp3> whole_grasp_moves(const Grasp3& g) {
  std::vector<Grasp3> out;
  Grasp3 directions = g;  // the verdict does not depend on a direction's length
  for (Contact3& c : directions.contacts) {
    if (c.form == Form::Circular) to_coprime_integers(pointers(c.n));
    for (Vec3Q& e : c.edges) to_coprime_integers(pointers(e));
  }
  out.push_back(directions);
  Grasp3 positions = g;  // a similarity: every position times one positive rational
  std::vector<mpq_class*> p;
  for (Contact3& c : positions.contacts)
    for (mpq_class* x : pointers(c.p)) p.push_back(x);
  to_coprime_integers(p);
  out.push_back(positions);
  for (int k = 0; k < 3; ++k) {  // a translation putting contact k at the origin
    Grasp3 t = g;
    for (Contact3& c : t.contacts)
      for (int a = 0; a < 3; ++a) c.p[a] -= g.contacts[k].p[a];
    out.push_back(t);
  }
  // The cone moves (the reference decides whether the grasp still disagrees).
  std::size_t edges = 0;
  bool polyhedral = true;
  for (const Contact3& c : g.contacts) {
    polyhedral &= c.form == Form::Polyhedral;
    edges = std::max(edges, c.edges.size());
  }
  if (!polyhedral) return out;
  for (std::size_t j = 0; edges > 1 && j < edges; ++j) {  // edge j dropped everywhere: K - 1 edges
    Grasp3 d = g;
    for (Contact3& c : d.contacts)
      if (j < c.edges.size() && c.edges.size() > 1) c.edges.erase(c.edges.begin() + static_cast<long>(j));
    out.push_back(d);
  }
  for (int k = 0; k < 3; ++k) {  // an edge of contact k replaced by its simplest other edge
    const std::vector<Vec3Q>& e = g.contacts[k].edges;
    auto bits = [](const Vec3Q& v) { return bit_length(v[0]) + bit_length(v[1]) + bit_length(v[2]); };
    for (std::size_t j = 0; j < e.size(); ++j) {
      std::optional<std::size_t> simplest;
      for (std::size_t i = 0; i < e.size(); ++i)
        if (e[i] != e[j] && (!simplest || bits(e[i]) < bits(e[*simplest]))) simplest = i;
      if (!simplest || bits(e[*simplest]) >= bits(e[j])) continue;
      Grasp3 d = g;
      d.contacts[k].edges[j] = e[*simplest];
      out.push_back(d);
    }
  }
  return out;
}

struct SpatialShrinkOps {
  std::size_t size(const Grasp3& g) const { return grasp3_size_bits(g); }
  std::optional<Grasp3> read_back(const Grasp3& g) const { return fc::read_back(g); }
  std::vector<Grasp3> moves(const Grasp3& g) const { return whole_grasp_moves(g); }
  std::vector<mpq_class*> slots(Grasp3& g) const { return line_numbers(g); }
};

}  // namespace

std::size_t grasp3_size_bits(const Grasp3& g) {
  Grasp3 copy = g;
  // The line pads every polyhedral contact to the largest edge count.
  std::size_t edges = 0;
  for (const Contact3& c : copy.contacts) edges = std::max(edges, c.edges.size());
  for (Contact3& c : copy.contacts)
    if (c.form == Form::Polyhedral && !c.edges.empty())
      while (c.edges.size() < edges) c.edges.push_back(c.edges.back());
  std::size_t total = 0;
  for (const mpq_class* v : line_numbers(copy)) total += bit_length(*v);
  return total;
}

ShrinkResult3 shrink_grasp3(const Grasp3& g, const std::function<bool(const Grasp3&)>& still_disagrees,
                            int budget) {
  return greedy_shrink(g, still_disagrees, budget, SpatialShrinkOps{});
}

}  // namespace fc
