// corpus/grasps_io: each line kind reads to the exact grasp it states, every
// bad line is reported with its line number and a reason, in file order, and
// writing then reading gives back the same grasps.
#include <catch2/catch.hpp>

#include <gmpxx.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>  // getpid, for scratch file names

#include "corpus/grasps_io.hpp"
#include "test_support.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using fc::Contact;
using fc::Grasp;

namespace {

std::uint64_t test_seed() { return fc::test::seed(0x9e3779b97f4a7c15ULL); }

mpq_class q(const char* text) {
  mpq_class r(text, 10);
  r.canonicalize();
  return r;
}

// Equal as a corpus line states them: the fields a contact's form uses.
bool same_contact(const Contact& a, const Contact& b) {
  if (a.form != b.form || a.x != b.x || a.y != b.y) return false;
  if (a.form == Contact::Form::Normal) return a.nx == b.nx && a.ny == b.ny && a.mu == b.mu;
  return a.lx == b.lx && a.ly == b.ly && a.rx == b.rx && a.ry == b.ry;
}

bool same_grasp(const Grasp& a, const Grasp& b) {
  for (int i = 0; i < 3; ++i)
    if (!same_contact(a.contacts[i], b.contacts[i])) return false;
  return a.expected == b.expected;
}

fc::ReadResult read_text(const std::string& text) {
  std::istringstream in(text);
  return fc::read_grasps(in, "t.grasps");
}

Grasp must_parse_line(const std::string& line) {
  std::string why;
  bool blank = true;
  std::optional<Grasp> g = fc::parse_grasp_line(line, &why, &blank);
  INFO("line '" << line << "' rejected: " << why);
  REQUIRE(g.has_value());
  REQUIRE_FALSE(blank);
  return *g;
}

std::string line_rejection(const std::string& line) {
  std::string why;
  bool blank = true;
  std::optional<Grasp> g = fc::parse_grasp_line(line, &why, &blank);
  INFO("line '" << line.substr(0, 200) << "'");
  REQUIRE_FALSE(g.has_value());
  REQUIRE_FALSE(blank);
  REQUIRE_FALSE(why.empty());
  return why;
}

std::string all_messages(const fc::ReadResult& r) {
  std::string out;
  for (const fc::ReadError& e : r.errors) out += e.message() + "; ";
  return out;
}

std::string write_text(const std::vector<Grasp>& gs, const std::string& header = "") {
  std::ostringstream out;
  fc::write_grasps(out, gs, header);
  return out.str();
}

// A scratch file, removed when the test ends.
struct TempFile {
  std::filesystem::path path;
  explicit TempFile(const std::string& bytes) {
    static int counter = 0;
    path = std::filesystem::temp_directory_path() /
           ("fc_test_grasps_io_" + std::to_string(::getpid()) + "_" +
            std::to_string(counter++) + ".grasps");
    std::ofstream(path, std::ios::binary) << bytes;
  }
  ~TempFile() {
    std::error_code ec;
    std::filesystem::remove(path, ec);
  }
};

const char* const kPlain = "0 0 1 0  1 0 -1 0  0 1 0 -1  1/2";
const char* const kMus = "mus 0 0 1 0 1/2  1 0 -1 0 0x1p-2  0 1 0 -1 3";
const char* const kCone = "cone 0 0 1 1 1 -1  1 0 -1 1 -1 -1  0 1 1 -1 -1 -1";

}  // namespace

