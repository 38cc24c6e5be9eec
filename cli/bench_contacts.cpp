#include "cli/bench_contacts.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <stdexcept>

#include "cli/bench_table.hpp"
#include "cli/commands.hpp"
#include "corpus/circle_sampler.hpp"
#include "kernels/n/evaluate_n.hpp"
#include "kernels/n/ns_n.hpp"
#include "kernels/n/references_n.hpp"
#include "support/svg.hpp"

namespace fc::cli {
namespace {

std::vector<NGrasp> circle_n_grasps(std::size_t count, std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed * 1000003u + n);
  const mpq_class r(100), mu(1120, 6351);
  std::vector<NGrasp> out(count);
  for (NGrasp& g : out) {
    for (std::size_t i = 0; i < n; ++i) {
      mpq_class x, y;
      circle_point(rng, r, x, y);
      g.contacts.push_back(Contact::with_normal(x, y, -x, -y, mu));  // inward: towards the centre
    }
  }
  return out;
}

// One polyline a kernel (ns per test against N, both log), the N log N line
// through ns-n double's first point, dashed.
void write_plot(const std::string& path, const std::vector<BenchRow>& rows) {
  std::map<std::string, std::vector<std::pair<double, double>>> series;
  double lo_n = 1e300, hi_n = 0, lo_t = 1e300, hi_t = 0;
  for (const BenchRow& r : rows) {
    series[r.kernel + " " + r.precision].push_back({double(r.contacts), r.ns_per_test});
    lo_n = std::min(lo_n, double(r.contacts));
    hi_n = std::max(hi_n, double(r.contacts));
    lo_t = std::min(lo_t, r.ns_per_test);
    hi_t = std::max(hi_t, r.ns_per_test);
  }
  if (rows.empty() || !(hi_n > lo_n)) return;
  Svg svg(760, 480);
  const Axis x{lo_n, hi_n, 80, 560, true};
  const Axis y{std::pow(10, std::floor(std::log10(lo_t))), std::pow(10, std::ceil(std::log10(hi_t))), 430, 30, true};
  draw_y_axis(svg, y, 80, 560, "ns per test");
  draw_x_axis(svg, x, 430, "contacts N");
  const char* colours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b"};
  int k = 0;
  double legend_y = 40;
  for (const auto& [name, pts] : series) {
    std::vector<SvgPoint> px;
    for (const auto& [n, t] : pts) px.push_back({x(n), y(t)});
    SvgStyle s;
    s.stroke = colours[k++ % 6];
    s.stroke_width = 2;
    svg.polyline(px, s);
    svg.line(575, legend_y, 600, legend_y, s);
    svg.text(605, legend_y + 4, name);
    legend_y += 18;
  }
  // N log N through ns-n double's smallest-N point.
  const auto& base = series["ns-n double"];
  if (!base.empty()) {
    const double n0 = base.front().first, t0 = base.front().second;
    std::vector<SvgPoint> ref;
    for (double n = lo_n; n <= hi_n * 1.0001; n *= 1.25)
      ref.push_back({x(n), y(t0 * (n * std::log2(n)) / (n0 * std::log2(n0)))});
    SvgStyle s;
    s.stroke = "gray";
    s.dash = "5 4";
    svg.begin_clipped_group(80, 30, 480, 400);
    svg.polyline(ref, s);
    svg.end_group();
    svg.line(575, legend_y, 600, legend_y, s);
    svg.text(605, legend_y + 4, "N log N (through ns-n double)");
  }
  svg.text(320, 20, "force-closure test time against the number of contacts", SvgTextStyle{14, "middle"});
  if (!svg.save(path)) throw std::runtime_error("cannot write " + path);
}

}  // namespace

