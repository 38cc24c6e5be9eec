// The 3D shrinker (fuzz/3d/shrink3.hpp): the result keeps the property asked
// for, is smaller in bits when it says so, is always a grasp the .grasps3
// reader accepts, and the budget holds; the cone moves (fewer edges) happen.
#include <sstream>

#include "corpus/3d/grasps3_io.hpp"
#include "fuzz/3d/shrink3.hpp"
#include "test_support.hpp"

using fc::test::q;

namespace {

fc::Vec3Q v(const char* x, const char* y, const char* z) { return {q(x), q(y), q(z)}; }

bool reader_accepts3(const fc::Grasp3& g) {
  std::ostringstream line;
  fc::write_grasp3_line(line, g);
  std::string text = line.str();
  text.pop_back();
  return fc::parse_grasp3_line(text).has_value();
}

fc::Grasp3 circular_grasp() {
  fc::Grasp3 g;
  const mpq_class mu = q("1120/6351");
  g.contacts[0] = fc::Contact3::circular(v("123456789/1024", "-7/3", "5/7"), v("11/13", "1/3", "-2/9"), mu);
  g.contacts[1] = fc::Contact3::circular(v("1/3", "2/3", "-1"), v("0", "1", "3/7"), mu);
  g.contacts[2] = fc::Contact3::circular(v("-987654321/65536", "40000/3", "0"), v("-1", "5/11", "1/17"), mu);
  return g;
}

fc::Grasp3 polyhedral_grasp() {
  fc::Grasp3 g;
  const std::vector<fc::Vec3Q> pyramid = {v("1/3", "1/5", "1"), v("-1/7", "1/3", "1"), v("-1/9", "-2/7", "1"),
                                          v("3/11", "-1/13", "1")};
  g.contacts[0] = fc::Contact3::polyhedral(v("5/3", "7/2", "3/5"), pyramid);
  g.contacts[1] = fc::Contact3::polyhedral(v("9/4", "-1/3", "1/7"), pyramid);
  g.contacts[2] = fc::Contact3::polyhedral(v("-2/3", "5/9", "-1/2"), pyramid);
  return g;
}

}  // namespace

TEST_CASE("3D shrinking keeps the property and reduces the bits", "[3d][fuzz][shrink]") {
  const fc::Grasp3 g = circular_grasp();
  REQUIRE(reader_accepts3(g));
  int calls = 0;
  // A property a person can check: contact 1 lies beyond x = 100, and mu stays above 1/8.
  auto property = [&](const fc::Grasp3& c) {
    ++calls;
    return c.contacts[0].p[0] > 100 && c.contacts[0].mu > q("1/8");
  };
  const fc::ShrinkResult3 r = fc::shrink_grasp3(g, property, 2000);
  CHECK(r.simplified);
  CHECK(r.grasp.contacts[0].p[0] > 100);
  CHECK(r.evaluations == calls);
  CHECK(reader_accepts3(r.grasp));
  for (const fc::Contact3& c : r.grasp.contacts) CHECK(c.mu == r.grasp.contacts[0].mu);  // one mu a line
  CHECK(fc::grasp3_size_bits(r.grasp) < fc::grasp3_size_bits(g) / 3);
}

TEST_CASE("3D shrinking drops polyhedral edges when the property allows", "[3d][fuzz][shrink]") {
  const fc::Grasp3 g = polyhedral_grasp();
  REQUIRE(reader_accepts3(g));
  bool refused = false;
  const fc::ShrinkResult3 r = fc::shrink_grasp3(g, [&](const fc::Grasp3& c) {
    refused = refused || !reader_accepts3(c);
    return true;  // everything still "disagrees": the search goes as far as it can
  }, 3000);
  CHECK_FALSE(refused);
  CHECK(r.simplified);
  // One edge a contact (a frictionless contact) is the fewest the reader takes.
  for (const fc::Contact3& c : r.grasp.contacts) CHECK(c.edges.size() == 1);
}

TEST_CASE("3D shrinking respects its budget and returns the input when nothing simpler works", "[3d][fuzz][shrink]") {
  for (const fc::Grasp3& g : {circular_grasp(), polyhedral_grasp()}) {
    int calls = 0;
    const fc::ShrinkResult3 none = fc::shrink_grasp3(g, [&](const fc::Grasp3&) { return ++calls, false; }, 25);
    CHECK_FALSE(none.simplified);
    CHECK(none.evaluations == 25);
    CHECK(calls == 25);
    CHECK(fc::grasp3_size_bits(none.grasp) == fc::grasp3_size_bits(g));
  }
}
