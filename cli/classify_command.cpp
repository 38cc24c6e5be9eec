// fcstudy classify: one verdict a grasp line, in input order.
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/classify_files.hpp"
#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "corpus/grasps_io.hpp"
#include "kernels/registry.hpp"

namespace fc::cli {

namespace {

const char* const kDescription =
    "Prints one verdict a grasp line, in order: 1 force closure, 0 not, ? undecided\n"
    "(only the interval precision can be undecided). '-' reads standard input.";

const char* const kFooter =
    "A bad line (wrong token count, unparsable number, NaN/inf, zero normal, mu <= 0,\n"
    "...) is reported as FILE:LINE: reason on stderr with exit status 2, and without\n"
    "--keep-going no verdict at all is printed: all or nothing.";

struct Options {
  std::string kernel = "ns";
  PrecisionChoice precision{PrecisionChoice::Kind::Filtered};
  bool stats = false;
  bool keep_going = false;
  double epsilon = 0;  // 0: not given, the kernel's default (a given one is > 0)
  std::vector<std::string> files;
};

int run_classify(const Options& o) {
  KernelOptions options;
  if (o.epsilon > 0) {
    if (o.kernel != "zc") {
      std::fprintf(stderr, "fcstudy classify: --epsilon applies to the zc kernel only\n");
      return kExitBadInput;
    }
    options.zc_epsilon = o.epsilon;
  }
  const PrecisionChoice& precision = o.precision;
  std::optional<Classifier> classifier;
  try {
    classifier.emplace(o.kernel, precision, options);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "fcstudy classify: %s\n", e.what());
    return kExitBadInput;
  }

  // ns and ns-hom classify each chunk as batches, the others line by line.
  const ClassifyRun run{"classify",        o.stats, o.keep_going, o.kernel, precision.name(),
                        /*parallel_verdicts=*/true, /*batch_verdicts=*/has_batch_lanes(o.kernel)};
  return classify_files<Grasp>(run, o.files, parse_grasp_file_line, *classifier);
}

}  // namespace

void add_classify_command(CommandLine& cli) {
  CLI::App* app = cli.add_command(
      cli.root(), "classify", "one verdict a grasp line: 1 force closure, 0 not, ? undecided", kDescription, kFooter);
  auto o = std::make_shared<Options>();
  add_any_kernel(*app, "--kernel", o->kernel, "force-closure test (default ns; `fcstudy kernels` lists them)");
  add_precision(*app, "--precision", o->precision,
                "double | interval | exact | filtered | mpfr:BITS (default filtered:\n"
                "exact verdicts, interval-style filter first)");
  app->add_flag("--stats", o->stats,
                "on stderr: grasps, force-closure verdicts, undecided, filter\n"
                "fallbacks, library precision errors (key=value lines)");
  app->add_flag("--keep-going", o->keep_going, "print '!' for a bad line and go on (exit status is still 2)");
  add_positive_double(*app, "--epsilon", o->epsilon, "zc's termination tolerance, > 0 (default 1e-6; zc only)");
  app->add_option("FILE", o->files, "grasp files (.grasps), '-' for standard input")
      ->type_name("FILE")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cli.on_run(app, [o] { return run_classify(*o); });
}

}  // namespace fc::cli
