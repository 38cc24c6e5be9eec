#include "corpus/grasps_io.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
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

bool reject(std::string* why, std::string reason) {
  if (why) *why = std::move(reason);
  return false;
}

// The number a value token (0-based, after the keyword) of a line kind sets.
// A plain line's shared mu lands in contact 1 and is copied to the others.
mpq_class& value_slot(Kind kind, Grasp& g, std::size_t i) {
  const std::size_t per = info(kind).per_contact.size();
  if (i == 3 * per) return g.contacts[0].mu;
  Contact& c = g.contacts[i / per];
  switch (i % per) {
    case 0: return c.x;
    case 1: return c.y;
    case 2: return kind == Kind::Cone ? c.lx : c.nx;
    case 3: return kind == Kind::Cone ? c.ly : c.ny;
    case 4: return kind == Kind::Cone ? c.rx : c.mu;
    default: return c.ry;
  }
}

// Parses into `g` in place: the numbers are written into g's own rationals,
// so a caller that parses line after line into the same grasp (the
// streaming reader's chunks) stops allocating once they are large enough.
// Every field a fresh grasp would hold is set (the unused form's to 0), so
// the result is the grasp a fresh parse gives. On a bad line g is garbage.
bool parse_line_into(std::string_view line, std::size_t column_base, Grasp& g, std::string* why,
                     bool* is_blank) {
  if (is_blank) *is_blank = false;
  thread_local std::vector<Token> tokens;  // its capacity is kept from line to line
  if (!line_reader::split_line_into(line, column_base, tokens, why)) return false;
  if (tokens.empty()) {
    if (is_blank) *is_blank = true;
    if (why) why->clear();
    return false;
  }

  if (tokens[0].text == "n") {  // any number of contacts: corpus/n/n_grasp_line.hpp
    std::optional<NGrasp> n = parse_n_grasp_tokens(tokens, why);
    if (!n) return false;
    g.expected = n->expected;
    g.many = std::make_shared<const NGrasp>(std::move(*n));
    return true;
  }
  g.many.reset();  // g may hold an earlier line's N-contact grasp
  Kind kind = Kind::Plain;
  if (tokens[0].text == "mus") kind = Kind::Mus;
  else if (tokens[0].text == "cone") kind = Kind::Cone;
  else if (line_reader::is_unknown_keyword(tokens[0].text))
    return reject(why, "unknown line kind " + quote(tokens[0].text) +
                           " (a line starts with a number, 'mus', 'cone' or 'n')");
  const KindInfo& k = info(kind);
  const std::size_t first = k.keyword ? 1 : 0;
  const std::size_t values = 3 * k.per_contact.size() + (k.shared_mu ? 1 : 0);
  const std::size_t found = tokens.size() - first;
  if (found != values && found != values + 1) {
    const std::string where = k.keyword ? std::string(" after '") + k.keyword + "'" : "";
    return reject(why, line_reader::wrong_token_count(found, where, values, k.layout));
  }

  for (std::size_t i = 0; i < values; ++i) {
    const Token& t = tokens[first + i];
    std::string reason;
    if (!parse_rational_into(t.text, value_slot(kind, g, i), &reason)) {
      const std::size_t per = k.per_contact.size();
      const std::string field = i < 3 * per ? std::string(k.per_contact[i % per]) + std::to_string(i / per + 1)
                                            : std::string("mu");
      return reject(why, line_reader::bad_number(first + i + 1, field, t, reason));
    }
  }

  g.expected.reset();
  if (found == values + 1) {
    bool verdict = false;
    if (!line_reader::parse_expected_verdict(tokens.back(), tokens.size(), &verdict, why)) return false;
    g.expected = verdict;
  }

  for (int c = 0; c < 3; ++c) {
    Contact& ct = g.contacts[c];
    auto who = [c] { return "contact " + std::to_string(c + 1) + ": "; };  // built for a message only
    if (kind == Kind::Cone) {
      const mpq_class &lx = ct.lx, &ly = ct.ly, &rx = ct.rx, &ry = ct.ry;
      if (sgn(lx) == 0 && sgn(ly) == 0) return reject(why, who() + "zero left cone edge (lx = ly = 0)");
      if (sgn(rx) == 0 && sgn(ry) == 0) return reject(why, who() + "zero right cone edge (rx = ry = 0)");
      if (sgn(mpq_class(lx * ry - ly * rx)) == 0 && sgn(mpq_class(lx * rx + ly * ry)) < 0)
        return reject(why, who() +
                               "cone edges point in opposite directions (a half-angle of 90 degrees "
                               "is not a friction cone)");
      ct.form = Contact::Form::Cone;
      ct.nx = 0;
      ct.ny = 0;
      ct.mu = 0;
    } else {
      if (kind == Kind::Plain && c > 0) ct.mu = g.contacts[0].mu;
      if (sgn(ct.nx) == 0 && sgn(ct.ny) == 0) return reject(why, who() + "zero normal (nx = ny = 0)");
      if (sgn(ct.mu) <= 0)
        return reject(why, (kind == Kind::Mus ? who() : std::string()) + "mu must be > 0, got " +
                               format_rational(ct.mu));
      ct.form = Contact::Form::Normal;
      ct.lx = 0;
      ct.ly = 0;
      ct.rx = 0;
      ct.ry = 0;
    }
  }
  return true;
}

