// reports/verdict_cache: the exact-verdict cache file round-trips, and every
// way a file can be wrong (another key, a flipped bit, truncation, padding,
// a count that does not match its bits, garbage) is refused with a reason,
// never read as verdicts. Writes leave no temporary file behind.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "corpus/test_objects.hpp"
#include "reports/verdict_cache.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using fc::test::slurp;

namespace {

fc::VerdictKey sample_key(int n = 10) {
  fc::VerdictKey k;
  k.object = "c-superellipse";
  k.mu = "1120/6351";
  k.seed = 42;
  k.n = n;
  k.contacts = 0x0123456789abcdefULL;
  return k;
}

std::vector<std::uint8_t> sample_verdicts(std::size_t count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::uint8_t> v(count);
  for (auto& x : v) x = static_cast<std::uint8_t>(rng() >> 63);
  return v;
}

void spit(const fs::path& p, const std::string& s) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << s;
}

fc::CacheLoad load(const fs::path& p, const fc::VerdictKey& k, std::vector<std::uint8_t>* out = nullptr) {
  std::vector<std::uint8_t> v = {9};  // must be cleared on refusal
  const fc::CacheLoad r = fc::load_verdicts(p.string(), k, v);
  if (r.status != fc::CacheLoadStatus::Loaded) CHECK(v.empty());
  if (out) *out = v;
  return r;
}

}  // namespace

TEST_CASE("verdict cache: a stored file loads back exactly", "[verdict_cache]") {
  fc::test::TempDir dir("cache");
  // 120 triples (a multiple of 8) and 220 (not: padding bits in the last byte).
  for (int n : {10, 12}) {
    const fc::VerdictKey key = sample_key(n);
    const auto verdicts = sample_verdicts(fc::triple_count(n), fc::test::seed(n));
    const fs::path path = dir.path / "sub" / key.file_name();  // the directory is created
    fc::store_verdicts(path.string(), key, verdicts);
    std::vector<std::uint8_t> back;
    const fc::CacheLoad r = load(path, key, &back);
    INFO(r.reason);
    REQUIRE(r.status == fc::CacheLoadStatus::Loaded);
    CHECK(back == verdicts);
    CHECK(slurp(path) == fc::encode_verdicts(key, verdicts));
  }
  // Nothing but the final files: the temporary files were renamed.
  std::size_t files = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir.path)) {
    if (!e.is_regular_file()) continue;
    ++files;
    CHECK(e.path().string().find(".tmp.") == std::string::npos);
  }
  CHECK(files == 2);
}

TEST_CASE("verdict cache: a missing file is a miss, not an error", "[verdict_cache]") {
  fc::test::TempDir dir("cache");
  CHECK(load(dir.path / "nothing.verdicts", sample_key()).status == fc::CacheLoadStatus::Missing);
}

