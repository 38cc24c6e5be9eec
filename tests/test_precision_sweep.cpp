// reports/precision_sweep: the sweep's counts against an independent
// recomputation (the same Classifier builds, one grasp at a time, and the
// exact-input count from MPFR's own ternary value), a zero-error property
// that holds by construction (ns-hom on unrounded inputs at 2000 bits),
// thread-count independence, the curve summary and the generated text on
// hand-made curves, and the writers (CSV rows, one SVG polyline a family,
// zero drawn below the log scale).
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <mpfr.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "corpus/degenerate_corpus.hpp"
#include "kernels/registry.hpp"
#include "reports/precision_sweep.hpp"
#include "support/integer_text.hpp"
#include "test_support.hpp"

namespace {

using fc::test::contact;
using fc::test::q;

std::vector<fc::FamilySpec> families(const char* list) {
  std::string why;
  const auto f = fc::parse_family_list(list, &why);
  REQUIRE(f);
  return *f;
}

fc::PrecisionChoice mpfr(int bits) {
  fc::PrecisionChoice p;
  p.kind = fc::PrecisionChoice::Kind::Mpfr;
  p.bits = bits;
  return p;
}

fc::PrecisionChoice exact() {
  fc::PrecisionChoice p;
  p.kind = fc::PrecisionChoice::Kind::Exact;
  return p;
}

// Whether MPFR rounds q to `bits` bits without error: its ternary value, an
// answer independent of binary_significand_bits.
bool rounds_exactly(const mpq_class& v, int bits) {
  mpfr_t x;
  mpfr_init2(x, bits);
  const int ternary = mpfr_set_q(x, v.get_mpq_t(), MPFR_RNDN);
  mpfr_clear(x);
  return ternary == 0;
}

bool inputs_unrounded(const fc::Grasp& g, int bits) {
  for (const fc::Contact& c : g.contacts) {
    std::vector<const mpq_class*> v = {&c.x, &c.y};
    if (c.form == fc::Contact::Form::Cone)
      v.insert(v.end(), {&c.lx, &c.ly, &c.rx, &c.ry});
    else
      v.insert(v.end(), {&c.nx, &c.ny, &c.mu});
    for (const mpq_class* x : v)
      if (!rounds_exactly(*x, bits)) return false;
  }
  return true;
}

// A family result with the given error counts out of `grasps`, as the
// writers and the summary see one.
fc::SweepFamilyResult curve(const std::string& name, std::uint64_t grasps, const std::vector<int>& bits,
                            const std::vector<std::uint64_t>& errors) {
  fc::SweepFamilyResult f;
  f.name = name;
  f.grasps = grasps;
  for (std::size_t k = 0; k < bits.size(); ++k) {
    fc::SweepPoint p;
    p.bits = bits[k];
    p.grasps = grasps;
    p.errors = errors[k];
    p.false_force_closure = errors[k];
    f.points.push_back(p);
  }
  return f;
}

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out(1);
  for (char c : s) {
    if (c == sep)
      out.emplace_back();
    else
      out.back() += c;
  }
  return out;
}

std::size_t count_of(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

// The y pixel coordinates of every polyline, in document order.
std::vector<std::vector<double>> polyline_ys(const std::string& svg) {
  std::vector<std::vector<double>> out;
  for (std::size_t p = svg.find("<polyline"); p != std::string::npos; p = svg.find("<polyline", p + 1)) {
    const std::size_t a = svg.find("points=\"", p) + 8, b = svg.find('"', a);
    std::vector<double> ys;
    for (const std::string& pair : split(svg.substr(a, b - a), ' '))
      if (!pair.empty()) ys.push_back(std::stod(split(pair, ',').at(1)));
    out.push_back(ys);
  }
  return out;
}

}  // namespace

