// Writers of a Study3Result: our Tables V and VI in Markdown
// (study3d_tables.cpp), the paper's tables beside ours with a written
// comparison (comparison3d.cpp), CSV and JSON (study3d_files.cpp), and all
// of them with the figures (figures3d.hpp) under one directory. Pure
// functions of the result; the only I/O is to the streams and files given.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "reports/3d/study3d.hpp"

namespace fc {

// The time of a method for all triples relative to ns in double (Table V).
double ratio_to_ns_double(const Table5Row& row, const Method5& m);

void write_tables3d(std::ostream& out, const Study3Result& r);      // tables3d.md
void write_comparison3d(std::ostream& out, const Study3Result& r);  // comparison3d.md

// table5.csv: object,contacts,triples,method,precision,run_on,subsampled,
//   time_s,measured_s,ratio_to_ns_double,force_closure,errors,
//   errors_linearization_or_input,errors_arithmetic,false_force_closure,
//   missed_force_closure
void write_table5_csv(std::ostream& out, const Study3Result& r);
// table6.csv: object,contacts,pairs,kept_pairs,pair_rejection,
//   candidate_triples,tested_triples,force_closure,pruned_s_double,
//   pruned_s_filtered,triples,unpruned_s_double,unpruned_s_filtered,
//   pruned_force_closure_double,unpruned_force_closure_double,fallbacks
void write_table6_csv(std::ostream& out, const Study3Result& r);
// study3d.json: {"study": options, "table5": [...], "table6": [...]}
void write_study3d_json(std::ostream& out, const Study3Result& r);

// Writes tables3d.md, comparison3d.md, table5.csv, table6.csv, study3d.json
// and, if `figures`, figures/*.svg into `dir`; returns the paths written.
std::vector<std::string> write_study3d_outputs(const Study3Result& r, const std::string& dir, bool figures);

}  // namespace fc