TEST_CASE("a plain line reads to the exact grasp", "[grasps_io]") {
  const Grasp g = must_parse_line("-1.5e-3 .5 0x1.8p-1 2  3 -4 5. -6  7 8 -9 10  0.1 1");
  const Contact& a = g.contacts[0];
  CHECK(a.form == Contact::Form::Normal);
  CHECK(a.x == q("-3/2000"));
  CHECK(a.y == q("1/2"));
  CHECK(a.nx == q("3/4"));
  CHECK(a.ny == 2);
  CHECK(g.contacts[1].x == 3);
  CHECK(g.contacts[1].ny == -6);
  CHECK(g.contacts[2].nx == -9);
  CHECK(g.contacts[2].ny == 10);
  for (const Contact& c : g.contacts) CHECK(c.mu == q("1/10"));
  REQUIRE(g.expected.has_value());
  CHECK(*g.expected == true);
  SECTION("without the 14th token there is no expected verdict") {
    CHECK_FALSE(must_parse_line(kPlain).expected.has_value());
  }
  SECTION("expected 0 is false") {
    const Grasp z = must_parse_line(std::string(kPlain) + " 0");
    REQUIRE(z.expected.has_value());
    CHECK(*z.expected == false);
  }
}

TEST_CASE("a mus line reads a mu per contact", "[grasps_io]") {
  const Grasp g = must_parse_line(std::string(kMus) + " 0");
  for (const Contact& c : g.contacts) CHECK(c.form == Contact::Form::Normal);
  CHECK(g.contacts[0].mu == q("1/2"));
  CHECK(g.contacts[1].mu == q("1/4"));
  CHECK(g.contacts[2].mu == 3);
  CHECK(g.contacts[1].x == 1);
  CHECK(g.contacts[1].nx == -1);
  CHECK(g.contacts[2].ny == -1);
  REQUIRE(g.expected.has_value());
  CHECK(*g.expected == false);
}

TEST_CASE("a cone line reads the edges directly", "[grasps_io]") {
  const Grasp g = must_parse_line(kCone);
  for (const Contact& c : g.contacts) CHECK(c.form == Contact::Form::Cone);
  const Contact& b = g.contacts[1];
  CHECK(b.x == 1);
  CHECK(b.y == 0);
  CHECK(b.lx == -1);
  CHECK(b.ly == 1);
  CHECK(b.rx == -1);
  CHECK(b.ry == -1);
  CHECK(g.contacts[2].lx == 1);
  CHECK(g.contacts[2].ly == -1);
  CHECK_FALSE(g.expected.has_value());
  SECTION("edges in the same direction are a zero-width (frictionless) cone, accepted") {
    CHECK(must_parse_line("cone 0 0 1 0 2 0  1 0 -1 1 -1 -1  0 1 1 -1 -1 -1").contacts[0].rx == 2);
  }
}

TEST_CASE("comments, blank lines, tabs, CRLF and a byte order mark", "[grasps_io]") {
  SECTION("blank and comment-only lines are blank, not errors") {
    for (const char* line : {"", "   ", "\t", "# just a comment", "   # indented", "\r", "#x\r"}) {
      std::string why = "untouched";
      bool blank = false;
      CHECK_FALSE(fc::parse_grasp_line(line, &why, &blank).has_value());
      CHECK(blank);
      CHECK(why.empty());
    }
  }
  SECTION("a trailing comment after the tokens") {
    CHECK(must_parse_line(std::string(kPlain) + " 1 # verdict from the paper, Fig. 3").expected == true);
    CHECK(must_parse_line(std::string(kPlain) + "#no space before the comment").contacts[0].mu == q("1/2"));
  }
  SECTION("tabs separate tokens") {
    CHECK(must_parse_line("0\t0\t1\t0\t1 0 -1 0\t\t0 1 0 -1 1/2").contacts[2].ny == -1);
  }
  SECTION("CRLF line endings") {
    const fc::ReadResult r =
        read_text("# header\r\n" + std::string(kPlain) + " 1\r\n\r\n" + kMus + "\r\n" + kCone + " # c\r\n");
    INFO("errors: " << all_messages(r));
    REQUIRE(r.ok());
    REQUIRE(r.grasps.size() == 3);
    CHECK(r.grasps[0].line_number == 2);
    CHECK(r.grasps[0].grasp.expected == true);
    CHECK(r.grasps[1].line_number == 4);
    CHECK(r.grasps[2].line_number == 5);
    CHECK(r.grasps[2].grasp.contacts[2].ry == -1);
  }
  SECTION("a UTF-8 byte order mark at the start of the file") {
    const fc::ReadResult r = read_text("\xEF\xBB\xBF" + std::string(kPlain) + "\n");
    REQUIRE(r.ok());
    CHECK(r.grasps.size() == 1);
  }
  SECTION("the last line needs no newline") {
    const fc::ReadResult r = read_text(std::string(kPlain) + "\n" + kCone);
    REQUIRE(r.ok());
    CHECK(r.grasps.size() == 2);
  }
  SECTION("UTF-8 text in a comment is fine") {
    CHECK(must_parse_line(std::string(kPlain) + " # \xce\xbc = 0.5, \xe2\x88\x9e \xf0\x9f\xa4\x96").contacts[0].mu ==
          q("1/2"));
  }
}

