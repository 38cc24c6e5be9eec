#include "reports/verdict_cache.hpp"

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "support/durable_file.hpp"
#include "corpus/rational_text.hpp"
#include "corpus/test_objects.hpp"

namespace fc {

namespace {

const char* const kMagic = "fcstudy verdict cache v1";

std::string hex64(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

bool has_space(const std::string& s) {
  for (char c : s)
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\0') return true;
  return s.empty();
}

void check_key(const VerdictKey& key) {
  if (has_space(key.reference) || has_space(key.object) || has_space(key.mu))
    throw std::invalid_argument("verdict cache: key fields must be non-empty and hold no whitespace");
  if (key.n < 0) throw std::invalid_argument("verdict cache: n < 0");
}

std::string header(const VerdictKey& key, std::uint64_t triples, std::uint64_t force_closure, std::uint64_t bits) {
  std::ostringstream h;
  h << kMagic << '\n'
    << "reference " << key.reference << '\n'
    << "object " << key.object << '\n'
    << "mu " << key.mu << '\n'
    << "seed " << key.seed << '\n'
    << "n " << key.n << '\n'
    << "contacts " << hex64(key.contacts) << '\n'
    << "triples " << triples << '\n'
    << "force_closure " << force_closure << '\n'
    << "bits " << hex64(bits) << '\n'
    << "end\n";
  return h.str();
}

std::string pack(const std::vector<std::uint8_t>& verdicts) {
  std::string bits((verdicts.size() + 7) / 8, '\0');
  for (std::size_t t = 0; t < verdicts.size(); ++t)
    if (verdicts[t]) bits[t / 8] = static_cast<char>(static_cast<unsigned char>(bits[t / 8]) | (1u << (t % 8)));
  return bits;
}

std::string sanitise(const std::string& s) {
  std::string out;
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                    c == '-' || c == '_';
    out += ok ? c : '_';
  }
  return out;
}

// Reads "name value\n" at `pos`, advancing it; false if the line is not that.
bool read_field(const std::string& text, std::size_t& pos, const std::string& name, std::string& value) {
  const std::size_t eol = text.find('\n', pos);
  if (eol == std::string::npos) return false;
  const std::string line = text.substr(pos, eol - pos);
  pos = eol + 1;
  if (line.compare(0, name.size() + 1, name + " ") != 0) return false;
  value = line.substr(name.size() + 1);
  return true;
}

bool parse_u64(const std::string& s, std::uint64_t& v, int base = 10) {
  if (s.empty() || s.size() > 20) return false;
  for (char c : s) {
    const bool digit = (c >= '0' && c <= '9') || (base == 16 && ((c >= 'a' && c <= 'f')));
    if (!digit) return false;
  }
  errno = 0;
  char* end = nullptr;
  const unsigned long long x = std::strtoull(s.c_str(), &end, base);
  if (errno != 0 || *end != '\0') return false;
  v = x;
  return true;
}

CacheLoad invalid(std::string why) { return {CacheLoadStatus::Invalid, std::move(why)}; }

}  // namespace

std::uint64_t fnv1a64(const void* data, std::size_t size, std::uint64_t h) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) {
    h ^= p[i];
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::uint64_t contact_checksum(const std::vector<Contact>& contacts) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  auto add = [&h](const std::string& s) {
    h = fnv1a64(s.data(), s.size(), h);
    h = fnv1a64(";", 1, h);
  };
  add(std::to_string(contacts.size()));
  for (const Contact& c : contacts) {
    add(format_rational(c.x));
    add(format_rational(c.y));
    if (c.form == Contact::Form::Normal) {
      add("n");
      add(format_rational(c.nx));
      add(format_rational(c.ny));
      add(format_rational(c.mu));
    } else {
      add("c");
      add(format_rational(c.lx));
      add(format_rational(c.ly));
      add(format_rational(c.rx));
      add(format_rational(c.ry));
    }
  }
  return h;
}

std::uint64_t VerdictKey::verdict_count() const {
  return triples ? triples : triple_count(static_cast<std::size_t>(n));
}

