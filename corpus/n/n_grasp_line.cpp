#include "corpus/n/n_grasp_line.hpp"

#include <ostream>
#include <stdexcept>

#include "corpus/rational_text.hpp"
#include "support/integer_text.hpp"

namespace fc {
namespace {

constexpr std::size_t kPerContact = 5;  // x y nx ny mu
const char* const kFields[kPerContact] = {"x", "y", "nx", "ny", "mu"};

std::optional<NGrasp> fail(std::string* why, std::string reason) {
  if (why) *why = std::move(reason);
  return std::nullopt;
}

}  // namespace

std::optional<NGrasp> parse_n_grasp_tokens(const std::vector<line_reader::Token>& tokens, std::string* why) {
  using line_reader::quote;
  if (tokens.size() < 2) return fail(why, "missing the number of contacts N after 'n'");
  const std::optional<std::size_t> count = parse_integer<std::size_t>(tokens[1].text);
  if (!count)
    return fail(why, "bad number of contacts " + quote(tokens[1].text) + " after 'n' (an integer from " +
                         std::to_string(kMinContactsN) + " to " + std::to_string(kMaxContactsN) + ")");
  const std::size_t n = *count;
  if (n < kMinContactsN || n > kMaxContactsN)
    return fail(why, "number of contacts N = " + std::to_string(n) + " out of range " +
                         std::to_string(kMinContactsN) + ".." + std::to_string(kMaxContactsN));
  const std::size_t values = kPerContact * n;
  const std::size_t found = tokens.size() - 2;
  if (found != values && found != values + 1)
    return fail(why, line_reader::wrong_token_count(found, " after 'n " + std::to_string(n) + "'", values,
                                                    "x y nx ny mu for each of " + std::to_string(n) +
                                                        " contacts"));
  NGrasp g;
  if (found == values + 1) {
    bool verdict = false;
    if (!line_reader::parse_expected_verdict(tokens.back(), tokens.size(), &verdict, why)) return std::nullopt;
    g.expected = verdict;
  }
  g.contacts.reserve(n);
  mpq_class v[kPerContact];
  for (std::size_t c = 0; c < n; ++c) {
    for (std::size_t k = 0; k < kPerContact; ++k) {
      const std::size_t index = 2 + c * kPerContact + k;
      const line_reader::Token& t = tokens[index];
      std::string reason;
      std::optional<mpq_class> q = parse_rational(t.text, &reason);
      if (!q)
        return fail(why, line_reader::bad_number(index + 1, kFields[k] + std::to_string(c + 1), t, reason));
      v[k] = std::move(*q);
    }
    const std::string who = "contact " + std::to_string(c + 1) + ": ";
    if (sgn(v[2]) == 0 && sgn(v[3]) == 0) return fail(why, who + "zero normal (nx = ny = 0)");
    if (sgn(v[4]) < 0) return fail(why, who + "mu must be >= 0 (0: frictionless), got " + format_rational(v[4]));
    g.contacts.push_back(Contact::with_normal(v[0], v[1], v[2], v[3], v[4]));
  }
  return g;
}

void write_n_grasp_line(std::ostream& out, const NGrasp& g) {
  // Groups separated by two spaces, as docs/input.md lays the line out.
  std::string line = "n " + std::to_string(g.contacts.size());
  for (const Contact& c : g.contacts) {
    if (c.form != Contact::Form::Normal)
      throw std::invalid_argument("an 'n' line states normals and mu; a cone-form contact has no such form");
    line += "  ";
    line += format_rational(c.x) + ' ' + format_rational(c.y) + ' ' + format_rational(c.nx) + ' ' +
            format_rational(c.ny) + ' ' + format_rational(c.mu);
  }
  if (g.expected) line += *g.expected ? "  1" : "  0";
  line += '\n';
  out << line;
}

}  // namespace fc
