// reports/study: a small reproduce (two objects, 12 contacts, 220 triples)
// checked against an independent exact build of NS, for determinism, for the
// verdict cache (reused on a second run; a flipped byte, a truncated file or
// a file of another key is detected and rebuilt with the right verdicts), for
// thread-count independence, and the input-rounding / arithmetic split on
// constructed cases whose causes are known.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "corpus/test_objects.hpp"
#include "corpus/input_rounding.hpp"
#include "kernels/error_cause.hpp"
#include "kernels/evaluate.hpp"
#include "kernels/hull_exact.hpp"
#include "kernels/ns/ns.hpp"
#include "predicates/precision.hpp"
#include "reports/study.hpp"
#include "reports/study_output.hpp"
#include "reports/verdict_cache.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using fc::test::contact;
using fc::test::slurp;

namespace {

fc::StudyOptions small_options(const std::string& cache) {
  fc::StudyOptions o;
  o.objects = {"b-ellipse", "h-hexagon"};
  o.mus = {mpq_class(1120, 6351)};
  o.n = 12;
  o.seed = fc::test::seed(7);
  o.threads = 2;
  o.cache_dir = cache;
  o.min_timing_s = 0;  // one pass: the test is about counts
  return o;
}

fc::VerdictKey key_of(const fc::CaseResult& c) {
  fc::VerdictKey k;
  k.object = c.object;
  k.mu = c.mu_text();
  k.seed = c.seed;
  k.n = c.n;
  k.contacts = c.contact_checksum;
  return k;
}

std::string cache_path(const std::string& dir, const fc::CaseResult& c) {
  return (fs::path(dir) / key_of(c).file_name()).string();
}

void spit(const std::string& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << content;
}

// Every count of two runs (times excepted).
void require_same_counts(const fc::StudyResult& a, const fc::StudyResult& b) {
  REQUIRE(a.cases.size() == b.cases.size());
  REQUIRE(a.kernel_names == b.kernel_names);
  for (std::size_t c = 0; c < a.cases.size(); ++c) {
    const fc::CaseResult& x = a.cases[c];
    const fc::CaseResult& y = b.cases[c];
    INFO(x.object << " mu=" << x.mu_text());
    CHECK(x.object == y.object);
    CHECK(x.triples == y.triples);
    CHECK(x.exact_force_closure == y.exact_force_closure);
    CHECK(x.exact_verdicts == y.exact_verdicts);
    REQUIRE(x.kernels.size() == y.kernels.size());
    for (std::size_t k = 0; k < x.kernels.size(); ++k) {
      INFO("kernel " << x.kernels[k].kernel);
      CHECK(x.kernels[k].force_closure == y.kernels[k].force_closure);
      CHECK(x.kernels[k].errors == y.kernels[k].errors);
      CHECK(x.kernels[k].errors_input_rounding == y.kernels[k].errors_input_rounding);
      CHECK(x.kernels[k].errors_arithmetic == y.kernels[k].errors_arithmetic);
      CHECK(x.kernels[k].false_force_closure == y.kernels[k].false_force_closure);
      CHECK(x.kernels[k].wrong_examples == y.kernels[k].wrong_examples);
    }
  }
}

// A double kernel that makes no arithmetic error at all: it takes its double
// input exactly and asks the exact reference. It can only err where rounding
// the input already changed the verdict.
bool exact_on_doubles(const fc::ConeGrasp<double>& g) {
  fc::ConeGrasp<mpq_class> e;
  for (int i = 0; i < 3; ++i) {
    const fc::ConeContact<double>& c = g.c[i];
    e.c[i] = {mpq_class(c.x), mpq_class(c.y), mpq_class(c.lx), mpq_class(c.ly), mpq_class(c.rx), mpq_class(c.ry)};
  }
  return fc::hull_exact_force_closure(e);
}
bool never_force_closure(const fc::ConeGrasp<double>&) { return false; }

}  // namespace

TEST_CASE("triple numbering is lexicographic and invertible", "[study]") {
  for (std::size_t n : {3u, 4u, 7u, 12u}) {
    std::uint64_t expected = 0;
    fc::for_each_triple(n, [&](std::size_t i, std::size_t j, std::size_t k) {
      REQUIRE(fc::triple_index(n, i, j, k) == expected);
      const auto t = fc::triple_at(n, expected);
      REQUIRE(t == (std::array<std::size_t, 3>{i, j, k}));
      ++expected;
    });
    REQUIRE(expected == fc::triple_count(n));
    REQUIRE_THROWS_AS(fc::triple_at(n, expected), std::out_of_range);
  }
}