TEST_CASE("each bad line gives its line number and a recognisable reason", "[grasps_io]") {
  struct Case {
    const char* name;
    std::string line;
    std::vector<std::string> words;  // all must appear in the reason
  };
  const std::string ok = kPlain;
  const std::vector<Case> cases = {
      {"too few tokens", "0 0 1 0  1 0 -1 0  0 1 0 -1", {"found 12", "expected 13", "or 14"}},
      {"too many tokens", ok + " 1 1", {"found 15", "expected 13"}},
      {"mus count", "mus 0 0 1 0 1  1 0 -1 0 1  0 1 0 -1", {"found 14 after 'mus'", "expected 15", "or 16"}},
      {"cone count", "cone 0 0 1 1 1 -1", {"found 6 after 'cone'", "expected 18", "or 19"}},
      {"unparsable token", "0 0 abc 0  1 0 -1 0  0 1 0 -1  1/2", {"token 3", "nx1", "column 5", "'abc'"}},
      {"trailing garbage", "0 0 1 0  1 0 -1 0  0 1 0 -1  0.5x", {"token 13", "mu", "'0.5x'", "unexpected"}},
      {"nan", "0 0 1 0  1 0 -1 0  nan 1 0 -1  1/2", {"token 9", "x3", "finite"}},
      {"inf", "0 0 1 0  1 0 -1 0  0 1 0 -Inf  1/2", {"finite"}},
      {"infinity mu", "0 0 1 0  1 0 -1 0  0 1 0 -1  infinity", {"finite"}},
      {"zero denominator", "0 0 1 0  1 0 -1 0  0 1 0 -1  1/0", {"zero denominator"}},
      {"absurd exponent", "0 0 1 0  1e999999 0 -1 0  0 1 0 -1  1/2", {"exponent out of range"}},
      {"zero normal", "0 0 1 0  1 0 0 0/7  0 1 0 -1  1/2", {"contact 2", "zero normal"}},
      {"mu zero", "0 0 1 0  1 0 -1 0  0 1 0 -1  0", {"mu must be > 0", "got 0"}},
      {"mu negative", "0 0 1 0  1 0 -1 0  0 1 0 -1  -1/2", {"mu must be > 0", "-0x1p-1"}},
      {"mus mu zero", "mus 0 0 1 0 1  1 0 -1 0 0  0 1 0 -1 1", {"contact 2", "mu must be > 0"}},
      {"zero left edge", "cone 0 0 0 0 1 -1  1 0 -1 1 -1 -1  0 1 1 -1 -1 -1", {"contact 1", "zero left cone edge"}},
      {"zero right edge", "cone 0 0 1 1 1 -1  1 0 -1 1 -1 -1  0 1 1 -1 0 0", {"contact 3", "zero right cone edge"}},
      {"opposite edges", "cone 0 0 1 1 1 -1  1 0 -1 1 1/2 -1/2  0 1 1 -1 -1 -1", {"contact 2", "opposite", "90 degrees"}},
      {"expected 2", ok + " 2", {"token 14", "must be 0 or 1", "'2'"}},
      {"expected 1.0", ok + " 1.0", {"must be 0 or 1"}},
      {"expected on mus", std::string(kMus) + " -1", {"token 17", "must be 0 or 1"}},
      {"NUL byte", ok + std::string(" #\0", 3), {"NUL", "column 35"}},
      {"invalid UTF-8", "0 0 1 0  1 0 -1 0  0 1 0 -1  1/2 # caf\xe9", {"invalid UTF-8", "column 39"}},
      {"overlong UTF-8", std::string("\xc0\xaf ") + ok, {"invalid UTF-8", "column 1"}},
      {"surrogate in UTF-8", ok + " # \xed\xa0\x80", {"invalid UTF-8"}},
      {"truncated UTF-8", ok + " # \xe2\x88", {"invalid UTF-8"}},
      {"beyond U+10FFFF", ok + " # \xf4\x90\x80\x80", {"invalid UTF-8"}},
      {"stray continuation byte", ok + " # \x80", {"invalid UTF-8"}},
      {"unknown kind", "frob 0 0 1 0 1", {"unknown line kind", "'frob'"}},
      {"keyword case matters", "MUS 0 0 1 0 1  1 0 -1 0 1  0 1 0 -1 1", {"unknown line kind"}},
      {"stray CR inside", "0 0 1 0  1 0 -1 0\r 0 1 0 -1  1/2", {"\\x0d"}},
  };
  for (const Case& c : cases) {
    // The bad line sits at line 3, after a comment and a good line.
    const fc::ReadResult r = read_text("# header\n" + ok + "\n" + c.line + "\n" + kCone + "\n");
    INFO("case: " << c.name);
    REQUIRE(r.errors.size() == 1);
    const fc::ReadError& e = r.errors[0];
    INFO("message: " << e.message());
    CHECK(e.line == 3);
    CHECK(e.file == "t.grasps");
    CHECK_THAT(e.message(), StartsWith("t.grasps:3: "));
    for (const std::string& w : c.words) CHECK_THAT(e.reason, Contains(w));
    CHECK(e.reason.find('\n') == std::string::npos);
    // The good lines around it are still read.
    REQUIRE(r.grasps.size() == 2);
    CHECK(r.grasps[0].line_number == 2);
    CHECK(r.grasps[1].line_number == 4);
  }
}

