// `fcstudy fuzz report`: every kernel x precision x family against the exact
// reference, on the same grasps the campaigns test (corpus_grasp indices
// 0..n-1), with the filtered builds' fallback rates and their cost beside
// the double build on each family. Files: fuzz_report.md (tables and a
// generated reading of them), .csv and .json (one record per cell), .svg
// (the error rates as a heat map).
#pragma once

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "fuzz/campaign_state.hpp"
#include "fuzz/filter_cost.hpp"

namespace fc {

struct FuzzReportConfig {
  Dimension dimension = Dimension::Planar;        // planar or spatial kernels and families
  std::vector<std::string> kernels;               // empty: every kernel of the catalogue but the reference
  std::vector<PrecisionChoice::Kind> precisions;  // empty: double, interval, filtered, exact
  std::vector<std::string> families;              // canonical names; empty: every family
  std::uint64_t n = 1000;                         // grasps per family
  std::uint64_t seed = 1;
  int threads = 0;
  CampaignOptions options;
  std::string reference = "hull-exact";
  bool time_filter = true;  // measure the filtered builds' cost (single-threaded)
};

struct FuzzReportCell {
  std::string kernel;
  PrecisionChoice precision;
  std::size_t family = 0;  // index into FuzzReport::families
  FamilyTally tally;
  double seconds = 0;
};

struct FuzzReportCost {
  std::string kernel;
  std::size_t family = 0;
  FilterCost cost;
};

struct FuzzReport {
  FuzzReportConfig config;             // with the defaults filled in
  std::vector<std::string> families;
  std::vector<std::uint64_t> exact_force_closure;  // per family
  std::vector<std::uint64_t> reference_undecided;  // per family: the reference's own '?' (spatial)
  std::vector<FuzzReportCell> cells;   // kernel-major, then precision, then family
  std::vector<FuzzReportCost> costs;
  double seconds = 0;
};

// progress(stage, done, total) after each cell; stage names the cell.
FuzzReport run_fuzz_report(const FuzzReportConfig& config,
                           const std::function<void(const std::string&, std::size_t, std::size_t)>& progress = {});

void write_fuzz_report_markdown(std::ostream& out, const FuzzReport& r);
// Columns: kernel,precision,family,tested,disagreements,rate,false_force_closure,
// missed_force_closure,undecided,exact_force_closure,filter_evaluations,
// filter_fallbacks,fallback_rate,double_ns,filtered_ns,filtered_over_double
void write_fuzz_report_csv(std::ostream& out, const FuzzReport& r);
void write_fuzz_report_json(std::ostream& out, const FuzzReport& r);
std::string fuzz_report_svg(const FuzzReport& r);

// Writes fuzz_report.{md,csv,json,svg} into dir (created); returns the paths.
std::vector<std::string> write_fuzz_report(const FuzzReport& r, const std::string& dir);

}  // namespace fc