std::optional<Grasp> parse_line(std::string_view line, std::size_t column_base, std::string* why,
                                bool* is_blank) {
  std::optional<Grasp> g(std::in_place);
  if (!parse_line_into(line, column_base, *g, why, is_blank)) g.reset();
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

// format_rational of a finite double's exact value, without GMP for all but
// integers beyond 2^63. Its cases: 0; an integer in decimal; any other
// double (a dyadic rational) as the normalized hexfloat "[-]0x1.HHHp-E"
// with trailing zero digits dropped, the shortest form of hexfloat_text
// (corpus/rational_text.cpp). A double's text is far below the reader's
// caps, so format_rational never takes its long-number alternatives here.
void append_double(std::string& out, double d) {
  if (d == 0) {
    out += '0';  // -0.0 too: its exact value is 0
    return;
  }
  char buf[32];
  if (d == std::floor(d)) {
    if (std::fabs(d) < 0x1p63) {
      const auto r = std::to_chars(buf, buf + sizeof buf, static_cast<long long>(d));
      out.append(buf, r.ptr);
    } else {
      mpz_class z;
      mpz_set_d(z.get_mpz_t(), d);  // exact: d is an integer
      out += z.get_str(10);
    }
    return;
  }
  int e2 = 0;
  const double f = std::frexp(std::fabs(d), &e2);  // |d| = f 2^e2, f in [1/2, 1), also for subnormals
  std::uint64_t m = static_cast<std::uint64_t>(std::ldexp(f, 53));  // exact: f has at most 53 bits
  long long e = static_cast<long long>(e2) - 53;                    // |d| = m 2^e
  const int zeros = __builtin_ctzll(m);
  m >>= zeros;  // m odd
  e += zeros;
  const int bits = 64 - __builtin_clzll(m);
  const long long exponent = (bits - 1) + e;
  std::uint64_t fraction = m & ~(std::uint64_t{1} << (bits - 1));
  const int fraction_bits = bits - 1, pad = (4 - fraction_bits % 4) % 4;
  fraction <<= pad;
  int digits = (fraction_bits + pad) / 4;
  out += d < 0 ? "-0x1" : "0x1";
  if (digits > 0) {
    while (digits > 0 && (fraction & 0xf) == 0) fraction >>= 4, --digits;  // trailing zeros
    if (digits > 0) {
      out += '.';
      static const char hex[] = "0123456789abcdef";
      for (int k = digits - 1; k >= 0; --k) out += hex[(fraction >> (4 * k)) & 0xf];
    }
  }
  out += exponent < 0 ? "p-" : "p+";
  const auto r = std::to_chars(buf, buf + sizeof buf, exponent < 0 ? -exponent : exponent);
  out.append(buf, r.ptr);
}

}  // namespace

void append_grasp_line(std::string& out, const DoubleContacts& k, const std::optional<bool>& expected) {
  // The layout of write_grasp_line: plain when the three mu are equal (as
  // rationals, so as doubles), else `mus`; groups separated by two spaces.
  const bool shared_mu = k[0][4] == k[1][4] && k[0][4] == k[2][4];
  if (!shared_mu) out += "mus  ";
  for (int c = 0; c < 3; ++c) {
    if (c) out += "  ";
    for (int j = 0; j < (shared_mu ? 4 : 5); ++j) {
      if (j) out += ' ';
      append_double(out, k[c][j]);
    }
  }
  if (shared_mu) out += "  ", append_double(out, k[0][4]);
  if (expected) out += *expected ? "  1" : "  0";
  out += '\n';
}

std::optional<Grasp> parse_grasp_line(std::string_view line, std::string* why, bool* is_blank) {
  try {
    return parse_line(line, 0, why, is_blank);
  } catch (const std::bad_alloc&) {
    if (is_blank) *is_blank = false;
    return fail(why, "out of memory");
  }
}

bool parse_grasp_file_line(std::string_view line, std::size_t column_base, Grasp& out, std::string* why,
                           bool* is_blank) {
  return parse_line_into(line, column_base, out, why, is_blank);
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
