// .contacts3: sampled contacts written and read back exactly; bad lines
// named `file:line: reason`.
#include <catch2/catch.hpp>

#include <sstream>

#include "corpus/3d/contacts3_io.hpp"
#include "test_support.hpp"

using fc::test::q;

TEST_CASE("contacts3: lossless round trip, comments and blank lines", "[3d][mesh]") {
  std::vector<fc::SurfaceContact3> cs(3);
  cs[0].p = {q("1/10"), q("-1/3"), q("0")};
  cs[0].n = {q("0"), q("0"), q("-1")};
  cs[1].p = {q("123456789/4294967296"), q("7"), q("-22/7")};
  cs[1].n = {q("3"), q("-4"), q("12")};
  cs[2].p = {q("1/1000000"), q("2"), q("3")};
  cs[2].n = {q("1/2"), q("0"), q("0")};
  std::ostringstream out;
  fc::write_contacts3(out, cs, "fcstudy corpus3d sample: object test\nn 3, seed 1");
  CHECK_THAT(out.str(), Catch::StartsWith("# fcstudy corpus3d sample: object test\n# n 3, seed 1\n"));
  std::istringstream in(out.str() + "\n   # trailing comment\n");
  const fc::ContactsRead3 r = fc::read_contacts3(in, "t.contacts3");
  REQUIRE(r.ok());
  REQUIRE(r.contacts.size() == 3);
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(r.contacts[i].contact.p == cs[i].p);
    CHECK(r.contacts[i].contact.n == cs[i].n);
  }
  CHECK(r.contacts[0].line_number == 3);
  // Any number spelling reads: 0.1 is 1/10 exactly.
  const auto c = fc::parse_contact3_line("0.1 0x1p-1 -2/4 1e-3 0 1\r");
  REQUIRE(c);
  CHECK(c->p[0] == q("1/10"));
  CHECK(c->p[1] == q("1/2"));
  CHECK(c->p[2] == q("-1/2"));
  CHECK(c->n[0] == q("1/1000"));
}

TEST_CASE("contacts3: bad lines and empty files", "[3d][mesh]") {
  std::istringstream in("0 0 0 0 0 1\n0 0 0 0 0\n0 0 nan 0 0 1\n1 2 3 0 0 0\nedges 1 2 3 4 5 6\n");
  const fc::ContactsRead3 r = fc::read_contacts3(in, "f.contacts3");
  CHECK(r.contacts.size() == 1);
  REQUIRE(r.errors.size() == 4);
  CHECK_THAT(r.errors[0].message(), Catch::StartsWith("f.contacts3:2: wrong number of tokens: found 5"));
  CHECK_THAT(r.errors[1].message(), Catch::StartsWith("f.contacts3:3: bad number in token 3 (z"));
  CHECK(r.errors[2].message() == "f.contacts3:4: zero normal");
  CHECK_THAT(r.errors[3].message(), Catch::StartsWith("f.contacts3:5: unknown line kind 'edges'"));
  std::istringstream empty("# nothing\n\n");
  const fc::ContactsRead3 e = fc::read_contacts3(empty, "e.contacts3");
  REQUIRE(e.errors.size() == 1);
  CHECK(e.errors[0].message() == "e.contacts3: no contacts");
  CHECK(fc::read_contacts3_file("/nonexistent/x.contacts3").errors.size() == 1);
}
