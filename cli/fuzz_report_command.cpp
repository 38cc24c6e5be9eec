// fcstudy fuzz report: every kernel x precision x family against the exact
// reference (fuzz/fuzz_report.hpp), as tables on stdout and files in -o DIR.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/fuzz_options.hpp"
#include "cli/options.hpp"
#include "cli/progress.hpp"
#include "fuzz/fuzz_report.hpp"
#include "kernels/3d/registry3.hpp"

namespace fc::cli {

namespace {

const char* const kDescription =
    "Runs every build (each kernel in each precision it supports among those\n"
    "asked for) on n grasps of every family and counts its disagreements with\n"
    "the exact reference (hull-exact), per family. For the filtered builds it\n"
    "adds the share of grasps that fell back to exact arithmetic and, for the\n"
    "templated kernels, the cost of the filtered build over the double build on\n"
    "that family (prepared inputs, one thread). --dim 3 does the same for the 3D\n"
    "kernels and families against hull-exact 3D (its own `?` answers are counted\n"
    "and compared with nothing); --dim n for the N-contact kernels and families\n"
    "(N drawn from --contacts LO,HI) against hull-exact over all the wrenches.";

const char* const kFooter = "The Markdown report goes to stdout.";

struct Options {
  FuzzReportConfig config;
  std::string families;  // as given: read once the dimension is known
  std::string dir;
  const CLI::Option* facets = nullptr;
  const CLI::Option* contacts = nullptr;
};

int run_report(Options& o) {
  const char* me = "fcstudy fuzz report";
  if (o.facets->count() > 0 && o.config.dimension != Dimension::Spatial) {
    std::fprintf(stderr, "%s: --facets is for spatial reports (--dim 3)\n", me);
    return kExitBadInput;
  }
  if (o.contacts->count() > 0 && o.config.dimension != Dimension::Contacts) {
    std::fprintf(stderr, "%s: --contacts is for N-contact reports (--dim n)\n", me);
    return kExitBadInput;
  }
  std::string why;
  if (!resolve_fuzz_names(campaign_dimension(o.config.dimension), o.families, o.config.families, o.config.kernels,
                          why)) {
    std::fprintf(stderr, "%s: %s\n", me, why.c_str());
    return kExitBadInput;
  }
  std::unique_ptr<Progress> bar;
  FuzzReport r;
  try {
    r = run_fuzz_report(o.config, [&](const std::string&, std::size_t done, std::size_t total) {
      if (!bar) bar = std::make_unique<Progress>("fuzz report", total);
      bar->update(done);
    });
    bar.reset();  // ends the progress line before the report
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "%s: %s\n", me, e.what());
    return kExitBadInput;
  }
  write_fuzz_report_markdown(std::cout, r);
  if (!o.dir.empty()) {
    try {
      for (const std::string& p : write_fuzz_report(r, o.dir)) std::fprintf(stderr, "%s: wrote %s\n", me, p.c_str());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: %s\n", me, e.what());
      return kExitFailure;
    }
  }
  return kExitOk;
}

}  // namespace

void add_fuzz_report_command(CommandLine& cli, CLI::App& fuzz) {
  CLI::App* app = cli.add_command(fuzz, "report", "every kernel x precision x family against the exact reference",
                                  kDescription, kFooter);
  auto o = std::make_shared<Options>();
  FuzzReportConfig& c = o->config;
  add_dimension(*app, c.dimension);
  add_fuzz_kernel_list(*app, "--kernels", c.kernels,
                       "kernels to run, comma-separated (default: every kernel of the\n"
                       "dimension but hull-exact; see `fcstudy kernels`)");
  add_value(
      *app, "--precisions", "LIST",
      "precisions to run each in, comma-separated, among double, interval,\nfiltered, exact (default: those four)",
      [o](const std::string& text) {
        std::vector<PrecisionChoice::Kind> kinds;
        for (const std::string& p : split_commas(text)) {
          std::string why;
          const auto choice = parse_precision(p, &why);
          if (!choice) return why;
          if (choice->kind == PrecisionChoice::Kind::Mpfr)
            return "'" + p + "' is not one of double, interval, filtered, exact (the report's precisions)";
          kinds.push_back(choice->kind);
        }
        o->config.precisions = kinds;
        return std::string();
      });
  add_fuzz_families(*app, "--family", o->families,
                    "families, comma-separated, `all` for every one (default all;\nthe 3D ones with --dim 3, the N-contact ones with --dim n)");
  o->facets = add_integer(*app, "--facets", c.options.facets, kMinPyramidFacets, kMaxPyramidFacets,
                          "--dim 3, the 6D peers: edges of a circular cone's inscribed pyramid\n(default " +
                              std::to_string(c.options.facets) + ")",
                          "K");
  o->contacts = add_contacts_range(*app, c.options);
  add_integer(*app, "--n", c.n, 1, 10000000, "grasps a family, 1 to 10000000 (default " + std::to_string(c.n) + ")");
  add_seed(*app, c.seed, "corpus seed");
  add_threads(*app, c.threads);
  app->add_flag(
      "--no-timing", [o](std::int64_t) { o->config.time_filter = false; }, "skip the filtered-vs-double timing");
  add_path(*app, "-o,--output", o->dir, "DIR", "also write fuzz_report.md, .csv, .json and .svg there");
  cli.on_run(app, [o] { return run_report(*o); });
}

}  // namespace fc::cli
