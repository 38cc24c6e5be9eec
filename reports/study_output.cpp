#include "reports/study_output.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "corpus/test_objects.hpp"
#include "reports/figures.hpp"
#include "reports/paper_tables.hpp"
#include "support/text_formats.hpp"

namespace fc {

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string lower(const std::string& s) {
  std::string out = s;
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string label(const std::string& kernel) { return kernel_label(kernel); }

std::string dash(std::uint64_t v) { return v == 0 ? "-" : thousands(v); }

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string pct_text(double v) { return std::isfinite(v) ? fixed(v, v < 10 ? 1 : 0) : "n/a"; }

std::string seconds_text(double v) {
  if (!std::isfinite(v)) return "n/a";
  if (v >= 0.1 || v <= 0) return fixed(v, 3);
  // Three significant digits in fixed notation: 0.0123, 0.0000509.
  return fixed(v, std::min(12, 2 - static_cast<int>(std::floor(std::log10(v)))));
}

std::string us_per_test(double seconds, std::uint64_t tests) {
  return tests ? fixed(seconds / tests * 1e6, 3) : "n/a";
}

double half_angle_degrees(const mpq_class& mu) { return std::atan(mu.get_d()) * 180 / 3.14159265358979323846; }

bool has_ns(const StudyResult& r) {
  for (const std::string& k : r.kernel_names)
    if (lower(k) == "ns") return true;
  return false;
}

std::vector<const CaseResult*> cases_of(const StudyResult& r, const mpq_class& mu) {
  std::vector<const CaseResult*> out;
  for (const CaseResult& c : r.cases)
    if (c.mu == mu) out.push_back(&c);
  return out;
}

void row(std::ostream& out, const std::vector<std::string>& cells) {
  out << '|';
  for (const std::string& c : cells) out << ' ' << c << " |";
  out << '\n';
}

void header(std::ostream& out, const std::vector<std::string>& cells) {
  row(out, cells);
  out << '|';
  for (std::size_t i = 0; i < cells.size(); ++i) out << (i == 0 ? ":---|" : "---:|");
  out << '\n';
}

// The case of our run for the paper's object letter, if any.
const CaseResult* case_for_letter(const std::vector<const CaseResult*>& cs, char letter) {
  for (const CaseResult* c : cs)
    if (!c->object.empty() && c->object[0] == letter) return c;
  return nullptr;
}

std::uint64_t total_errors(const StudyResult& r, const mpq_class& mu, const std::string& kernel,
                           std::uint64_t* input = nullptr, std::uint64_t* arithmetic = nullptr) {
  std::uint64_t e = 0, in = 0, ar = 0;
  for (const CaseResult* c : cases_of(r, mu))
    if (const KernelCaseResult* k = c->kernel(kernel)) {
      e += k->errors;
      in += k->errors_input_rounding;
      ar += k->errors_arithmetic;
    }
  if (input) *input = in;
  if (arithmetic) *arithmetic = ar;
  return e;
}

std::string join(const std::vector<std::string>& parts, const std::string& sep) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) out += (i ? sep : "") + parts[i];
  return out;
}

}  // namespace

std::string kernel_label(const std::string& kernel) {
  static const std::map<std::string, std::string> paper = {{"ns", "NS"},   {"bm", "BM"}, {"llc", "LLC"},
                                                           {"gjk", "GJK"}, {"liu", "Liu"}, {"zc", "ZC"},
                                                           {"zw", "ZW"}};
  const auto it = paper.find(lower(kernel));
  return it == paper.end() ? kernel : it->second;
}

double pct_of_ns(const CaseResult& c, const KernelCaseResult& k) {
  const KernelCaseResult* ns = c.kernel("ns");
  if (!ns || !(ns->time_s > 0)) return kNaN;
  return 100.0 * k.time_s / ns->time_s;
}