TEST_CASE("sweep configuration: refusals and the precisions swept", "[sweep]") {
  fc::SweepConfig c;
  c.families = families("near:16");
  CHECK(fc::sweep_config_error(c).empty());
  c.kernel = "liu";  // double only
  CHECK(fc::sweep_config_error(c).find("no MPFR build") != std::string::npos);
  c.kernel = "no-such-kernel";
  CHECK(fc::sweep_config_error(c).find("unknown kernel") != std::string::npos);
  CHECK_THROWS_AS(fc::run_precision_sweep(c), std::invalid_argument);
  c.kernel = "ns";
  c.bits_lo = 1;
  CHECK_FALSE(fc::sweep_config_error(c).empty());
  c.bits_lo = 8;
  c.bits_hi = 100001;
  CHECK_FALSE(fc::sweep_config_error(c).empty());
  c.bits_hi = 7;
  CHECK_FALSE(fc::sweep_config_error(c).empty());
  c.bits_hi = 113;
  c.bits_step = 0;
  CHECK_FALSE(fc::sweep_config_error(c).empty());
  c.bits_step = 1;
  c.families.clear();
  CHECK_FALSE(fc::sweep_config_error(c).empty());

  c.bits_lo = 8, c.bits_hi = 24, c.bits_step = 8;
  CHECK(fc::sweep_bits(c) == std::vector<int>{8, 16, 24});
  c.bits_hi = 30;  // the top of the range is always swept
  CHECK(fc::sweep_bits(c) == std::vector<int>{8, 16, 24, 30});
  c.bits_lo = c.bits_hi = 53;
  CHECK(fc::sweep_bits(c) == std::vector<int>{53});
}

TEST_CASE("sweep: binary significand bits of a grasp's input numbers", "[sweep]") {
  // 3/4 = 0.11b (2 bits), 5 = 101b (3), -12 = -1100b (2), 1/2 (1).
  fc::Grasp g = fc::test::grasp(contact(q("3/4"), q("5"), q("-12"), q("1"), q("1/2")),
                                contact(q("0"), q("0"), q("1"), q("0"), q("1/2")),
                                contact(q("-1"), q("7/8"), q("0"), q("-1"), q("1/2")));
  CHECK(fc::binary_significand_bits(g) == 3);  // 5 and 7/8 = 0.111b
  g.contacts[1].x = q("1023/1024");            // ten ones
  CHECK(fc::binary_significand_bits(g) == 10);
  g.contacts[2].mu = q("1120/6351");  // no finite binary expansion
  CHECK(fc::binary_significand_bits(g) == -1);
}

TEST_CASE("sweep counts equal a grasp-by-grasp recomputation", "[sweep]") {
  const std::uint64_t seed = fc::test::seed(1);
  INFO("seed " << seed << " (FC_TEST_SEED overrides)");
  fc::SweepConfig c;
  c.kernel = "ns";
  c.families = families("near:16,boundary,copunctual");
  c.n = 150;
  c.seed = seed;
  c.bits_lo = 10, c.bits_hi = 30, c.bits_step = 20;  // 10 and 30 bits
  c.threads = 2;
  const fc::SweepResult r = fc::run_precision_sweep(c);
  REQUIRE(r.bits == std::vector<int>{10, 30});
  REQUIRE(r.families.size() == 3);

  std::uint64_t total_errors = 0;
  for (std::size_t fi = 0; fi < c.families.size(); ++fi) {
    const fc::SweepFamilyResult& f = r.families[fi];
    INFO("family " << f.name);
    CHECK(f.name == c.families[fi].name());
    CHECK(f.grasps == c.n);
    fc::Classifier reference("hull-exact", exact());
    std::uint64_t exact_fc = 0;
    std::vector<bool> exact_verdict;
    for (std::uint64_t i = 0; i < c.n; ++i) {
      const bool e = reference.classify(fc::corpus_grasp(c.families[fi], seed, i)) == fc::Verdict::ForceClosure;
      exact_verdict.push_back(e);
      exact_fc += e;
    }
    CHECK(f.exact_force_closure == exact_fc);
    for (std::size_t k = 0; k < r.bits.size(); ++k) {
      const int bits = r.bits[k];
      INFO("bits " << bits);
      fc::Classifier build("ns", mpfr(bits));
      std::uint64_t false_fc = 0, missed_fc = 0, unrounded = 0, errors_unrounded = 0;
      std::vector<std::uint64_t> wrong;
      for (std::uint64_t i = 0; i < c.n; ++i) {
        const fc::Grasp g = fc::corpus_grasp(c.families[fi], seed, i);
        const bool v = build.classify(g) == fc::Verdict::ForceClosure;
        const bool u = inputs_unrounded(g, bits);
        unrounded += u;
        if (v == exact_verdict[i]) continue;
        (v ? false_fc : missed_fc) += 1;
        errors_unrounded += u;
        wrong.push_back(i);
      }
      const fc::SweepPoint& p = f.points[k];
      CHECK(p.bits == bits);
      CHECK(p.grasps == c.n);
      CHECK(p.false_force_closure == false_fc);
      CHECK(p.missed_force_closure == missed_fc);
      CHECK(p.no_verdict == 0);
      CHECK(p.errors == false_fc + missed_fc);
      CHECK(p.exact_inputs == unrounded);
      CHECK(p.errors_exact_inputs == errors_unrounded);
      if (wrong.size() > fc::kSweepWrongExamples) wrong.resize(fc::kSweepWrongExamples);
      CHECK(p.wrong_examples == wrong);
      total_errors += p.errors;
    }
  }
  // The comparison above means something only if there was something to count.
  CHECK(total_errors > 0);
}

