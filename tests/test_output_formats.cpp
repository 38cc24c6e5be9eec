// The machine-readable files of reports/ and fuzz/: every JSON writer's
// output is read back by a strict parser (nlohmann-json, no comments, no
// trailing commas) with names that need escaping (a quote, a backslash, a
// newline, a control character, a comma, a carriage return) written by
// hand into the results, which come back unchanged; NaN and the infinities
// are null; a byte that is not UTF-8 still gives valid JSON. Every CSV
// writer quotes by RFC 4180, checked by a reader written here; the output
// directories name the path when they cannot be made.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "fuzz/campaign.hpp"
#include "fuzz/fuzz_report.hpp"
#include "reports/precision_sweep.hpp"
#include "reports/study_output.hpp"
#include "support/csv.hpp"
#include "support/text_formats.hpp"
#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Every character a hand-made JSON or CSV writer gets wrong.
const std::string kOdd = std::string("a\"b\\c\nd") + '\x01' + "e,f\rg\th/\x7f";

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

// Throws (and so fails the test) on anything but strict JSON.
json strict(const std::string& text) {
  return json::parse(text, /*callback=*/nullptr, /*allow_exceptions=*/true, /*ignore_comments=*/false);
}

// An RFC 4180 reader, independent of the writers: fields separated by
// commas, records by CRLF or LF; a quoted field may hold anything, a quote
// doubled. Throws on a quote inside an unquoted field or an unclosed quote.
std::vector<std::vector<std::string>> read_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string field;
  std::size_t i = 0;
  bool quoted = false, at_field_start = true;
  auto end_field = [&] {
    row.push_back(field);
    field.clear();
    quoted = false;
    at_field_start = true;
  };
  while (i < text.size()) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        i += 2;
      } else if (c == '"') {
        quoted = false;
        ++i;
        if (i < text.size() && text[i] != ',' && text[i] != '\n' && text[i] != '\r')
          throw std::runtime_error("text after a closing quote");
      } else {
        field += c;
        ++i;
      }
      continue;
    }
    if (c == '"') {
      if (!at_field_start) throw std::runtime_error("a quote inside an unquoted field");
      quoted = true;
      at_field_start = false;
      ++i;
    } else if (c == ',') {
      end_field();
      ++i;
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && (i + 1 >= text.size() || text[i + 1] != '\n'))
        throw std::runtime_error("a bare carriage return outside quotes");
      end_field();
      rows.push_back(row);
      row.clear();
      i += c == '\r' ? 2 : 1;
    } else {
      field += c;
      at_field_start = false;
      ++i;
    }
  }
  if (quoted) throw std::runtime_error("an unclosed quote");
  if (!at_field_start || !row.empty()) {
    end_field();
    rows.push_back(row);
  }
  return rows;
}

// A study of one case and two kernels, by hand: kOdd names the object and
// a kernel; NS's time is 0, so the other's % of NS is NaN.
fc::StudyResult odd_study() {
  fc::StudyResult r;
  r.kernel_names = {kOdd, "ns"};
  r.n = 3;
  r.seed = 5;
  r.wall_s = kNaN;
  fc::CaseResult c;
  c.object = kOdd;
  c.mu = mpq_class(1, 2);
  c.n = 3;
  c.seed = 5;
  c.triples = 1;
  c.exact_force_closure = 1;
  c.exact_time_s = kInf;
  fc::KernelCaseResult odd;
  odd.kernel = kOdd;
  odd.time_s = 0.25;
  odd.errors = 1;
  odd.missed_force_closure = 1;
  odd.errors_arithmetic = 1;
  odd.wrong_examples = {0};
  fc::KernelCaseResult ns;
  ns.kernel = "ns";
  ns.force_closure = 1;
  c.kernels = {odd, ns};
  r.cases = {c};
  return r;
}