double mean_pct_of_ns(const StudyResult& r, const mpq_class& mu, const std::string& kernel) {
  double sum = 0;
  int count = 0;
  for (const CaseResult* c : cases_of(r, mu)) {
    const KernelCaseResult* k = c->kernel(kernel);
    if (!k) continue;
    const double p = pct_of_ns(*c, *k);
    if (!std::isfinite(p)) return kNaN;
    sum += p;
    ++count;
  }
  return count ? sum / count : kNaN;
}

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
    out << "## mu = " << mu.get_str() << " (friction cone half-angle " << fixed(half_angle_degrees(mu), 3)
        << " degrees)\n\n";

    // Running time.
    out << "Table " << next_table() << ". Running time over all " << thousands(cs.front()->triples)
        << " triples of each object, mu = " << mu.get_str() << ". "
        << (ns ? "NS in seconds, the others as % of NS." : "Seconds (NS did not run).") << "\n\n";
    std::vector<std::string> h = {"Object", ns ? "NS (s)" : "time (s)"};
    for (const std::string& k : r.kernel_names)
      if (!ns || lower(k) != "ns") h.push_back(ns ? label(k) + " (%)" : label(k));
    header(out, h);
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
        if (ns && lower(k.kernel) == "ns") continue;
        const double v = ns ? pct_of_ns(*c, k) : k.time_s;
        cells.push_back(ns ? pct_text(v) : seconds_text(v));
        sums[col++] += v;
      }
      row(out, cells);
    }
    std::vector<std::string> avg = {"Avg.", ns ? seconds_text(sums[0] / cs.size()) : ""};
    for (std::size_t col = 1; col < h.size() - 1; ++col)
      avg.push_back(ns ? pct_text(sums[col] / cs.size()) : seconds_text(sums[col] / cs.size()));
    row(out, avg);
    out << '\n';

    // Errors.
    out << "Table " << next_table() << ". Number of errors, mu = " << mu.get_str()
        << ". \"Exact FC\" is the number of force-closure triples by the exact reference; '-' is no error.\n\n";
    h = {"Object", "Exact FC"};
    for (const std::string& k : r.kernel_names) h.push_back(label(k));
    header(out, h);
    std::uint64_t fc_total = 0;
    std::vector<std::uint64_t> err_total(r.kernel_names.size(), 0);
    for (const CaseResult* c : cs) {
      std::vector<std::string> cells = {c->object, thousands(c->exact_force_closure)};
      fc_total += c->exact_force_closure;
      for (std::size_t k = 0; k < c->kernels.size(); ++k) {
        cells.push_back(dash(c->kernels[k].errors));
        err_total[k] += c->kernels[k].errors;
      }
      row(out, cells);
    }
    std::vector<std::string> total = {"Total", thousands(fc_total)};
    for (std::uint64_t e : err_total) total.push_back(dash(e));
    row(out, total);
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
    for (std::size_t k : erring) h.push_back(label(r.kernel_names[k]) + " (in / ar)");
    header(out, h);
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
      row(out, cells);
    }
    total = {"Total"};
    for (std::size_t k : erring) total.push_back(thousands(in_total[k]) + " / " + thousands(ar_total[k]));
    row(out, total);
    std::vector<std::string> clean;
    for (std::size_t k = 0; k < err_total.size(); ++k)
      if (err_total[k] == 0) clean.push_back(label(r.kernel_names[k]));
    if (!clean.empty()) out << "\nNo errors: " << join(clean, ", ") << ".\n";
    out << '\n';
  }
}

void write_csv(std::ostream& out, const StudyResult& r) {
  out << "object,mu,n,seed,triples,exact_force_closure,cache_hit,kernel,time_s,pct_of_ns,force_closure,errors,"
         "errors_input_rounding,errors_arithmetic,false_force_closure,missed_force_closure\n";
  for (const CaseResult& c : r.cases)
    for (const KernelCaseResult& k : c.kernels) {
      const double p = pct_of_ns(c, k);
      out << csv_field(c.object) << ',' << c.mu_text() << ',' << c.n << ',' << c.seed << ',' << c.triples << ','
          << c.exact_force_closure << ',' << (c.cache_hit ? 1 : 0) << ',' << csv_field(k.kernel) << ','
          << json_number(k.time_s) << ',' << (std::isfinite(p) ? json_number(p) : "") << ',' << k.force_closure
          << ',' << k.errors << ',' << k.errors_input_rounding << ',' << k.errors_arithmetic << ','
          << k.false_force_closure << ',' << k.missed_force_closure << '\n';
    }
}

