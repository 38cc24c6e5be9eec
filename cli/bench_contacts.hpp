// `fcstudy bench --contacts 3,4,8,...`: the N-contact benchmark. For each N,
// seeded grasps of N contacts on a circle of radius 100 with mu = 1120/6351;
// ns per test of ns-n in double and filtered, hull-exact, qhull and lp, each
// as a ratio to ns-n double at the same N, all from one run; a table, CSV and
// JSON rows (each naming its `contacts`) and a log-log SVG of time against N
// with an N log N reference line.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace fc::cli {

struct BenchContactsOptions {
  std::vector<std::size_t> contacts;
  std::uint64_t seed = 1;
  double budget_s = 0.3;  // per kernel and N, about
  std::string json_path, csv_path, svg_path;
};

int run_bench_contacts(const BenchContactsOptions& o);

}  // namespace fc::cli
