// fcstudy sweep: one kernel under MPFR at every precision of a range, its
// error rate against the exact verdict per corpus family. The work
// and the writers are reports/precision_sweep; this file declares the options.
#include <cstdio>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "cli/progress.hpp"
#include "corpus/degenerate_corpus.hpp"
#include "kernels/registry.hpp"
#include "reports/precision_sweep.hpp"

namespace fc::cli {

namespace {

const char* const kDefaultFamilies = "near:16,near:32,near:48,collinear,infinity,boundary,generic";

const char* const kDescription =
    "Runs one kernel under MPFR at each precision of a range (every input number\n"
    "rounded to BITS bits, every operation rounded to BITS bits) on n grasps of each\n"
    "family, and counts its disagreements with the exact verdict (hull-exact, the\n"
    "exact convex hull of the rational grasp, computed once a grasp). Prints a\n"
    "Markdown report on stdout: a table per family, the error rate per precision\n"
    "(rows = bits, columns = families) and a generated text saying what each curve\n"
    "does. near:K (a degeneracy of fixed size 2^-K) should fall to zero once BITS is\n"
    "well above K; an exact degeneracy has no size, and its curve need not fall.";

const char* const kFooter =
    "Columns (sweep.csv, one row a family and precision):\n"
    "  kernel, family, bits      what was run\n"
    "  grasps                    grasps of the family (n)\n"
    "  exact_force_closure       how many of them are in force closure, exactly\n"
    "  errors, error_rate        disagreements with the exact verdict, and errors/grasps\n"
    "  false_force_closure       the build says force closure, exactly it is not\n"
    "  missed_force_closure      exactly force closure, the build says not\n"
    "  no_verdict                the build stopped (a NaN sign); counted as errors\n"
    "  exact_inputs              grasps whose every input number has at most BITS\n"
    "                            significant bits: the build saw them unrounded\n"
    "  errors_exact_inputs       errors among those: the kernel's own arithmetic\n"
    "  kernel_us_per_grasp       CPU time of the build per grasp (summed over threads)\n"
    "The Markdown cells are `rate% (errors)`; sweep.json also lists, per point, the\n"
    "least indices of wrong grasps (see them with `fcstudy corpus gen`).\n"
    "\n"
    "Exit status: 0 done, 1 a file could not be written, 2 bad options.";

// parse_precision's range for mpfr:BITS, which the sweep runs.
constexpr int kMinBits = 2, kMaxBits = 100000;

// "LO..HI" or "B" (LO = HI = B), 2 <= LO <= HI <= 100000; "" or why not.
std::string read_bit_range(const std::string& text, SweepConfig& c) {
  const std::size_t dots = text.find("..");
  const std::string lo_text = text.substr(0, dots);
  const std::string hi_text = dots == std::string::npos ? lo_text : text.substr(dots + 2);
  const auto lo = parse_integer(lo_text, kMinBits, kMaxBits), hi = parse_integer(hi_text, kMinBits, kMaxBits);
  if (!lo || !hi || *lo > *hi) return "'" + text + "' is not LO..HI (integers, 2 <= LO <= HI <= 100000) or B";
  c.bits_lo = static_cast<int>(*lo);
  c.bits_hi = static_cast<int>(*hi);
  return std::string();
}

struct Options {
  SweepConfig config;
  std::string output;
  Options() {
    std::string why;
    config.families = *parse_family_list(kDefaultFamilies, &why);
  }
};

constexpr const char* kMe = "fcstudy sweep";

int run_sweep(Options& o) {
  SweepConfig& config = o.config;
  const std::string& output = o.output;
  const std::string why = sweep_config_error(config);
  if (!why.empty()) {
    std::fprintf(stderr, "%s: %s\n", kMe, why.c_str());
    return kExitBadInput;
  }

  Progress progress("sweep (grasps, every precision each)", config.n * config.families.size());
  const SweepResult result =
      run_precision_sweep(config, [&](std::uint64_t done, std::uint64_t) { progress.update(done); });
  progress.finish();
  write_sweep_markdown(std::cout, result);
  std::cout.flush();
  if (!std::cout) {
    std::fprintf(stderr, "%s: error writing stdout\n", kMe);
    return kExitFailure;
  }
  if (!output.empty()) {
    try {
      for (const std::string& path : write_sweep_outputs(result, output))
        std::fprintf(stderr, "%s: wrote %s\n", kMe, path.c_str());
    } catch (const std::runtime_error& e) {
      std::fprintf(stderr, "%s: %s\n", kMe, e.what());
      return kExitFailure;
    }
  }
  return kExitOk;
}

}  // namespace

void add_sweep_command(CommandLine& cli) {
  CLI::App* app =
      cli.add_command(cli.root(), "sweep", "NS under mpfr at each precision in a range: error rate against exact",
                      kDescription, kFooter);
  auto o = std::make_shared<Options>();
  SweepConfig& c = o->config;
  add_kernel(*app, "--kernel", c.kernel, "a kernel with an MPFR build: ns, ns-hom, bm, llc, gjk (default ns)");
  add_value(*app, "--bits", "LO..HI",
            "precisions from LO to HI bits, 2 <= LO <= HI <= 100000, or one\n"
            "number B for LO = HI = B (default 8..113)",
            [o](const std::string& text) { return read_bit_range(text, o->config); });
  add_integer(*app, "--step", c.bits_step, 1, 100000, "LO, LO+S, LO+2S, ... and always HI itself (default 1)", "S");
  add_family_list(*app, "--family,--families", c.families,
                  std::string("comma-separated families, `all` for every one (default\n") + kDefaultFamilies +
                      ";\n`fcstudy corpus families` lists them; near:K, K = 1..1000)");
  add_integer(*app, "--n", c.n, 1, 1000000, "grasps a family, indices 0..N-1 of the corpus (default 2000)");
  add_seed(*app, c.seed, "corpus seed: the grasps of `fcstudy corpus gen`");
  add_threads(*app, c.threads);
  add_path(*app, "-o,--output", o->output, "DIR",
           "also write DIR/sweep.md, sweep.csv, sweep.json, sweep.svg\n(DIR is created if needed)");
  cli.on_run(app, [o] { return run_sweep(*o); });
}

}  // namespace fc::cli
