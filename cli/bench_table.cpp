#include "cli/bench_table.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "support/csv.hpp"
#include "support/json_text.hpp"
#include "support/timing.hpp"

namespace fc::cli {

namespace {

// ostream's default formatting (6 significant digits), which the CSV has always had.
std::string text(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

// The row a row's ratio is to: the first one of the same grasp size.
double base_of(const std::vector<BenchRow>& rows, const BenchRow& r) {
  for (const BenchRow& b : rows)
    if (b.contacts == r.contacts) return b.ns_per_test;
  return 1.0;
}

bool any_contacts(const std::vector<BenchRow>& rows) {
  return std::any_of(rows.begin(), rows.end(), [](const BenchRow& r) { return r.contacts != 0; });
}

bool any_mode(const std::vector<BenchRow>& rows) {
  return std::any_of(rows.begin(), rows.end(), [](const BenchRow& r) { return !r.mode.empty(); });
}

std::string mode_of(const BenchRow& r) { return r.mode.empty() ? "one-grasp" : r.mode; }
std::string family_of(const BenchRow& r) { return r.family.empty() ? "circle" : r.family; }

void write_text(const std::string& path, const std::string& content) {
  std::ofstream f(path, std::ios::binary);
  f << content;
  if (!f) throw std::runtime_error("cannot write " + path);
}

}  // namespace

BenchRow time_row(const std::string& kernel, const std::string& precision, std::size_t n, int passes,
                  const std::function<std::size_t()>& body) {
  const Timing t = best_of(passes, body);
  BenchRow r{kernel, precision, n, 0, static_cast<std::size_t>(t.result), 0, 0};
  r.ns_per_test = n ? t.best_seconds * 1e9 / static_cast<double>(n) : 0;
  return r;
}

BenchRow time_row_within(const std::string& kernel, const std::string& precision, std::size_t available,
                         double budget_s, const std::function<std::size_t(std::size_t)>& body,
                         const std::function<void(std::size_t)>& prepare) {
  const std::size_t probe = std::min<std::size_t>(available, 2000);
  if (prepare) prepare(probe);
  const BenchRow trial = time_row(kernel, precision, probe, 1, [&] { return body(probe); });
  const std::size_t count = std::max(
      probe, std::min(available, static_cast<std::size_t>(budget_s * 1e9 / std::max(trial.ns_per_test, 1.0))));
  if (prepare) prepare(count);
  return time_row(kernel, precision, count, count == available ? 3 : 1, [&] { return body(count); });
}

void print_bench_table(const std::vector<BenchRow>& rows, const std::function<double(const BenchRow&)>& paper) {
  std::printf("%-11s %-9s %9s %12s %12s %10s %10s\n", "kernel", "precision", "grasps", "ns/test", "x NS double",
              "paper", "fallbacks");
  for (const BenchRow& r : rows) {
    const double p = paper ? paper(r) : 0;
    char paper_text[32] = "-";
    if (p > 0) std::snprintf(paper_text, sizeof paper_text, "%.2f", p);
    std::printf("%-11s %-9s %9zu %12.1f %12.2f %10s %10llu\n", r.kernel.c_str(), r.precision.c_str(), r.grasps,
                r.ns_per_test, r.ns_per_test / base_of(rows, r), paper_text, static_cast<unsigned long long>(r.fallbacks));
  }
  std::printf("\nforce-closure verdicts: ");
  for (const BenchRow& r : rows)
    std::printf("%s/%s %zu of %zu; ", r.kernel.c_str(), r.precision.c_str(), r.force_closure, r.grasps);
  std::printf("\n");
}

void write_bench_csv(const std::string& path, const std::vector<BenchRow>& rows) {
  const bool sized = any_contacts(rows), moded = any_mode(rows);
  std::ostringstream f;
  std::vector<std::string> head{"kernel", "precision", "grasps", "ns_per_test", "ratio_to_ns_double", "force_closure",
                                "fallbacks"};
  if (sized) head.insert(head.begin(), "contacts");
  if (moded) head.insert(head.end(), {"family", "mode"});
  write_csv_row(f, head);
  for (const BenchRow& r : rows) {
    std::vector<std::string> row{r.kernel, r.precision, std::to_string(r.grasps), text(r.ns_per_test),
                                 text(r.ns_per_test / base_of(rows, r)), std::to_string(r.force_closure),
                                 std::to_string(r.fallbacks)};
    if (sized) row.insert(row.begin(), std::to_string(r.contacts));
    if (moded) row.insert(row.end(), {family_of(r), mode_of(r)});
    write_csv_row(f, row);
  }
  write_text(path, f.str());
}

namespace {

Json bench_json(const std::vector<BenchRow>& rows, std::size_t grasps, std::uint64_t seed) {
  const bool sized = any_contacts(rows), moded = any_mode(rows);
  Json out;
  out["grasps"] = grasps;
  out["seed"] = seed;
  out["rows"] = Json::array();
  for (const BenchRow& r : rows) {
    Json row = {{"kernel", r.kernel},
                {"precision", r.precision},
                {"grasps", r.grasps},
                {"ns_per_test", r.ns_per_test},
                {"ratio_to_ns_double", r.ns_per_test / base_of(rows, r)},
                {"force_closure", r.force_closure},
                {"fallbacks", r.fallbacks}};
    if (sized) row["contacts"] = r.contacts;
    if (moded) {
      row["family"] = family_of(r);
      row["mode"] = mode_of(r);
    }
    out["rows"].push_back(row);
  }
  return out;
}

double ratio(double a, double b) { return b > 0 ? a / b : 0; }

}  // namespace

void write_bench_json(const std::string& path, const std::vector<BenchRow>& rows, std::size_t grasps,
                      std::uint64_t seed) {
  write_text(path, json_text(bench_json(rows, grasps, seed)));
}

void print_stage_table(const std::vector<StageRow>& rows, const std::vector<std::string>& stage_names) {
  std::printf("%-7s %-11s %8s %10s %12s %8s %12s", "kernel", "family", "grasps", "double ns", "filtered ns",
              "x double", "exact ns");
  for (const std::string& s : stage_names) std::printf(" %12s", s.c_str());
  std::printf("\n");
  for (const StageRow& r : rows) {
    std::printf("%-7s %-11s %8zu %10.1f %12.1f %8.2f %12.1f", r.kernel.c_str(), r.family.c_str(), r.grasps,
                r.double_ns, r.filtered_ns, ratio(r.filtered_ns, r.double_ns), r.exact_ns);
    for (std::uint64_t d : r.decided)
      std::printf(" %11.2f%%", 100.0 * ratio(static_cast<double>(d), static_cast<double>(r.grasps)));
    std::printf("\n");
  }
}

void write_stage_csv(const std::string& path, const std::vector<StageRow>& rows,
                     const std::vector<std::string>& stage_names) {
  std::ostringstream f;
  std::vector<std::string> header = {"kernel",      "family",       "grasps",  "double_ns", "filtered_ns",
                                     "filtered_over_double", "exact_grasps", "exact_ns"};
  for (const std::string& s : stage_names) header.push_back("decided_" + s);
  write_csv_row(f, header);
  for (const StageRow& r : rows) {
    std::vector<std::string> cells = {r.kernel,
                                      r.family,
                                      std::to_string(r.grasps),
                                      text(r.double_ns),
                                      text(r.filtered_ns),
                                      text(ratio(r.filtered_ns, r.double_ns)),
                                      std::to_string(r.exact_grasps),
                                      text(r.exact_ns)};
    for (std::uint64_t d : r.decided) cells.push_back(std::to_string(d));
    write_csv_row(f, cells);
  }
  write_text(path, f.str());
}

void write_bench_json(const std::string& path, const std::vector<BenchRow>& rows, std::size_t grasps,
                      std::uint64_t seed, const std::vector<StageRow>& stage_rows,
                      const std::vector<std::string>& stage_names) {
  Json out = bench_json(rows, grasps, seed);
  out["families"] = Json::array();
  for (const StageRow& r : stage_rows) {
    Json decided = Json::object();
    for (std::size_t k = 0; k < r.decided.size() && k < stage_names.size(); ++k) decided[stage_names[k]] = r.decided[k];
    out["families"].push_back({{"kernel", r.kernel},
                               {"family", r.family},
                               {"grasps", r.grasps},
                               {"double_ns", r.double_ns},
                               {"filtered_ns", r.filtered_ns},
                               {"filtered_over_double", ratio(r.filtered_ns, r.double_ns)},
                               {"exact_grasps", r.exact_grasps},
                               {"exact_ns", r.exact_ns},
                               {"decided", decided}});
  }
  write_text(path, json_text(out));
}

}  // namespace fc::cli
