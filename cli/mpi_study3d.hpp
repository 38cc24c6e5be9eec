// The 3D study of `fcstudy reproduce3d` over the ranks of an MPI job: its
// units (Table V and Table VI of each object, in the study's order) are
// dealt round-robin to the ranks (cli/mpi_cases.hpp), each rank runs its own
// with its own threads, and rank 0 gathers the rows into the Study3Result
// one process would have made: the same tables and files, the counts
// exactly; the times are each rank's measurements.
#pragma once

#include <optional>

#include "reports/3d/study3d.hpp"

namespace fc::cli {

// The whole result on rank 0, nullopt on the others. Throws as run_study3d
// on the rank whose options are refused, std::runtime_error on every other
// rank then.
std::optional<Study3Result> run_study3d_on_ranks(const Study3Options& options, const Study3Callbacks& callbacks);

}  // namespace fc::cli
