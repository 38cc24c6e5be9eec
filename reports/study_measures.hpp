// Numbers derived from a StudyResult that the tables, the paper comparison,
// the data files and the figures all show: time as % of NS, error totals,
// and the paper's name of a kernel.
#pragma once

#include <gmpxx.h>

#include <cstdint>
#include <string>
#include <vector>

#include "reports/study.hpp"

namespace fc {

// The paper's column label of a kernel (NS, BM, LLC, GJK, Liu, ZC, ZW), else
// its catalogue name.
std::string kernel_label(const std::string& kernel);

// 100 * time / time of NS for one case; NaN without NS.
double pct_of_ns(const CaseResult& c, const KernelCaseResult& k);

// Mean over the objects of a mu of a kernel's time as % of NS; NaN if NS or
// the kernel did not run.
double mean_pct_of_ns(const StudyResult& r, const mpq_class& mu, const std::string& kernel);

// Whether NS is among the kernels that ran (the time tables are relative to it).
bool has_ns(const StudyResult& r);

// The cases of one mu, in run order.
std::vector<const CaseResult*> cases_of(const StudyResult& r, const mpq_class& mu);

// A kernel's errors over the objects of a mu, and (if asked) their split
// into input rounding and arithmetic.
std::uint64_t total_errors(const StudyResult& r, const mpq_class& mu, const std::string& kernel,
                           std::uint64_t* input = nullptr, std::uint64_t* arithmetic = nullptr);

}  // namespace fc
