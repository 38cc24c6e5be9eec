// fcstudy bench: ns per test of every kernel on the same seeded generic grasps
// (contacts on a circle of radius 100, mu = 1120/6351), all measured in one
// run and reported as ratios to NS in double. Fast kernels run on all grasps,
// best of three passes; slow ones (LPs, outside libraries, exact arithmetic)
// on a prefix of the same grasps, since their per-test cost does not depend
// on which generic grasps they see. Input conversion is not timed.
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "cli/bench_batch.hpp"
#include "cli/bench_contacts.hpp"
#include "cli/bench_table.hpp"
#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "corpus/circle_sampler.hpp"
#include "corpus/degenerate_corpus.hpp"
#include "kernels/batch/force_closure_batch.hpp"
#include "kernels/evaluate.hpp"
#include "kernels/hull_exact.hpp"
#include "kernels/ns/ns.hpp"
#include "kernels/registry.hpp"

namespace fc::cli {

namespace {

const char* const kDescription =
    "Times every kernel on N seeded generic grasps (contacts on a circle of radius\n"
    "100, mu = 1120/6351) and prints ns per test and the ratio to NS in double, all\n"
    "from this one run. Kernels in exact arithmetic or outside libraries run on the\n"
    "first M of the same grasps. Also reports every kernel's force-closure count on\n"
    "the timed grasps. Then ns-hom per family (these circle grasps, and K grasps of\n"
    "each family of `fcstudy corpus families`): one-grasp ns per test in double,\n"
    "filtered and exact, and the share of grasps each stage of the filtered policy\n"
    "decided (static, semi-static, bounded, exact on fixed-width integers, exact\n"
    "in GMP). Last, one grasp at a time against the batch API for every policy\n"
    "(double, interval, filtered, exact, mpfr:80), on the grasps rounded to\n"
    "doubles: ns-hom and ns on the circle grasps, ns-hom on each family's.";

const char* const kFooter =
    "Files: --csv and --json hold one row a kernel and precision: kernel, precision,\n"
    "grasps, ns_per_test, ratio_to_ns_double, force_closure, fallbacks (the JSON adds\n"
    "the run's grasps and seed, and \"families\": the per-family rows); the batch\n"
    "comparison's rows follow, with columns family and mode (one-grasp, batch).\n"
    "--stages-csv\n"
    "holds one row a family: kernel, family, grasps, double_ns, filtered_ns,\n"
    "filtered_over_double, exact_grasps, exact_ns, decided_<stage> for each stage.";

// Every grasp is held four times (exact and three prepared forms): a bound
// on --n that keeps a typo from asking for terabytes.
constexpr std::size_t kMaxGrasps = 100000000;

struct Options {
  std::size_t n = 1000000, slow_n = 20000, family_n = 100000;
  std::uint64_t seed = 1;
  std::string json_path, csv_path, stages_csv_path, svg_path;
  std::vector<std::size_t> contacts;  // the N-contact benchmark when given
};

std::vector<std::string> stage_names() {
  std::vector<std::string> names;
  for (int s = 0; s < kFilterStages; ++s) names.push_back(filter_stage_name(static_cast<FilterStage>(s)));
  return names;
}

// ns-hom on one family's grasps: double and filtered on all of them (best of
// three, inputs prepared), exact on as many as fit in about a second.
StageRow family_row(const std::string& family, const std::vector<Grasp>& grasps,
                    const std::vector<ConeGrasp<double>>& as_double,
                    const std::vector<ConeGrasp<SemiStaticDouble>>& as_semi_static) {
  const NsHomogeneousKernel kernel;
  const std::size_t n = grasps.size();
  StageRow row;
  row.kernel = "ns-hom";
  row.family = family;
  row.grasps = n;
  row.double_ns = time_row("ns-hom", "double", n, 3, [&] {
                    std::size_t c = 0;
                    for (std::size_t i = 0; i < n; ++i) c += kernel(as_double[i]);
                    return c;
                  }).ns_per_test;
  FilterStats stats;
  row.filtered_ns = time_row("ns-hom", "filtered", n, 3, [&] {
                      stats = FilterStats{};
                      std::size_t c = 0;
                      for (std::size_t i = 0; i < n; ++i)
                        c += Evaluate<precision::Filtered>::run_prepared(kernel, as_semi_static[i], grasps[i],
                                                                          &stats) == Verdict::ForceClosure;
                      return c;
                    }).ns_per_test;
  row.decided.assign(std::begin(stats.decided), std::end(stats.decided));
  const BenchRow exact = time_row_within("ns-hom", "exact", n, 1.0, [&](std::size_t count) {
    std::size_t c = 0;
    for (std::size_t i = 0; i < count; ++i) c += evaluate<precision::Exact>(kernel, grasps[i]) == Verdict::ForceClosure;
    return c;
  });
  row.exact_ns = exact.ns_per_test;
  row.exact_grasps = exact.grasps;
  std::fprintf(stderr, "bench: ns-hom on %-10s double %.1f, filtered %.1f, exact %.1f ns/test\n", family.c_str(),
               row.double_ns, row.filtered_ns, row.exact_ns);
  return row;
}

int run_bench(const Options& o) {
  if (!o.contacts.empty()) {
    BenchContactsOptions c;
    c.contacts = o.contacts;
    c.seed = o.seed;
    c.json_path = o.json_path;
    c.csv_path = o.csv_path;
    c.svg_path = o.svg_path;
    return run_bench_contacts(c);
  }
  const std::size_t n = o.n;
  const std::uint64_t seed = o.seed;
  const std::size_t slow_n = std::min(o.slow_n, n);

  std::fprintf(stderr, "bench: generating %zu grasps (seed %llu)...\n", n, static_cast<unsigned long long>(seed));
  std::vector<Grasp> grasps = circle_grasps(n, seed, mpq_class(100), mpq_class(1120, 6351));
  std::vector<ConeGrasp<double>> as_double(n);
  std::vector<ConeGrasp<BoundedDouble>> as_bounded(n);
  std::vector<ConeGrasp<SemiStaticDouble>> as_semi_static(n);
  for (std::size_t i = 0; i < n; ++i) {
    as_double[i] = to_cone_grasp<double>(grasps[i]);
    as_bounded[i] = to_cone_grasp<BoundedDouble>(grasps[i]);
    as_semi_static[i] = to_cone_grasp<SemiStaticDouble>(grasps[i]);
  }

  std::vector<BenchRow> rows;
  std::fputs("bench: timing...\n", stderr);
  // Every kernel that runs in double, through the same plain function
  // pointer (so the call costs the same for all), NS first: the baseline.
  // A kernel runs on as many of the grasps as fit in about a second (all of
  // them for the fast ones, best of three passes), measured first on 2,000.
  for (const KernelInfo& k : kernel_catalog()) {
    if (!k.double_fn) continue;
    const DoubleKernelFn fn = k.double_fn;
    rows.push_back(time_row_within(k.name, "double", n, 1.0, [&](std::size_t count) {
      std::size_t c = 0;
      for (std::size_t i = 0; i < count; ++i) c += fn(as_double[i]);
      return c;
    }));
    std::fprintf(stderr, "bench: %-10s %10.1f ns/test on %zu grasps\n", k.name.c_str(), rows.back().ns_per_test,
                 rows.back().grasps);
  }
  // Filtered: the whole policy, fallbacks included, on prepared inputs.
  auto filtered_row = [&](const char* name, const auto& kernel, const auto& prepared) {
    FilterStats stats;
    BenchRow r = time_row(name, "filtered", n, 3, [&] {
      stats = FilterStats{};
      std::size_t c = 0;
      for (std::size_t i = 0; i < n; ++i)
        c += Evaluate<precision::Filtered>::run_prepared(kernel, prepared[i], grasps[i], &stats) ==
             Verdict::ForceClosure;
      return c;
    });
    r.fallbacks = stats.fallbacks;
    return r;
  };
  rows.push_back(filtered_row("ns-hom", NsHomogeneousKernel{}, as_semi_static));
  rows.push_back(filtered_row("ns", NsKernel{}, as_bounded));
  // Exact: the whole policy (its input conversion included: for ns-hom that
  // is the scaling to integers), and the reference.
  rows.push_back(time_row("ns", "exact", slow_n, 1, [&] {
    std::size_t c = 0;
    for (std::size_t i = 0; i < slow_n; ++i)
      c += evaluate<precision::Exact>(NsKernel{}, grasps[i]) == Verdict::ForceClosure;
    return c;
  }));
  rows.push_back(time_row("ns-hom", "exact", slow_n, 1, [&] {
    std::size_t c = 0;
    for (std::size_t i = 0; i < slow_n; ++i)
      c += evaluate<precision::Exact>(NsHomogeneousKernel{}, grasps[i]) == Verdict::ForceClosure;
    return c;
  }));
  rows.push_back(time_row("hull-exact", "exact", slow_n, 1, [&] {
    std::size_t c = 0;
    for (std::size_t i = 0; i < slow_n; ++i) c += hull_exact_force_closure(grasps[i]);
    return c;
  }));

  // Table I of the paper, the average row: each method's time as a ratio to
  // NS (mu = 1120/6351, their nine objects, their 2012 machine).
  auto paper_ratio = [](const BenchRow& r) -> double {
    if (r.precision != "double") return 0;
    static const std::pair<const char*, double> table[] = {{"ns", 1.0},    {"bm", 1.52},  {"llc", 2.13}, {"gjk", 8.13},
                                                           {"liu", 28.07}, {"zc", 29.68}, {"zw", 45.81}};
    for (const auto& [name, ratio] : table)
      if (r.kernel == name) return ratio;
    return 0;
  };
  std::printf("NS benchmark: %zu generic grasps (circle r=100, mu=1120/6351, seed %llu), one run\n\n", n,
              static_cast<unsigned long long>(seed));
  print_bench_table(rows, paper_ratio);
  std::printf("\n'paper': the method's time over NS's in the paper's Table I (average row).\n");

  // ns-hom per family: the circle grasps above, then each corpus family.
  std::vector<StageRow> stage_rows;
  std::vector<std::pair<std::string, std::vector<Grasp>>> family_doubles;  // for the batch rows
  if (o.family_n > 0) {
    const std::size_t circle = std::min(n, o.family_n);
    stage_rows.push_back(family_row("circle", std::vector<Grasp>(grasps.begin(), grasps.begin() + circle),
                                    std::vector<ConeGrasp<double>>(as_double.begin(), as_double.begin() + circle),
                                    std::vector<ConeGrasp<SemiStaticDouble>>(as_semi_static.begin(),
                                                                             as_semi_static.begin() + circle)));
    for (const FamilyInfo& f : corpus_families()) {
      std::vector<Grasp> fg(o.family_n);
      std::vector<ConeGrasp<double>> fd(o.family_n);
      std::vector<ConeGrasp<SemiStaticDouble>> fs(o.family_n);
      for (std::size_t i = 0; i < o.family_n; ++i) {
        fg[i] = corpus_grasp(FamilySpec{f.family, 0}, seed, i);
        fd[i] = to_cone_grasp<double>(fg[i]);
        fs[i] = to_cone_grasp<SemiStaticDouble>(fg[i]);
      }
      stage_rows.push_back(family_row(f.name, fg, fd, fs));
      family_doubles.emplace_back(f.name, rounded_to_doubles(std::move(fg)));
    }
    std::printf("\nns-hom per family (%zu grasps each, seed %llu; exact on the first 'exact' of them):\n"
                "ns per test in each policy, and the share of grasps each filter stage decided\n\n",
                o.family_n, static_cast<unsigned long long>(seed));
    print_stage_table(stage_rows, stage_names());
  }

  // One grasp at a time against the batch, every policy, on the grasps
  // rounded to doubles (what a float64 caller hands the batch): the circle
  // grasps for ns-hom and ns, then each family's for ns-hom.
  std::vector<BenchRow> batch;
  {
    const std::vector<Grasp> circle = rounded_to_doubles(std::move(grasps));
    for (const char* kernel : {"ns-hom", "ns"})
      for (BenchRow& r : batch_rows(kernel, "circle", circle, 1.0)) batch.push_back(std::move(r));
  }
  for (const auto& [name, fg] : family_doubles)
    for (BenchRow& r : batch_rows("ns-hom", name, fg, 0.25)) batch.push_back(std::move(r));
  std::printf("\nOne grasp at a time against the batch (lanes: %s), the grasps rounded to doubles;\n"
              "ns per test, and the batch's fallbacks (lanes it handed to the one-grasp path's exact stages)\n\n",
              batch_lanes_target());
  print_batch_table(batch);
  rows.insert(rows.end(), batch.begin(), batch.end());

  if (!o.csv_path.empty()) write_bench_csv(o.csv_path, rows);
  if (!o.stages_csv_path.empty()) write_stage_csv(o.stages_csv_path, stage_rows, stage_names());
  if (!o.json_path.empty()) write_bench_json(o.json_path, rows, n, seed, stage_rows, stage_names());
  return kExitOk;
}

}  // namespace

void add_bench_command(CommandLine& cli) {
  CLI::App* app = cli.add_command(
      cli.root(), "bench", "time every kernel on seeded generic grasps (ns per test, ratios)", kDescription, kFooter);
  auto o = std::make_shared<Options>();
  add_integer(*app, "--n", o->n, 1, kMaxGrasps,
              "generic grasps every fast kernel is timed on (default " + std::to_string(o->n) + ")");
  add_integer(*app, "--slow-n", o->slow_n, 1, kMaxGrasps,
              "the first M of them, for the slow kernels (default " + std::to_string(o->slow_n) + "; at most N)", "M");
  add_integer(*app, "--family-n", o->family_n, 0, kMaxGrasps,
              "grasps of each corpus family in the per-family ns-hom table (default " +
                  std::to_string(o->family_n) + "; 0: no such table)",
              "K");
  add_seed(*app, o->seed, "seed of the grasps");
  add_path(*app, "--json", o->json_path, "FILE", "also write the rows as JSON to FILE (default: no JSON file)");
  add_path(*app, "--csv", o->csv_path, "FILE", "also write the rows as CSV to FILE (default: no CSV file)");
  add_path(*app, "--stages-csv", o->stages_csv_path, "FILE",
           "also write the per-family rows as CSV to FILE (default: no such file)");
  add_integer_list(*app, "--contacts", o->contacts, 1, 100000,
                   "instead: the N-contact benchmark (ns-n, hull-exact, qhull, lp) for\n"
                   "each N listed, e.g. 3,4,8,16,32,64,128,256,512,1024,2048,4096");
  add_path(*app, "--svg", o->svg_path, "FILE", "with --contacts: a log-log plot of time against N to FILE");
  cli.on_run(app, [o] { return run_bench(*o); });
}

}  // namespace fc::cli
