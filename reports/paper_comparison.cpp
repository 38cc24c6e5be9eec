#include "reports/paper_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "reports/paper_tables.hpp"
#include "reports/study_markdown.hpp"
#include "reports/study_measures.hpp"
#include "support/text_formats.hpp"
#include "support/triples.hpp"

namespace fc {

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

// The case of our run for the paper's object letter, if any.
const CaseResult* case_for_letter(const std::vector<const CaseResult*>& cs, char letter) {
  for (const CaseResult* c : cs)
    if (!c->object.empty() && c->object[0] == letter) return c;
  return nullptr;
}

}  // namespace

void write_paper_comparison(std::ostream& out, const StudyResult& r) {
  out << "# The paper's Tables I-IV beside ours\n\n"
      << "Each cell is *paper / ours*. The paper's rows are its objects (a)-(i) of its Fig. 6 with 200 contacts "
         "each; ours are our reconstructions with the same letters (corpus/test_objects.hpp) and "
      << r.n << " contacts each, so the counts are comparable in pattern (which kernels err, and where), not in "
         "value. Paper times: one thread of an Intel Core i7 3.4 GHz; ours: wall time with "
      << r.threads << " thread" << (r.threads == 1 ? "" : "s") << ".\n\n";
  const auto& cols = paper_columns();
  for (const mpq_class& mu : r.mus()) {
    const PaperTables* p = paper_tables_for(mu.get_str());
    if (!p) continue;
    const auto cs = cases_of(r, mu);
    std::vector<int> present;  // indices into cols that ran
    for (int c = 0; c < 7; ++c)
      for (const std::string& k : r.kernel_names)
        if (ascii_lower(k) == cols[c]) present.push_back(c);
    const bool ns = has_ns(r);

    out << "## Table " << p->time_table << " (mu = " << p->mu << "): running time, paper / ours\n\n";
    out << "NS as microseconds per test (the paper's seconds over its 1,313,400 triples; ours over "
        << thousands(cs.front()->triples) << ", wall time with " << r.threads << " thread"
        << (r.threads == 1 ? "" : "s") << "), the others as % of NS.\n\n";
    std::vector<std::string> h = {"Object", "NS (us/test)"};
    for (int c : present)
      if (c > 0) h.push_back(kernel_label(cols[c]) + " (%)");
    markdown_header(out, h);
    for (const PaperTimeRow& pr : p->time) {
      const CaseResult* c = case_for_letter(cs, pr.object);
      std::vector<std::string> cells = {std::string("(") + pr.object + ")" + (c ? " " + c->object : "")};
      const KernelCaseResult* nsr = c ? c->kernel("ns") : nullptr;
      cells.push_back(us_per_test(pr.ns_seconds, 1313400) + " / " + (nsr ? us_per_test(nsr->time_s, c->triples) : "n/a"));
      for (int col : present) {
        if (col == 0) continue;
        const KernelCaseResult* k = c ? c->kernel(cols[col]) : nullptr;
        cells.push_back(pct_text(pr.pct[col - 1]) + " / " + (k && ns ? pct_text(pct_of_ns(*c, *k)) : "n/a"));
      }
      markdown_row(out, cells);
    }
    std::vector<std::string> avg = {"Avg.", us_per_test(p->time_average.ns_seconds, 1313400) + " / "};
    {
      double s = 0;
      std::uint64_t m = 0;
      for (const CaseResult* c : cs)
        if (const KernelCaseResult* k = c->kernel("ns")) s += k->time_s, m += c->triples;
      avg[1] += us_per_test(s, m);
    }
    for (int col : present)
      if (col > 0) avg.push_back(pct_text(p->time_average.pct[col - 1]) + " / " + pct_text(mean_pct_of_ns(r, mu, cols[col])));
    markdown_row(out, avg);
    out << '\n';

    out << "## Table " << p->error_table << " (mu = " << p->mu << "): errors, paper / ours\n\n";
    h = {"Object", "Exact FC"};
    for (int c : present) h.push_back(kernel_label(cols[c]));
    markdown_header(out, h);
    for (const PaperErrorRow& pr : p->errors) {
      const CaseResult* c = case_for_letter(cs, pr.object);
      std::vector<std::string> cells = {std::string("(") + pr.object + ")" + (c ? " " + c->object : ""),
                                        thousands(pr.exact_force_closure) + " / " +
                                            (c ? thousands(c->exact_force_closure) : "n/a")};
      for (int col : present) {
        const KernelCaseResult* k = c ? c->kernel(cols[col]) : nullptr;
        cells.push_back(dash(static_cast<std::uint64_t>(pr.errors[col])) + " / " + (k ? dash(k->errors) : "n/a"));
      }
      markdown_row(out, cells);
    }
    std::uint64_t fc = 0;
    for (const CaseResult* c : cs) fc += c->exact_force_closure;
    std::vector<std::string> total = {"Total", thousands(p->error_total.exact_force_closure) + " / " + thousands(fc)};
    for (int col : present)
      total.push_back(dash(static_cast<std::uint64_t>(p->error_total.errors[col])) + " / " +
                      dash(total_errors(r, mu, cols[col])));
    markdown_row(out, total);
    out << '\n';
  }
  write_comparison_text(out, r);
}