TEST_CASE("sweep: ns-hom at 2000 bits errs on no grasp whose inputs arrive unrounded", "[sweep]") {
  // Why this holds by construction: every input number of these families is
  // a binary fraction of few significant bits (small rationals k/1, k/2, k/4,
  // mus 1/2, 3/4, 1; near:20 multiplies one of them by 1 +- 2^-20) or is not
  // binary at all (k/3, mu = 1/5, 1120/6351); those are the grasps this test
  // leaves out. ns-hom is division-free: each value it computes is a
  // polynomial of bounded degree (cone edges, torques, 3x3 determinants of
  // homogeneous dual points) in the inputs, so on binary inputs of at most s
  // significant bits and exponents in a narrow range every intermediate
  // value is a binary fraction of a few hundred bits at most, far below
  // 2000: each MPFR operation is then exact and the build computes exactly
  // what ns-hom computes over the rationals, whose verdict is hull-exact's
  // (ns-hom's exact differential tests). The paper's ns divides, and a
  // quotient like 1/3 rounds at any precision, so nothing like this holds
  // for it; nor for grasps with non-binary inputs, which a 2000-bit
  // rounding still pushes off an exact degeneracy (the error rate of those
  // is what the sweep is for).
  const std::uint64_t seed = fc::test::seed(3);
  INFO("seed " << seed << " (FC_TEST_SEED overrides)");
  fc::SweepConfig c;
  c.kernel = "ns-hom";
  c.families = families("near:20,collinear,infinity,copunctual,boundary");
  c.n = 80;
  c.seed = seed;
  c.bits_lo = c.bits_hi = 2000;
  const fc::SweepResult r = fc::run_precision_sweep(c);
  std::uint64_t unrounded = 0;
  for (const fc::SweepFamilyResult& f : r.families) {
    INFO("family " << f.name);
    REQUIRE(f.points.size() == 1);
    const fc::SweepPoint& p = f.points[0];
    // The premise: few significant bits, so 2000 bits cover the arithmetic.
    CHECK(f.max_significand_bits <= 32);
    CHECK(p.exact_inputs == f.binary_input_grasps);
    CHECK(p.errors_exact_inputs == 0);
    unrounded += p.exact_inputs;
  }
  CHECK(unrounded >= 10);  // not vacuous: the families do hold binary-input grasps
}