TEST_CASE("study kernels: the paper's order first, unknown names refused", "[study]") {
  const auto all = fc::study_kernels();
  REQUIRE(!all.empty());
  REQUIRE(all.front().name == "ns");  // ns is in the catalogue with a double build
  // The paper's kernels that are present come first, in the paper's order.
  std::size_t last = 0;
  bool seen_other = false;
  for (const fc::StudyKernel& k : all) {
    const auto& order = fc::paper_kernel_order();
    const auto it = std::find(order.begin(), order.end(), k.name);
    if (it == order.end()) {
      seen_other = true;
      continue;
    }
    CHECK_FALSE(seen_other);
    const std::size_t pos = static_cast<std::size_t>(it - order.begin());
    CHECK(pos >= last);
    last = pos;
  }
  for (const fc::KernelInfo& k : fc::kernel_catalog()) {
    const bool listed = std::any_of(all.begin(), all.end(), [&](const fc::StudyKernel& s) { return s.name == k.name; });
    CHECK(listed == (k.double_fn != nullptr));
  }
  REQUIRE(fc::study_kernels({"NS"}).size() == 1);
  REQUIRE_THROWS_WITH(fc::study_kernels({"no-such-kernel"}), Catch::Contains("unknown kernel 'no-such-kernel'"));
  REQUIRE_THROWS_WITH(fc::study_kernels({"hull-exact"}), Catch::Contains("no double build"));
}

TEST_CASE("a small reproduce: exact NS agrees, counts repeat, the cache is reused and rebuilt", "[study]") {
  fc::test::TempDir dir("study");
  const std::string cache = (dir.path / "cache").string();
  const fc::StudyOptions options = small_options(cache);
  const fc::StudyResult first = fc::run_study(options);

  REQUIRE(first.cases.size() == 2);
  REQUIRE(first.kernel_names == [] {
    std::vector<std::string> names;
    for (const fc::StudyKernel& k : fc::study_kernels()) names.push_back(k.name);
    return names;
  }());
  CHECK(first.counters.exact_evaluations == 2 * 220);
  CHECK(first.counters.cache_hits == 0);
  CHECK(first.counters.cache_misses == 2);
  CHECK(first.counters.cache_writes == 2);

  for (const fc::CaseResult& c : first.cases) {
    INFO(c.object);
    REQUIRE(c.n == 12);
    REQUIRE(c.triples == 220);
    REQUIRE(c.triples == fc::triple_count(12));
    REQUIRE(c.exact_verdicts.size() == 220);
    REQUIRE_FALSE(c.cache_hit);
    // The independent check: NS's exact build on every triple, here.
    std::uint64_t ns_exact_errors = 0, fc_count = 0;
    fc::for_each_triple(12, [&](std::size_t i, std::size_t j, std::size_t k) {
      const fc::Grasp g = fc::triple_grasp(c.contacts, i, j, k);
      const bool ns = fc::evaluate<fc::precision::Exact>(fc::NsKernel{}, g) == fc::Verdict::ForceClosure;
      ns_exact_errors += ns != (c.exact_verdicts[fc::triple_index(12, i, j, k)] != 0);
      fc_count += ns;
    });
    CHECK(ns_exact_errors == 0);
    CHECK(fc_count == c.exact_force_closure);
    CHECK(c.exact_force_closure > 0);  // the sample is not trivially all "not force closure"
    CHECK(c.exact_force_closure < c.triples);
    for (const fc::KernelCaseResult& k : c.kernels) {
      INFO(k.kernel);
      CHECK(k.errors == k.false_force_closure + k.missed_force_closure);
      CHECK(k.errors == k.errors_input_rounding + k.errors_arithmetic);
      CHECK(k.force_closure + k.missed_force_closure - k.false_force_closure == c.exact_force_closure);
      CHECK(k.time_s > 0);
    }
    // The cache file exists and holds exactly these verdicts.
    std::vector<std::uint8_t> cached;
    REQUIRE(fc::load_verdicts(cache_path(cache, c), key_of(c), cached).status == fc::CacheLoadStatus::Loaded);
    CHECK(cached == c.exact_verdicts);
  }

  SECTION("a second run gives the same counts from the cache, computing nothing") {
    const fc::StudyResult second = fc::run_study(options);
    require_same_counts(first, second);
    CHECK(second.counters.cache_hits == 2);
    CHECK(second.counters.exact_evaluations == 0);
    CHECK(second.counters.cache_writes == 0);
    for (const fc::CaseResult& c : second.cases) CHECK(c.cache_hit);
  }

  SECTION("the thread count changes no count") {
    fc::StudyOptions one = options;
    one.threads = 1;
    one.cache_dir.clear();
    const fc::StudyResult serial = fc::run_study(one);
    require_same_counts(first, serial);
    CHECK(serial.counters.exact_evaluations == 2 * 220);
  }

  SECTION("a corrupted cache file is refused, reported and rebuilt") {
    const fc::CaseResult& victim = first.cases[0];
    const std::string path = cache_path(cache, victim);
    const std::string good = slurp(path);
    REQUIRE(good.size() > 28);
    const std::size_t bits_at = good.size() - 28;  // ceil(220 / 8) = 28 bytes of verdicts
    std::string bad = good;
    std::string what;
    SECTION("a flipped byte in the verdicts") {
      bad[bits_at + 3] = static_cast<char>(bad[bits_at + 3] ^ 0x10);
      what = "checksum";
    }
    SECTION("a flipped byte in the header") {
      const std::size_t p = bad.find("seed ");
      REQUIRE(p != std::string::npos);
      bad[p + 5] = bad[p + 5] == '9' ? '8' : static_cast<char>(bad[p + 5] + 1);
      what = "key mismatch";
    }
    SECTION("a truncated file") {
      bad.resize(bad.size() - 5);
      what = "size mismatch";
    }
    SECTION("the file of another key") {
      bad = slurp(cache_path(cache, first.cases[1]));
      what = "key mismatch";
    }
    spit(path, bad);
    const fc::StudyResult again = fc::run_study(options);
    CHECK(again.counters.cache_rebuilds == 1);
    CHECK(again.counters.cache_hits == 1);
    CHECK(again.counters.exact_evaluations == 220);
    REQUIRE(again.cache_messages.size() == 1);
    CHECK_THAT(again.cache_messages[0], Catch::Contains(path) && Catch::Contains(what));
    CHECK_FALSE(again.cases[0].cache_hit);
    CHECK(again.cases[1].cache_hit);
    require_same_counts(first, again);
    // Rebuilt: the file is valid again and says what the first run said.
    std::vector<std::uint8_t> cached;
    REQUIRE(fc::load_verdicts(path, key_of(victim), cached).status == fc::CacheLoadStatus::Loaded);
    CHECK(cached == victim.exact_verdicts);
    CHECK(slurp(path) == good);
  }
}