TEST_CASE("a long bad token is quoted truncated", "[grasps_io]") {
  const std::string junk = "z" + std::string(500, '7');
  const std::string why = line_rejection("0 0 1 0  1 0 -1 0  0 1 0 -1  " + junk);
  CHECK_THAT(why, Contains("'z777"));
  CHECK_THAT(why, Contains("(501 bytes)"));
  CHECK(why.size() < 200);
}

TEST_CASE("every bad line is reported, in file order with the good ones", "[grasps_io]") {
  const std::string text = std::string(kPlain) + "\n"  // 1 good
                           "0 0 1 0\n"                  // 2 bad: count
                           "\n"                         // 3 blank
                           + kMus + "\n"                // 4 good
                           "# comment\n"                // 5 blank
                           + kPlain + " 7\n"            // 6 bad: expected
                           + kCone + "\n"               // 7 good
                           "nan nan\n";                 // 8 bad: count
  const fc::ReadResult r = read_text(text);
  REQUIRE(r.errors.size() == 3);
  CHECK(r.errors[0].line == 2);
  CHECK(r.errors[1].line == 6);
  CHECK(r.errors[2].line == 8);
  CHECK_THAT(r.errors[1].reason, Contains("0 or 1"));
  REQUIRE(r.grasps.size() == 3);
  CHECK_FALSE(r.ok());
  // entries interleave them exactly as the file does.
  const std::vector<std::size_t> lines = {1, 2, 4, 6, 7, 8};
  const std::vector<bool> good = {true, false, true, false, true, false};
  REQUIRE(r.entries.size() == lines.size());
  for (std::size_t i = 0; i < lines.size(); ++i) {
    INFO("entry " << i);
    const fc::ReadEntry& e = r.entries[i];
    CHECK(e.line_number == lines[i]);
    CHECK(e.is_grasp == good[i]);
    if (e.is_grasp) {
      REQUIRE(e.index < r.grasps.size());
      CHECK(r.grasps[e.index].line_number == lines[i]);
    } else {
      REQUIRE(e.index < r.errors.size());
      CHECK(r.errors[e.index].line == lines[i]);
    }
  }
}

