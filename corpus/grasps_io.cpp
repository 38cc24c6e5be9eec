#include "corpus/grasps_io.hpp"

#include <istream>
#include <new>
#include <ostream>

#include "corpus/n/n_grasp_line.hpp"
#include "corpus/rational_text.hpp"

namespace fc {
namespace {

using line_reader::quote;
using line_reader::Token;

std::optional<Grasp> fail(std::string* why, std::string reason) {
  if (why) *why = std::move(reason);
  return std::nullopt;
}

enum class Kind { Plain, Mus, Cone };

struct KindInfo {
  const char* keyword;                 // nullptr for the plain kind
  std::vector<const char*> per_contact;  // field names of one contact's tokens
  bool shared_mu;                      // one mu token after the contacts
  const char* layout;                  // for the wrong-count message
};

const KindInfo& info(Kind k) {
  static const KindInfo plain{nullptr, {"x", "y", "nx", "ny"}, true,
                              "x y nx ny for each of 3 contacts, then mu"};
  static const KindInfo mus{"mus", {"x", "y", "nx", "ny", "mu"}, false,
                            "x y nx ny mu for each of 3 contacts"};
  static const KindInfo cone{"cone", {"x", "y", "lx", "ly", "rx", "ry"}, false,
                             "x y lx ly rx ry for each of 3 contacts"};
  return k == Kind::Plain ? plain : k == Kind::Mus ? mus : cone;
}

std::optional<Grasp> parse_line(std::string_view line, std::size_t column_base, std::string* why,
                                bool* is_blank) {
  if (is_blank) *is_blank = false;
  std::optional<std::vector<Token>> split = line_reader::split_line(line, column_base, why);
  if (!split) return std::nullopt;
  const std::vector<Token>& tokens = *split;
  if (tokens.empty()) {
    if (is_blank) *is_blank = true;
    if (why) why->clear();
    return std::nullopt;
  }

  if (tokens[0].text == "n") {  // any number of contacts: corpus/n/n_grasp_line.hpp
    std::optional<NGrasp> n = parse_n_grasp_tokens(tokens, why);
    if (!n) return std::nullopt;
    Grasp g;
    g.expected = n->expected;
    g.many = std::make_shared<const NGrasp>(std::move(*n));
    return g;
  }
  Kind kind = Kind::Plain;
  if (tokens[0].text == "mus") kind = Kind::Mus;
  else if (tokens[0].text == "cone") kind = Kind::Cone;
  else if (line_reader::is_unknown_keyword(tokens[0].text))
    return fail(why, "unknown line kind " + quote(tokens[0].text) +
                         " (a line starts with a number, 'mus', 'cone' or 'n')");
  const KindInfo& k = info(kind);
  const std::size_t first = k.keyword ? 1 : 0;
  const std::size_t values = 3 * k.per_contact.size() + (k.shared_mu ? 1 : 0);
  const std::size_t found = tokens.size() - first;
  if (found != values && found != values + 1) {
    const std::string where = k.keyword ? std::string(" after '") + k.keyword + "'" : "";
    return fail(why, line_reader::wrong_token_count(found, where, values, k.layout));
  }

  std::vector<mpq_class> v;
  v.reserve(values);
  for (std::size_t i = 0; i < values; ++i) {
    const Token& t = tokens[first + i];
    const std::size_t per = k.per_contact.size();
    std::string field = i < 3 * per ? std::string(k.per_contact[i % per]) + std::to_string(i / per + 1)
                                    : std::string("mu");
    std::string reason;
    std::optional<mpq_class> q = parse_rational(t.text, &reason);
    if (!q) return fail(why, line_reader::bad_number(first + i + 1, field, t, reason));
    v.push_back(std::move(*q));
  }

  Grasp g;
  if (found == values + 1) {
    bool verdict = false;
    if (!line_reader::parse_expected_verdict(tokens.back(), tokens.size(), &verdict, why))
      return std::nullopt;
    g.expected = verdict;
  }

  for (int c = 0; c < 3; ++c) {
    const std::string who = "contact " + std::to_string(c + 1) + ": ";
    const std::size_t base = static_cast<std::size_t>(c) * k.per_contact.size();
    const mpq_class& x = v[base];
    const mpq_class& y = v[base + 1];
    if (kind == Kind::Cone) {
      const mpq_class &lx = v[base + 2], &ly = v[base + 3], &rx = v[base + 4], &ry = v[base + 5];
      if (sgn(lx) == 0 && sgn(ly) == 0) return fail(why, who + "zero left cone edge (lx = ly = 0)");
      if (sgn(rx) == 0 && sgn(ry) == 0) return fail(why, who + "zero right cone edge (rx = ry = 0)");
      if (sgn(mpq_class(lx * ry - ly * rx)) == 0 && sgn(mpq_class(lx * rx + ly * ry)) < 0)
        return fail(why, who +
                             "cone edges point in opposite directions (a half-angle of 90 degrees "
                             "is not a friction cone)");
      g.contacts[c] = Contact::with_cone(x, y, lx, ly, rx, ry);
    } else {
      const mpq_class &nx = v[base + 2], &ny = v[base + 3];
      const mpq_class& mu = kind == Kind::Mus ? v[base + 4] : v.back();
      if (sgn(nx) == 0 && sgn(ny) == 0) return fail(why, who + "zero normal (nx = ny = 0)");
      if (sgn(mu) <= 0)
        return fail(why, (kind == Kind::Mus ? who : std::string()) + "mu must be > 0, got " +
                             format_rational(mu));
      g.contacts[c] = Contact::with_normal(x, y, nx, ny, mu);
    }
  }
  return g;
}

std::string join(const std::vector<std::string>& parts, const char* sep) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (i) out += sep;
    out += parts[i];
  }
  return out;
}

}  // namespace