TEST_CASE("the error split: input rounding vs arithmetic", "[study]") {
  // Contact A at the origin, normal +x, and B at (10, 1), normal -x. The line
  // AB has slope 1/10: with mu = 1/10 exactly it lies on both cone edges (the
  // boundary: not force closure). nearest_double(1/10) > 1/10, so the
  // rounded grasp is strictly inside both cones: force closure. A third
  // contact equal to A adds no wrench.
  const mpq_class tenth(1, 10);
  REQUIRE(mpq_class(fc::nearest_double(tenth)) > tenth);
  const fc::Contact a = contact(0, 0, 1, 0, tenth);
  const fc::Contact b = contact(10, 1, -1, 0, tenth);
  const fc::Grasp boundary = fc::test::grasp(a, a, b);
  REQUIRE_FALSE(fc::hull_exact_force_closure(boundary));
  REQUIRE(fc::hull_exact_force_closure(fc::rounded_grasp(boundary)));
  CHECK(fc::error_cause(boundary, false) == fc::ErrorCause::InputRounding);

  // Two antipodal contacts with integer points and mu = 3/4 (a double): a
  // robust force-closure grasp that rounding does not touch.
  const fc::Contact p = contact(1, 0, -1, 0, mpq_class(3, 4));
  const fc::Contact q = contact(-1, 0, 1, 0, mpq_class(3, 4));
  const fc::Contact r = contact(0, 1, 0, -1, mpq_class(3, 4));
  const fc::Grasp robust = fc::test::grasp(p, q, r);
  REQUIRE(fc::hull_exact_force_closure(robust));
  CHECK(fc::error_cause(robust, true) == fc::ErrorCause::Arithmetic);

  fc::StudyOptions o;
  o.contact_sets = {{"boundary", tenth, 0, {a, a, b}}, {"robust", mpq_class(3, 4), 0, {p, q, r}}};
  o.kernels = {{"exact-on-doubles", exact_on_doubles}, {"never", never_force_closure}};
  o.threads = 1;
  o.min_timing_s = 0;
  const fc::StudyResult res = fc::run_study(o);
  REQUIRE(res.cases.size() == 2);
  const fc::CaseResult& c0 = res.cases[0];
  const fc::CaseResult& c1 = res.cases[1];
  REQUIRE(c0.triples == 1);
  REQUIRE(c0.exact_force_closure == 0);
  REQUIRE(c1.exact_force_closure == 1);

  // The perfect double kernel errs on the boundary grasp, only by rounding.
  const fc::KernelCaseResult* perfect = c0.kernel("exact-on-doubles");
  REQUIRE(perfect);
  CHECK(perfect->errors == 1);
  CHECK(perfect->errors_input_rounding == 1);
  CHECK(perfect->errors_arithmetic == 0);
  CHECK(perfect->false_force_closure == 1);
  REQUIRE(perfect->wrong_examples == std::vector<std::uint64_t>{0});
  CHECK(c1.kernel("exact-on-doubles")->errors == 0);
  // "never" is right on the boundary grasp and wrong on the robust one, where
  // rounding changed nothing: an arithmetic error.
  CHECK(c0.kernel("never")->errors == 0);
  const fc::KernelCaseResult* never = c1.kernel("never");
  CHECK(never->errors == 1);
  CHECK(never->errors_arithmetic == 1);
  CHECK(never->errors_input_rounding == 0);
  CHECK(never->missed_force_closure == 1);
  CHECK(res.counters.rounded_evaluations == 2);
  // No NS in the run: no ratios, and the writers say so rather than invent them.
  CHECK(std::isnan(fc::pct_of_ns(c0, *perfect)));
  std::ostringstream md;
  fc::write_markdown_tables(md, res);
  CHECK_THAT(md.str(), Catch::Contains("exact-on-doubles (in / ar)") && Catch::Contains("1 / 0"));
}