std::string VerdictKey::file_name() const {
  // The 2D study's names (reference hull-exact, every triple) stay as they were.
  std::string name = sanitise(object) + "_mu" + sanitise(mu) + "_seed" + std::to_string(seed) + "_n" + std::to_string(n);
  if (triples) name += "_t" + std::to_string(triples);
  if (reference != "hull-exact") name = sanitise(reference) + "_" + name;
  return name + "_" + hex64(contacts) + ".verdicts";
}

std::string encode_verdicts(const VerdictKey& key, const std::vector<std::uint8_t>& verdicts) {
  check_key(key);
  const std::uint64_t triples = key.verdict_count();
  if (verdicts.size() != triples)
    throw std::invalid_argument("verdict cache: " + std::to_string(verdicts.size()) + " verdicts for " +
                                std::to_string(triples) + " triples");
  std::uint64_t fc = 0;
  for (std::uint8_t v : verdicts) fc += v != 0;
  const std::string bits = pack(verdicts);
  return header(key, triples, fc, fnv1a64(bits.data(), bits.size())) + bits;
}

CacheLoad load_verdicts(const std::string& path, const VerdictKey& key, std::vector<std::uint8_t>& verdicts) {
  verdicts.clear();
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) return {CacheLoadStatus::Missing, ""};
    return invalid("cannot be opened");
  }
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) return invalid("read error");

  const std::uint64_t triples = key.verdict_count();
  std::size_t pos = 0;
  const std::size_t eol = text.find('\n');
  if (eol == std::string::npos || text.compare(0, eol, kMagic) != 0) return invalid("not a verdict cache file (v1)");
  pos = eol + 1;
  std::string v;
  auto expect = [&](const std::string& name, const std::string& want) -> std::string {
    if (!read_field(text, pos, name, v)) return "header line '" + name + "' missing or malformed";
    if (v != want) return "key mismatch: " + name + " is '" + v + "', expected '" + want + "'";
    return "";
  };
  const std::pair<std::string, std::string> fields[] = {
      {"reference", key.reference}, {"object", key.object}, {"mu", key.mu},
      {"seed", std::to_string(key.seed)}, {"n", std::to_string(key.n)}, {"contacts", hex64(key.contacts)},
      {"triples", std::to_string(triples)}};
  for (const auto& [name, want] : fields) {
    const std::string why = expect(name, want);
    if (!why.empty()) return invalid(why);
  }
  std::uint64_t fc = 0, bits_sum = 0;
  if (!read_field(text, pos, "force_closure", v) || !parse_u64(v, fc))
    return invalid("header line 'force_closure' missing or malformed");
  if (!read_field(text, pos, "bits", v) || v.size() != 16 || !parse_u64(v, bits_sum, 16))
    return invalid("header line 'bits' missing or malformed");
  if (text.compare(pos, 4, "end\n") != 0) return invalid("header does not end with 'end'");
  pos += 4;

  const std::size_t nbytes = static_cast<std::size_t>((triples + 7) / 8);
  if (text.size() - pos != nbytes)
    return invalid("size mismatch: " + std::to_string(text.size() - pos) + " bytes of verdicts, expected " +
                   std::to_string(nbytes) + " (truncated or padded)");
  const unsigned char* bits = reinterpret_cast<const unsigned char*>(text.data() + pos);
  if (fnv1a64(bits, nbytes) != bits_sum) return invalid("checksum of the verdict bits does not match");
  if (triples % 8 != 0 && (bits[nbytes - 1] >> (triples % 8)) != 0) return invalid("nonzero padding bits");

  std::vector<std::uint8_t> out(static_cast<std::size_t>(triples));
  std::uint64_t count = 0;
  for (std::size_t t = 0; t < out.size(); ++t) {
    out[t] = (bits[t / 8] >> (t % 8)) & 1u;
    count += out[t];
  }
  if (count != fc)
    return invalid("force_closure says " + std::to_string(fc) + " but the bits hold " + std::to_string(count));
  verdicts = std::move(out);
  return {CacheLoadStatus::Loaded, ""};
}

void store_verdicts(const std::string& path, const VerdictKey& key, const std::vector<std::uint8_t>& verdicts) {
  try {
    write_file_atomically(path, encode_verdicts(key, verdicts));
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("verdict cache: ") + e.what());
  }
}

}  // namespace fc