void write_json(std::ostream& out, const StudyResult& r) {
  out << "{\n  \"study\": {\"n\": " << r.n << ", \"seed\": " << r.seed << ", \"threads\": " << r.threads
      << ", \"parallel\": " << json_string("openmp")
      << ", \"wall_s\": " << json_number(r.wall_s) << ",\n    \"kernels\": [";
  for (std::size_t i = 0; i < r.kernel_names.size(); ++i) out << (i ? ", " : "") << json_string(r.kernel_names[i]);
  out << "],\n    \"mus\": [";
  const auto mus = r.mus();
  for (std::size_t i = 0; i < mus.size(); ++i) out << (i ? ", " : "") << json_string(mus[i].get_str());
  out << "],\n    \"objects\": [";
  const auto objects = r.objects();
  for (std::size_t i = 0; i < objects.size(); ++i) out << (i ? ", " : "") << json_string(objects[i]);
  const StudyCounters& k = r.counters;
  out << "],\n    \"counters\": {\"exact_evaluations\": " << k.exact_evaluations
      << ", \"rounded_evaluations\": " << k.rounded_evaluations << ", \"cache_hits\": " << k.cache_hits
      << ", \"cache_misses\": " << k.cache_misses << ", \"cache_rebuilds\": " << k.cache_rebuilds
      << ", \"cache_writes\": " << k.cache_writes << "}},\n  \"cases\": [\n";
  for (std::size_t i = 0; i < r.cases.size(); ++i) {
    const CaseResult& c = r.cases[i];
    out << "    {\"object\": " << json_string(c.object) << ", \"mu\": " << json_string(c.mu_text())
        << ", \"n\": " << c.n << ", \"seed\": " << c.seed << ", \"triples\": " << c.triples
        << ", \"exact_force_closure\": " << c.exact_force_closure << ", \"cache_hit\": "
        << (c.cache_hit ? "true" : "false") << ", \"exact_time_s\": " << json_number(c.exact_time_s) << "}"
        << (i + 1 < r.cases.size() ? "," : "") << '\n';
  }
  out << "  ],\n  \"records\": [\n";
  bool first = true;
  for (const CaseResult& c : r.cases)
    for (const KernelCaseResult& kr : c.kernels) {
      if (!first) out << ",\n";
      first = false;
      out << "    {\"object\": " << json_string(c.object) << ", \"mu\": " << json_string(c.mu_text())
          << ", \"kernel\": " << json_string(kr.kernel) << ", \"triples\": " << c.triples
          << ", \"exact_force_closure\": " << c.exact_force_closure << ", \"time_s\": " << json_number(kr.time_s)
          << ", \"pct_of_ns\": " << json_number(pct_of_ns(c, kr)) << ", \"force_closure\": " << kr.force_closure
          << ", \"errors\": " << kr.errors << ", \"errors_input_rounding\": " << kr.errors_input_rounding
          << ", \"errors_arithmetic\": " << kr.errors_arithmetic
          << ", \"false_force_closure\": " << kr.false_force_closure
          << ", \"missed_force_closure\": " << kr.missed_force_closure << ", \"wrong_examples\": [";
      for (std::size_t w = 0; w < kr.wrong_examples.size(); ++w) {
        const auto t = triple_at(static_cast<std::size_t>(c.n), kr.wrong_examples[w]);
        out << (w ? ", " : "") << '[' << t[0] << ", " << t[1] << ", " << t[2] << ']';
      }
      out << "]}";
    }
  out << "\n  ]\n}\n";
}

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
        if (lower(k) == cols[c]) present.push_back(c);
    const bool ns = has_ns(r);

    out << "## Table " << p->time_table << " (mu = " << p->mu << "): running time, paper / ours\n\n";
    out << "NS as microseconds per test (the paper's seconds over its 1,313,400 triples; ours over "
        << thousands(cs.front()->triples) << ", wall time with " << r.threads << " thread"
        << (r.threads == 1 ? "" : "s") << "), the others as % of NS.\n\n";
    std::vector<std::string> h = {"Object", "NS (us/test)"};
    for (int c : present)
      if (c > 0) h.push_back(label(cols[c]) + " (%)");
    header(out, h);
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
      row(out, cells);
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
    row(out, avg);
    out << '\n';

    out << "## Table " << p->error_table << " (mu = " << p->mu << "): errors, paper / ours\n\n";
    h = {"Object", "Exact FC"};
    for (int c : present) h.push_back(label(cols[c]));
    header(out, h);
    for (const PaperErrorRow& pr : p->errors) {
      const CaseResult* c = case_for_letter(cs, pr.object);
      std::vector<std::string> cells = {std::string("(") + pr.object + ")" + (c ? " " + c->object : ""),
                                        thousands(pr.exact_force_closure) + " / " +
                                            (c ? thousands(c->exact_force_closure) : "n/a")};
      for (int col : present) {
        const KernelCaseResult* k = c ? c->kernel(cols[col]) : nullptr;
        cells.push_back(dash(static_cast<std::uint64_t>(pr.errors[col])) + " / " + (k ? dash(k->errors) : "n/a"));
      }
      row(out, cells);
    }
    std::uint64_t fc = 0;
    for (const CaseResult* c : cs) fc += c->exact_force_closure;
    std::vector<std::string> total = {"Total", thousands(p->error_total.exact_force_closure) + " / " + thousands(fc)};
    for (int col : present)
      total.push_back(dash(static_cast<std::uint64_t>(p->error_total.errors[col])) + " / " +
                      dash(total_errors(r, mu, cols[col])));
    row(out, total);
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
    out << "- Force-closure share (exact): ours " << fixed(triples ? 100.0 * fc / triples : kNaN, 1) << "% of "
        << thousands(triples) << " triples";
    if (p) {
      const double paper_triples = 1313400.0 * p->errors.size();
      out << "; paper " << fixed(100.0 * p->error_total.exact_force_closure / paper_triples, 1) << "%";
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
      for (const auto& [m, k] : ours) parts.push_back(label(k) + " " + pct_text(m) + "%");
      out << "- Ranking by mean time as % of NS, ours: " << join(parts, " < ") << ".\n";
      if (p) {
        std::vector<std::pair<double, std::string>> paper = {{100.0, "ns"}};
        for (int c = 1; c < 7; ++c) paper.emplace_back(p->time_average.pct[c - 1], cols[c]);
        std::stable_sort(paper.begin(), paper.end());
        parts.clear();
        for (const auto& [m, k] : paper) parts.push_back(label(k) + " " + pct_text(m) + "%");
        out << "- Ranking, paper (Avg. row): " << join(parts, " < ") << ".\n";
        // The paper's kernels that ran, in both orders.
        std::vector<std::string> ours_common, paper_common;
        for (const auto& [m, k] : ours)
          if (std::find(cols.begin(), cols.end(), lower(k)) != cols.end()) ours_common.push_back(lower(k));
        for (const auto& [m, k] : paper)
          if (std::find(ours_common.begin(), ours_common.end(), k) != ours_common.end()) paper_common.push_back(k);
        if (ours_common.size() < 2) {
          out << "- Too few of the paper's kernels ran to compare their order.\n";
        } else if (ours_common == paper_common) {
          std::vector<std::string> names;
          for (const std::string& k : ours_common) names.push_back(label(k));
          out << "- Same order as the paper for the " << ours_common.size() << " of its kernels that ran ("
              << join(names, ", ") << ").\n";
        } else {
          std::vector<std::string> swaps;
          for (std::size_t a = 0; a < paper_common.size(); ++a)
            for (std::size_t b = a + 1; b < paper_common.size(); ++b) {
              const auto pa = std::find(ours_common.begin(), ours_common.end(), paper_common[a]);
              const auto pb = std::find(ours_common.begin(), ours_common.end(), paper_common[b]);
              if (pb < pa) swaps.push_back(label(paper_common[b]) + " before " + label(paper_common[a]));
            }
          out << "- Order differs from the paper's: " << join(swaps, "; ") << " (the paper has them the other way).\n";
        }
        double ns_s = 0;
        std::uint64_t ns_triples = 0;
        for (const CaseResult* c : cs)
          if (const KernelCaseResult* k = c->kernel("ns")) ns_s += k->time_s, ns_triples += c->triples;
        if (ns_triples > 0)
          out << "- NS per test: paper " << fixed(p->time_average.ns_seconds / 1313400.0 * 1e6, 3)
              << " us (one thread); ours " << fixed(ns_s / ns_triples * 1e6, 3) << " us of wall time with "
              << r.threads << " thread" << (r.threads == 1 ? "" : "s") << " ("
              << fixed(ns_s / ns_triples * 1e6 * r.threads, 3) << " us x threads).\n";
      }
    }

    // Which kernels err.
    std::vector<std::string> ours_err, ours_clean;
    for (const std::string& k : r.kernel_names) {
      std::uint64_t in = 0, ar = 0;
      const std::uint64_t e = total_errors(r, mu, k, &in, &ar);
      if (e > 0)
        ours_err.push_back(label(k) + " " + thousands(e) + " (input rounding " + thousands(in) + ", arithmetic " +
                           thousands(ar) + ")");
      else
        ours_clean.push_back(label(k));
    }
    out << "- Kernels that err, ours: " << (ours_err.empty() ? "none" : join(ours_err, "; ")) << ".";
    if (!ours_clean.empty()) out << " No errors: " << join(ours_clean, ", ") << ".";
    out << '\n';
    if (p) {
      std::vector<std::string> paper_err, both, only_paper, only_ours;
      for (int c = 0; c < 7; ++c) {
        const bool ran = std::find_if(r.kernel_names.begin(), r.kernel_names.end(), [&](const std::string& k) {
                           return lower(k) == cols[c];
                         }) != r.kernel_names.end();
        const bool pe = p->error_total.errors[c] > 0;
        if (pe) paper_err.push_back(label(cols[c]) + " " + thousands(static_cast<std::uint64_t>(p->error_total.errors[c])));
        if (!ran) continue;
        const bool oe = total_errors(r, mu, cols[c]) > 0;
        if (pe && oe) both.push_back(label(cols[c]));
        if (pe && !oe) only_paper.push_back(label(cols[c]));
        if (!pe && oe) only_ours.push_back(label(cols[c]));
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

OutputFiles write_study_outputs(const StudyResult& r, const std::string& dir, bool figures) {
  OutputFiles files;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create " + dir + ": " + ec.message());
  auto write = [&](const std::string& name, auto&& writer) {
    const std::string path = (std::filesystem::path(dir) / name).string();
    std::ofstream out(path, std::ios::binary);
    writer(out);
    out.close();
    if (!out) throw std::runtime_error("cannot write " + path);
    files.written.push_back(path);
  };
  write("tables.md", [&](std::ostream& o) { write_markdown_tables(o, r); });
  write("comparison.md", [&](std::ostream& o) { write_paper_comparison(o, r); });
  write("results.csv", [&](std::ostream& o) { write_csv(o, r); });
  write("results.json", [&](std::ostream& o) { write_json(o, r); });
  if (figures) {
    const std::vector<std::string> svgs = write_figures(r, (std::filesystem::path(dir) / "figures").string());
    files.written.insert(files.written.end(), svgs.begin(), svgs.end());
  }
  return files;
}

}  // namespace fc