std::optional<Grasp> parse_grasp_line(std::string_view line, std::string* why, bool* is_blank) {
  try {
    return parse_line(line, 0, why, is_blank);
  } catch (const std::bad_alloc&) {
    if (is_blank) *is_blank = false;
    return fail(why, "out of memory");
  }
}

ReadResult read_grasps(std::istream& in, const std::string& name) {
  return line_reader::read_lines<ReadResult>(
      in, name, [](std::string_view line, std::size_t column_base, std::string* why, bool* blank) {
        return parse_line(line, column_base, why, blank);
      });
}

ReadResult read_grasps_file(const std::string& path) {
  return line_reader::read_file<ReadResult>(
      path, [](std::istream& in, const std::string& name) { return read_grasps(in, name); });
}

void write_grasp_line(std::ostream& out, const Grasp& g) {
  if (g.many) return write_n_grasp_line(out, *g.many);
  bool all_normal = true;
  for (const Contact& c : g.contacts) all_normal = all_normal && c.form == Contact::Form::Normal;
  const bool shared_mu = all_normal && g.contacts[0].mu == g.contacts[1].mu &&
                         g.contacts[0].mu == g.contacts[2].mu;

  // Groups are separated by two spaces, as docs/input.md lays the line out.
  std::vector<std::string> groups;
  if (!shared_mu) groups.push_back(all_normal ? "mus" : "cone");
  for (const Contact& c : g.contacts) {
    std::vector<std::string> t{format_rational(c.x), format_rational(c.y)};
    if (!all_normal) {
      if (c.form == Contact::Form::Cone) {
        for (const mpq_class* q : {&c.lx, &c.ly, &c.rx, &c.ry}) t.push_back(format_rational(*q));
      } else {
        // n ± mu*rot90(n), rot90(x, y) = (-y, x), exactly as kernels/cone_grasp.hpp.
        t.push_back(format_rational(mpq_class(c.nx - c.mu * c.ny)));
        t.push_back(format_rational(mpq_class(c.ny + c.mu * c.nx)));
        t.push_back(format_rational(mpq_class(c.nx + c.mu * c.ny)));
        t.push_back(format_rational(mpq_class(c.ny - c.mu * c.nx)));
      }
    } else {
      t.push_back(format_rational(c.nx));
      t.push_back(format_rational(c.ny));
      if (!shared_mu) t.push_back(format_rational(c.mu));
    }
    groups.push_back(join(t, " "));
  }
  if (shared_mu) groups.push_back(format_rational(g.contacts[0].mu));
  if (g.expected) groups.push_back(*g.expected ? "1" : "0");
  out << join(groups, "  ") << '\n';
}

void write_grasps(std::ostream& out, const std::vector<Grasp>& gs, const std::string& header_comment) {
  line_reader::write_comment(out, header_comment);
  for (const Grasp& g : gs) write_grasp_line(out, g);
}

}  // namespace fc