// A sweep of one caller-given family named kOdd, kernel kOdd, by hand.
fc::SweepResult odd_sweep() {
  fc::SweepResult r;
  r.config.kernel = kOdd;
  r.config.bits_lo = 8, r.config.bits_hi = 16, r.config.bits_step = 8;
  r.config.n = 10;
  r.bits = {8, 16};
  r.wall_seconds = kNaN;
  fc::SweepFamilyResult f;
  f.name = kOdd;
  f.grasps = 10;
  f.exact_seconds = -kInf;
  for (int b : r.bits) {
    fc::SweepPoint p;
    p.bits = b;
    p.grasps = 10;
    p.errors = b == 8 ? 3 : 0;
    p.false_force_closure = p.errors;
    if (p.errors) p.wrong_examples = {1, 4, 9};
    f.points.push_back(p);
  }
  r.families = {f};
  return r;
}

// A fuzz report of one filtered cell with its measured cost, by hand.
fc::FuzzReport odd_fuzz_report() {
  fc::FuzzReport r;
  r.config.reference = kOdd;
  r.config.n = 4;
  r.families = {"collinear"};
  r.exact_force_closure = {2};
  r.reference_undecided = {0};
  fc::FuzzReportCell cell;
  cell.kernel = kOdd;
  cell.precision.kind = fc::PrecisionChoice::Kind::Filtered;
  cell.tally.tested = 4;
  cell.tally.disagreements = 1;
  cell.tally.false_force_closure = 1;
  cell.tally.cursor = 4;
  cell.seconds = kNaN;
  r.cells = {cell};
  fc::FuzzReportCost cost;
  cost.kernel = kOdd;
  cost.cost.double_ns = 10;
  cost.cost.filtered_ns = 25;
  r.costs = {cost};
  r.seconds = 1.5;
  return r;
}

fc::CampaignState odd_campaign() {
  fc::CampaignConfig c;
  c.kernel = kOdd;
  c.reference = kOdd;
  c.families = {"generic"};
  c.n = 4;
  fc::CampaignState s = fc::CampaignState::start(c);
  s.families[0].cursor = 4;
  s.families[0].tested = 4;
  s.families[0].disagreements = 1;
  s.families[0].missed_force_closure = 1;
  s.seconds = kInf;
  return s;
}

}  // namespace

TEST_CASE("csv_field quotes by RFC 4180, carriage returns included", "[output]") {
  CHECK(fc::csv_field("plain") == "plain");
  CHECK(fc::csv_field("a,b") == "\"a,b\"");
  CHECK(fc::csv_field("say \"hi\"") == "\"say \"\"hi\"\"\"");
  CHECK(fc::csv_field("two\nlines") == "\"two\nlines\"");
  CHECK(fc::csv_field("cr\ronly") == "\"cr\ronly\"");
  CHECK(fc::csv_number(0.125) == "0.125");
  CHECK(fc::csv_number(kNaN).empty());
  CHECK(fc::csv_number(kInf).empty());
  // The reader of this file agrees on hand-written text.
  const auto rows = read_csv("a,\"b,\"\"c\"\"\r\nd\"\r\n1,2\n");
  REQUIRE(rows.size() == 2);
  CHECK(rows[0] == std::vector<std::string>{"a", "b,\"c\"\r\nd"});
  CHECK(rows[1] == std::vector<std::string>{"1", "2"});
  CHECK_THROWS(read_csv("a\"b\n"));
  CHECK_THROWS(read_csv("\"open\n"));
  CHECK_THROWS(read_csv("bare\rcr\n"));
}

