// The `n` line kind of .grasps files (docs/input.md, "N planar contacts"):
// exact numbers, mu = 0, the bad-input rules, a lossless round trip, files
// that mix line kinds.
#include <sstream>

#include "corpus/grasps_io.hpp"
#include "corpus/n/n_families.hpp"
#include "corpus/n/n_grasp_line.hpp"
#include "test_support.hpp"

using fc::test::q;

namespace {

std::string why_bad(const std::string& line) {
  std::string why;
  bool blank = true;
  REQUIRE_FALSE(fc::parse_grasp_line(line, &why, &blank));
  CHECK_FALSE(blank);
  return why;
}

}  // namespace

TEST_CASE("an n line reads every number exactly, mu = 0 included", "[n][io]") {
  std::string why;
  const auto g = fc::parse_grasp_line("n 2  0.1 -3/4 0x1p-3 1 0  1e2 2 -1 0 1120/6351  1", &why);
  REQUIRE(g);
  REQUIRE(g->many);
  const fc::NGrasp& n = *g->many;
  REQUIRE(n.contacts.size() == 2);
  CHECK(n.contacts[0].x == q("1/10"));
  CHECK(n.contacts[0].y == q("-3/4"));
  CHECK(n.contacts[0].nx == q("1/8"));
  CHECK(fc::frictionless(n.contacts[0]));
  CHECK(n.contacts[1].x == 100);
  CHECK(n.contacts[1].mu == q("1120/6351"));
  CHECK_FALSE(fc::frictionless(n.contacts[1]));
  REQUIRE(n.expected);
  CHECK(*n.expected);
  CHECK(g->expected == n.expected);
}

TEST_CASE("bad n lines name their reason", "[n][io]") {
  CHECK(why_bad("n").find("missing the number of contacts") != std::string::npos);
  CHECK(why_bad("n x 0 0 1 0 1").find("bad number of contacts") != std::string::npos);
  CHECK(why_bad("n -1 0 0 1 0 1").find("bad number of contacts") != std::string::npos);
  CHECK(why_bad("n 0").find("out of range") != std::string::npos);
  CHECK(why_bad("n 100001").find("out of range") != std::string::npos);
  CHECK(why_bad("n 2  0 0 1 0 1").find("wrong number of tokens") != std::string::npos);
  CHECK(why_bad("n 1  0 0 1 0 1  1 0").find("wrong number of tokens") != std::string::npos);
  CHECK(why_bad("n 1  0 0 0 0 1").find("zero normal") != std::string::npos);
  CHECK(why_bad("n 1  0 0 1 0 -1/2").find("mu must be >= 0") != std::string::npos);
  CHECK(why_bad("n 1  0 nan 1 0 1").find("bad number in token 4 (y1") != std::string::npos);
  CHECK(why_bad("n 1  0 0 1 0 1  2").find("expected") != std::string::npos);
  CHECK(why_bad("q 1 2").find("'n'") != std::string::npos);  // the unknown-kind message lists n
}

TEST_CASE("N = 100000 contacts is one line, read whole", "[n][io]") {
  std::string line = "n 100000";
  for (int i = 0; i < 100000; ++i) line += " " + std::to_string(i) + " 1 0 -1 1/4";
  const auto g = fc::parse_grasp_line(line);
  REQUIRE(g);
  CHECK(g->many->contacts.size() == 100000);
  CHECK(g->many->contacts.back().x == 99999);
}

TEST_CASE("n lines round-trip losslessly through the writer", "[n][io]") {
  for (fc::NFamily f : {fc::NFamily::Generic, fc::NFamily::Scaled, fc::NFamily::Boundary}) {
    for (std::uint64_t i = 0; i < 20; ++i) {
      fc::Grasp g;
      g.many = std::make_shared<const fc::NGrasp>(fc::n_family_grasp(f, 7, i, 1, 40));
      std::ostringstream out;
      fc::write_grasp_line(out, g);
      std::string text = out.str();
      text.pop_back();
      std::string why;
      const auto back = fc::parse_grasp_line(text, &why);
      INFO(text << " " << why);
      REQUIRE(back);
      REQUIRE(back->many);
      REQUIRE(back->many->contacts.size() == g.many->contacts.size());
      CHECK(back->many->expected == g.many->expected);
      for (std::size_t k = 0; k < g.many->contacts.size(); ++k) {
        const fc::Contact &a = g.many->contacts[k], &b = back->many->contacts[k];
        CHECK((a.x == b.x && a.y == b.y && a.nx == b.nx && a.ny == b.ny && a.mu == b.mu));
      }
    }
  }
}

TEST_CASE("a file mixes n lines with the three-contact kinds", "[n][io]") {
  std::istringstream in(
      "# mixed\n"
      "0 0 1 0  1 0 -1 0  0 1 0 -1  1/2\n"
      "n 4  0 1 -1 0 0  0 -1 1 0 0  -1 0 0 1 0  1 0 0 -1 0  1\n"
      "mus 0 0 1 0 1  1 0 -1 0 1  0 1 0 -1 1\n"
      "n 1  0 0 0 0 1\n");
  const fc::ReadResult r = fc::read_grasps(in, "mixed.grasps");
  REQUIRE(r.grasps.size() == 3);
  REQUIRE(r.errors.size() == 1);
  CHECK(r.errors[0].message().rfind("mixed.grasps:5: contact 1: zero normal", 0) == 0);
  CHECK_FALSE(r.grasps[0].grasp.many);
  REQUIRE(r.grasps[1].grasp.many);
  CHECK(r.grasps[1].grasp.many->contacts.size() == 4);
  CHECK(r.grasps[1].line_number == 3);
  CHECK_FALSE(r.grasps[2].grasp.many);
}