TEST_CASE("an empty or comment-only file has no grasps", "[grasps_io]") {
  for (const char* text : {"", "\n\n", "# only\n# comments\n   \n", "#", "\r\n"}) {
    const fc::ReadResult r = read_text(text);
    INFO("text '" << text << "'");
    REQUIRE(r.errors.size() == 1);
    CHECK(r.errors[0].line == 0);
    CHECK(r.errors[0].reason == "no grasps");
    CHECK(r.errors[0].message() == "t.grasps: no grasps");
    CHECK(r.grasps.empty());
    CHECK(r.entries.empty());
  }
  SECTION("a file of bad lines only reports those, not also \"no grasps\"") {
    const fc::ReadResult r = read_text("1 2 3\n");
    REQUIRE(r.errors.size() == 1);
    CHECK(r.errors[0].line == 1);
  }
}

TEST_CASE("a 1 MB line is read whole, quickly, whatever it holds", "[grasps_io]") {
  const std::size_t mb = std::size_t(1) << 20;
  const auto start = std::chrono::steady_clock::now();
  SECTION("valid tokens padded with a megabyte of blanks and comment") {
    const std::string line = std::string(mb, ' ') + kPlain + std::string(mb, '\t') + " 1 #" +
                             std::string(mb, 'c');
    const fc::ReadResult r = read_text("# first\n" + line + "\n" + kCone + "\n");
    REQUIRE(r.ok());
    REQUIRE(r.grasps.size() == 2);
    CHECK(r.grasps[0].line_number == 2);
    CHECK(r.grasps[0].grasp.expected == true);
    CHECK(r.grasps[1].line_number == 3);
  }
  SECTION("one megabyte-long token") {
    const fc::ReadResult r = read_text("0 0 1 0  1 0 -1 0  0 1 0 -1  " + std::string(mb, '9') + "\n");
    REQUIRE(r.errors.size() == 1);
    CHECK(r.errors[0].line == 1);
    CHECK_THAT(r.errors[0].reason, Contains("too long"));
    CHECK(r.errors[0].reason.size() < 300);
  }
  SECTION("half a million tokens") {
    std::string line;
    for (std::size_t i = 0; i < mb / 2; ++i) line += "1 ";
    const fc::ReadResult r = read_text(line + "\n" + kPlain + "\n");
    REQUIRE(r.errors.size() == 1);
    CHECK(r.errors[0].line == 1);
    CHECK_THAT(r.errors[0].reason, Contains("found 524288"));
    CHECK(r.grasps.size() == 1);
  }
  // Not a benchmark: a generous bound that only a quadratic or hanging
  // reader would miss.
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(20));
}

TEST_CASE("reading files", "[grasps_io]") {
  SECTION("a file with a NUL byte") {
    TempFile f(std::string(kPlain) + "\n" + std::string("0 0 1 0  1 0 -1 0  0 1\0 0 -1  1/2\n", 34) + kCone + "\n");
    const fc::ReadResult r = fc::read_grasps_file(f.path.string());
    REQUIRE(r.errors.size() == 1);
    CHECK(r.errors[0].line == 2);
    CHECK(r.errors[0].file == f.path.string());
    CHECK_THAT(r.errors[0].reason, Contains("NUL"));
    CHECK(r.grasps.size() == 2);
  }
  SECTION("CRLF file read in binary") {
    TempFile f(std::string(kPlain) + " 0\r\n" + kMus + "\r\n");
    const fc::ReadResult r = fc::read_grasps_file(f.path.string());
    REQUIRE(r.ok());
    REQUIRE(r.grasps.size() == 2);
    CHECK(r.grasps[0].grasp.expected == false);
  }
  SECTION("an empty file") {
    TempFile f("");
    const fc::ReadResult r = fc::read_grasps_file(f.path.string());
    REQUIRE(r.errors.size() == 1);
    CHECK(r.errors[0].message() == f.path.string() + ": no grasps");
  }
  SECTION("a missing file is one error at line 0") {
    const fc::ReadResult r = fc::read_grasps_file("/nonexistent/dir/none.grasps");
    REQUIRE(r.errors.size() == 1);
    CHECK(r.errors[0].line == 0);
    CHECK_THAT(r.errors[0].reason, Contains("cannot open"));
    CHECK_THAT(r.errors[0].reason, Contains("No such file"));
    CHECK(r.entries.empty());
  }
  SECTION("a directory is one error at line 0") {
    const fc::ReadResult r = fc::read_grasps_file(std::filesystem::temp_directory_path().string());
    REQUIRE(r.errors.size() == 1);
    CHECK(r.errors[0].line == 0);
    CHECK_THAT(r.errors[0].reason, Contains("directory"));
  }
}

