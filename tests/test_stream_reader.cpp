// corpus/stream_reader: the chunked, parallel reader hands over exactly what
// the collecting readers (read_grasps, read_grasps3) report, line by line and
// in file order: the same grasps, the same bad lines with the same reasons,
// the same whole-file error, whatever the chunk size and thread count.
#include <catch2/catch.hpp>

#include <cstdint>
#include <random>
#include <sstream>
#include <streambuf>
#include <string>
#include <vector>

#include "corpus/3d/grasps3_io.hpp"
#include "corpus/grasps_io.hpp"
#include "corpus/stream_reader.hpp"
#include "test_support.hpp"

namespace {

std::uint64_t test_seed() { return fc::test::seed(0x57ea4); }

bool same_contact(const fc::Contact& a, const fc::Contact& b) {
  return a.form == b.form && a.x == b.x && a.y == b.y && a.nx == b.nx && a.ny == b.ny && a.mu == b.mu &&
         a.lx == b.lx && a.ly == b.ly && a.rx == b.rx && a.ry == b.ry;
}
bool same_grasp(const fc::Grasp& a, const fc::Grasp& b) {
  for (int i = 0; i < 3; ++i)
    if (!same_contact(a.contacts[i], b.contacts[i])) return false;
  return a.expected == b.expected;
}
bool same_grasp(const fc::Grasp3& a, const fc::Grasp3& b) {
  for (int i = 0; i < 3; ++i) {
    const fc::Contact3 &x = a.contacts[i], &y = b.contacts[i];
    if (x.form != y.form || x.p != y.p || x.n != y.n || x.mu != y.mu || x.edges != y.edges) return false;
  }
  return a.expected == b.expected;
}

// What the streaming reader hands over, collected.
template <class G>
struct Streamed {
  std::vector<fc::LineOutcome<G>> lines;
  fc::StreamSummary summary;
};

template <class G, class Parse>
Streamed<G> stream_text(const std::string& text, Parse parse, const fc::StreamOptions& options) {
  std::istringstream in(text);
  Streamed<G> s;
  std::uint64_t chunks = 0;
  s.summary = fc::stream_lines<G>(
      in, "t", parse, [&](fc::LineOutcome<G>& o) { s.lines.push_back(o); },
      [&](const fc::StreamSummary&) { ++chunks; }, options);
  CHECK((chunks >= 1) == (s.summary.lines > 0));  // progress is told after each chunk
  return s;
}

// The streamed lines against read_*'s result, entry by entry.
template <class G, class Result>
void require_same(const Streamed<G>& s, const Result& r) {
  REQUIRE(s.lines.size() == r.entries.size());
  for (std::size_t i = 0; i < s.lines.size(); ++i) {
    const fc::ReadEntry& e = r.entries[i];
    const fc::LineOutcome<G>& o = s.lines[i];
    INFO("entry " << i << ", line " << e.line_number);
    REQUIRE(o.line_number == e.line_number);
    REQUIRE(o.is_grasp == e.is_grasp);
    if (e.is_grasp) {
      CHECK(same_grasp(o.grasp, r.grasps[e.index].grasp));
    } else {
      CHECK(o.why == r.errors[e.index].reason);
      CHECK(r.errors[e.index].line == o.line_number);
    }
  }
  const bool whole = !r.errors.empty() && r.errors.back().line == 0;
  REQUIRE(s.summary.stream_error.has_value() == whole);
  if (whole) CHECK(s.summary.stream_error->message() == r.errors.back().message());
}

// A seeded file of good, bad, blank and comment lines, CRLF here and there,
// a byte order mark sometimes, the last newline sometimes missing.
std::string random_file(std::mt19937_64& rng, const std::vector<std::string>& good,
                        const std::vector<std::string>& bad, int lines) {
  std::string text = rng() % 3 == 0 ? "\xEF\xBB\xBF" : "";
  for (int i = 0; i < lines; ++i) {
    const auto r = rng() % 10;
    if (r < 6) text += good[rng() % good.size()];
    else if (r < 8) text += bad[rng() % bad.size()];
    else if (r < 9) text += "   # a comment";
    text += rng() % 4 == 0 ? "\r\n" : "\n";
  }
  if (rng() % 2 && !text.empty()) text.pop_back();
  return text;
}

const std::vector<fc::StreamOptions> kOptions{{1, 1, 1 << 20}, {2, 3, 1 << 20}, {2, 64, 1 << 20},
                                              {2, 1000, 1 << 20}, {2, 1000, 100}, {0, 1 << 14, 16 << 20}};

}  // namespace

