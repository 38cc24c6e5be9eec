#include "corpus/grasps_io.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <istream>
#include <new>
#include <ostream>

#include "corpus/rational_text.hpp"

namespace fc {
namespace {

constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";
constexpr std::size_t kQuoteLimit = 40;  // bytes of a bad token shown in a message

// Offset of the first byte that does not start a well-formed UTF-8 sequence
// (overlong forms, surrogates and code points above U+10FFFF are rejected),
// or npos when all of `s` is valid.
std::size_t first_invalid_utf8(std::string_view s) {
  auto cont = [&](std::size_t i) {
    return i < s.size() && (static_cast<unsigned char>(s[i]) & 0xC0) == 0x80;
  };
  std::size_t i = 0;
  while (i < s.size()) {
    const auto b = static_cast<unsigned char>(s[i]);
    if (b < 0x80) {
      ++i;
      continue;
    }
    std::size_t length = 0;
    unsigned char lo = 0x80, hi = 0xBF;  // allowed range of the second byte
    if (b >= 0xC2 && b <= 0xDF) {
      length = 2;
    } else if (b >= 0xE0 && b <= 0xEF) {
      length = 3;
      if (b == 0xE0) lo = 0xA0;  // overlong
      if (b == 0xED) hi = 0x9F;  // UTF-16 surrogates
    } else if (b >= 0xF0 && b <= 0xF4) {
      length = 4;
      if (b == 0xF0) lo = 0x90;  // overlong
      if (b == 0xF4) hi = 0x8F;  // above U+10FFFF
    } else {
      return i;
    }
    if (i + 1 >= s.size()) return i;
    const auto second = static_cast<unsigned char>(s[i + 1]);
    if (second < lo || second > hi) return i;
    for (std::size_t k = 2; k < length; ++k)
      if (!cont(i + k)) return i;
    i += length;
  }
  return std::string_view::npos;
}

struct Token {
  std::string_view text;
  std::size_t column;  // 1-based byte column in the line as the file has it
};

// Tokens are separated by spaces and tabs only; everything from '#' on is a
// comment, even directly after a token ("1#note" is the token "1").
std::vector<Token> tokenize(std::string_view line, std::size_t column_base) {
  std::vector<Token> tokens;
  std::size_t i = 0;
  const std::size_t end = std::min(line.find('#'), line.size());
  while (i < end) {
    while (i < end && (line[i] == ' ' || line[i] == '\t')) ++i;
    if (i == end) break;
    const std::size_t start = i;
    while (i < end && line[i] != ' ' && line[i] != '\t') ++i;
    tokens.push_back({line.substr(start, i - start), column_base + start + 1});
  }
  return tokens;
}

// A token as a message shows it: at most kQuoteLimit bytes, cut on a
// character boundary, control bytes escaped so a message stays one line.
std::string quote(std::string_view token) {
  std::size_t cut = token.size();
  if (cut > kQuoteLimit) {
    cut = kQuoteLimit;
    while (cut > 0 && (static_cast<unsigned char>(token[cut]) & 0xC0) == 0x80) --cut;
  }
  std::string out = "'";
  for (std::size_t i = 0; i < cut; ++i) {
    const auto u = static_cast<unsigned char>(token[i]);
    if (u < 0x20 || u == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", u);
      out += buf;
    } else {
      out += token[i];
    }
  }
  out += cut < token.size() ? "'... (" + std::to_string(token.size()) + " bytes)" : "'";
  return out;
}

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

// A first token made of letters is a line kind this reader does not know
// (an extension from a newer writer, or a typo), not a bad number; nan and
// inf are numbers the number parser names itself.
bool is_unknown_keyword(std::string_view t) {
  auto letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
  if (t.empty() || !letter(t[0])) return false;
  for (char c : t)
    if (!letter(c) && !(c >= '0' && c <= '9') && c != '_') return false;
  std::string lowered(t);
  for (char& c : lowered)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  for (const char* word : {"nan", "inf", "infinity", "snan", "qnan"})
    if (lowered == word) return false;
  return true;
}

std::optional<Grasp> parse_line(std::string_view line, std::size_t column_base, std::string* why,
                                bool* is_blank) {
  if (is_blank) *is_blank = false;
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);  // CRLF
  // Checked over the whole line, comment included: a NUL or a broken byte
  // means the file is not the text it claims to be.
  if (const std::size_t nul = line.find('\0'); nul != std::string_view::npos)
    return fail(why, "NUL byte at column " + std::to_string(column_base + nul + 1));
  if (const std::size_t bad = first_invalid_utf8(line); bad != std::string_view::npos)
    return fail(why, "invalid UTF-8 at column " + std::to_string(column_base + bad + 1));

  const std::vector<Token> tokens = tokenize(line, column_base);
  if (tokens.empty()) {
    if (is_blank) *is_blank = true;
    if (why) why->clear();
    return std::nullopt;
  }

