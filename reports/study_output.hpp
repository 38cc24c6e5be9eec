// Writers of a StudyResult: the machine-readable CSV and JSON (one record
// per object x mu x kernel), and all of the study's files under one output
// directory: our tables (reports/study_tables.hpp), the paper comparison
// (reports/paper_comparison.hpp), the data files and the figures
// (reports/figures.hpp). Pure functions of the result; the only I/O is to
// the streams and files they are given. Including this header gives all the
// study's writers and measures.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "reports/paper_comparison.hpp"
#include "reports/study.hpp"
#include "reports/study_measures.hpp"
#include "reports/study_tables.hpp"

namespace fc {

// Columns: object,mu,n,seed,triples,exact_force_closure,cache_hit,kernel,
// time_s,pct_of_ns,force_closure,errors,errors_input_rounding,
// errors_arithmetic,false_force_closure,missed_force_closure
void write_csv(std::ostream& out, const StudyResult& r);

// {"study": {...}, "cases": [per object x mu], "records": [per object x mu x kernel]}
void write_json(std::ostream& out, const StudyResult& r);

struct OutputFiles {
  std::vector<std::string> written;
};

// Writes tables.md, comparison.md, results.csv, results.json into `dir`
// (created if needed) and, if `figures`, the SVG figures into dir/figures.
// Throws std::runtime_error if a file cannot be written.
OutputFiles write_study_outputs(const StudyResult& r, const std::string& dir, bool figures);

}  // namespace fc
