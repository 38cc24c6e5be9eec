// corpus/3d/grasps3_io: both line kinds read to the exact grasp they state,
// every bad line is reported with its line number and a reason naming the
// token, in file order among the good ones, and writing then reading gives
// back the same grasps (hand-made and seeded random ones, hexfloats with huge
// and tiny exponents, up to 64 edges a contact).
#include <catch2/catch.hpp>
#include <gmpxx.h>

#include <cstdint>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "corpus/3d/grasps3_io.hpp"
#include "corpus/dyadic.hpp"
#include "corpus/rational_text.hpp"
#include "test_support.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using fc::Contact3;
using fc::Grasp3;
using fc::Vec3Q;

namespace {

// A circular line and an edges line (K = 2), both valid.
const char* const kCircular = "0 0 0 0 0 1  1 0 0 -1 0 0  0 1 0 0 -1 0  1/2";
const char* const kEdges = "edges 2  0 0 0 0 0 1 1 0 1  1 0 0 -1 0 0 -1 1 0  0 1 0 0 -1 0 0 -1 1";

fc::ReadResult3 read_text(const std::string& text) {
  std::istringstream in(text);
  return fc::read_grasps3(in, "t.grasps3");
}

Grasp3 must_parse(const std::string& line) {
  std::string why;
  bool blank = true;
  const std::optional<Grasp3> g = fc::parse_grasp3_line(line, &why, &blank);
  INFO("line '" << line.substr(0, 300) << "' rejected: " << why);
  REQUIRE(g.has_value());
  REQUIRE_FALSE(blank);
  return *g;
}

std::string rejection(const std::string& line) {
  std::string why;
  bool blank = true;
  const std::optional<Grasp3> g = fc::parse_grasp3_line(line, &why, &blank);
  INFO("line '" << line.substr(0, 300) << "'");
  REQUIRE_FALSE(g.has_value());
  REQUIRE_FALSE(blank);
  REQUIRE_FALSE(why.empty());
  return why;
}

bool same_vec(const Vec3Q& a, const Vec3Q& b) { return a[0] == b[0] && a[1] == b[1] && a[2] == b[2]; }

bool same_grasp(const Grasp3& a, const Grasp3& b) {
  for (int i = 0; i < 3; ++i) {
    const Contact3 &x = a.contacts[i], &y = b.contacts[i];
    if (x.form != y.form || !same_vec(x.p, y.p)) return false;
    if (x.form == Contact3::Form::Circular) {
      if (!same_vec(x.n, y.n) || x.mu != y.mu) return false;
    } else {
      if (x.edges.size() != y.edges.size()) return false;
      for (std::size_t e = 0; e < x.edges.size(); ++e)
        if (!same_vec(x.edges[e], y.edges[e])) return false;
    }
  }
  return a.expected == b.expected;
}

std::string line_of(const Grasp3& g) {
  std::ostringstream out;
  fc::write_grasp3_line(out, g);
  std::string s = out.str();
  REQUIRE(!s.empty());
  REQUIRE(s.back() == '\n');
  s.pop_back();
  REQUIRE(s.find('\n') == std::string::npos);
  return s;
}

Vec3Q v3(const char* x, const char* y, const char* z) {
  return {fc::test::q(x), fc::test::q(y), fc::test::q(z)};
}

// A random exact rational in one of the forms a corpus may hold: small
// integers, fractions, and dyadics far outside double's range both ways.
mpq_class random_rational(std::mt19937_64& rng, bool nonzero = false) {
  for (;;) {
    mpq_class q;
    switch (rng() % 5) {
      case 0: q = static_cast<long>(rng() % 21) - 10; break;
      case 1: q = mpq_class(static_cast<long>(rng() % 2001) - 1000, static_cast<long>(rng() % 997 + 1)); break;
      case 2: q = mpq_class(1120, 6351); break;
      case 3: q = mpq_class(static_cast<long>(rng() % 2001) - 1000) * fc::power_of_two(static_cast<long>(rng() % 10001) - 5000); break;
      default: q = mpq_class(static_cast<long>(rng() % 1000001) - 500000, 3) * fc::power_of_two(static_cast<long>(rng() % 2201) - 1100); break;
    }
    q.canonicalize();
    if (!nonzero || sgn(q) != 0) return q;
  }
}

Vec3Q random_vec(std::mt19937_64& rng, bool nonzero) {
  for (;;) {
    Vec3Q v{random_rational(rng), random_rational(rng), random_rational(rng)};
    if (!nonzero || sgn(v[0]) != 0 || sgn(v[1]) != 0 || sgn(v[2]) != 0) return v;
  }
}

mpq_class dot(const Vec3Q& a, const Vec3Q& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// A valid random grasp: every polyhedral edge has e . n > 0 for a random n,
// so the cone is pointed by construction.
Grasp3 random_grasp(std::mt19937_64& rng, bool polyhedral, std::size_t k) {
  Grasp3 g;
  const mpq_class mu = abs(random_rational(rng, true));
  for (Contact3& c : g.contacts) {
    const Vec3Q p = random_vec(rng, false);
    const Vec3Q n = random_vec(rng, true);
    if (!polyhedral) {
      c = Contact3::circular(p, n, mu);
      continue;
    }
    std::vector<Vec3Q> edges;
    for (std::size_t e = 0; e < k; ++e) {
      Vec3Q r = random_vec(rng, false);
      const int s = sgn(dot(r, n));
      if (s == 0) r = n;
      else if (s < 0)
        for (mpq_class& x : r) x = -x;
      edges.push_back(r);
    }
    c = Contact3::polyhedral(p, edges);
  }
  const auto verdict = rng() % 3;
  if (verdict < 2) g.expected = verdict == 1;
  return g;
}

}  // namespace

TEST_CASE("a circular line reads to the exact grasp", "[3d][grasps3_io]") {
  const Grasp3 g = must_parse("-1.5e-3 .5 0x1.8p-1  2 3 -4  5. -6 7  8 -9 10  1120/6351 0 0  0 0 -0x1p-1074  0.1  1");
  for (const Contact3& c : g.contacts) {
    CHECK(c.form == Contact3::Form::Circular);
    CHECK(c.mu == fc::test::q("1/10"));
  }
  CHECK(same_vec(g.contacts[0].p, v3("-3/2000", "1/2", "3/4")));
  CHECK(same_vec(g.contacts[0].n, v3("2", "3", "-4")));
  CHECK(same_vec(g.contacts[1].p, v3("5", "-6", "7")));
  CHECK(same_vec(g.contacts[1].n, v3("8", "-9", "10")));
  CHECK(same_vec(g.contacts[2].p, v3("1120/6351", "0", "0")));
  CHECK(g.contacts[2].n[2] == -fc::power_of_two(-1074));
  REQUIRE(g.expected.has_value());
  CHECK(*g.expected);
  CHECK_FALSE(must_parse(kCircular).expected.has_value());
  CHECK(must_parse(std::string(kCircular) + " 0").expected == false);
}

TEST_CASE("an edges line reads each contact's position and K edges", "[3d][grasps3_io]") {
  const Grasp3 g = must_parse(std::string(kEdges) + "  0");
  for (const Contact3& c : g.contacts) {
    CHECK(c.form == Contact3::Form::Polyhedral);
    CHECK(c.edges.size() == 2);
  }
  CHECK(same_vec(g.contacts[1].p, v3("1", "0", "0")));
  CHECK(same_vec(g.contacts[1].edges[0], v3("-1", "0", "0")));
  CHECK(same_vec(g.contacts[1].edges[1], v3("-1", "1", "0")));
  CHECK(same_vec(g.contacts[2].edges[1], v3("0", "-1", "1")));
  CHECK(g.expected == false);
  SECTION("K = 1, a frictionless contact") {
    const Grasp3 f = must_parse("edges 1  0 0 0 0 0 1  1 0 0 -1 0 0  0 1 0 0 -1 0");
    CHECK(f.contacts[0].edges.size() == 1);
    CHECK(same_vec(f.contacts[2].edges[0], v3("0", "-1", "0")));
  }
  SECTION("K = 64, edges around the normal, with a trailing comment") {
    std::string line = "edges 64";
    for (int c = 0; c < 3; ++c) {
      line += "  " + std::to_string(c) + " 0 0";
      for (int e = 0; e < 64; ++e) line += " " + std::to_string(e % 8 - 4) + " " + std::to_string(e / 8 - 4) + " 5";
    }
    const Grasp3 f = must_parse(line + " 1 # sixty-four");
    CHECK(f.contacts[2].edges.size() == 64);
    CHECK(same_vec(f.contacts[2].edges[63], v3("3", "3", "5")));
    CHECK(f.expected == true);
  }
}

TEST_CASE("comments, blank lines, tabs, CRLF and a byte order mark (.grasps3)", "[3d][grasps3_io]") {
  for (const char* line : {"", "  ", "\t", "# c", "  # c", "\r"}) {
    std::string why = "untouched";
    bool blank = false;
    CHECK_FALSE(fc::parse_grasp3_line(line, &why, &blank));
    CHECK(blank);
    CHECK(why.empty());
  }
  const fc::ReadResult3 r = read_text("\xEF\xBB\xBF# header\r\n" + std::string(kCircular) + "\t1\r\n\r\n" +
                                      kEdges + "#c\r\n");
  REQUIRE(r.ok());
  REQUIRE(r.grasps.size() == 2);
  CHECK(r.grasps[0].line_number == 2);
  CHECK(r.grasps[0].grasp.expected == true);
  CHECK(r.grasps[1].line_number == 4);
  CHECK(same_vec(r.grasps[1].grasp.contacts[2].edges[1], v3("0", "-1", "1")));
  SECTION("a bad byte after the byte order mark is placed at the file's column") {
    const fc::ReadResult3 b = read_text("\xEF\xBB\xBF" "1 \xff\n");
    REQUIRE(b.errors.size() == 1);
    CHECK(b.errors[0].reason == "invalid UTF-8 at column 6");
  }
}

TEST_CASE("each bad .grasps3 line gives its line number and a recognisable reason", "[3d][grasps3_io]") {
  struct Case {
    const char* name;
    std::string line;
    std::vector<std::string> words;  // all must appear in the reason
  };
  const std::string ok = kCircular;
  const std::string edges_rest = "  0 0 0 0 0 1 1 0 1  1 0 0 -1 0 0 -1 1 0  0 1 0 0 -1 0 0 -1 1";
  const std::vector<Case> cases = {
      {"too few tokens", "0 0 0 0 0 1  1 0 0 -1 0 0  0 1 0 0 -1 0", {"found 18", "expected 19", "or 20"}},
      {"too many tokens", ok + " 1 1", {"found 21", "expected 19"}},
      {"a 2D line", "0 0 1 0  1 0 -1 0  0 1 0 -1  1/2", {"found 13", "expected 19"}},
      {"edges count short", "edges 2  0 0 0 0 0 1 1 0 1", {"found 9 after 'edges 2'", "expected 27", "or 28"}},
      {"edges count for another K", "edges 3" + edges_rest, {"found 27 after 'edges 3'", "expected 36", "or 37"}},
      {"edges alone", "edges", {"'edges' must be followed by the edge count K", "1 to 64"}},
      {"K = 0", "edges 0  0 0 0  1 0 0  0 1 0", {"edge count K (token 2, column 7)", "1 to 64", "got '0'"}},
      {"K = 65", "edges 65" + edges_rest, {"edge count K", "got '65'"}},
      {"K huge", "edges 99999999999999999999999" + edges_rest, {"edge count K", "1 to 64"}},
      {"K fraction", "edges 2/1" + edges_rest, {"edge count K", "'2/1'"}},
      {"K decimal", "edges 2.0" + edges_rest, {"edge count K", "'2.0'"}},
      {"K signed", "edges +2" + edges_rest, {"edge count K", "'+2'"}},
      {"K negative", "edges -2" + edges_rest, {"edge count K", "'-2'"}},
      {"K hex", "edges 0x2" + edges_rest, {"edge count K", "'0x2'"}},
      {"K word", "edges two" + edges_rest, {"edge count K", "'two'"}},
      {"unparsable position", "0 0 abc 0 0 1  1 0 0 -1 0 0  0 1 0 0 -1 0  1/2", {"token 3", "z1", "column 5", "'abc'"}},
      {"unparsable normal", "0 0 0 0 0 1  1 0 0 -1 0 0  0 1 0 0 -1 x  1/2", {"token 18", "nz3", "'x'"}},
      {"unparsable mu", ok + "x", {"token 19", "(mu,", "'1/2x'"}},
      {"unparsable edge", "edges 2  0 0 0 0 0 1 1 0 1  1 0 0 -1 0 0 -1 abc 0  0 1 0 0 -1 0 0 -1 1",
       {"token 19", "e2.2y", "'abc'"}},
      {"unparsable edge position", "edges 2  0 0 0 0 0 1 1 0 1  1 0 0 -1 0 0 -1 1 0  0 1 q 0 -1 0 0 -1 1",
       {"token 23", "z3", "'q'"}},
      {"nan", "0 0 0 0 0 1  1 0 0 -1 0 0  nan 1 0 0 -1 0  1/2", {"token 13", "x3", "finite"}},
      {"inf edge", "edges 1  0 0 0 0 0 inf  1 0 0 -1 0 0  0 1 0 0 -1 0", {"e1.1z", "finite"}},
      {"-Infinity mu", "0 0 0 0 0 1  1 0 0 -1 0 0  0 1 0 0 -1 0  -Infinity", {"finite"}},
      {"zero denominator", ok.substr(0, ok.size() - 3) + "1/0", {"zero denominator"}},
      {"absurd exponent", "0 0 0 0 0 1e999999  1 0 0 -1 0 0  0 1 0 0 -1 0  1/2", {"exponent out of range"}},
      {"token too long", "0 0 0 0 0 " + std::string(100001, '1') + "  1 0 0 -1 0 0  0 1 0 0 -1 0  1/2",
       {"token 6", "nz1", "(100001 bytes)"}},
      {"zero normal", "0 0 0 0 0 1  1 0 0 0 0/7 -0  0 1 0 0 -1 0  1/2", {"contact 2", "zero normal", "nz = 0"}},
      {"mu zero", ok.substr(0, ok.size() - 3) + "0", {"mu must be > 0", "got 0"}},
      {"mu negative", ok.substr(0, ok.size() - 3) + "-1/2", {"mu must be > 0", "-0x1p-1"}},
      {"zero edge", "edges 2  0 0 0 0 0 1 1 0 1  1 0 0 -1 0 0 -1 1 0  0 1 0 0 -1 0 0 0 0",
       {"contact 3", "zero edge 2", "e3.2x = e3.2y = e3.2z = 0"}},
      {"opposite edges", "edges 2  0 0 0 0 0 1 0 0 -2  1 0 0 -1 0 0 -1 1 0  0 1 0 0 -1 0 0 -1 1",
       {"contact 1", "open half-space", "not a pointed cone"}},
      {"edges spanning a plane", "edges 3  0 0 0 1 0 0 -1 1 0 -1 -1 0  1 0 0 -1 0 0 -1 1 0 -1 0 1  0 1 0 0 -1 0 0 -1 1 1 -1 0",
       {"contact 1", "open half-space"}},
      {"edges around the origin", "edges 4  0 0 0 1 0 0 0 1 0 0 0 1 -1 -1 -1  1 0 0 -1 0 0 -1 1 0 -1 0 1 -1 0 -1  0 1 0 0 -1 0 0 -1 1 1 -1 0 -1 -1 0",
       {"contact 1", "open half-space"}},
      {"a half-plane of edges", "edges 3  0 0 0 0 0 1 1 0 1 0 0 1  1 0 0 -1 0 0 -1 1 0 -1 0 1  0 1 0 0 1 0 0 -1 0 0 -1 1",
       {"contact 3", "open half-space"}},
      {"expected 2", ok + " 2", {"token 20", "must be 0 or 1", "'2'"}},
      {"expected 1.0 on edges", std::string(kEdges) + " 1.0", {"token 30", "must be 0 or 1", "'1.0'"}},
      {"NUL byte", ok + std::string(" #\0", 3), {"NUL", "column 47"}},
      {"invalid UTF-8", ok + " # caf\xe9", {"invalid UTF-8", "column 51"}},
      {"overlong UTF-8", std::string("\xc0\xaf ") + ok, {"invalid UTF-8", "column 1"}},
      {"unknown kind", "cone 0 0 1 0 1", {"unknown line kind", "'cone'", "'edges'"}},
      {"keyword case matters", "EDGES 2" + edges_rest, {"unknown line kind", "'EDGES'"}},
      {"stray CR inside", "0 0 0 0 0 1\r 1 0 0 -1 0 0  0 1 0 0 -1 0  1/2", {"\\x0d"}},
  };
  for (const Case& c : cases) {
    // The bad line sits at line 3, after a comment and a good line.
    const fc::ReadResult3 r = read_text("# header\n" + ok + "\n" + c.line + "\n" + kEdges + "\n");
    INFO("case: " << c.name);
    REQUIRE(r.errors.size() == 1);
    const fc::ReadError& e = r.errors[0];
    INFO("message: " << e.message());
    CHECK(e.line == 3);
    CHECK_THAT(e.message(), StartsWith("t.grasps3:3: "));
    for (const std::string& w : c.words) CHECK_THAT(e.reason, Contains(w));
    CHECK(e.reason.find('\n') == std::string::npos);
    CHECK(e.reason.size() < 300);
    REQUIRE(r.grasps.size() == 2);
    CHECK(r.grasps[0].line_number == 2);
    CHECK(r.grasps[1].line_number == 4);
    CHECK(rejection(c.line) == e.reason);
  }
}

TEST_CASE("every bad .grasps3 line is reported, in file order with the good ones", "[3d][grasps3_io]") {
  const std::string text = std::string(kCircular) + "\n"  // 1 good
                           "edges 9 1 2\n"                  // 2 bad: count
                           "\n"                             // 3 blank
                           + kEdges + " 1\n"                // 4 good
                           "# comment\n"                    // 5 blank
                           + kCircular + " 7\n"             // 6 bad: expected
                           + kEdges + "\n"                  // 7 good
                           "edges 1  0 0 0 0 0 0  1 0 0 1 0 0  0 1 0 0 1 0\n";  // 8 bad: zero edge
  const fc::ReadResult3 r = read_text(text);
  REQUIRE(r.errors.size() == 3);
  CHECK(r.errors[0].line == 2);
  CHECK(r.errors[1].line == 6);
  CHECK(r.errors[2].line == 8);
  CHECK_THAT(r.errors[0].reason, Contains("after 'edges 9'"));
  CHECK_THAT(r.errors[1].reason, Contains("0 or 1"));
  CHECK_THAT(r.errors[2].reason, Contains("zero edge 1"));
  REQUIRE(r.grasps.size() == 3);
  CHECK(r.grasps[1].grasp.expected == true);
  CHECK_FALSE(r.ok());
  const std::vector<std::size_t> lines = {1, 2, 4, 6, 7, 8};
  const std::vector<bool> good = {true, false, true, false, true, false};
  REQUIRE(r.entries.size() == lines.size());
  for (std::size_t i = 0; i < lines.size(); ++i) {
    INFO("entry " << i);
    const fc::ReadEntry& e = r.entries[i];
    CHECK(e.line_number == lines[i]);
    REQUIRE(e.is_grasp == good[i]);
    if (e.is_grasp) CHECK(r.grasps.at(e.index).line_number == lines[i]);
    else CHECK(r.errors.at(e.index).line == lines[i]);
  }
}

TEST_CASE("whole-file errors of the .grasps3 reader", "[3d][grasps3_io]") {
  for (const char* text : {"", "\n", "# only\n  \n"}) {
    const fc::ReadResult3 r = read_text(text);
    REQUIRE(r.errors.size() == 1);
    CHECK(r.errors[0].message() == "t.grasps3: no grasps");
    CHECK(r.entries.empty());
  }
  const fc::test::TempDir dir("grasps3_io");
  const fc::ReadResult3 missing = fc::read_grasps3_file(dir.sub("nope.grasps3"));
  REQUIRE(missing.errors.size() == 1);
  CHECK(missing.errors[0].line == 0);
  CHECK_THAT(missing.errors[0].reason, StartsWith("cannot open: "));
  const fc::ReadResult3 directory = fc::read_grasps3_file(dir.path.string());
  REQUIRE(directory.errors.size() == 1);
  CHECK(directory.errors[0].reason == "cannot read: is a directory");
}

TEST_CASE("the committed .grasps3 sample file", "[3d][grasps3_io]") {
  const fc::ReadResult3 r = fc::read_grasps3_file(std::string(FC_TEST_DATA_DIR) + "/grasps3_sample.grasps3");
  INFO((r.errors.empty() ? std::string() : r.errors[0].message()));
  REQUIRE(r.ok());
  REQUIRE(r.grasps.size() == 4);
  CHECK(r.grasps[0].grasp.contacts[0].form == Contact3::Form::Circular);
  CHECK(r.grasps[0].grasp.contacts[0].mu == fc::test::q("1120/6351"));
  CHECK(r.grasps[1].grasp.expected == false);  // collinear contacts
  CHECK(r.grasps[2].grasp.contacts[1].edges.size() == 4);
  CHECK(r.grasps[3].grasp.contacts[0].edges.size() == 1);
}

TEST_CASE("the writer picks the line kind and refuses grasps no line states exactly", "[3d][grasps3_io]") {
  const Grasp3 circular = must_parse(std::string(kCircular) + " 1");
  CHECK(line_of(circular) == "0 0 0 0 0 1  1 0 0 -1 0 0  0 1 0 0 -1 0  0x1p-1  1");
  const Grasp3 edges = must_parse(kEdges);
  CHECK(line_of(edges) == "edges 2  0 0 0 0 0 1 1 0 1  1 0 0 -1 0 0 -1 1 0  0 1 0 0 -1 0 0 -1 1");
  SECTION("different edge counts: the last edge repeated up to the largest K, the same cone") {
    Grasp3 g = edges;
    g.contacts[0].edges.pop_back();
    g.contacts[2].edges.push_back(v3("1", "-1", "1"));
    const std::string line = line_of(g);
    CHECK_THAT(line, StartsWith("edges 3  0 0 0 0 0 1 0 0 1 0 0 1  1 0 0 -1 0 0 -1 1 0 -1 1 0  "));
    const Grasp3 back = must_parse(line);
    CHECK(back.contacts[0].edges.size() == 3);
    CHECK(same_vec(back.contacts[2].edges[2], v3("1", "-1", "1")));
  }
  SECTION("circular contacts with different mu") {
    Grasp3 g = circular;
    g.contacts[1].mu = 2;
    std::ostringstream out;
    CHECK_THROWS_AS(fc::write_grasp3_line(out, g), std::invalid_argument);
    CHECK(out.str().empty());
  }
  SECTION("circular and polyhedral contacts mixed") {
    Grasp3 g = circular;
    g.contacts[2] = edges.contacts[2];
    std::ostringstream out;
    CHECK_THROWS_AS(fc::write_grasp3_line(out, g), std::invalid_argument);
    CHECK_THROWS_AS(fc::write_grasps3(out, {circular, g}), std::invalid_argument);
    CHECK(out.str().empty());  // nothing written, not even the first grasp
  }
  SECTION("a header comment") {
    std::ostringstream out;
    fc::write_grasps3(out, {circular, edges}, "made by\n\nhand");
    CHECK(out.str() == "# made by\n#\n# hand\n" + line_of(circular) + "\n" + line_of(edges) + "\n");
  }
}

TEST_CASE("write then read gives the same .grasps3 grasps", "[3d][grasps3_io]") {
  const std::uint64_t seed = fc::test::seed(0x3d3d3d);
  std::cout << "grasps3 round-trip seed " << seed << " (FC_TEST_SEED overrides)\n";
  std::mt19937_64 rng(seed);
  std::vector<Grasp3> all;
  for (int i = 0; i < 400; ++i) {
    const bool polyhedral = i % 2 == 1;
    const std::size_t k = i % 20 == 1 ? 64 : 1 + rng() % 6;
    all.push_back(random_grasp(rng, polyhedral, k));
  }
  // Hand-made extremes: numbers far outside double, both ways, and the
  // least subnormal's neighbours.
  Grasp3 extreme = must_parse(kCircular);
  extreme.contacts[0].p = {fc::power_of_two(-5000), -fc::power_of_two(5000) * 3, mpq_class(1, 3) * fc::power_of_two(-1075)};
  extreme.contacts[1].n = {fc::power_of_two(-1074), fc::power_of_two(1024), mpq_class(-7, 10)};
  extreme.contacts[0].mu = extreme.contacts[1].mu = extreme.contacts[2].mu = fc::power_of_two(-3000);
  all.push_back(extreme);
  int hexfloats = 0;
  for (const Grasp3& g : all) {
    const std::string line = line_of(g);
    hexfloats += line.find("0x") != std::string::npos;
    INFO("line " << line.substr(0, 400));
    REQUIRE(same_grasp(must_parse(line), g));
  }
  CHECK(hexfloats > 300);
  // And as one file, through the stream reader.
  std::ostringstream out;
  fc::write_grasps3(out, all, "round trip");
  const fc::ReadResult3 r = read_text(out.str());
  REQUIRE(r.ok());
  REQUIRE(r.grasps.size() == all.size());
  for (std::size_t i = 0; i < all.size(); ++i) {
    INFO(i);
    CHECK(r.grasps[i].line_number == i + 2);
    CHECK(same_grasp(r.grasps[i].grasp, all[i]));
  }
}

TEST_CASE("parse_grasp3_line takes null pointers", "[3d][grasps3_io]") {
  CHECK(fc::parse_grasp3_line(kCircular).has_value());
  CHECK_FALSE(fc::parse_grasp3_line("edges 0").has_value());
  CHECK_FALSE(fc::parse_grasp3_line("# c").has_value());
}