TEST_CASE("verdict cache: every mismatch and corruption is refused with a reason", "[verdict_cache]") {
  fc::test::TempDir dir("cache");
  const fc::VerdictKey key = sample_key(12);
  const auto verdicts = sample_verdicts(220, fc::test::seed(3));
  const fs::path path = dir.path / key.file_name();
  const std::string good = fc::encode_verdicts(key, verdicts);
  const std::size_t bits_at = good.size() - 28;

  struct Case {
    const char* name;
    std::string content;
    fc::VerdictKey key;
    const char* reason;
  };
  std::vector<Case> cases;
  auto with = [&](auto change) {
    fc::VerdictKey k = key;
    change(k);
    return k;
  };
  cases.push_back({"another object", good, with([](fc::VerdictKey& k) { k.object = "d-peanut"; }), "object"});
  cases.push_back({"another mu", good, with([](fc::VerdictKey& k) { k.mu = "3/4"; }), "mu"});
  cases.push_back({"another seed", good, with([](fc::VerdictKey& k) { k.seed = 43; }), "seed"});
  cases.push_back({"other contacts", good, with([](fc::VerdictKey& k) { k.contacts ^= 1; }), "contacts"});
  cases.push_back({"another reference", good, with([](fc::VerdictKey& k) { k.reference = "qhull"; }), "reference"});
  cases.push_back({"another n", good, with([](fc::VerdictKey& k) { k.n = 11; }), "n is"});
  {
    std::string s = good;
    s[bits_at] = static_cast<char>(s[bits_at] ^ 0x01);
    cases.push_back({"a flipped verdict bit", s, key, "checksum"});
  }
  {
    std::string s = good;
    s.pop_back();
    cases.push_back({"one byte short", s, key, "size mismatch"});
    cases.push_back({"one byte long", good + "x", key, "size mismatch"});
    cases.push_back({"cut in the header", good.substr(0, 40), key, ""});
    cases.push_back({"empty", "", key, "not a verdict cache"});
    cases.push_back({"garbage", "hello\nworld\n", key, "not a verdict cache"});
  }
  {
    // Padding bits set (220 = 27 * 8 + 4: the top 4 bits of the last byte), checksum made to match.
    std::string bits = good.substr(bits_at);
    bits.back() = static_cast<char>(bits.back() | 0x80);
    const std::string head = good.substr(0, bits_at);
    const std::size_t p = head.find("bits ");
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx",
                  static_cast<unsigned long long>(fc::fnv1a64(bits.data(), bits.size())));
    std::string h = head;
    h.replace(p + 5, 16, hex);
    cases.push_back({"padding bits set", h + bits, key, "padding"});
  }
  {
    // A force_closure count that does not match the bits (last digit changed, same length).
    std::string s = good;
    const std::size_t p = s.find("force_closure ");
    const std::size_t last = s.find('\n', p) - 1;
    s[last] = s[last] == '9' ? '0' : static_cast<char>(s[last] + 1);
    cases.push_back({"wrong force_closure count", s, key, "force_closure says"});
  }

  for (const Case& c : cases) {
    INFO(c.name);
    spit(path, c.content);
    const fc::CacheLoad r = load(path, c.key);
    CHECK(r.status == fc::CacheLoadStatus::Invalid);
    CHECK_FALSE(r.reason.empty());
    if (*c.reason) CHECK_THAT(r.reason, Catch::Contains(c.reason));
  }
}

TEST_CASE("verdict cache: keys and file names", "[verdict_cache]") {
  const fc::VerdictKey k = sample_key();
  CHECK(k.file_name() == "c-superellipse_mu1120_6351_seed42_n10_0123456789abcdef.verdicts");
  fc::VerdictKey other = k;
  other.seed = 1;
  CHECK(other.file_name() != k.file_name());
  fc::VerdictKey spaced = k;
  spaced.object = "two words";
  CHECK_THROWS_AS(fc::encode_verdicts(spaced, std::vector<std::uint8_t>(120)), std::invalid_argument);
  CHECK_THROWS_AS(fc::encode_verdicts(k, std::vector<std::uint8_t>(119)), std::invalid_argument);

  // The contact checksum sees every number of every contact.
  const fc::TestObject* o = fc::find_test_object("b");
  REQUIRE(o);
  auto cs = fc::sample_contacts(*o, 5, 1, mpq_class(3, 4));
  const std::uint64_t h = fc::contact_checksum(cs);
  CHECK(fc::contact_checksum(fc::sample_contacts(*o, 5, 1, mpq_class(3, 4))) == h);
  CHECK(fc::contact_checksum(fc::sample_contacts(*o, 5, 2, mpq_class(3, 4))) != h);
  CHECK(fc::contact_checksum(fc::sample_contacts(*o, 5, 1, mpq_class(1120, 6351))) != h);
  auto moved = cs;
  moved[4].ny += mpq_class(1, 1000000);
  CHECK(fc::contact_checksum(moved) != h);
  auto fewer = cs;
  fewer.pop_back();
  CHECK(fc::contact_checksum(fewer) != h);
}