TEST_CASE("the committed sample file", "[grasps_io]") {
#ifdef FC_TEST_DATA_DIR
  const std::filesystem::path dir = FC_TEST_DATA_DIR;
#else
  const std::filesystem::path dir = std::filesystem::path(__FILE__).parent_path() / "data";
#endif
  const std::filesystem::path path = dir / "grasps_io_sample.grasps";
  INFO("fixture " << path);
  REQUIRE(std::filesystem::exists(path));
  const fc::ReadResult r = fc::read_grasps_file(path.string());
  REQUIRE(r.errors.size() == 1);
  CHECK(r.errors[0].line == 8);
  CHECK_THAT(r.errors[0].reason, Contains("finite"));
  REQUIRE(r.grasps.size() == 4);
  CHECK(r.grasps[0].line_number == 4);
  CHECK(r.grasps[0].grasp.expected == true);
  CHECK(r.grasps[1].line_number == 5);
  CHECK(r.grasps[1].grasp.contacts[2].mu == q("1120/6351"));
  CHECK(r.grasps[2].line_number == 7);
  CHECK(r.grasps[2].grasp.contacts[0].form == Contact::Form::Cone);
  CHECK(r.grasps[2].grasp.expected == false);
  CHECK(r.grasps[3].line_number == 9);
  CHECK(r.grasps[3].grasp.contacts[0].x == q("-3/2000"));
  CHECK(r.grasps[3].grasp.contacts[0].mu == q("1/1000"));
  REQUIRE(r.entries.size() == 5);
  CHECK_FALSE(r.entries[3].is_grasp);
}

TEST_CASE("writing picks the simplest line kind", "[grasps_io]") {
  Grasp plain;
  plain.contacts = {Contact::with_normal(0, 0, 1, 0, q("1/3")), Contact::with_normal(1, 0, -1, 0, q("1/3")),
                    Contact::with_normal(0, 1, 0, -1, q("1/3"))};
  plain.expected = true;
  std::ostringstream out;
  fc::write_grasp_line(out, plain);
  CHECK(out.str() == "0 0 1 0  1 0 -1 0  0 1 0 -1  1/3  1\n");

  Grasp mus = plain;
  mus.contacts[1].mu = q("3/4");
  mus.expected.reset();
  out.str("");
  fc::write_grasp_line(out, mus);
  CHECK(out.str() == "mus  0 0 1 0 1/3  1 0 -1 0 0x1.8p-1  0 1 0 -1 1/3\n");

  SECTION("a cone-form contact makes a cone line, with the others' exact edges") {
    Grasp mixed = plain;
    mixed.contacts[0] = Contact::with_cone(0, 0, 1, 1, 1, -1);
    mixed.contacts[1].mu = q("1/2");  // n = (-1, 0): edges n ± mu*rot90(n) = (-1, -1/2), (-1, 1/2)
    out.str("");
    fc::write_grasp_line(out, mixed);
    CHECK(out.str() == "cone  0 0 1 1 1 -1  1 0 -1 -0x1p-1 -1 0x1p-1  0 1 1/3 -1 -1/3 -1  1\n");
    const std::string written = out.str();
    const Grasp back = must_parse_line(written.substr(0, written.size() - 1));  // without '\n'

    CHECK(back.contacts[1].form == Contact::Form::Cone);
    CHECK(back.contacts[1].ly == q("-1/2"));
  }
  SECTION("a header comment on each of its lines") {
    CHECK(write_text({plain}, "made by a test\n\nsecond line") ==
          "# made by a test\n#\n# second line\n0 0 1 0  1 0 -1 0  0 1 0 -1  1/3  1\n");
    CHECK(write_text({}, "") == "");
  }
}