TEST_CASE("study writers: CSV and JSON hold one record per object x mu x kernel", "[study]") {
  fc::StudyOptions o;
  o.objects = {"a"};
  o.mus = {mpq_class(3, 4), mpq_class(1120, 6351)};
  o.n = 6;
  o.min_timing_s = 0;
  o.kernels = fc::study_kernels({"ns"});
  const fc::StudyResult r = fc::run_study(o);
  std::ostringstream csv, json, cmp;
  fc::write_csv(csv, r);
  fc::write_json(json, r);
  fc::write_paper_comparison(cmp, r);
  std::istringstream lines(csv.str());
  std::string line;
  std::vector<std::string> rows;
  while (std::getline(lines, line)) rows.push_back(line);
  REQUIRE(rows.size() == 1 + 2);
  CHECK(rows[0].rfind("object,mu,n,seed,triples,exact_force_closure", 0) == 0);
  CHECK(rows[1].rfind("a-circle,3/4,6,1,20,", 0) == 0);
  CHECK_THAT(rows[1], Catch::Contains(",ns,"));
  // The JSON, read back by a strict parser (no comments, no trailing commas):
  // one record a case x kernel, NS at 100% of itself, mu as exact text.
  const nlohmann::json j = nlohmann::json::parse(json.str(), nullptr, true, false);
  REQUIRE(j.at("records").size() == 2);
  CHECK(j.at("cases").size() == 2);
  CHECK(j.at("study").at("mus") == nlohmann::json({"3/4", "1120/6351"}));
  for (const auto& rec : j.at("records")) {
    CHECK(rec.at("kernel") == "ns");
    CHECK(rec.at("pct_of_ns").get<double>() == Approx(100.0));
    CHECK(rec.at("triples") == 20);
  }
  CHECK(j.at("records")[1].at("mu") == "1120/6351");
  // The paper's Tables I-IV appear beside ours, and the prose names the order.
  CHECK_THAT(cmp.str(), Catch::Contains("Table I (mu = 1120/6351)") && Catch::Contains("Table IV (mu = 3/4)") &&
                            Catch::Contains("| 0.185 / ") && Catch::Contains("538,395 / ") &&
                            Catch::Contains("The objects are ours"));
}
