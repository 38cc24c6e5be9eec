#include "reports/study_tables.hpp"

#include <cmath>
#include <ostream>
#include <string>
#include <vector>

#include "reports/study_markdown.hpp"
#include "reports/study_measures.hpp"
#include "support/text_formats.hpp"
#include "support/triples.hpp"

namespace fc {

namespace {

double half_angle_degrees(const mpq_class& mu) { return std::atan(mu.get_d()) * 180 / 3.14159265358979323846; }

}  // namespace

void write_markdown_tables(std::ostream& out, const StudyResult& r) {
  const bool ns = has_ns(r);
  int table = 0;
  const char* const roman[] = {"I", "II", "III", "IV", "V", "VI", "VII", "VIII", "IX", "X", "XI", "XII"};
  auto next_table = [&]() { return std::string(table < 12 ? roman[table++] : "?"); };
  out << "# fcstudy reproduce: results\n\n";
  out << "Contacts per object: " << r.n << " (C(" << r.n << ", 3) = " << thousands(triple_count(r.n))
      << " triples), seed " << r.seed << ", " << r.threads << " thread" << (r.threads == 1 ? "" : "s") << " ("
      << "OpenMP" << "). Kernels in double; errors are disagreements with the exact "
      << "reference (hull-exact on the exact grasp).\n\n";
  for (const mpq_class& mu : r.mus()) {
    const auto cs = cases_of(r, mu);
    out << "## mu = " << mu.get_str() << " (friction cone half-angle " << fixed_text(half_angle_degrees(mu), 3)
        << " degrees)\n\n";

    // Running time.
    out << "Table " << next_table() << ". Running time over all " << thousands(cs.front()->triples)
        << " triples of each object, mu = " << mu.get_str() << ". "
        << (ns ? "NS in seconds, the others as % of NS." : "Seconds (NS did not run).") << "\n\n";
    std::vector<std::string> h = {"Object", ns ? "NS (s)" : "time (s)"};
    for (const std::string& k : r.kernel_names)
      if (!ns || ascii_lower(k) != "ns") h.push_back(ns ? kernel_label(k) + " (%)" : kernel_label(k));
    markdown_header(out, h);
    std::vector<double> sums(r.kernel_names.size() + 1, 0);
    for (const CaseResult* c : cs) {
      std::vector<std::string> cells = {c->object};
      const KernelCaseResult* nsr = c->kernel("ns");
      if (ns) {
        cells.push_back(seconds_text(nsr->time_s));
        sums[0] += nsr->time_s;
      } else {
        cells.push_back("");
      }
      std::size_t col = 1;
      for (const KernelCaseResult& k : c->kernels) {
        if (ns && ascii_lower(k.kernel) == "ns") continue;
        const double v = ns ? pct_of_ns(*c, k) : k.time_s;
        cells.push_back(ns ? pct_text(v) : seconds_text(v));
        sums[col++] += v;
      }
      markdown_row(out, cells);
    }
    std::vector<std::string> avg = {"Avg.", ns ? seconds_text(sums[0] / cs.size()) : ""};
    for (std::size_t col = 1; col < h.size() - 1; ++col)
      avg.push_back(ns ? pct_text(sums[col] / cs.size()) : seconds_text(sums[col] / cs.size()));
    markdown_row(out, avg);
    out << '\n';

    // Errors.
    out << "Table " << next_table() << ". Number of errors, mu = " << mu.get_str()
        << ". \"Exact FC\" is the number of force-closure triples by the exact reference; '-' is no error.\n\n";
    h = {"Object", "Exact FC"};
    for (const std::string& k : r.kernel_names) h.push_back(kernel_label(k));
    markdown_header(out, h);
    std::uint64_t fc_total = 0;
    std::vector<std::uint64_t> err_total(r.kernel_names.size(), 0);
    for (const CaseResult* c : cs) {
      std::vector<std::string> cells = {c->object, thousands(c->exact_force_closure)};
      fc_total += c->exact_force_closure;
      for (std::size_t k = 0; k < c->kernels.size(); ++k) {
        cells.push_back(dash(c->kernels[k].errors));
        err_total[k] += c->kernels[k].errors;
      }
      markdown_row(out, cells);
    }
    std::vector<std::string> total = {"Total", thousands(fc_total)};
    for (std::uint64_t e : err_total) total.push_back(dash(e));
    markdown_row(out, total);
    out << '\n';

    // The split.
    std::vector<std::size_t> erring;
    for (std::size_t k = 0; k < err_total.size(); ++k)
      if (err_total[k] > 0) erring.push_back(k);
    out << "Errors split, mu = " << mu.get_str()
        << ": input rounding / arithmetic. Input rounding: the exact verdict of the grasp with every input number "
           "rounded to double already differs from the truth; arithmetic: it does not, the kernel's own rounding "
           "is to blame.\n\n";
    if (erring.empty()) {
      out << "No kernel errs at this mu.\n\n";
      continue;
    }
    h = {"Object"};
    for (std::size_t k : erring) h.push_back(kernel_label(r.kernel_names[k]) + " (in / ar)");
    markdown_header(out, h);
    std::vector<std::uint64_t> in_total(r.kernel_names.size(), 0), ar_total(r.kernel_names.size(), 0);
    for (const CaseResult* c : cs) {
      std::vector<std::string> cells = {c->object};
      for (std::size_t k : erring) {
        const KernelCaseResult& kr = c->kernels[k];
        in_total[k] += kr.errors_input_rounding;
        ar_total[k] += kr.errors_arithmetic;
        cells.push_back(kr.errors == 0 ? "-"
                                       : thousands(kr.errors_input_rounding) + " / " + thousands(kr.errors_arithmetic));
      }
      markdown_row(out, cells);
    }
    total = {"Total"};
    for (std::size_t k : erring) total.push_back(thousands(in_total[k]) + " / " + thousands(ar_total[k]));
    markdown_row(out, total);
    std::vector<std::string> clean;
    for (std::size_t k = 0; k < err_total.size(); ++k)
      if (err_total[k] == 0) clean.push_back(kernel_label(r.kernel_names[k]));
    if (!clean.empty()) out << "\nNo errors: " << join(clean, ", ") << ".\n";
    out << '\n';
  }
}

}  // namespace fc
