#include "cli/mpi_cases.hpp"

#include <exception>
#include <stdexcept>

#include "cli/mpi_world.hpp"

namespace fc::cli::mpi {

std::vector<std::size_t> my_cases(std::size_t count) {
  const World w = world();
  std::vector<std::size_t> mine;
  for (std::size_t i = static_cast<std::size_t>(w.rank); i < count; i += static_cast<std::size_t>(w.size))
    mine.push_back(i);
  return mine;
}

std::optional<std::vector<std::string>> gather_case_reports(const std::function<std::string()>& run) {
  std::string report, failure;
  try {
    report = run();
  } catch (const std::exception& e) {
    failure = e.what();
    if (failure.empty()) failure = "failed";
  }
  // Every rank reaches this collective, also the failing one, so no rank
  // waits forever in the gather below.
  if (!all(failure.empty())) {
    if (!failure.empty()) throw std::invalid_argument(failure);
    throw std::runtime_error("another rank failed");
  }
  std::vector<std::string> reports = gather(report);
  if (world().rank != 0) return std::nullopt;
  return reports;
}

}  // namespace fc::cli::mpi