  Kind kind = Kind::Plain;
  if (tokens[0].text == "mus") kind = Kind::Mus;
  else if (tokens[0].text == "cone") kind = Kind::Cone;
  else if (is_unknown_keyword(tokens[0].text))
    return fail(why, "unknown line kind " + quote(tokens[0].text) +
                         " (a line starts with a number, 'mus' or 'cone')");
  const KindInfo& k = info(kind);
  const std::size_t first = k.keyword ? 1 : 0;
  const std::size_t values = 3 * k.per_contact.size() + (k.shared_mu ? 1 : 0);
  const std::size_t found = tokens.size() - first;
  if (found != values && found != values + 1) {
    std::string where = k.keyword ? std::string(" after '") + k.keyword + "'" : "";
    return fail(why, "wrong number of tokens: found " + std::to_string(found) + where +
                         ", expected " + std::to_string(values) + " (" + k.layout + ") or " +
                         std::to_string(values + 1) + " (with the expected verdict 0 or 1)");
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
    if (!q)
      return fail(why, "bad number in token " + std::to_string(first + i + 1) + " (" + field +
                           ", column " + std::to_string(t.column) + ") " + quote(t.text) + ": " +
                           reason);
    v.push_back(std::move(*q));
  }

  Grasp g;
  if (found == values + 1) {
    const Token& t = tokens.back();
    // Strictly the characters 0 or 1: a verdict, not a number to round.
    if (t.text != "0" && t.text != "1")
      return fail(why, "expected verdict (token " + std::to_string(tokens.size()) + ", column " +
                           std::to_string(t.column) + ") must be 0 or 1, got " + quote(t.text));
    g.expected = t.text == "1";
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

void add_entry(ReadResult& r, std::size_t line, std::optional<Grasp> g, const std::string& name,
               std::string why) {
  if (g) {
    r.entries.push_back({line, true, r.grasps.size()});
    r.grasps.push_back({std::move(*g), line});
  } else {
    r.entries.push_back({line, false, r.errors.size()});
    r.errors.push_back({name, line, std::move(why)});
  }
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

std::string ReadError::message() const {
  if (line == 0) return file + ": " + reason;
  return file + ":" + std::to_string(line) + ": " + reason;
}

std::optional<Grasp> parse_grasp_line(std::string_view line, std::string* why, bool* is_blank) {
  try {
    return parse_line(line, 0, why, is_blank);
  } catch (const std::bad_alloc&) {
    if (is_blank) *is_blank = false;
    return fail(why, "out of memory");
  }
}

ReadResult read_grasps(std::istream& in, const std::string& name) {
  ReadResult r;
  std::string line;
  std::size_t number = 0;
  // getline grows the string as needed, so a line of any length is read
  // whole, in time linear in its length.
  while (std::getline(in, line)) {
    ++number;
    std::string_view view(line);
    std::size_t column_base = 0;
    if (number == 1 && view.substr(0, kByteOrderMark.size()) == kByteOrderMark) {
      view.remove_prefix(kByteOrderMark.size());
      column_base = kByteOrderMark.size();
    }
    std::string why;
    bool blank = false;
    std::optional<Grasp> g;
    try {
      g = parse_line(view, column_base, &why, &blank);
    } catch (const std::bad_alloc&) {
      why = "out of memory";
    }
    if (!blank) add_entry(r, number, std::move(g), name, std::move(why));
  }
  if (in.bad())
    r.errors.push_back({name, 0, "read error after line " + std::to_string(number)});
  else if (r.entries.empty())
    r.errors.push_back({name, 0, "no grasps"});
  return r;
}

ReadResult read_grasps_file(const std::string& path) {
  auto whole_file_error = [&](std::string reason) {
    ReadResult r;
    r.errors.push_back({path, 0, std::move(reason)});
    return r;
  };
  std::error_code ec;
  // An ifstream opens a directory and then reads it as empty, which would
  // come out as "no grasps"; say what is really wrong.
  if (std::filesystem::is_directory(path, ec)) return whole_file_error("cannot read: is a directory");
  errno = 0;
  std::ifstream in(path, std::ios::binary);  // binary: CRLF is the reader's business
  if (!in.is_open())
    return whole_file_error(std::string("cannot open: ") +
                            (errno ? std::strerror(errno) : "unknown error"));
  return read_grasps(in, path);
}

void write_grasp_line(std::ostream& out, const Grasp& g) {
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
  std::size_t start = 0;
  while (start < header_comment.size()) {
    std::size_t end = header_comment.find('\n', start);
    if (end == std::string::npos) end = header_comment.size();
    const std::string_view text = std::string_view(header_comment).substr(start, end - start);
    out << (text.empty() ? "#" : "# ") << text << '\n';
    start = end + 1;
  }
  for (const Grasp& g : gs) write_grasp_line(out, g);
}

}  // namespace fc
