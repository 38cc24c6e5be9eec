// Shrinking: the result still has the property asked for, is strictly
// smaller in bits when it is said to be, is a grasp the reader accepts, and
// the budget of evaluations holds.
#include "corpus/degenerate_corpus.hpp"
#include "corpus/grasps_io.hpp"
#include "fuzz/shrink.hpp"
#include "kernels/registry.hpp"
#include "test_support.hpp"

using fc::test::contact;
using fc::test::grasp;
using fc::test::q;

TEST_CASE("shrinking keeps the property and reduces the bits", "[fuzz][shrink]") {
  const fc::Grasp g = grasp(contact(q("123456789/1024"), q("-7/3"), q("5/7"), q("11/13"), q("1120/6351")),
                            contact(q("1/3"), q("2/3"), q("-1"), q("0"), q("1120/6351")),
                            contact(q("-987654321/65536"), q("40000/3"), q("0"), q("-1"), q("1120/6351")));
  // A property a person can check: contact 1 lies right of x = 100.
  int calls = 0;
  auto property = [&](const fc::Grasp& c) {
    ++calls;
    return c.contacts[0].x > 100;
  };
  const fc::ShrinkResult r = fc::shrink_grasp(g, property, 1000);
  CHECK(r.simplified);
  CHECK(r.grasp.contacts[0].x > 100);
  CHECK(fc::grasp_size_bits(r.grasp) < fc::grasp_size_bits(g) / 3);
  CHECK(fc::test::reader_accepts(r.grasp));
  CHECK(r.evaluations == calls);
  // The smallest x above 100 in bits is 101 (7 bits) or 128 (8 bits, 0x1p+7):
  // the greedy search reaches one of them.
  CHECK(fc::grasp_size_bits(r.grasp) < 60);
}

TEST_CASE("shrinking respects its budget and returns the input when nothing simpler works", "[fuzz][shrink]") {
  const fc::Grasp g = grasp(contact(q("3/7"), q("1"), q("0"), q("1"), q("1/2")), contact(q("1"), q("0"), q("-1"), q("0"), q("1/2")),
                            contact(q("0"), q("-1"), q("0"), q("1"), q("1/2")));
  int calls = 0;
  const fc::ShrinkResult none = fc::shrink_grasp(g, [&](const fc::Grasp&) { return ++calls, false; }, 25);
  CHECK_FALSE(none.simplified);
  CHECK(none.evaluations <= 25);
  CHECK(calls == none.evaluations);
  CHECK(fc::grasp_size_bits(none.grasp) == fc::grasp_size_bits(g));
}

TEST_CASE("no shrunk candidate is a grasp the reader refuses", "[fuzz][shrink]") {
  const fc::Grasp g = grasp(contact(q("5/3"), q("7/2"), q("3/5"), q("-4/5"), q("1120/6351")),
                            contact(q("9/4"), q("-1/3"), q("1/7"), q("2/9"), q("3/4")),
                            contact(q("-2/3"), q("5/9"), q("-1/2"), q("1/3"), q("7/3")));
  bool refused = false;
  fc::shrink_grasp(g, [&](const fc::Grasp& c) {
    refused = refused || !fc::test::reader_accepts(c);
    return true;  // accept everything: the search then goes as far as it can
  });
  CHECK_FALSE(refused);
}

TEST_CASE("a real double disagreement shrinks to a smaller one", "[fuzz][shrink]") {
  fc::Classifier build("ns", fc::PrecisionChoice{fc::PrecisionChoice::Kind::Double});
  fc::Classifier reference("hull-exact", fc::PrecisionChoice{fc::PrecisionChoice::Kind::Exact});
  auto disagrees = [&](const fc::Grasp& c) { return build.classify(c) != reference.classify(c); };
  int shrunk = 0, found = 0;
  const fc::FamilySpec scaled{fc::CorpusFamily::Scaled, 0};
  for (std::uint64_t i = 0; i < 400 && found < 5; ++i) {
    const fc::Grasp g = fc::corpus_grasp(scaled, 1, i);
    if (!disagrees(g)) continue;
    ++found;
    const fc::ShrinkResult r = fc::shrink_grasp(g, disagrees, 300);
    CHECK(disagrees(r.grasp));
    if (r.simplified) {
      ++shrunk;
      CHECK(fc::grasp_size_bits(r.grasp) < fc::grasp_size_bits(g));
    }
  }
  REQUIRE(found == 5);
  CHECK(shrunk == found);  // 2^700-sized numbers always leave room
}
