// The batch half of `fcstudy bench`: one-grasp against batch ns per test
// (kernels/batch/force_closure_batch.hpp) for a kernel under every policy, on
// grasps that are doubles (the benchmark's grasps rounded to nearest, the
// input a float64 caller hands the batch). Both sides see the same grasps
// and must reach the same verdicts; a difference is an error, not a figure.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "cli/bench_table.hpp"
#include "corpus/grasp.hpp"

namespace fc::cli {

// Each number of each grasp rounded to the nearest double; grasps that are
// then no batch lane (a cone-form contact, a normal or mu rounded to zero)
// are left out.
std::vector<Grasp> rounded_to_doubles(std::vector<Grasp> grasps);

// For each policy (double, interval, filtered, exact, mpfr:80): a one-grasp
// row then a batch row (BenchRow::mode), `family` set on both. The fast
// policies run on all grasps (best of three); exact and mpfr on as many as
// fit in about `slow_budget_s` seconds, the batch on the same ones. Throws
// std::runtime_error if the two disagree on any grasp.
std::vector<BenchRow> batch_rows(const std::string& kernel, const std::string& family,
                                 const std::vector<Grasp>& doubles, double slow_budget_s);

// The rows as a table: family, kernel, policy, one-grasp and batch ns per
// test, and their ratio.
void print_batch_table(const std::vector<BenchRow>& rows);

}  // namespace fc::cli
