// fcstudy bench3d: ns per test of every 3D kernel on the same seeded generic
// spatial grasps (contacts at rational points of a sphere of radius 100,
// inward normals, circular cones with mu = 1120/6351, about tan 10 degrees,
// the paper's 3D half-angle), all measured in one run and reported as ratios
// to ns in double. The NS rows include the reduction (the contact plane and
// the cone slices), as the paper's Table V times them; the 6D peers are given
// their wrenches (16-sided pyramids) prepared, as the paper's peers were, so
// their rows time the tests alone. Slow kernels run on as many of the same
// grasps as fit in a few seconds (the peers on at most 100,000).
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
    "wrenches prepared. Slow kernels run on a prefix of the same grasps.";

const char* const kFooter =
    "Files: --csv and --json hold one row a kernel and precision: kernel, precision,\n"
    "grasps, ns_per_test, ratio_to_ns_double, force_closure, fallbacks (the JSON adds\n"
    "the run's grasps and seed).";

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
  std::string json_path, csv_path;
};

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
  auto filtered_row = [&](const char* name, const auto& kernel) {
    FilterStats stats;
    BenchRow r = time_row(name, "filtered", n, 3, [&] {
      stats = FilterStats{};
      std::size_t c = 0;
      for (std::size_t i = 0; i < n; ++i)
        c += Evaluate3<precision::Filtered>::run_prepared(kernel, as_filter[i], grasps[i], &stats) ==
             Verdict::ForceClosure;
      return c;
    });
    r.fallbacks = stats.fallbacks;
    rows.push_back(r);
    report();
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
  filtered_row("ns", Ns3Kernel{});
  filtered_row("ns-hom", Ns3HomogeneousKernel{});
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
  std::printf("\nThe paper's Table V: NS 3.4-3.8 us a test with the plane intersection, 2-5x faster than its GJK.\n");
  if (!o.csv_path.empty()) write_bench_csv(o.csv_path, rows);
  if (!o.json_path.empty()) write_bench_json(o.json_path, rows, n, o.seed);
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
  cli.on_run(app, [o] { return run_bench3d(*o); });
}

}  // namespace fc::cli
