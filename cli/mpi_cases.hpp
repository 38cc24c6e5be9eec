// The pattern every case-parallel MPI command shares (reproduce,
// reproduce3d): rank r of P takes the cases r, r + P, r + 2P, ... of a list
// every rank computes alike, runs them, and rank 0 gathers each rank's report
// (the rank's results as text, e.g. JSON) to rebuild the one-process result.
// Only the report's content differs between the commands.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace fc::cli::mpi {

// This rank's share of `count` cases, ascending.
std::vector<std::size_t> my_cases(std::size_t count);

// Runs `run` on every rank (it runs this rank's cases and returns their
// report) and gathers the reports on rank 0, in rank order; the other ranks
// get nullopt. If `run` throws on some rank, every rank throws after the
// others are done: std::invalid_argument with that rank's message on the
// failing rank (a refused option is bad input there), std::runtime_error
// "another rank failed" on the others.
std::optional<std::vector<std::string>> gather_case_reports(const std::function<std::string()>& run);

}  // namespace fc::cli::mpi