TEST_CASE("sweep counts do not depend on the thread count", "[sweep]") {
  const std::uint64_t seed = fc::test::seed(5);
  INFO("seed " << seed << " (FC_TEST_SEED overrides)");
  fc::SweepConfig c;
  c.families = families("near:12,copunctual,generic");
  c.n = 90;  // not a multiple of the work item size
  c.seed = seed;
  c.bits_lo = 8, c.bits_hi = 40, c.bits_step = 16;
  c.threads = 1;
  const fc::SweepResult one = fc::run_precision_sweep(c);
  c.threads = 2;
  const fc::SweepResult two = fc::run_precision_sweep(c);
  REQUIRE(one.families.size() == two.families.size());
  std::uint64_t errors = 0;
  for (std::size_t i = 0; i < one.families.size(); ++i) {
    const fc::SweepFamilyResult &a = one.families[i], &b = two.families[i];
    CHECK(a.exact_force_closure == b.exact_force_closure);
    CHECK(a.binary_input_grasps == b.binary_input_grasps);
    CHECK(a.upper_half_wrong_grasps == b.upper_half_wrong_grasps);
    REQUIRE(a.points.size() == b.points.size());
    for (std::size_t k = 0; k < a.points.size(); ++k) {
      CHECK(a.points[k].errors == b.points[k].errors);
      CHECK(a.points[k].false_force_closure == b.points[k].false_force_closure);
      CHECK(a.points[k].missed_force_closure == b.points[k].missed_force_closure);
      CHECK(a.points[k].exact_inputs == b.points[k].exact_inputs);
      CHECK(a.points[k].wrong_examples == b.points[k].wrong_examples);
      errors += a.points[k].errors;
    }
  }
  CHECK(errors > 0);
}

TEST_CASE("sweep: curve summary and generated text on constructed curves", "[sweep]") {
  const std::vector<int> bits = {8, 9, 10, 11};
  using Kind = fc::CurveSummary::Kind;

  const fc::CurveSummary falls = fc::summarize_curve(curve("a", 100, bits, {5, 3, 0, 0}));
  CHECK(falls.kind == Kind::ReachesZero);
  CHECK(falls.zero_from_bits == 10);
  CHECK(falls.rises == 0);

  const fc::CurveSummary bumpy = fc::summarize_curve(curve("b", 100, bits, {5, 0, 1, 0}));
  CHECK(bumpy.kind == Kind::ReachesZero);
  CHECK(bumpy.zero_from_bits == 11);
  CHECK(bumpy.rises == 1);

  CHECK(fc::summarize_curve(curve("c", 100, bits, {4, 4, 4, 4})).kind == Kind::Flat);
  CHECK(fc::summarize_curve(curve("d", 100, bits, {0, 0, 0, 0})).kind == Kind::ZeroThroughout);

  // Upper half: 10 and 11 bits, 2 to 3 errors; the counts are at most 3 from 9 bits on.
  const fc::CurveSummary floor = fc::summarize_curve(curve("e", 100, bits, {6, 2, 3, 2}));
  CHECK(floor.kind == Kind::NeverZero);
  CHECK(floor.upper_from_bits == 10);
  CHECK(floor.upper_min_errors == 2);
  CHECK(floor.upper_max_errors == 3);
  CHECK(floor.level_from_bits == 9);

  fc::SweepResult r;
  r.config.n = 100;
  r.config.bits_lo = 8, r.config.bits_hi = 11;
  r.bits = bits;
  r.families = {curve("a", 100, bits, {5, 3, 0, 0}), curve("c", 100, bits, {4, 4, 4, 4}),
                curve("d", 100, bits, {0, 0, 0, 0}), curve("e", 100, bits, {6, 2, 3, 2})};
  std::ostringstream md;
  fc::write_sweep_markdown(md, r);
  const std::string text = md.str();
  CHECK(text.find("- **a** (grasps given by the caller): falls from 5% (5) at 8 bits to zero at 10 bits") !=
        std::string::npos);
  CHECK(text.find("- **c** (grasps given by the caller): flat: 4% (4) at every precision") != std::string::npos);
  CHECK(text.find("- **d** (grasps given by the caller): no error at any precision") != std::string::npos);
  CHECK(text.find("between 2% (2) and 3% (3); it falls into that band at 9 bits") != std::string::npos);
  // The rate table: one row a precision, one column a family.
  for (int b : bits) CHECK(count_of(text, "\n| " + std::to_string(b) + " |") == 1);
  CHECK(text.find("| 8 | 5% (5) | 4% (4) | 0 | 6% (6) |") != std::string::npos);
}

