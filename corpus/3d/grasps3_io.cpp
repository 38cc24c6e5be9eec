#include "corpus/3d/grasps3_io.hpp"

#include <algorithm>
#include <charconv>
#include <istream>
#include <new>
#include <ostream>
#include <stdexcept>

#include "corpus/3d/pointed_cone.hpp"
#include "corpus/rational_text.hpp"

namespace fc {
namespace {

using line_reader::quote;
using line_reader::Token;

constexpr std::string_view kEdgesKeyword = "edges";
constexpr std::size_t kCircularValues = 19;  // 3 x (x y z nx ny nz), then mu

std::optional<Grasp3> fail(std::string* why, std::string reason) {
  if (why) *why = std::move(reason);
  return std::nullopt;
}

bool is_zero(const Vec3Q& v) { return sgn(v[0]) == 0 && sgn(v[1]) == 0 && sgn(v[2]) == 0; }

// The field number token i (0-based, after the keyword and K) states, for
// messages: x1, nz3, mu; x2, e2.5y (contact 2's fifth edge, y) for K edges.
std::string circular_field(std::size_t i, std::size_t /*k*/) {
  static const char* const names[] = {"x", "y", "z", "nx", "ny", "nz"};
  return i < 18 ? names[i % 6] + std::to_string(i / 6 + 1) : "mu";
}

std::string edges_field(std::size_t i, std::size_t k) {
  static const char* const axes[] = {"x", "y", "z"};
  const std::size_t per = 3 + 3 * k;
  const std::size_t contact = i / per + 1, at = i % per;
  if (at < 3) return axes[at] + std::to_string(contact);
  const std::size_t edge = (at - 3) / 3 + 1;
  return "e" + std::to_string(contact) + "." + std::to_string(edge) + axes[(at - 3) % 3];
}

// K: an integer token read with from_chars, digits only (no sign, no
// spaces), within [kMinConeEdges, kMaxConeEdges].
std::optional<int> parse_edge_count(std::string_view t) {
  if (t.empty() || t[0] < '0' || t[0] > '9') return std::nullopt;
  int k = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), k);
  if (ec != std::errc() || end != t.data() + t.size()) return std::nullopt;
  if (k < kMinConeEdges || k > kMaxConeEdges) return std::nullopt;
  return k;
}

// Reads tokens [first, first + count) as exact rationals.
bool parse_numbers(const std::vector<Token>& tokens, std::size_t first, std::size_t count,
                   std::string (*field)(std::size_t, std::size_t), std::size_t k,
                   std::vector<mpq_class>* out, std::string* why) {
  out->reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const Token& t = tokens[first + i];
    std::string reason;
    std::optional<mpq_class> q = parse_rational(t.text, &reason);
    if (!q) {
      if (why) *why = line_reader::bad_number(first + i + 1, field(i, k), t, reason);
      return false;
    }
    out->push_back(std::move(*q));
  }
  return true;
}

// The values move into the grasp, each being used once (mu, shared, is not
// taken this way): the reader's cost is mostly allocation.
Vec3Q take_vec(std::vector<mpq_class>& v, std::size_t at) {
  return {std::move(v[at]), std::move(v[at + 1]), std::move(v[at + 2])};
}

std::optional<Grasp3> parse_line(std::string_view line, std::size_t column_base, std::string* why,
                                 bool* is_blank) {
  if (is_blank) *is_blank = false;
  const std::optional<std::vector<Token>> split = line_reader::split_line(line, column_base, why);
  if (!split) return std::nullopt;
  const std::vector<Token>& tokens = *split;
  if (tokens.empty()) {
    if (is_blank) *is_blank = true;
    if (why) why->clear();
    return std::nullopt;
  }

  const bool polyhedral = tokens[0].text == kEdgesKeyword;
  if (!polyhedral && line_reader::is_unknown_keyword(tokens[0].text))
    return fail(why, "unknown line kind " + quote(tokens[0].text) +
                         " (a line starts with a number or 'edges')");

  std::size_t first = 0, values = kCircularValues, k = 0;
  std::string where, layout = "x y z nx ny nz for each of 3 contacts, then mu";
  if (polyhedral) {
    if (tokens.size() < 2)
      return fail(why, "'edges' must be followed by the edge count K, an integer from " +
                           std::to_string(kMinConeEdges) + " to " + std::to_string(kMaxConeEdges));
    const std::optional<int> count = parse_edge_count(tokens[1].text);
    if (!count)
      return fail(why, "edge count K (token 2, column " + std::to_string(tokens[1].column) +
                           ") must be an integer from " + std::to_string(kMinConeEdges) + " to " +
                           std::to_string(kMaxConeEdges) + ", got " + quote(tokens[1].text));
    k = static_cast<std::size_t>(*count);
    first = 2;
    values = 3 * (3 + 3 * k);
    where = " after 'edges " + std::to_string(k) + "'";
    layout = "x y z and then " + std::to_string(k) + (k == 1 ? " edge direction" : " edge directions") +
             " ex ey ez for each of 3 contacts";
  }
  const std::size_t found = tokens.size() - first;
  if (found != values && found != values + 1)
    return fail(why, line_reader::wrong_token_count(found, where, values, layout));

  std::vector<mpq_class> v;
  if (!parse_numbers(tokens, first, values, polyhedral ? edges_field : circular_field, k, &v, why))
    return std::nullopt;

  Grasp3 g;
  if (found == values + 1) {
    bool verdict = false;
    if (!line_reader::parse_expected_verdict(tokens.back(), tokens.size(), &verdict, why))
      return std::nullopt;
    g.expected = verdict;
  }

  for (std::size_t c = 0; c < 3; ++c) {
    const std::string who = "contact " + std::to_string(c + 1) + ": ";
    if (polyhedral) {
      const std::size_t base = c * (3 + 3 * k);
      std::vector<Vec3Q> edges;
      edges.reserve(k);
      for (std::size_t e = 0; e < k; ++e) {
        edges.push_back(take_vec(v, base + 3 + 3 * e));
        if (is_zero(edges.back())) {
          const std::string name = "e" + std::to_string(c + 1) + "." + std::to_string(e + 1);
          return fail(why, who + "zero edge " + std::to_string(e + 1) + " (" + name + "x = " + name +
                               "y = " + name + "z = 0)");
        }
      }
      if (!in_open_halfspace(edges))
        return fail(why, who +
                             "edges not inside an open half-space (a nonnegative combination of them "
                             "is zero: not a pointed cone)");
      g.contacts[c] = Contact3::polyhedral(take_vec(v, base), std::move(edges));
    } else {
      const std::size_t base = c * 6;
      Vec3Q n = take_vec(v, base + 3);
      if (is_zero(n)) return fail(why, who + "zero normal (nx = ny = nz = 0)");
      if (sgn(v.back()) <= 0) return fail(why, "mu must be > 0, got " + format_rational(v.back()));
      g.contacts[c] = Contact3::circular(take_vec(v, base), std::move(n), v.back());
    }
  }
  return g;
}

