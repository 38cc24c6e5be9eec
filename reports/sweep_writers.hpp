// The writers of a precision sweep's result: Markdown with generated prose
// (reports/sweep_text.cpp), CSV and JSON (reports/sweep_writers.cpp), the SVG
// figure (reports/sweep_figure.cpp), and all four into a directory.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "reports/sweep_result.hpp"
#include "support/svg.hpp"

namespace fc {

// A summary table per family, the error rate table (rows = bits, columns =
// families), and generated text saying, from the data, what each curve does.
void write_sweep_markdown(std::ostream& out, const SweepResult& r);

// Columns: kernel,family,bits,grasps,exact_force_closure,errors,error_rate,
// false_force_closure,missed_force_closure,no_verdict,exact_inputs,
// errors_exact_inputs,kernel_us_per_grasp
void write_sweep_csv(std::ostream& out, const SweepResult& r);

// {"sweep": {...}, "families": [{..., "curve": {...}, "points": [...]}]}
void write_sweep_json(std::ostream& out, const SweepResult& r);

// Error rate (log scale, with a separate row for zero) against bits, one
// polyline per family, legend.
Svg sweep_figure(const SweepResult& r);

// Writes sweep.md, sweep.csv, sweep.json, sweep.svg into `dir` (created if
// needed); returns the paths. Throws std::runtime_error on an I/O error.
std::vector<std::string> write_sweep_outputs(const SweepResult& r, const std::string& dir);

}  // namespace fc
