#include "cli/bench_batch.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "kernels/batch/force_closure_batch.hpp"
#include "kernels/evaluate.hpp"
#include "kernels/ns/ns.hpp"
#include "kernels/registry.hpp"

namespace fc::cli {

namespace {

std::size_t count_force_closure(const std::vector<Verdict>& v, std::size_t n) {
  std::size_t c = 0;
  for (std::size_t i = 0; i < n; ++i) c += v[i] == Verdict::ForceClosure;
  return c;
}

// The one-grasp side: double and filtered on inputs prepared outside the
// clock, as the benchmark's other rows; the other policies through the
// Classifier, which converts each grasp as the one-grasp path does.
template <class Kernel>
std::size_t one_grasp(const Kernel& kernel, const PrecisionChoice& p, const std::vector<Grasp>& grasps,
                      const std::vector<ConeGrasp<double>>& as_double,
                      const std::vector<ConeGrasp<typename Evaluate<precision::Filtered>::template filter_number<
                          Kernel>>>& as_filter,
                      std::size_t n, std::vector<Verdict>& out, FilterStats& stats) {
  using Kind = PrecisionChoice::Kind;
  stats = FilterStats{};
  if (p.kind == Kind::Double) {
    for (std::size_t i = 0; i < n; ++i) out[i] = verdict(kernel(as_double[i]));
  } else if (p.kind == Kind::Filtered) {
    for (std::size_t i = 0; i < n; ++i)
      out[i] = Evaluate<precision::Filtered>::run_prepared(kernel, as_filter[i], grasps[i], &stats);
  } else {
    Classifier c(std::is_same<Kernel, NsKernel>::value ? "ns" : "ns-hom", p);
    for (std::size_t i = 0; i < n; ++i) out[i] = c.classify(grasps[i]);
  }
  return count_force_closure(out, n);
}

template <class Kernel>
std::vector<BenchRow> rows_of(const Kernel& kernel, const std::string& name, const std::string& family,
                              const std::vector<Grasp>& grasps, double slow_budget_s) {
  using Kind = PrecisionChoice::Kind;
  using FilterNT = typename Evaluate<precision::Filtered>::template filter_number<Kernel>;
  const std::size_t n = grasps.size();
  std::vector<ConeGrasp<double>> as_double(n);
  std::vector<ConeGrasp<FilterNT>> as_filter(n);
  GraspBatchStorage soa;
  soa.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    as_double[i] = to_cone_grasp<double>(grasps[i]);
    as_filter[i] = to_cone_grasp<FilterNT>(grasps[i]);
    if (!exactly_doubles(grasps[i])) throw std::logic_error("bench: a batch grasp is not doubles");
    soa.push_back(grasps[i]);
  }
  std::vector<BenchRow> rows;
  std::vector<Verdict> one(n), batch(n);
  for (PrecisionChoice p : {PrecisionChoice{Kind::Double}, PrecisionChoice{Kind::Interval},
                            PrecisionChoice{Kind::Filtered}, PrecisionChoice{Kind::Exact},
                            PrecisionChoice{Kind::Mpfr, 80}}) {
    FilterStats stats;
    ClassifyStats batch_stats;
    auto one_body = [&](std::size_t count) { return one_grasp(kernel, p, grasps, as_double, as_filter, count, one, stats); };
    auto batch_body = [&](std::size_t count) {
      GraspBatch view = soa.view();
      view.size = count;
      batch_stats = ClassifyStats{};
      force_closure(view, Span<Verdict>(batch.data(), count), name, p, &batch_stats);
      return count_force_closure(batch, count);
    };
    const bool fast = p.kind == Kind::Double || p.kind == Kind::Filtered || p.kind == Kind::Interval;
    BenchRow o = fast ? time_row(name, p.name(), n, 3, [&] { return one_body(n); })
                      : time_row_within(name, p.name(), n, slow_budget_s, one_body);
    BenchRow b = time_row(name, p.name(), o.grasps, o.grasps == n ? 3 : 1, [&] { return batch_body(o.grasps); });
    for (std::size_t i = 0; i < o.grasps; ++i)
      if (one[i] != batch[i])
        throw std::runtime_error("bench: " + name + " " + p.name() + " on " + family + ": batch verdict of grasp " +
                                 std::to_string(i) + " differs from the one-grasp verdict");
    o.fallbacks = stats.fallbacks;
    b.fallbacks = batch_stats.filter.fallbacks;
    o.mode = "one-grasp";
    b.mode = "batch";
    o.family = b.family = family;
    rows.push_back(o);
    rows.push_back(b);
    std::fprintf(stderr, "bench: %-6s %-9s on %-10s one-grasp %8.1f, batch %8.1f ns/test (%zu grasps)\n",
                 name.c_str(), p.name().c_str(), family.c_str(), o.ns_per_test, b.ns_per_test, o.grasps);
  }
  return rows;
}

}  // namespace

std::vector<Grasp> rounded_to_doubles(std::vector<Grasp> grasps) {
  std::vector<Grasp> out;
  for (Grasp& g : grasps) {
    bool lane = !g.many;
    for (Contact& c : g.contacts) {
      for (mpq_class* q : {&c.x, &c.y, &c.nx, &c.ny, &c.mu}) {
        const double d = nearest_double(*q);
        lane = lane && std::isfinite(d);  // beyond double's range: no lane (and mpq_class(inf) traps)
        *q = mpq_class(lane ? d : 0.0);
      }
      lane = lane && c.form == Contact::Form::Normal && (c.nx != 0 || c.ny != 0) && c.mu > 0;
    }
    if (lane && exactly_doubles(g)) out.push_back(std::move(g));
  }
  return out;
}

std::vector<BenchRow> batch_rows(const std::string& kernel, const std::string& family,
                                 const std::vector<Grasp>& doubles, double slow_budget_s) {
  if (kernel == "ns") return rows_of(NsKernel{}, kernel, family, doubles, slow_budget_s);
  if (kernel == "ns-hom") return rows_of(NsHomogeneousKernel{}, kernel, family, doubles, slow_budget_s);
  throw std::logic_error("bench: no batch rows for " + kernel);
}

void print_batch_table(const std::vector<BenchRow>& rows) {
  std::printf("%-11s %-7s %-9s %9s %14s %10s %9s %10s\n", "family", "kernel", "precision", "grasps",
              "one-grasp ns", "batch ns", "speedup", "fallbacks");
  for (std::size_t i = 0; i + 1 < rows.size(); i += 2) {
    const BenchRow& o = rows[i];
    const BenchRow& b = rows[i + 1];
    std::printf("%-11s %-7s %-9s %9zu %14.1f %10.1f %9.2f %10llu\n", o.family.c_str(), o.kernel.c_str(),
                o.precision.c_str(), o.grasps, o.ns_per_test, b.ns_per_test,
                b.ns_per_test > 0 ? o.ns_per_test / b.ns_per_test : 0.0, static_cast<unsigned long long>(b.fallbacks));
  }
}

}  // namespace fc::cli