// Which line states g exactly (see the header), or throws.
bool writes_as_circular(const Grasp3& g) {
  const auto& c = g.contacts;
  int circular = 0;
  for (const Contact3& x : c) circular += x.form == Contact3::Form::Circular;
  if (circular == 3) {
    if (c[0].mu != c[1].mu || c[0].mu != c[2].mu)
      throw std::invalid_argument(
          "write_grasp3_line: circular contacts with different mu (a circular .grasps3 line carries one "
          "shared mu)");
    return true;
  }
  if (circular > 0)
    throw std::invalid_argument(
        "write_grasp3_line: circular and polyhedral contacts in one grasp (a circular cone has no exact "
        "polyhedral form)");
  for (const Contact3& x : c)
    if (x.edges.empty()) throw std::invalid_argument("write_grasp3_line: a polyhedral contact without edges");
  return false;
}

void write_line(std::ostream& out, const Grasp3& g, bool circular) {
  std::size_t k = 0;
  for (const Contact3& c : g.contacts) k = std::max(k, c.edges.size());
  // Groups are separated by two spaces, as the format lays the line out.
  std::string line;
  auto group = [&](const std::string& text) {
    if (!line.empty()) line += "  ";
    line += text;
  };
  if (!circular) group(std::string(kEdgesKeyword) + " " + std::to_string(k));
  for (const Contact3& c : g.contacts) {
    std::string t;
    auto add = [&](const Vec3Q& v) {
      for (const mpq_class& q : v) {
        if (!t.empty()) t += ' ';
        t += format_rational(q);
      }
    };
    add(c.p);
    if (circular) add(c.n);
    else
      for (std::size_t e = 0; e < k; ++e) add(c.edges[std::min(e, c.edges.size() - 1)]);
    group(t);
  }
  if (circular) group(format_rational(g.contacts[0].mu));
  if (g.expected) group(*g.expected ? "1" : "0");
  out << line << '\n';
}

}  // namespace

std::optional<Grasp3> parse_grasp3_line(std::string_view line, std::string* why, bool* is_blank) {
  try {
    return parse_line(line, 0, why, is_blank);
  } catch (const std::bad_alloc&) {
    if (is_blank) *is_blank = false;
    return fail(why, "out of memory");
  }
}

bool parse_grasp3_file_line(std::string_view line, std::size_t column_base, Grasp3& out, std::string* why,
                            bool* is_blank) {
  std::optional<Grasp3> g = parse_line(line, column_base, why, is_blank);
  if (!g) return false;
  out = std::move(*g);
  return true;
}

ReadResult3 read_grasps3(std::istream& in, const std::string& name) {
  return line_reader::read_lines<ReadResult3>(
      in, name, [](std::string_view line, std::size_t column_base, std::string* why, bool* blank) {
        return parse_line(line, column_base, why, blank);
      });
}

ReadResult3 read_grasps3_file(const std::string& path) {
  return line_reader::read_file<ReadResult3>(
      path, [](std::istream& in, const std::string& name) { return read_grasps3(in, name); });
}

void write_grasp3_line(std::ostream& out, const Grasp3& g) { write_line(out, g, writes_as_circular(g)); }

void write_grasps3(std::ostream& out, const std::vector<Grasp3>& gs, const std::string& header_comment) {
  std::vector<bool> circular;
  circular.reserve(gs.size());
  for (const Grasp3& g : gs) circular.push_back(writes_as_circular(g));
  line_reader::write_comment(out, header_comment);
  for (std::size_t i = 0; i < gs.size(); ++i) write_line(out, gs[i], circular[i]);
}

}  // namespace fc
