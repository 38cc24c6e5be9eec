#include "fuzz/fuzz_report.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "fuzz/campaign_dimension.hpp"
#include "support/json_text.hpp"
#include "support/output_dir.hpp"
#include "support/parallel.hpp"
#include "support/svg.hpp"
#include "support/csv.hpp"
#include "support/text_formats.hpp"

namespace fc {

namespace {

using Kind = PrecisionChoice::Kind;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

double rate(std::uint64_t part, std::uint64_t whole) {
  return whole ? static_cast<double>(part) / static_cast<double>(whole) : 0;
}

std::string percent(double r) {
  char buf[32];
  if (r == 0) return "0";
  std::snprintf(buf, sizeof buf, r < 0.001 ? "%.3f%%" : "%.2f%%", 100 * r);
  return buf;
}

const FuzzReportCost* find_cost(const FuzzReport& r, const std::string& kernel, std::size_t family) {
  for (const FuzzReportCost& c : r.costs)
    if (c.kernel == kernel && c.family == family) return &c;
  return nullptr;
}

const FuzzReportCell* find_cell(const FuzzReport& r, const std::string& kernel, Kind kind, std::size_t family) {
  for (const FuzzReportCell& c : r.cells)
    if (c.kernel == kernel && c.precision.kind == kind && c.family == family) return &c;
  return nullptr;
}

std::string build_name(const FuzzReportCell& c) { return c.kernel + " " + c.precision.name(); }

}  // namespace

FuzzReport run_fuzz_report(const FuzzReportConfig& config,
                           const std::function<void(const std::string&, std::size_t, std::size_t)>& progress) {
  FuzzReport r;
  r.config = config;
  FuzzReportConfig& c = r.config;
  const CampaignDimension& dim = campaign_dimension(c.dimension);
  const std::vector<KernelInfo>& catalog = dim.kernels();
  if (c.kernels.empty())
    for (const KernelInfo& k : catalog)
      if (k.name != c.reference) c.kernels.push_back(k.name);
  if (c.precisions.empty()) c.precisions = {Kind::Double, Kind::Interval, Kind::Filtered, Kind::Exact};
  if (c.families.empty()) c.families = dim.all_families();
  r.families = c.families;
  auto info_of = [&](const std::string& name) -> const KernelInfo& {
    for (const KernelInfo& k : catalog)
      if (k.name == name) return k;
    dim.check_build(name, PrecisionChoice{}, c.options);  // throws the registry's message
    throw std::invalid_argument("unknown kernel '" + name + "'");
  };
  for (const std::string& k : c.kernels) info_of(k);
  const PrecisionChoice exact{Kind::Exact};
  dim.check_build(c.reference, exact, c.options);

  std::size_t cells_total = 0;
  for (const std::string& k : c.kernels)
    for (Kind p : c.precisions) cells_total += runs_in(info_of(k), p) ? r.families.size() : 0;
  std::size_t cells_done = 0;
  const int threads = resolve_thread_count(c.threads);
  const auto began = Clock::now();

  // Family-major, so only one family's grasps and exact verdicts are held.
  std::vector<FuzzReportCell> by_family;
  for (std::size_t f = 0; f < r.families.size(); ++f) {
    const std::unique_ptr<FamilySample> sample =
        dim.sample(r.families[f], c.seed, c.n, c.options, c.reference, threads);
    std::vector<Verdict> truth(c.n);
    r.exact_force_closure.push_back(parallel_sum(c.n, threads, [&](std::size_t i) -> std::uint64_t {
      truth[i] = sample->reference(i);
      return truth[i] == Verdict::ForceClosure;
    }));
    r.reference_undecided.push_back(
        static_cast<std::uint64_t>(std::count(truth.begin(), truth.end(), Verdict::Undecided)));
    for (const std::string& kernel : c.kernels) {
      const KernelInfo& info = info_of(kernel);
      for (Kind p : c.precisions) {
        if (!runs_in(info, p)) continue;
        FuzzReportCell cell{kernel, PrecisionChoice{p}, f, {}, 0};
        std::vector<Verdict> got(c.n);
        std::vector<FilterStats> stats(c.n);
        const auto t0 = Clock::now();
        parallel_sum(c.n, threads, [&](std::size_t i) -> std::uint64_t {
          got[i] = sample->classify(kernel, cell.precision, i, &stats[i]);
          return 0;
        });
        cell.seconds = seconds_since(t0);
        FamilyTally& t = cell.tally;
        for (std::size_t i = 0; i < c.n; ++i) t.count(got[i], truth[i], stats[i]);
        t.cursor = c.n;
        by_family.push_back(std::move(cell));
        if (progress) progress(kernel + " " + PrecisionChoice{p}.name() + " " + r.families[f], ++cells_done,
                               cells_total);
      }
      if (c.time_filter && runs_in(info, Kind::Filtered))
        if (const std::optional<FilterCost> cost = sample->filter_cost(kernel)) r.costs.push_back({kernel, f, *cost});
    }
  }
  // Kernel-major order for the tables: stable over the family-major runs.
  for (const std::string& kernel : c.kernels)
    for (Kind p : c.precisions)
      for (const FuzzReportCell& cell : by_family)
        if (cell.kernel == kernel && cell.precision.kind == p) r.cells.push_back(cell);
  r.seconds = seconds_since(began);
  return r;
}

void write_fuzz_report_markdown(std::ostream& out, const FuzzReport& r) {
  const FuzzReportConfig& c = r.config;
  const bool spatial = c.dimension == Dimension::Spatial;
  const bool contacts = c.dimension == Dimension::Contacts;
  const std::string range = c.options.contacts_name();
  out << "# Fuzz report" << (spatial ? " (spatial)" : contacts ? " (N contacts, " + range + ")" : "")
      << ": every build against " << c.reference << " (exact)\n\n"
      << c.n << " grasps per family ("
      << (spatial ? "corpus_grasp3" : contacts ? "n_family_grasp, N in " + range + "," : "corpus_grasp")
      << " indices 0.." << c.n - 1 << ", seed " << c.seed << "; the grasps `fcstudy fuzz"
      << (spatial ? " --dim 3" : contacts ? " --dim n --contacts " + range : "") << "` and `fcstudy corpus "
      << (spatial ? "gen3d" : contacts ? "gen --n-family F --contacts " + range : "gen")
      << "` give). A cell is the number of\n"
         "grasps on which the build's verdict differs from the exact one, with its rate; `?` answers of\n"
         "the interval build are not disagreements and are counted apart.\n";
  if (spatial)
    out << "Grasps the reference itself leaves undecided (its `?`) are compared with nothing; the row\n"
           "*reference undecided* counts them.\n";
  out << '\n';
  auto header = [&](const char* first) {
    out << "| " << first << " |";
    for (const std::string& f : r.families) out << ' ' << f << " |";
    out << "\n|---|";
    for (std::size_t i = 0; i < r.families.size(); ++i) out << "---:|";
    out << '\n';
  };
  out << "## Disagreements with the exact verdict\n\n";
  header("build");
  out << "| *exact force closure* |";
  for (std::size_t f = 0; f < r.families.size(); ++f) out << ' ' << r.exact_force_closure[f] << " |";
  out << '\n';
  if (spatial) {
    out << "| *reference undecided* |";
    for (std::size_t f = 0; f < r.families.size(); ++f) out << ' ' << r.reference_undecided[f] << " |";
    out << '\n';
  }
  std::string last;
  for (const FuzzReportCell& cell : r.cells) {
    const std::string name = build_name(cell);
    if (name == last) continue;
    last = name;
    out << "| " << name << " |";
    for (std::size_t f = 0; f < r.families.size(); ++f) {
      const FuzzReportCell* x = find_cell(r, cell.kernel, cell.precision.kind, f);
      out << ' ' << x->tally.disagreements;
      if (x->tally.disagreements) out << " (" << percent(rate(x->tally.disagreements, x->tally.tested)) << ")";
      if (x->tally.undecided) out << ", " << x->tally.undecided << " ?";
      out << " |";
    }
    out << '\n';
  }

  out << "\n## Filtered builds: exact fallbacks, and cost beside double\n\n"
         "Fallback rate: the share of grasps the filter could not decide, which were decided again in\n"
         "exact arithmetic. Cost: ns per grasp of the filtered build over the double build, both on\n"
         "inputs converted beforehand, best of three passes, one thread.\n\n";
  header("kernel");
  for (const std::string& kernel : c.kernels) {
    if (!find_cell(r, kernel, Kind::Filtered, 0)) continue;
    out << "| " << kernel << " fallbacks |";
    for (std::size_t f = 0; f < r.families.size(); ++f) {
      const FilterStats& s = find_cell(r, kernel, Kind::Filtered, f)->tally.filter;
      out << ' ' << percent(rate(s.fallbacks, s.evaluations)) << " |";
    }
    out << '\n';
    if (!find_cost(r, kernel, 0)) continue;
    out << "| " << kernel << " filtered/double |";
    for (std::size_t f = 0; f < r.families.size(); ++f) {
      const FilterCost& k = find_cost(r, kernel, f)->cost;
      char buf[64];
      std::snprintf(buf, sizeof buf, " %.2fx (%.0f / %.0f ns) |", k.ratio(), k.filtered_ns, k.double_ns);
      out << buf;
    }
    out << '\n';
  }

  out << "\n## Reading\n\n";
  std::vector<std::string> clean, erring;
  last.clear();
  for (const FuzzReportCell& cell : r.cells) {
    const std::string name = build_name(cell);
    if (name == last) continue;
    last = name;
    std::uint64_t total = 0, tested = 0;
    std::string worst;
    double worst_rate = -1;
    for (std::size_t f = 0; f < r.families.size(); ++f) {
      const FamilyTally& t = find_cell(r, cell.kernel, cell.precision.kind, f)->tally;
      total += t.disagreements;
      tested += t.tested;
      if (rate(t.disagreements, t.tested) > worst_rate) {
        worst_rate = rate(t.disagreements, t.tested);
        worst = r.families[f];
      }
    }
    if (total == 0)
      clean.push_back(name);
    else
      erring.push_back(name + ": " + std::to_string(total) + " of " + std::to_string(tested) + ", most on " + worst +
                       " (" + percent(worst_rate) + ")");
  }
  out << "- Never disagreed with the exact verdict on any family: " << (clean.empty() ? "none" : "");
  for (std::size_t i = 0; i < clean.size(); ++i) out << (i ? ", " : "") << clean[i];
  out << ".\n- Disagreed:\n";
  for (const std::string& e : erring) out << "  - " << e << '\n';
  if (erring.empty()) out << "  - none\n";
  std::string own;  // kernels whose exact build errs: their method's error, not arithmetic's
  for (const std::string& kernel : c.kernels) {
    std::uint64_t wrong = 0;
    for (std::size_t f = 0; f < r.families.size(); ++f)
      if (const FuzzReportCell* x = find_cell(r, kernel, Kind::Exact, f)) wrong += x->tally.disagreements;
    if (wrong) own += (own.empty() ? "" : ", ") + kernel;
  }
  if (!own.empty())
    out << "- The exact builds of " << own
        << " disagree too: those are the methods' own errors, which no precision removes (their interval\n"
           "  and filtered builds follow their exact build, as they must).\n";
  char secs[64];
  std::snprintf(secs, sizeof secs, "\n%.1f s in all.\n", r.seconds);
  out << secs;
}

void write_fuzz_report_csv(std::ostream& out, const FuzzReport& r) {
  out << "kernel,precision,family,tested,disagreements,rate,false_force_closure,missed_force_closure,undecided,"
         "exact_force_closure,filter_evaluations,filter_fallbacks,fallback_rate,double_ns,filtered_ns,"
         "filtered_over_double\n";
  for (const FuzzReportCell& c : r.cells) {
    const FamilyTally& t = c.tally;
    out << csv_field(c.kernel) << ',' << csv_field(c.precision.name()) << ',' << csv_field(r.families[c.family])
        << ',' << t.tested << ',' << t.disagreements << ',' << rate(t.disagreements, t.tested) << ','
        << t.false_force_closure << ',' << t.missed_force_closure << ',' << t.undecided << ','
        << t.exact_force_closure << ',' << t.filter.evaluations << ',' << t.filter.fallbacks << ','
        << rate(t.filter.fallbacks, t.filter.evaluations) << ',';
    const FuzzReportCost* k = c.precision.kind == Kind::Filtered ? find_cost(r, c.kernel, c.family) : nullptr;
    if (k) out << k->cost.double_ns << ',' << k->cost.filtered_ns << ',' << k->cost.ratio();
    else out << ",,";
    out << '\n';
  }
}

void write_fuzz_report_json(std::ostream& out, const FuzzReport& r) {
  Json families = Json::array();
  for (std::size_t f = 0; f < r.families.size(); ++f)
    families.push_back({{"family", r.families[f]},
                        {"exact_force_closure", r.exact_force_closure[f]},
                        {"reference_undecided", r.reference_undecided[f]}});
  Json cells = Json::array();
  for (const FuzzReportCell& c : r.cells) {
    const FamilyTally& t = c.tally;
    Json cell = {{"kernel", c.kernel},
                 {"precision", c.precision.name()},
                 {"family", r.families[c.family]},
                 {"tested", t.tested},
                 {"disagreements", t.disagreements},
                 {"rate", rate(t.disagreements, t.tested)},
                 {"false_force_closure", t.false_force_closure},
                 {"missed_force_closure", t.missed_force_closure},
                 {"undecided", t.undecided},
                 {"filter_evaluations", t.filter.evaluations},
                 {"filter_fallbacks", t.filter.fallbacks},
                 {"seconds", c.seconds}};
    // The cost only where it was measured: filtered builds of the timed kernels.
    if (const FuzzReportCost* k = c.precision.kind == Kind::Filtered ? find_cost(r, c.kernel, c.family) : nullptr) {
      cell["double_ns"] = k->cost.double_ns;
      cell["filtered_ns"] = k->cost.filtered_ns;
      cell["filtered_over_double"] = k->cost.ratio();
    }
    cells.push_back(std::move(cell));
  }
  // As the campaigns' summary.json: "n" for N contacts, else 2 or 3.
  const Json dimension = r.config.dimension == Dimension::Contacts ? Json(dimension_name(r.config.dimension))
                                                                   : Json(dimension_number(r.config.dimension));
  Json report = {{"dimension", dimension},
                 {"reference", r.config.reference},
                 {"n", r.config.n},
                 {"seed", r.config.seed}};
  if (r.config.dimension == Dimension::Contacts)
    report["contacts"] = {r.config.options.min_contacts, r.config.options.max_contacts};
  report["seconds"] = r.seconds;
  report["families"] = std::move(families);
  report["cells"] = std::move(cells);
  out << json_text(report);
}

std::string fuzz_report_svg(const FuzzReport& r) {
  std::vector<const FuzzReportCell*> rows;  // the first cell of each build
  for (const FuzzReportCell& c : r.cells)
    if (c.family == 0) rows.push_back(&c);
  const double left = 150, top = 60, cell_w = 92, cell_h = 20;
  const double width = left + cell_w * static_cast<double>(r.families.size()) + 20;
  const double height = top + cell_h * static_cast<double>(rows.size()) + 60;
  Svg svg(width, height);
  SvgTextStyle title;
  title.size = 14;
  title.bold = true;
  svg.text(10, 20, "Disagreements with the exact verdict, per build and family", title);
  SvgTextStyle small;
  small.size = 10;
  svg.text(10, 36, "colour: rate on a log scale, white = none; " + std::to_string(r.config.n) + " grasps per cell",
           small);
  SvgTextStyle head = small;
  head.anchor = "middle";
  head.bold = true;
  for (std::size_t f = 0; f < r.families.size(); ++f)
    svg.text(left + cell_w * (static_cast<double>(f) + 0.5), top - 6, r.families[f], head);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double y = top + cell_h * static_cast<double>(i);
    SvgTextStyle label = small;
    label.anchor = "end";
    svg.text(left - 6, y + 14, build_name(*rows[i]), label);
    for (std::size_t f = 0; f < r.families.size(); ++f) {
      const FamilyTally& t = find_cell(r, rows[i]->kernel, rows[i]->precision.kind, f)->tally;
      const double x = left + cell_w * static_cast<double>(f);
      const double rr = rate(t.disagreements, t.tested);
      // 1e-4 and below pale, 1 full red: log10 of the rate from -4 to 0.
      const double s = rr == 0 ? 0 : std::clamp((std::log10(rr) + 4) / 4, 0.08, 1.0);
      char colour[16];
      std::snprintf(colour, sizeof colour, "#%02x%02x%02x", 255, static_cast<int>(255 * (1 - 0.8 * s)),
                    static_cast<int>(255 * (1 - s)));
      SvgStyle box;
      box.fill = colour;
      box.stroke = "#cccccc";
      svg.rect(x, y, cell_w, cell_h, box);
      SvgTextStyle value = small;
      value.anchor = "middle";
      svg.text(x + cell_w / 2, y + 14,
               t.disagreements ? std::to_string(t.disagreements) + " (" + percent(rr) + ")" : "0", value);
    }
  }
  return svg.str();
}

std::vector<std::string> write_fuzz_report(const FuzzReport& r, const std::string& dir) {
  OutputDir out(dir);
  std::ostringstream md, csv, json;
  write_fuzz_report_markdown(md, r);
  write_fuzz_report_csv(csv, r);
  write_fuzz_report_json(json, r);
  out.write("fuzz_report.md", md.str());
  out.write("fuzz_report.csv", csv.str());
  out.write("fuzz_report.json", json.str());
  out.write("fuzz_report.svg", fuzz_report_svg(r));
  return out.written();
}

}  // namespace fc