TEST_CASE("streamed .grasps lines are read_grasps's, for every chunking", "[stream_reader]") {
  const std::uint64_t seed = test_seed();
  INFO("seed " << seed << " (derived from FC_TEST_SEED)");
  std::mt19937_64 rng(seed);
  const std::vector<std::string> good{"0 0 1 0  1 0 -1 0  0 1 0 -1  1/2",
                                      "mus 0 0 1 0 1/2  1 0 -1 0 0x1p-2  0 1 0 -1 3  1",
                                      "cone 0 0 1 1 1 -1  1 0 -1 1 -1 -1  0 1 1 -1 -1 -1",
                                      "0x1.8p-1 -2.5e-3 1 0  1 0 -1 0  0 1 0 -1  0.25 0",
                                      "\t0 0 1 0 1 0 -1 0 0 1 0 -1 7/3 # trailing comment"};
  const std::vector<std::string> bad{"0 0 1 0  1 0 -1 0  0 1 0 -1",       "0 0 nan 0  1 0 -1 0  0 1 0 -1  1",
                                     "0 0 0 0  1 0 -1 0  0 1 0 -1  1",    "0 0 1 0  1 0 -1 0  0 1 0 -1  -1",
                                     "frob 1 2 3",                        "0 0 1 0  1 0 -1 0  0 1 0 -1  1 2",
                                     "0 0 1 0  1 0 -1 0  0 1 0 -1  1/0",  "0 0 1 0 \xff 1 0 -1 0  0 1 0 -1  1",
                                     std::string("0 0 1 0  1 0 -1 0  0 1\0 0 -1  1", 30)};
  for (int round = 0; round < 40; ++round) {
    const std::string text = random_file(rng, good, bad, 1 + static_cast<int>(rng() % 300));
    std::istringstream in(text);
    const fc::ReadResult r = fc::read_grasps(in, "t");
    for (const fc::StreamOptions& o : kOptions) {
      INFO("round " << round << ", chunk " << o.chunk_lines << " lines / " << o.chunk_bytes << " bytes, threads "
                    << o.threads);
      require_same(stream_text<fc::Grasp>(text, fc::parse_grasp_file_line, o), r);
    }
  }
}

TEST_CASE("streamed .grasps3 lines are read_grasps3's", "[stream_reader][3d]") {
  const std::uint64_t seed = test_seed() ^ 3;
  INFO("seed " << seed << " (derived from FC_TEST_SEED)");
  std::mt19937_64 rng(seed);
  const std::vector<std::string> good{"0 0 0 1 0 0  1 0 0 -1 0 0  0 1 0 0 -1 0  1/2",
                                      "edges 1  0 0 0 1 0 0  1 0 0 -1 0 0  0 1 0 0 -1 0  1",
                                      "0 0 1 0 0 -1  1 0 0 -1 0 0  0 1 0 0 -1 0  0x1p-3"};
  const std::vector<std::string> bad{"0 0 0 1 0 0  1 0 0 -1 0 0  0 1 0 0 -1 0", "edges 0  1 2 3",
                                     "0 0 0 0 0 0  1 0 0 -1 0 0  0 1 0 0 -1 0  1/2",
                                     "edges 2  0 0 0 1 0 0 -1 0 0  1 0 0 -1 0 0 1 0 0  0 1 0 0 -1 0 0 1 0"};
  for (int round = 0; round < 20; ++round) {
    const std::string text = random_file(rng, good, bad, 1 + static_cast<int>(rng() % 200));
    std::istringstream in(text);
    const fc::ReadResult3 r = fc::read_grasps3(in, "t");
    for (const fc::StreamOptions& o : kOptions) {
      INFO("round " << round << ", chunk " << o.chunk_lines << ", threads " << o.threads);
      require_same(stream_text<fc::Grasp3>(text, fc::parse_grasp3_file_line, o), r);
    }
  }
}

TEST_CASE("streaming: no grasps, and a stream that fails mid-way", "[stream_reader]") {
  for (const std::string text : {"", "\n\n# only comments\n", "\xEF\xBB\xBF"}) {
    const auto s = stream_text<fc::Grasp>(text, fc::parse_grasp_file_line, {2, 2, 1 << 20});
    CHECK(s.lines.empty());
    REQUIRE(s.summary.stream_error);
    CHECK(s.summary.stream_error->message() == "t: no grasps");
  }
  // A stream buffer that gives three lines and then fails: getline sets badbit.
  struct Failing : std::streambuf {
    std::string text = "0 0 1 0  1 0 -1 0  0 1 0 -1  1/2\n\nx\n";
    bool given = false;
    int_type underflow() override {
      if (given) throw std::runtime_error("disk gone");
      given = true;
      setg(text.data(), text.data(), text.data() + text.size());
      return traits_type::to_int_type(text[0]);
    }
  } buf;
  std::istream in(&buf);
  std::vector<fc::LineOutcome<fc::Grasp>> lines;
  const fc::StreamSummary s = fc::stream_lines<fc::Grasp>(
      in, "t", fc::parse_grasp_file_line, [&](fc::LineOutcome<fc::Grasp>& o) { lines.push_back(o); },
      [](const fc::StreamSummary&) {}, {2, 2, 1 << 20});
  REQUIRE(lines.size() == 2);
  CHECK(lines[0].is_grasp);
  CHECK_FALSE(lines[1].is_grasp);
  CHECK(lines[1].line_number == 3);
  REQUIRE(s.stream_error);
  CHECK(s.stream_error->message() == "t: read error after line 3");
}