TEST_CASE("study: results.json is strict JSON and results.csv RFC 4180, whatever the names", "[output][study]") {
  const fc::StudyResult r = odd_study();
  std::ostringstream js, csv;
  fc::write_json(js, r);
  fc::write_csv(csv, r);

  const json j = strict(js.str());
  CHECK(j.at("study").at("kernels") == json({kOdd, "ns"}));
  CHECK(j.at("study").at("objects") == json({kOdd}));
  CHECK(j.at("study").at("mus") == json({"1/2"}));
  CHECK(j.at("study").at("wall_s").is_null());
  REQUIRE(j.at("cases").size() == 1);
  CHECK(j.at("cases")[0].at("object") == kOdd);
  CHECK(j.at("cases")[0].at("cache_hit") == false);
  CHECK(j.at("cases")[0].at("exact_time_s").is_null());
  REQUIRE(j.at("records").size() == 2);
  const json& odd = j.at("records")[0];
  CHECK(odd.at("object") == kOdd);
  CHECK(odd.at("kernel") == kOdd);
  CHECK(odd.at("mu") == "1/2");
  CHECK(odd.at("time_s") == 0.25);
  CHECK(odd.at("pct_of_ns").is_null());  // NS took no time: no ratio
  CHECK(odd.at("errors") == 1);
  CHECK(odd.at("missed_force_closure") == 1);
  CHECK(odd.at("wrong_examples") == json::array({json::array({0, 1, 2})}));  // triple 0 of 3 contacts
  CHECK(j.at("records")[1].at("force_closure") == 1);

  const auto rows = read_csv(csv.str());
  REQUIRE(rows.size() == 3);
  REQUIRE(rows[1].size() == 16);
  CHECK(rows[1][0] == kOdd);
  CHECK(rows[1][1] == "1/2");
  CHECK(rows[1][7] == kOdd);
  CHECK(rows[1][8] == "0.25");
  CHECK(rows[1][9].empty());  // the NaN % of NS
  CHECK(rows[2][7] == "ns");
}

TEST_CASE("study: a name that is not UTF-8 still gives valid JSON", "[output][study]") {
  fc::StudyResult r = odd_study();
  const std::string bad = "bad\xff\xfe";
  r.kernel_names[0] = bad;
  r.cases[0].kernels[0].kernel = bad;
  std::ostringstream js;
  fc::write_json(js, r);
  const json j = strict(js.str());
  // Each byte that is no UTF-8 becomes U+FFFD.
  CHECK(j.at("records")[0].at("kernel") == "bad\xef\xbf\xbd\xef\xbf\xbd");
}

TEST_CASE("sweep: sweep.json is strict JSON and sweep.csv RFC 4180, whatever the names", "[output][sweep]") {
  const fc::SweepResult r = odd_sweep();
  std::ostringstream js, csv;
  fc::write_sweep_json(js, r);
  fc::write_sweep_csv(csv, r);

  const json j = strict(js.str());
  CHECK(j.at("sweep").at("kernel") == kOdd);
  CHECK(j.at("sweep").at("reference") == "hull-exact");
  CHECK(j.at("sweep").at("bits") == json({8, 16}));
  CHECK(j.at("sweep").at("wall_seconds").is_null());
  REQUIRE(j.at("families").size() == 1);
  const json& f = j.at("families")[0];
  CHECK(f.at("family") == kOdd);
  CHECK(f.at("description") == "grasps given by the caller");
  CHECK(f.at("exact_seconds").is_null());
  CHECK(f.at("curve").at("kind") == "reaches-zero");
  CHECK(f.at("curve").at("zero_from_bits") == 16);
  REQUIRE(f.at("points").size() == 2);
  CHECK(f.at("points")[0].at("errors") == 3);
  CHECK(f.at("points")[0].at("error_rate") == 0.3);
  CHECK(f.at("points")[0].at("wrong_examples") == json({1, 4, 9}));
  CHECK(f.at("points")[1].at("wrong_examples") == json::array());

  // A curve that never reaches zero has no zero_from_bits: null, not absent.
  fc::SweepResult flat = r;
  flat.families[0].points[1].errors = 3;
  std::ostringstream js2;
  fc::write_sweep_json(js2, flat);
  const json j2 = strict(js2.str());
  CHECK(j2.at("families")[0].at("curve").at("kind") == "flat");
  CHECK(j2.at("families")[0].at("curve").at("zero_from_bits").is_null());

  const auto rows = read_csv(csv.str());
  REQUIRE(rows.size() == 3);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    REQUIRE(rows[i].size() == 13);
    CHECK(rows[i][0] == kOdd);
    CHECK(rows[i][1] == kOdd);
  }
  CHECK(rows[1][6] == "0.3");
}

