// fcstudy bench3d: ns per test of every 3D kernel on the same seeded generic
// spatial grasps (contacts at rational points of a sphere of radius 100,
// inward normals, circular cones with mu = 1120/6351, about tan 10 degrees,
// the paper's 3D half-angle), all measured in one run and reported as ratios
// to ns in double. The NS rows include the reduction (the contact plane and
// the cone slices), as the paper's Table V times them; the 6D peers are given
// their wrenches (16-sided pyramids) prepared, as the paper's peers were, so
// their rows time the tests alone. Slow kernels run on as many of the same
// grasps as fit in a few seconds (the peers on at most 100,000). The
// filtered rows come with the share of grasps each filter stage decided, and
// with the filtered policy timed once more without its static stage (the
// semi-static reduction first), so that the static stage's gain is a ratio
// of one run.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli/bench_table.hpp"
#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "cli/progress.hpp"
#include "corpus/3d/degenerate_corpus3.hpp"
#include "kernels/3d/evaluate3.hpp"
#include "kernels/3d/gjk6.hpp"
#include "kernels/3d/hull_exact3d.hpp"
#include "kernels/3d/lp6.hpp"
#include "kernels/3d/ns3.hpp"
#include "kernels/3d/qhull6.hpp"
#include "kernels/3d/wrenches6.hpp"
#include "kernels/3d/zc6.hpp"
#include "kernels/3d/zw6.hpp"