int run_bench_contacts(const BenchContactsOptions& o) {
  std::vector<BenchRow> rows;
  for (const std::size_t n : o.contacts) {
    // Enough grasps for the fast kernels to take a measurable time.
    const std::size_t count = std::max<std::size_t>(8, 400000 / (n * 8));
    std::fprintf(stderr, "bench: N = %zu, %zu grasps...\n", n, count);
    const std::vector<NGrasp> grasps = circle_n_grasps(count, n, o.seed);
    std::vector<NConeGrasp<double>> as_double(count);
    std::vector<NConeGrasp<SemiStaticDouble>> as_semi_static(count);
    for (std::size_t i = 0; i < count; ++i) {
      as_double[i] = to_n_cone_grasp<double>(grasps[i]);
      as_semi_static[i] = to_n_cone_grasp<SemiStaticDouble>(grasps[i]);
    }
    const NsNKernel ns_n;
    auto add = [&](BenchRow r) {
      r.contacts = n;
      std::fprintf(stderr, "bench: N = %-5zu %-10s %-8s %12.1f ns/test on %zu grasps\n", n, r.kernel.c_str(),
                   r.precision.c_str(), r.ns_per_test, r.grasps);
      rows.push_back(r);
    };
    add(time_row_within("ns-n", "double", count, o.budget_s, [&](std::size_t c) {
      std::size_t fc = 0;
      for (std::size_t i = 0; i < c; ++i) fc += ns_n(as_double[i]);
      return fc;
    }));
    FilterStats stats;
    BenchRow filtered = time_row_within("ns-n", "filtered", count, o.budget_s, [&](std::size_t c) {
      stats = FilterStats{};
      std::size_t fc = 0;
      for (std::size_t i = 0; i < c; ++i)
        fc += EvaluateN<precision::Filtered>::run_prepared(ns_n, as_semi_static[i], grasps[i], &stats) ==
              Verdict::ForceClosure;
      return fc;
    });
    filtered.fallbacks = stats.fallbacks;
    add(filtered);
    add(time_row_within("ns-n", "exact", count, o.budget_s, [&](std::size_t c) {
      std::size_t fc = 0;
      for (std::size_t i = 0; i < c; ++i) fc += evaluate_n<precision::Exact>(ns_n, grasps[i]) == Verdict::ForceClosure;
      return fc;
    }));
    add(time_row_within("hull-exact", "exact", count, o.budget_s, [&](std::size_t c) {
      std::size_t fc = 0;
      for (std::size_t i = 0; i < c; ++i) fc += hull_exact_n_force_closure(grasps[i]);
      return fc;
    }));
    add(time_row_within("qhull", "double", count, o.budget_s, [&](std::size_t c) {
      std::size_t fc = 0;
      for (std::size_t i = 0; i < c; ++i) fc += qhull_n_force_closure(as_double[i]).force_closure;
      return fc;
    }));
    add(time_row_within("lp", "double", count, o.budget_s, [&](std::size_t c) {
      std::size_t fc = 0;
      for (std::size_t i = 0; i < c; ++i) fc += lp_n_force_closure(as_double[i]).force_closure;
      return fc;
    }));
  }
  std::printf("N-contact benchmark: contacts on a circle of radius 100, mu = 1120/6351, seed %llu, one run;\n"
              "each ratio is to ns-n double at the same N\n\n",
              static_cast<unsigned long long>(o.seed));
  std::printf("%-9s %-11s %-9s %9s %12s %12s %10s\n", "contacts", "kernel", "precision", "grasps", "ns/test",
              "x ns-n dbl", "fallbacks");
  for (const BenchRow& r : rows) {
    double base = r.ns_per_test;
    for (const BenchRow& b : rows)
      if (b.contacts == r.contacts) {
        base = b.ns_per_test;
        break;
      }
    std::printf("%-9zu %-11s %-9s %9zu %12.1f %12.2f %10llu\n", r.contacts, r.kernel.c_str(), r.precision.c_str(),
                r.grasps, r.ns_per_test, r.ns_per_test / base, static_cast<unsigned long long>(r.fallbacks));
  }
  if (!o.csv_path.empty()) write_bench_csv(o.csv_path, rows);
  if (!o.json_path.empty()) write_bench_json(o.json_path, rows, 0, o.seed);
  if (!o.svg_path.empty()) write_plot(o.svg_path, rows);
  return kExitOk;
}

}  // namespace fc::cli
