// fcstudy classify3d: one verdict a spatial grasp line (.grasps3), in input order.
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/classify_files.hpp"
#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "corpus/3d/grasps3_io.hpp"
#include "kernels/3d/registry3.hpp"

namespace fc::cli {

namespace {

const char* const kDescription =
    "Prints one verdict a spatial three-contact grasp line (.grasps3), in order:\n"
    "1 force closure, 0 not, ? undecided (interval; and hull-exact where its cone\n"
    "sandwich cannot decide). '-' reads standard input. The default kernel, ns,\n"
    "reduces the grasp to the plane of its contacts (Prop. 5 of Li et al.) and is\n"
    "exact in the exact and filtered precisions, circular cones included.";

const char* const kFooter =
    "Lines: 19 tokens (three points and inward normals, then one mu: circular cones)\n"
    "or `edges K` then each contact's point and K edge directions (polyhedral\n"
    "cones); an optional expected verdict 0/1 ends either (docs/input.md). A bad\n"
    "line is reported as FILE:LINE: reason on stderr with exit status 2, and\n"
    "without --keep-going no verdict at all is printed.";

struct Options {
  std::string kernel = "ns";
  PrecisionChoice precision{PrecisionChoice::Kind::Filtered};
  int facets = kDefaultPyramidFacets;
  bool stats = false;
  bool keep_going = false;
  double epsilon = 0;  // 0: not given, zc's default
  std::vector<std::string> files;
};

int run_classify3d(const Options& o) {
  Kernel3Options options;
  options.facets = o.facets;
  if (o.epsilon > 0) {
    if (o.kernel != "zc") {
      std::fprintf(stderr, "fcstudy classify3d: --epsilon applies to the zc kernel only\n");
      return kExitBadInput;
    }
    options.zc_epsilon = o.epsilon;
  }
  std::optional<Classifier3> classifier;
  try {
    classifier.emplace(o.kernel, o.precision, options);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "fcstudy classify3d: %s\n", e.what());
    return kExitBadInput;
  }
  const ClassifyRun run{"classify3d", o.stats, o.keep_going, o.kernel, o.precision.name()};
  return classify_files<Grasp3>(run, o.files, parse_grasp3_file_line, *classifier);
}

}  // namespace

void add_classify3d_command(CommandLine& cli) {
  CLI::App* app = cli.add_command(cli.root(), "classify3d",
                                  "one verdict a spatial grasp line (.grasps3): 1, 0 or ?", kDescription, kFooter);
  auto o = std::make_shared<Options>();
  add_value(*app, "--kernel", "NAME",
            "3D force-closure test (default ns): " + kernel3_names() + " (`fcstudy kernels` describes them)",
            [o](const std::string& text) {
              if (!find_kernel3(text)) return "unknown 3D kernel '" + text + "' (known: " + kernel3_names() + ")";
              o->kernel = text;
              return std::string();
            });
  add_precision(*app, "--precision", o->precision,
                "double | interval | exact | filtered | mpfr:BITS (default filtered:\n"
                "exact verdicts, certified floating point first)");
  add_integer(*app, "--facets", o->facets, kMinPyramidFacets, kMaxPyramidFacets,
              "edges of the pyramid inscribed in a circular cone, for the 6D peers\n"
              "gjk, zc, zw, qhull, lp (default 16, the paper's)");
  app->add_flag("--stats", o->stats,
                "on stderr: grasps, force-closure verdicts, undecided, filter\n"
                "fallbacks, library errors (key=value lines)");
  app->add_flag("--keep-going", o->keep_going, "print '!' for a bad line and go on (exit status is still 2)");
  add_positive_double(*app, "--epsilon", o->epsilon, "zc's termination tolerance, > 0 (default 1e-6; zc only)");
  app->add_option("FILE", o->files, "grasp files (.grasps3), '-' for standard input")
      ->type_name("FILE")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cli.on_run(app, [o] { return run_classify3d(*o); });
}

}  // namespace fc::cli