TEST_CASE("fuzz report: fuzz_report.json is strict JSON and its CSV RFC 4180, whatever the names",
          "[output][fuzz]") {
  const fc::FuzzReport r = odd_fuzz_report();
  std::ostringstream js, csv;
  fc::write_fuzz_report_json(js, r);
  fc::write_fuzz_report_csv(csv, r);

  const json j = strict(js.str());
  CHECK(j.at("reference") == kOdd);
  CHECK(j.at("n") == 4);
  CHECK(j.at("seconds") == 1.5);
  CHECK(j.at("families") == json::array({{{"family", "collinear"}, {"exact_force_closure", 2}, {"reference_undecided", 0}}}));
  REQUIRE(j.at("cells").size() == 1);
  const json& c = j.at("cells")[0];
  CHECK(c.at("kernel") == kOdd);
  CHECK(c.at("precision") == "filtered");
  CHECK(c.at("family") == "collinear");
  CHECK(c.at("rate") == 0.25);
  CHECK(c.at("seconds").is_null());
  CHECK(c.at("double_ns") == 10.0);
  CHECK(c.at("filtered_over_double") == 2.5);

  const auto rows = read_csv(csv.str());
  REQUIRE(rows.size() == 2);
  REQUIRE(rows[1].size() == 16);
  CHECK(rows[1][0] == kOdd);
  CHECK(rows[1][1] == "filtered");
  CHECK(rows[1][2] == "collinear");
  CHECK(rows[1][15] == "2.5");
}

TEST_CASE("campaign: summary.json is strict JSON whatever the names, written into the campaign directory",
          "[output][fuzz][campaign]") {
  fc::test::TempDir tmp("summary");
  const fc::CampaignState s = odd_campaign();
  const fc::CampaignFiles files = fc::CampaignFiles::in(tmp.sub("new/campaign"));
  fc::write_summaries(s, files);  // creates the directory
  const json j = strict(fc::test::slurp(tmp.sub("new/campaign/summary.json")));
  CHECK(j.at("campaign").at("kernel") == kOdd);
  CHECK(j.at("campaign").at("reference") == kOdd);
  CHECK(j.at("campaign").at("shard") == "0/1");
  CHECK(j.at("campaign").at("indices") == json({0, 4}));
  CHECK(j.at("campaign").at("complete") == true);
  REQUIRE(j.at("families").size() == 1);
  CHECK(j.at("families")[0].at("family") == "generic");
  CHECK(j.at("families")[0].at("rate") == 0.25);
  CHECK(j.at("families")[0].at("fallback_rate") == 0);
  CHECK(j.at("total").at("tested") == 4);
  CHECK(j.at("total").at("missed_force_closure") == 1);
  CHECK(j.at("seconds").is_null());
  CHECK_THAT(fc::test::slurp(tmp.sub("new/campaign/summary.txt")), Catch::Contains("fuzz campaign"));
}

TEST_CASE("output directories: made with their parents, files complete, a clear error naming the path",
          "[output][fuzz][sweep]") {
  fc::test::TempDir tmp("outdir");
  const std::vector<std::string> paths = fc::write_fuzz_report(odd_fuzz_report(), tmp.sub("a/b"));
  REQUIRE(paths.size() == 4);
  for (const std::string& p : paths) CHECK(fs::file_size(p) > 0);
  CHECK(strict(fc::test::slurp(tmp.sub("a/b/fuzz_report.json"))).at("reference") == kOdd);
  // Atomic replacement leaves no temporary behind.
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(tmp.sub("a/b"))) {
    ++entries;
    CHECK(e.path().filename().string().find(".tmp") == std::string::npos);
  }
  CHECK(entries == 4);

  // A file where the directory should be, and a directory below a file.
  std::ofstream(tmp.sub("file")) << "x";
  CHECK_THROWS_WITH(fc::write_sweep_outputs(odd_sweep(), tmp.sub("file")),
                    Catch::Contains("cannot create") && Catch::Contains(tmp.sub("file")));
  CHECK_THROWS_WITH(fc::write_sweep_outputs(odd_sweep(), tmp.sub("file/sub")),
                    Catch::Contains("cannot create") && Catch::Contains(tmp.sub("file/sub")));
  CHECK_THROWS_AS(fc::write_study_outputs(odd_study(), tmp.sub("file"), false), std::runtime_error);
}
