// The study of `fcstudy reproduce` over the ranks of an MPI job: rank r of P
// runs the cases r, r + P, r + 2P, ... (objects x mus, in the study's order)
// with its own threads, and rank 0 gathers them into the StudyResult one
// process would have made, so its tables and files are the same (the counts
// exactly; the times are each rank's measurements). Each rank keeps its
// cases' exact verdicts in the shared cache directory.
#pragma once

#include <optional>

#include "reports/study.hpp"

namespace fc::cli {

// The whole result on rank 0, nullopt on the others. Throws as run_study on
// the rank whose options are refused, std::runtime_error on every rank when
// some rank failed.
std::optional<StudyResult> run_study_on_ranks(const StudyOptions& options, const StudyCallbacks& callbacks);

}  // namespace fc::cli
