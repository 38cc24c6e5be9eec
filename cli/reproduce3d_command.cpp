// fcstudy reproduce3d: the paper's Tables V and VI (Sec. 6) on the 3D study
// objects. The work is in reports/3d/ (run_study3d and its writers); this
// file declares the options, draws the progress line and prints the tables.
// Under mpirun the tables' rows spread over the ranks (cli/mpi_study3d.hpp)
// and rank 0 alone prints and writes.
#include <cstdio>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "cli/commands.hpp"
#include "cli/mpi_study3d.hpp"
#include "cli/mpi_world.hpp"
#include "cli/options.hpp"
#include "cli/progress.hpp"
#include "corpus/3d/mesh_file3.hpp"
#include "reports/3d/object3.hpp"
#include "reports/3d/study3d.hpp"
#include "reports/3d/study3d_output.hpp"

namespace fc::cli {

namespace {

// --quick: Table V on 10^5 triples, Table VI on 80 contacts (82,160 triples).
constexpr std::uint64_t kQuickTriples = 100000;
constexpr std::size_t kQuickContacts = 80;
constexpr std::uint64_t kQuickCrosscheck = 1000;
constexpr std::uint64_t kQuickSlowSubsample = 5000;
constexpr std::uint64_t kQuickQhullSubsample = 20;

const char* const kDescription =
    "Reproduces the paper's 3D study (Sec. 6, Tables V and VI) on the 3D objects:\n"
    "Table V times ns (double), gjk, zc, zw, qhull, lp and ns (filtered) on seeded\n"
    "random triples of each object's contacts (circular cones, mu = 1120/6351; the\n"
    "peers on 16-sided pyramids) and counts each method's errors against the exact\n"
    "verdicts (ns filtered, cross-checked by hull-exact), split into linearization /\n"
    "input rounding and arithmetic; Table VI tests every triple of the contacts with\n"
    "and without pair pruning.";

const char* const kFooter =
    "Writes tables3d.md, comparison3d.md, table5.csv, table6.csv, study3d.json and\n"
    "figures/*.svg under --out; the tables also go to stdout, progress to stderr.\n"
    "Exit status 1 if hull-exact contradicts an exact verdict (a bug).";

struct Options {
  Study3Options study;
  std::string out_dir = "reports/out3d";
  std::string cache_dir = "reports/out3d/cache";
  bool quick = false, no_cache = false, no_figures = false;
  const CLI::Option* contacts = nullptr;
  const CLI::Option* triples = nullptr;
  const CLI::Option* crosscheck = nullptr;
  const CLI::Option* slow_subsample = nullptr;
  const CLI::Option* qhull_subsample = nullptr;
};

int run_reproduce3d(Options& o) {
  const char* const me = "fcstudy reproduce3d";
  Study3Options& s = o.study;
  if (o.quick) {
    if (!o.contacts || o.contacts->count() == 0) s.contacts = kQuickContacts;
    if (!o.triples || o.triples->count() == 0) s.t5.triples = kQuickTriples;
    auto given = [](const CLI::Option* option) { return option && option->count() > 0; };
    if (!given(o.crosscheck)) s.t5.crosscheck = kQuickCrosscheck;
    if (!given(o.slow_subsample)) s.t5.slow_subsample = kQuickSlowSubsample;
    if (!given(o.qhull_subsample)) s.t5.qhull_subsample = kQuickQhullSubsample;
  }
  s.t5.cache_dir = o.no_cache ? "" : o.cache_dir;

  Progress progress;
  std::string stage;
  Study3Callbacks callbacks;
  callbacks.progress = [&](const std::string& label, std::uint64_t done, std::uint64_t total) {
    if (label != stage) progress.restart(stage = label, total);
    progress.update(done);
  };
  callbacks.log = [&](const std::string& line) { progress.log(line); };

  Study3Result result;
  try {
    if (mpi::world().several()) {  // mpirun -n P: the tables spread over the ranks, rank 0 writes
      std::optional<Study3Result> gathered = run_study3d_on_ranks(s, callbacks);
      if (!gathered) return kExitOk;
      result = std::move(*gathered);
    } else {
      result = run_study3d(s, callbacks);
    }
    progress.finish();
  } catch (const std::invalid_argument& e) {
    progress.finish();
    std::fprintf(stderr, "%s: %s\n", me, e.what());
    return kExitBadInput;
  } catch (const MeshFileError& e) {  // a mesh that cannot be read, or is not closed
    progress.finish();
    std::fprintf(stderr, "%s: %s\n", me, e.what());
    return kExitBadInput;
  }
  std::ostringstream tables;
  write_tables3d(tables, result);
  std::fputs(tables.str().c_str(), stdout);
  std::fflush(stdout);
  for (const std::string& f : write_study3d_outputs(result, o.out_dir, !o.no_figures))
    std::fprintf(stderr, "wrote %s\n", f.c_str());
  std::fprintf(stderr, "reproduce3d: %zu objects, %zu contacts each, %d thread%s, %.1f s\n", result.objects.size(),
               s.contacts, result.threads, result.threads == 1 ? "" : "s", result.wall_s);
  std::uint64_t contradictions = 0;
  for (const Table5Row& row : result.table5) contradictions += row.reference_contradictions;
  if (contradictions) {
    std::fprintf(stderr,
                 "%s: BUG: hull-exact contradicts %llu exact verdicts of ns filtered (listed in study3d.json)\n", me,
                 static_cast<unsigned long long>(contradictions));
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace

int reproduce3d_quick(const std::string& out_dir, int threads, bool figures, bool cache) {
  Options o;
  o.quick = true;
  o.out_dir = out_dir;
  o.cache_dir = out_dir + "/cache";
  o.no_cache = !cache;  // reproduce --quick --no-cache keeps no 3D verdicts either
  o.no_figures = !figures;
  o.study.threads = threads;
  return run_reproduce3d(o);
}

void add_reproduce3d_command(CommandLine& cli) {
  CLI::App* app = cli.add_command(cli.root(), "reproduce3d",
                                  "the paper's 3D study: Tables V and VI, errors, pair pruning, figures",
                                  kDescription, kFooter);
  auto o = std::make_shared<Options>();
  Study3Options& s = o->study;
  app->add_flag("--quick", o->quick,
                "Table V on " + std::to_string(kQuickTriples) + " triples, Table VI on " +
                    std::to_string(kQuickContacts) + " contacts\n(explicit --contacts, --triples, --crosscheck, --*-subsample win)");
  add_path(*app, "--out", o->out_dir, "DIR", "where the tables, data files and figures go (default " + o->out_dir + ")");
  add_value(*app, "--objects", "LIST", "comma-separated object names (default all: " + [] {
    std::string k;
    for (const std::string& n : study_object3_names()) k += (k.empty() ? "" : ", ") + n;
    return k;
  }() + ")",
            [o](const std::string& text) {
              o->study.objects = split_commas(text);
              try {
                check_object3_names(o->study.objects);
              } catch (const std::invalid_argument& e) {
                return std::string(e.what());
              }
              return std::string();
            });
  app->add_option("--mesh", s.mesh_files,
                  "a closed triangle mesh of your own (OFF, OBJ, STL, PLY; repeatable), read\n"
                  "exactly and sampled like the built-in objects; alone it replaces them")
      ->type_name("FILE")
      ->check(CLI::ExistingFile);
  add_positive_rational(*app, "--mu", s.mu, "friction coefficient, an exact rational (default 1120/6351)");
  o->contacts = add_integer(*app, "--contacts", s.contacts, 3, 5000,
                            "contacts per object (default 400: C(400, 3) = 10,586,800 triples)");
  o->triples = add_integer(*app, "--triples", s.t5.triples, 1, 100000000,
                           "Table V's random triples per object (default 10^7)");
  o->crosscheck = add_integer(*app, "--crosscheck", s.t5.crosscheck, 0, 100000000,
              "triples per object re-decided by hull-exact besides the disputed ones (default 10,000)");
  o->slow_subsample = add_integer(*app, "--slow-subsample", s.t5.slow_subsample, 1, 100000000,
              "triples a slow peer (> 2 us a test) runs on (default 100,000)");
  o->qhull_subsample = add_integer(*app, "--qhull-subsample", s.t5.qhull_subsample, 1, 100000000,
              "triples qhull runs on if slow (default 500: it takes 10-100 ms a test)");
  add_seed(*app, s.seed, "seed of the contacts and triples");
  add_threads(*app, s.threads);
  add_integer(*app, "--repeat", s.t6.passes, 1, 100, "time each Table VI run R times, keep the best (default 1)", "R");
  CLI::Option* cache = add_path(*app, "--cache", o->cache_dir, "DIR",
                                "exact-verdict cache (default " + o->cache_dir + ")");
  app->add_flag("--no-cache", o->no_cache, "keep no exact verdicts")->excludes(cache);
  app->add_flag("--no-figures", o->no_figures, "skip the SVG figures");
  cli.on_run(app, [o] { return run_reproduce3d(*o); });
}

}  // namespace fc::cli
