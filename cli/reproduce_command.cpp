// fcstudy reproduce: the paper's Tables I-IV (and figures) on our nine test
// objects. The work is in reports/ (run_study and its writers); this file
// declares the options, draws the progress line and prints the tables.
#include <cstdio>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/mpi_study.hpp"
#include "cli/mpi_world.hpp"
#include "cli/options.hpp"
#include "cli/progress.hpp"
#include "corpus/test_objects.hpp"
#include "reports/study.hpp"
#include "reports/study_output.hpp"

namespace fc::cli {

namespace {

// --quick: contacts per object. Measured on the 2-core reference machine
// (see README / the reproduce report): the default quick run, both mus, all
// nine objects and every catalogued kernel, with an empty cache.
constexpr int kQuickN = 60;

const char* const kDescription =
    "Reproduces the paper's Sec. 4.2 study (Tables I-IV): for each test object and\n"
    "friction coefficient, n contacts are sampled exactly (seeded), every triple of\n"
    "them is tested by every kernel that runs in double (timed, all threads), and\n"
    "each verdict is compared with the exact reference (hull-exact on the exact\n"
    "grasp). Errors are split into input rounding (the exact verdict of the grasp\n"
    "rounded to double already differs) and arithmetic.";

const char* const kFooter =
    "The tables are printed on stdout and written under --out; progress goes to\n"
    "stderr. Counts are deterministic for given options; times are not.";

struct Options {
  StudyOptions study;
  std::string out_dir = "reports/out";
  bool quick = false, no_cache = false, no_figures = false, no_3d = false;
  std::vector<std::string> kernels;
  const CLI::Option* n = nullptr;  // given or not: an explicit --n wins over --quick
  Options() { study.cache_dir = "reports/out/cache"; }
};

std::string known_objects() {
  std::string known;
  for (const TestObject& t : test_objects()) known += (known.empty() ? "" : ", ") + t.name;
  return known;
}

int run_reproduce(Options& o) {
  const char* const me = "fcstudy reproduce";
  StudyOptions& options = o.study;
  if (o.quick && o.n->count() == 0) options.n = kQuickN;
  if (o.no_cache) options.cache_dir.clear();
  if (!o.kernels.empty()) {
    std::vector<std::string> names = o.kernels;
    bool has_ns = false;
    for (const std::string& k : names) has_ns = has_ns || k == "ns";
    if (!has_ns) names.insert(names.begin(), "ns");  // the baseline of the time ratios
    try {
      options.kernels = study_kernels(names);
    } catch (const std::invalid_argument& e) {  // a kernel without a double build
      std::fprintf(stderr, "%s: %s\n", me, e.what());
      return kExitBadInput;
    }
  }

  // One line a stage of a case; log lines above it.
  Progress progress;
  std::string stage;
  StudyCallbacks callbacks;
  callbacks.progress = [&](const StudyProgress& p) {
    const std::string label = "[" + std::to_string(p.case_index + 1) + "/" + std::to_string(p.case_count) + "] " +
                              p.object + " mu=" + p.mu + " " + p.stage;
    if (label != stage) progress.restart(stage = label, p.total);
    progress.update(p.done);
  };
  callbacks.log = [&](const std::string& line) { progress.log(line); };

  StudyResult result;
  try {
    if (mpi::world().several()) {  // mpirun -n P: the cases spread over the ranks, rank 0 writes
      std::optional<StudyResult> gathered = run_study_on_ranks(options, callbacks);
      if (!gathered) {  // rank 0 writes the tables and files; every rank takes part in the 3D study
        return o.quick && !o.no_3d ? reproduce3d_quick(o.out_dir + "/3d", options.threads, !o.no_figures, !o.no_cache) : kExitOk;
      }
      result = std::move(*gathered);
    } else {
      result = run_study(options, callbacks);
    }
    progress.finish();
  } catch (const std::invalid_argument& e) {
    progress.finish();
    std::fprintf(stderr, "%s: %s\n", me, e.what());
    return kExitBadInput;
  }

  std::ostringstream tables;
  write_markdown_tables(tables, result);
  write_comparison_text(tables, result);
  std::fputs(tables.str().c_str(), stdout);
  std::fflush(stdout);

  const OutputFiles files = write_study_outputs(result, o.out_dir, !o.no_figures);
  for (const std::string& f : files.written) std::fprintf(stderr, "wrote %s\n", f.c_str());
  const StudyCounters& c = result.counters;
  std::fprintf(stderr,
               "reproduce: %zu cases, %d contacts each, %d thread%s, %.1f s; exact evaluations %llu, cache hits "
               "%llu, misses %llu, rebuilt %llu; rounded-input evaluations %llu\n",
               result.cases.size(), result.n, result.threads, result.threads == 1 ? "" : "s", result.wall_s,
               static_cast<unsigned long long>(c.exact_evaluations), static_cast<unsigned long long>(c.cache_hits),
               static_cast<unsigned long long>(c.cache_misses), static_cast<unsigned long long>(c.cache_rebuilds),
               static_cast<unsigned long long>(c.rounded_evaluations));
  // The quick run is the whole reproduction: the 3D study's quick run too.
  if (o.quick && !o.no_3d) return reproduce3d_quick(o.out_dir + "/3d", options.threads, !o.no_figures, !o.no_cache);
  return kExitOk;
}

}  // namespace

void add_reproduce_command(CommandLine& cli) {
  CLI::App* app =
      cli.add_command(cli.root(), "reproduce", "the paper's study: nine objects, every triple, Tables I-IV, figures",
                      kDescription, kFooter);
  auto o = std::make_shared<Options>();
  StudyOptions& s = o->study;
  app->add_flag("--quick", o->quick,
                "n = " + std::to_string(kQuickN) +
                    " contacts per object (34,220 triples): minutes, not hours\n(an explicit --n wins)");
  add_path(
      *app, "--out", o->out_dir, "DIR",
      "where tables.md, comparison.md, results.csv, results.json and\nfigures/*.svg go (default " + o->out_dir + ")");
  add_value(*app, "--objects", "LIST",
            "comma-separated names or letters (default all nine; see\n`fcstudy corpus objects`)",
            [o](const std::string& text) {
              std::vector<std::string> names = split_commas(text);
              for (const std::string& name : names)
                if (!find_test_object(name))
                  return "unknown object '" + name + "' (known: " + known_objects() +
                         "; a letter or the short name also works)";
              o->study.objects = names;
              return std::string();
            });
  add_positive_rational_list(*app, "--mu", s.mus, "friction coefficients, exact rationals (default 1120/6351,3/4)");
  o->n = add_integer(
      *app, "--n", s.n, 3, 5000,
      "contacts per object, 3 to 5000 (default " + std::to_string(s.n) + ", the paper's: 1,313,400 triples)");
  add_seed(*app, s.seed);
  add_kernel_list(*app, "--kernels", o->kernels,
                  "kernels to time (default every kernel with a double build, the\n"
                  "paper's NS, BM, LLC, GJK, Liu, ZC, ZW first); ns is always added\n"
                  "as the baseline of the time ratios");
  add_threads(*app, s.threads);
  CLI::Option* cache =
      add_path(*app, "--cache", s.cache_dir, "DIR",
               "exact-verdict cache (default " + s.cache_dir +
                   "); files are\nvalidated on load and rebuilt if they do not match (not with --no-cache)");
  app->add_flag("--no-cache", o->no_cache, "compute every exact verdict, keep none")->excludes(cache);
  add_integer(*app, "--repeat", s.timing_passes, 1, 100, "time each kernel R times, keep the best (default 1)", "R");
  app->add_flag("--no-figures", o->no_figures, "skip the SVG figures");
  app->add_flag("--no-3d", o->no_3d,
                "with --quick: skip the 3D quick study that otherwise follows\n(reproduce3d --quick into OUT/3d)");
  cli.on_run(app, [o] { return run_reproduce(*o); });
}

}  // namespace fc::cli