void write_comparison_text(std::ostream& out, const StudyResult& r) {
  const auto& cols = paper_columns();
  out << "## Comparison with the paper\n\n";
  out << "- **The objects are ours, not the paper's.** The paper does not publish its shapes or samples; ours are "
         "exact rational reconstructions of its nine kinds of objects (Fig. 6), sampled with our own generator ("
      << r.n << " contacts per object, seed " << r.seed
      << "). Error counts are therefore comparable in pattern (which kernels err, on which kinds of object), not "
         "in value; force-closure shares are comparable in magnitude.\n";
  if (r.n != 200)
    out << "- This run uses " << r.n << " contacts per object (" << thousands(triple_count(r.n))
        << " triples), not the paper's 200 (1,313,400): every count is over fewer triples; rare errors may not "
           "show at all.\n";
  bool any = false;
  for (const mpq_class& mu : r.mus()) {
    const PaperTables* p = paper_tables_for(mu.get_str());
    const auto cs = cases_of(r, mu);
    out << "\n### mu = " << mu.get_str() << (p ? " (paper Tables " + p->time_table + " and " + p->error_table + ")" : " (not in the paper)")
        << "\n\n";
    any = true;

    // Force-closure share.
    std::uint64_t fc = 0, triples = 0;
    for (const CaseResult* c : cs) fc += c->exact_force_closure, triples += c->triples;
    out << "- Force-closure share (exact): ours " << fixed_text(triples ? 100.0 * fc / triples : kNaN, 1) << "% of "
        << thousands(triples) << " triples";
    if (p) {
      const double paper_triples = 1313400.0 * p->errors.size();
      out << "; paper " << fixed_text(100.0 * p->error_total.exact_force_closure / paper_triples, 1) << "%";
    }
    out << ".\n";

    // Ranking by mean time ratio.
    std::vector<std::pair<double, std::string>> ours;
    for (const std::string& k : r.kernel_names) {
      const double m = mean_pct_of_ns(r, mu, k);
      if (std::isfinite(m)) ours.emplace_back(m, k);
    }
    std::stable_sort(ours.begin(), ours.end());
    if (ours.empty()) {
      out << "- Ranking by time: NS did not run, no ratios.\n";
    } else {
      std::vector<std::string> parts;
      for (const auto& [m, k] : ours) parts.push_back(kernel_label(k) + " " + pct_text(m) + "%");
      out << "- Ranking by mean time as % of NS, ours: " << join(parts, " < ") << ".\n";
      if (p) {
        std::vector<std::pair<double, std::string>> paper = {{100.0, "ns"}};
        for (int c = 1; c < 7; ++c) paper.emplace_back(p->time_average.pct[c - 1], cols[c]);
        std::stable_sort(paper.begin(), paper.end());
        parts.clear();
        for (const auto& [m, k] : paper) parts.push_back(kernel_label(k) + " " + pct_text(m) + "%");
        out << "- Ranking, paper (Avg. row): " << join(parts, " < ") << ".\n";
        // The paper's kernels that ran, in both orders.
        std::vector<std::string> ours_common, paper_common;
        for (const auto& [m, k] : ours)
          if (std::find(cols.begin(), cols.end(), ascii_lower(k)) != cols.end()) ours_common.push_back(ascii_lower(k));
        for (const auto& [m, k] : paper)
          if (std::find(ours_common.begin(), ours_common.end(), k) != ours_common.end()) paper_common.push_back(k);
        if (ours_common.size() < 2) {
          out << "- Too few of the paper's kernels ran to compare their order.\n";
        } else if (ours_common == paper_common) {
          std::vector<std::string> names;
          for (const std::string& k : ours_common) names.push_back(kernel_label(k));
          out << "- Same order as the paper for the " << ours_common.size() << " of its kernels that ran ("
              << join(names, ", ") << ").\n";
        } else {
          std::vector<std::string> swaps;
          for (std::size_t a = 0; a < paper_common.size(); ++a)
            for (std::size_t b = a + 1; b < paper_common.size(); ++b) {
              const auto pa = std::find(ours_common.begin(), ours_common.end(), paper_common[a]);
              const auto pb = std::find(ours_common.begin(), ours_common.end(), paper_common[b]);
              if (pb < pa) swaps.push_back(kernel_label(paper_common[b]) + " before " + kernel_label(paper_common[a]));
            }
          out << "- Order differs from the paper's: " << join(swaps, "; ") << " (the paper has them the other way).\n";
        }
        double ns_s = 0;
        std::uint64_t ns_triples = 0;
        for (const CaseResult* c : cs)
          if (const KernelCaseResult* k = c->kernel("ns")) ns_s += k->time_s, ns_triples += c->triples;
        if (ns_triples > 0)
          out << "- NS per test: paper " << fixed_text(p->time_average.ns_seconds / 1313400.0 * 1e6, 3)
              << " us (one thread); ours " << fixed_text(ns_s / ns_triples * 1e6, 3) << " us of wall time with "
              << r.threads << " thread" << (r.threads == 1 ? "" : "s") << " ("
              << fixed_text(ns_s / ns_triples * 1e6 * r.threads, 3) << " us x threads).\n";
      }
    }

    // Which kernels err.
    std::vector<std::string> ours_err, ours_clean;
    for (const std::string& k : r.kernel_names) {
      std::uint64_t in = 0, ar = 0;
      const std::uint64_t e = total_errors(r, mu, k, &in, &ar);
      if (e > 0)
        ours_err.push_back(kernel_label(k) + " " + thousands(e) + " (input rounding " + thousands(in) + ", arithmetic " +
                           thousands(ar) + ")");
      else
        ours_clean.push_back(kernel_label(k));
    }
    out << "- Kernels that err, ours: " << (ours_err.empty() ? "none" : join(ours_err, "; ")) << ".";
    if (!ours_clean.empty()) out << " No errors: " << join(ours_clean, ", ") << ".";
    out << '\n';
    if (p) {
      std::vector<std::string> paper_err, both, only_paper, only_ours;
      for (int c = 0; c < 7; ++c) {
        const bool ran = std::find_if(r.kernel_names.begin(), r.kernel_names.end(), [&](const std::string& k) {
                           return ascii_lower(k) == cols[c];
                         }) != r.kernel_names.end();
        const bool pe = p->error_total.errors[c] > 0;
        if (pe) paper_err.push_back(kernel_label(cols[c]) + " " + thousands(static_cast<std::uint64_t>(p->error_total.errors[c])));
        if (!ran) continue;
        const bool oe = total_errors(r, mu, cols[c]) > 0;
        if (pe && oe) both.push_back(kernel_label(cols[c]));
        if (pe && !oe) only_paper.push_back(kernel_label(cols[c]));
        if (!pe && oe) only_ours.push_back(kernel_label(cols[c]));
      }
      out << "- Kernels that err, paper: " << (paper_err.empty() ? "none" : join(paper_err, "; ")) << ".\n";
      out << "- Of the paper's kernels that ran: err in both: " << (both.empty() ? "none" : join(both, ", "))
          << "; only in the paper: " << (only_paper.empty() ? "none" : join(only_paper, ", "))
          << "; only in ours: " << (only_ours.empty() ? "none" : join(only_ours, ", ")) << ".\n";
    }
  }
  if (!any) out << "No case ran.\n";
  out << '\n';
}

}  // namespace fc