TEST_CASE("sweep writers: CSV rows, JSON, one SVG polyline a family, zero below the log scale", "[sweep]") {
  fc::SweepConfig c;
  c.families = families("near:16,collinear,generic");
  c.n = 24;
  c.bits_lo = 8, c.bits_hi = 24, c.bits_step = 8;
  const fc::SweepResult r = fc::run_precision_sweep(c);

  std::ostringstream csv;
  fc::write_sweep_csv(csv, r);
  const auto rows = lines_of(csv.str());
  REQUIRE(rows.size() == 1 + 3 * 3);
  CHECK(rows[0] ==
        "kernel,family,bits,grasps,exact_force_closure,errors,error_rate,false_force_closure,"
        "missed_force_closure,no_verdict,exact_inputs,errors_exact_inputs,kernel_us_per_grasp");
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto f = split(rows[i], ',');
    REQUIRE(f.size() == 13);
    const fc::SweepFamilyResult& fam = r.families[(i - 1) / 3];
    const fc::SweepPoint& p = fam.points[(i - 1) % 3];
    CHECK(f[0] == "ns");
    CHECK(f[1] == fam.name);
    const auto count = [&](std::size_t k) { return fc::parse_integer<std::uint64_t>(f[k]).value_or(~0ull); };
    CHECK(fc::parse_integer<int>(f[2]) == p.bits);
    CHECK(count(5) == p.errors);
    CHECK(std::stod(f[6]) == Approx(static_cast<double>(p.errors) / 24.0));
    CHECK(count(5) == count(7) + count(8) + count(9));
  }

  std::ostringstream json;
  fc::write_sweep_json(json, r);
  // Read back by a strict parser: a record a family, a point a precision,
  // the counts those of the result.
  const nlohmann::json j = nlohmann::json::parse(json.str(), nullptr, true, false);
  CHECK(j.at("sweep").at("bits") == nlohmann::json({8, 16, 24}));
  REQUIRE(j.at("families").size() == 3);
  CHECK(j.at("families")[0].at("family") == "near:16");
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& points = j.at("families")[i].at("points");
    REQUIRE(points.size() == 3);
    CHECK(points[1].at("bits") == 16);
    for (std::size_t k = 0; k < 3; ++k) CHECK(points[k].at("errors") == r.families[i].points[k].errors);
  }

  const std::string svg = fc::sweep_figure(r).str();
  CHECK(svg.rfind("<?xml", 0) == 0);
  CHECK(svg.find("</svg>") != std::string::npos);
  CHECK(count_of(svg, "<polyline") == 3);
  CHECK(svg.find("nan") == std::string::npos);

  // Constructed rates: 10%, 1%, 0 and a family without errors. Higher rates
  // sit higher (smaller y); both zeros on the same row, below the 1% point.
  fc::SweepResult made;
  made.config.n = 100;
  made.bits = {8, 16, 24};
  made.families = {curve("falls", 100, made.bits, {10, 1, 0}), curve("none", 100, made.bits, {0, 0, 0})};
  const auto ys = polyline_ys(fc::sweep_figure(made).str());
  REQUIRE(ys.size() == 2);
  REQUIRE(ys[0].size() == 3);
  REQUIRE(ys[1].size() == 3);
  CHECK(ys[0][0] < ys[0][1]);
  CHECK(ys[0][1] < ys[0][2]);
  CHECK(ys[0][2] == ys[1][0]);
  CHECK(ys[1][0] == ys[1][1]);
  CHECK(ys[1][1] == ys[1][2]);
}