namespace fc::cli {

namespace {

const char* const kDescription =
    "Times every 3D kernel on N seeded generic spatial grasps (contacts on a sphere\n"
    "of radius 100, inward normals, mu = 1120/6351: the paper's 10-degree cones) and\n"
    "prints ns per test and the ratio to ns in double, all from this one run. ns\n"
    "includes the plane intersection; the 6D peers get their 16-sided pyramids'\n"
    "wrenches prepared. Slow kernels run on a prefix of the same grasps. The\n"
    "filtered rows also run without their static stage ('filtered-ss': the\n"
    "semi-static reduction first), and a table gives the share of grasps each\n"
    "filter stage decided.";

const char* const kFooter =
    "Files: --csv and --json hold one row a kernel and precision: kernel, precision,\n"
    "grasps, ns_per_test, ratio_to_ns_double, force_closure, fallbacks (the JSON adds\n"
    "the run's grasps and seed, and \"families\": the stage counts). --stages-csv holds\n"
    "one row a filtered kernel: kernel, family, grasps, double_ns, filtered_ns,\n"
    "filtered_over_double, exact_grasps, exact_ns, decided_<stage> for each stage.";

// Every grasp is held in its exact form and two prepared ones.
constexpr std::size_t kMaxGrasps = 20000000;
// A peer's 48 prepared wrenches take 2.3 kB a grasp: its timing is capped at
// this many grasps (230 MB), which at a few microseconds a test is still
// about a second of work.
constexpr std::size_t kMaxPeerGrasps = 100000;

struct Options {
  std::size_t n = 1000000;
  double slow_seconds = 3;
  std::uint64_t seed = 1;
  int facets = kDefaultPyramidFacets;
  std::string json_path, csv_path, stages_csv_path;
};

// The 3D grasp kind without its static stage: the filtered policy as it ran
// before that stage, timed next to it.
struct Grasps3WithoutStatic : Grasps3 {
  template <class Kernel>
  static constexpr bool static_stage_for = false;
};

std::vector<std::string> stage_names() {
  std::vector<std::string> names;
  for (int s = 0; s < kFilterStages; ++s) names.push_back(filter_stage_name(static_cast<FilterStage>(s)));
  return names;
}

int run_bench3d(const Options& o) {
  const std::size_t n = o.n;
  std::fprintf(stderr, "bench3d: generating %zu grasps (seed %llu)...\n", n, static_cast<unsigned long long>(o.seed));
  std::vector<Grasp3> grasps(n);
  std::vector<Grasp3View<double>> as_double(n);
  std::vector<Grasp3View<SemiStaticDouble>> as_filter(n);
  {
    Progress progress("bench3d: generating", n);
    for (std::size_t i = 0; i < n; ++i) {
      grasps[i] = sphere_grasp3(o.seed, i);
      as_double[i] = to_grasp3_view<double>(grasps[i]);
      as_filter[i] = to_grasp3_view<SemiStaticDouble>(grasps[i]);
      if ((i & 0xfff) == 0) progress.update(i);
    }
    progress.update(n);
    progress.finish();
  }
  // The peers' wrenches, prepared (outside the clock) for as many grasps as
  // a peer's budget asks, at most kMaxPeerGrasps; computed once.
  std::vector<std::vector<Wrench6d>> wrenches;
  auto wrenches_for = [&](std::size_t count) {
    for (std::size_t i = wrenches.size(); i < count; ++i) wrenches.push_back(primitive_wrenches6(grasps[i], o.facets));
  };

  std::vector<BenchRow> rows;
  std::fputs("bench3d: timing...\n", stderr);
  auto report = [&] {
    const BenchRow& r = rows.back();
    std::fprintf(stderr, "bench3d: %-10s %-9s %12.1f ns/test on %zu grasps\n", r.kernel.c_str(), r.precision.c_str(),
                 r.ns_per_test, r.grasps);
  };
  auto double_row = [&](const char* name, const auto& kernel) {
    rows.push_back(time_row(name, "double", n, 3, [&] {
      std::size_t c = 0;
      for (std::size_t i = 0; i < n; ++i) c += kernel(as_double[i]);
      return c;
    }));
    report();
  };
  std::vector<StageRow> stage_rows;
  // `Filter` is a PolicyEvaluation of the filtered policy; with_stages adds
  // the row's stage counts (the last pass's) to the stage table.
  auto filtered_row = [&](const char* name, const char* precision, const auto& kernel, auto filter,
                          bool with_stages) {
    using Filter = decltype(filter);
    FilterStats stats;
    BenchRow r = time_row(name, precision, n, 3, [&] {
      stats = FilterStats{};
      std::size_t c = 0;
      for (std::size_t i = 0; i < n; ++i)
        c += Filter::run_prepared(kernel, as_filter[i], grasps[i], &stats) == Verdict::ForceClosure;
      return c;
    });
    r.fallbacks = stats.fallbacks;
    rows.push_back(r);
    report();
    if (!with_stages) return;
    StageRow s;
    s.kernel = name;
    s.family = "sphere";
    s.grasps = n;
    s.filtered_ns = r.ns_per_test;
    for (const BenchRow& d : rows)
      if (d.kernel == name && d.precision == "double") s.double_ns = d.ns_per_test;
    s.decided.assign(stats.decided, stats.decided + kFilterStages);
    stage_rows.push_back(s);
  };
  auto slow_row = [&](const char* name, const char* precision, auto test) {
    rows.push_back(time_row_within(name, precision, n, o.slow_seconds, [&](std::size_t count) {
      std::size_t c = 0;
      for (std::size_t i = 0; i < count; ++i) c += test(i);
      return c;
    }));
    report();
  };
  double_row("ns", Ns3Kernel{});
  double_row("ns-hom", Ns3HomogeneousKernel{});
  using Filtered = Evaluate3<precision::Filtered>;
  using FilteredWithoutStatic = PolicyEvaluation<Grasps3WithoutStatic, precision::Filtered>;
  filtered_row("ns", "filtered", Ns3Kernel{}, Filtered{}, true);
  filtered_row("ns-hom", "filtered", Ns3HomogeneousKernel{}, Filtered{}, true);
  filtered_row("ns", "filtered-ss", Ns3Kernel{}, FilteredWithoutStatic{}, false);
  filtered_row("ns-hom", "filtered-ss", Ns3HomogeneousKernel{}, FilteredWithoutStatic{}, false);
  slow_row("ns", "exact", [&](std::size_t i) {
    return evaluate3<precision::Exact>(Ns3Kernel{}, grasps[i]) == Verdict::ForceClosure;
  });
  slow_row("hull-exact", "exact", [&](std::size_t i) { return hull_exact3d(grasps[i]) == Verdict::ForceClosure; });
  // The peers: wrenches prepared before the clock starts (up to the count a
  // peer's budget allows; the probe sizes them).
  auto peer_row = [&](const char* name, auto test) {
    rows.push_back(time_row_within(
        name, "double", std::min(n, kMaxPeerGrasps), o.slow_seconds,
        [&](std::size_t count) {
          std::size_t c = 0;
          for (std::size_t i = 0; i < count; ++i) c += test(wrenches[i]);
          return c;
        },
        [&](std::size_t count) { wrenches_for(count); }));
    report();
  };
  peer_row("gjk", [](const std::vector<Wrench6d>& w) { return gjk6_intersect(w).force_closure; });
  peer_row("zc", [](const std::vector<Wrench6d>& w) { return zc6_ray_shoot(w).force_closure; });
  peer_row("lp", [](const std::vector<Wrench6d>& w) { return lp6_force_closure(w).force_closure; });
  peer_row("zw", [](const std::vector<Wrench6d>& w) { return zw6_q_distance(w.data(), w.size()).force_closure; });
  peer_row("qhull", [](const std::vector<Wrench6d>& w) { return qhull6_force_closure(w).force_closure; });

  std::printf("3D benchmark: %zu generic grasps (sphere r=100, inward normals, mu=1120/6351, seed %llu), one run;\n"
              "the peers on %d-sided inscribed pyramids\n\n",
              n, static_cast<unsigned long long>(o.seed), o.facets);
  print_bench_table(rows);
  std::printf("\nThe paper's Table V: NS 3.4-3.8 us a test with the plane intersection, 2-5x faster than its GJK.\n"
              "'filtered-ss': the filtered policy without its static stage (the semi-static reduction first).\n");
  std::printf("\nThe filtered policy on these grasps: ns per test, and the share of grasps each filter stage decided\n\n");
  print_stage_table(stage_rows, stage_names());
  if (!o.csv_path.empty()) write_bench_csv(o.csv_path, rows);
  if (!o.stages_csv_path.empty()) write_stage_csv(o.stages_csv_path, stage_rows, stage_names());
  if (!o.json_path.empty()) write_bench_json(o.json_path, rows, n, o.seed, stage_rows, stage_names());
  return kExitOk;
}

}  // namespace

void add_bench3d_command(CommandLine& cli) {
  CLI::App* app = cli.add_command(cli.root(), "bench3d",
                                  "time every 3D kernel on seeded generic spatial grasps (ns per test, ratios)",
                                  kDescription, kFooter);
  auto o = std::make_shared<Options>();
  add_integer(*app, "--n", o->n, 1, kMaxGrasps,
              "generic grasps the fast kernels are timed on (default " + std::to_string(o->n) + ")");
  add_positive_double(*app, "--slow-seconds", o->slow_seconds,
                      "time budget of each slow kernel (exact, LPs, Qhull), > 0 (default 3)");
  add_seed(*app, o->seed, "grasp seed");
  add_integer(*app, "--facets", o->facets, 3, 1024, "edges of the peers' inscribed pyramids (default 16)");
  add_path(*app, "--json", o->json_path, "FILE", "also write the rows as JSON to FILE (default: no JSON file)");
  add_path(*app, "--csv", o->csv_path, "FILE", "also write the rows as CSV to FILE (default: no CSV file)");
  add_path(*app, "--stages-csv", o->stages_csv_path, "FILE",
           "also write the filter-stage table as CSV to FILE (default: no such file)");
  cli.on_run(app, [o] { return run_bench3d(*o); });
}

}  // namespace fc::cli
