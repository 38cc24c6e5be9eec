// The rows `fcstudy bench` and `fcstudy bench3d` measure and print: one a
// kernel and precision, timed as the best of several passes over the same
// prepared grasps (support/timing.hpp), each as a ratio to the first row, in
// a table for people and in CSV and JSON files for scripts.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace fc::cli {

struct BenchRow {
  std::string kernel, precision;
  std::size_t grasps = 0;
  double ns_per_test = 0;
  std::size_t force_closure = 0;
  std::uint64_t fallbacks = 0;
  // The N-contact benchmark's grasp size (0: the three-contact benchmark).
  // Ratios are to the first row of the same size; the CSV and JSON carry a
  // `contacts` column when some row has one.
  std::size_t contacts = 0;
  // The batch rows (cli/bench_batch.hpp): "one-grasp" or "batch", and the
  // grasps' family; the CSV and JSON carry `family` and `mode` columns when
  // some row has a mode (an empty one is a one-grasp row).
  std::string mode, family;
};

// Best of `passes` runs of body(), which tests `n` grasps and returns how
// many it calls force closure.
BenchRow time_row(const std::string& kernel, const std::string& precision, std::size_t n, int passes,
                  const std::function<std::size_t()>& body);

// The same, on as many of `available` grasps as fit in about `budget_s`
// seconds (probed on up to 2,000 first; all of them, best of three, when they
// fit): body(count) tests the first `count`. prepare(count), if given, runs
// before each timing, outside the clock (inputs a kernel is given ready).
BenchRow time_row_within(const std::string& kernel, const std::string& precision, std::size_t available,
                         double budget_s, const std::function<std::size_t(std::size_t count)>& body,
                         const std::function<void(std::size_t count)>& prepare = {});

// The table on stdout: every row's ns per test and its ratio to rows[0] (NS
// in double, the baseline of both benchmarks);
// `paper(row)`, if given and positive, is the paper's ratio for that row.
void print_bench_table(const std::vector<BenchRow>& rows, const std::function<double(const BenchRow&)>& paper = {});

// Columns kernel, precision, grasps, ns_per_test, ratio_to_ns_double (to
// rows[0], NS in double), force_closure, fallbacks; the JSON adds the run's
// grasps and seed. Throws std::runtime_error naming a file it cannot write.
void write_bench_csv(const std::string& path, const std::vector<BenchRow>& rows);
void write_bench_json(const std::string& path, const std::vector<BenchRow>& rows, std::size_t grasps,
                      std::uint64_t seed);

// One family's line of the filter-stage table: one-grasp ns per test of a
// kernel in each policy on the family's grasps (exact on the first
// exact_grasps of them), and how many grasps each stage of the filtered
// policy decided (kernels/evaluate.hpp, FilterStage order).
struct StageRow {
  std::string kernel, family;
  std::size_t grasps = 0, exact_grasps = 0;
  double double_ns = 0, filtered_ns = 0, exact_ns = 0;
  std::vector<std::uint64_t> decided;  // one count a stage
};
// The table (shares in percent), the stage names heading its columns.
void print_stage_table(const std::vector<StageRow>& rows, const std::vector<std::string>& stage_names);
// Columns kernel, family, grasps, double_ns, filtered_ns, filtered_over_double,
// exact_grasps, exact_ns, then one count a stage (named by the stage).
void write_stage_csv(const std::string& path, const std::vector<StageRow>& rows,
                     const std::vector<std::string>& stage_names);
// write_bench_json, plus "families": the stage rows as objects.
void write_bench_json(const std::string& path, const std::vector<BenchRow>& rows, std::size_t grasps,
                      std::uint64_t seed, const std::vector<StageRow>& stage_rows,
                      const std::vector<std::string>& stage_names);

}  // namespace fc::cli