TEST_CASE("write then read gives the same grasps, all three kinds", "[grasps_io]") {
  const std::uint64_t seed = test_seed();
  INFO("seed " << seed << " (set FC_TEST_SEED to override)");
  std::mt19937_64 rng(seed);
  // Numbers of every textual form: integers, dyadics huge and tiny, p/q.
  auto number = [&](bool nonzero) {
    for (;;) {
      mpq_class v;
      switch (rng() % 4) {
        case 0: v = static_cast<long>(rng() % 2001) - 1000; break;
        case 1: {
          v = static_cast<long>(rng() % 2001) - 1000;
          const long e = static_cast<long>(rng() % 2400) - 1200;
          if (e >= 0) mpq_mul_2exp(v.get_mpq_t(), v.get_mpq_t(), static_cast<mp_bitcnt_t>(e));
          else mpq_div_2exp(v.get_mpq_t(), v.get_mpq_t(), static_cast<mp_bitcnt_t>(-e));
          break;
        }
        default: {
          v = mpq_class(static_cast<long>(rng() % 200001) - 100000, static_cast<long>(rng() % 99999) + 1);
          v.canonicalize();
        }
      }
      if (!nonzero || v != 0) return v;
    }
  };
  auto positive = [&] { return mpq_class(abs(number(true))); };
  std::vector<Grasp> gs;
  for (int i = 0; i < 300; ++i) {
    Grasp g;
    const int kind = i % 3;
    const mpq_class shared = positive();
    for (Contact& c : g.contacts) {
      if (kind == 2) {
        mpq_class lx = number(true), ly = number(true), rx = number(true), ry = number(true);
        c = Contact::with_cone(number(false), number(false), lx, ly, rx, ry);
      } else {
        c = Contact::with_normal(number(false), number(false), number(true), number(false),
                                 kind == 0 ? shared : positive());
      }
    }
    if (kind == 1) g.contacts[2].mu = g.contacts[0].mu + 1;  // surely not all equal
    if (rng() % 3) g.expected = (rng() & 1) != 0;
    gs.push_back(g);
  }
  const std::string text = write_text(gs, "round trip, seed " + std::to_string(seed));
  const fc::ReadResult r = read_text(text);
  INFO("errors: " << all_messages(r));
  REQUIRE(r.ok());
  REQUIRE(r.grasps.size() == gs.size());
  std::istringstream lines(text);
  std::string line;
  std::getline(lines, line);  // the header
  for (std::size_t i = 0; i < gs.size(); ++i) {
    INFO("grasp " << i);
    CHECK(r.grasps[i].line_number == i + 2);
    CHECK(same_grasp(r.grasps[i].grasp, gs[i]));
    std::getline(lines, line);
    const char* kind = i % 3 == 0 ? "0" : i % 3 == 1 ? "mus " : "cone ";
    if (i % 3 == 0) CHECK_FALSE((line.rfind("mus", 0) == 0 || line.rfind("cone", 0) == 0));
    else CHECK_THAT(line, StartsWith(kind));
  }
}

TEST_CASE("parse_grasp_line takes null pointers", "[grasps_io]") {
  CHECK(fc::parse_grasp_line(kPlain).has_value());
  CHECK_FALSE(fc::parse_grasp_line("1 2 3").has_value());
  CHECK_FALSE(fc::parse_grasp_line("# c").has_value());
}
