// fcstudy sweep: one kernel under MPFR at every precision of a range, its
// error rate against the exact verdict per corpus family. The work
// and the writers are reports/precision_sweep; this file parses options.
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string>

#include "cli/commands.hpp"
#include "cli/option_values.hpp"
#include "cli/progress.hpp"
#include "corpus/degenerate_corpus.hpp"
#include "kernels/registry.hpp"
#include "reports/precision_sweep.hpp"

namespace fc::cli {

namespace {

const char* const kDefaultFamilies = "near:16,near:32,near:48,collinear,infinity,boundary,generic";

const char* const kHelp =
    "usage: fcstudy sweep [--kernel ns] [--bits 8..113] [--step 1] [--family F[,F...]]\n"
    "                     [--n 2000] [--seed 1] [--threads 0] [-o DIR]\n"
    "\n"
    "Runs one kernel under MPFR at each precision of a range (every input number\n"
    "rounded to BITS bits, every operation rounded to BITS bits) on n grasps of each\n"
    "family, and counts its disagreements with the exact verdict (hull-exact, the\n"
    "exact convex hull of the rational grasp, computed once a grasp). Prints a\n"
    "Markdown report on stdout: a table per family, the error rate per precision\n"
    "(rows = bits, columns = families) and a generated text saying what each curve\n"
    "does. near:K (a degeneracy of fixed size 2^-K) should fall to zero once BITS is\n"
    "well above K; an exact degeneracy has no size, and its curve need not fall.\n"
    "\n"
    "  --kernel NAME   a kernel with an MPFR build: ns, ns-hom, bm, llc, gjk (default ns)\n"
    "  --bits LO..HI   precisions from LO to HI bits, 2 <= LO <= HI <= 100000, or one\n"
    "                  number B for LO = HI = B (default 8..113)\n"
    "  --step S        LO, LO+S, LO+2S, ... and always HI itself (default 1)\n"
    "  --family LIST   comma-separated families, `all` for every one (default\n"
    "                  near:16,near:32,near:48,collinear,infinity,boundary,generic;\n"
    "                  `fcstudy corpus families` lists them; near:K, K = 1..1000)\n"
    "  --n N           grasps a family, indices 0..N-1 of the corpus (default 2000)\n"
    "  --seed S        corpus seed (default 1): the grasps of `fcstudy corpus gen`\n"
    "  --threads T     worker threads, 0 = every core (default 0)\n"
    "  -o DIR          also write DIR/sweep.md, sweep.csv, sweep.json, sweep.svg\n"
    "                  (DIR is created if needed)\n"
    "\n"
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
    "Exit status: 0 done, 1 a file could not be written, 2 bad options.\n";

// "LO..HI" or "B"; the range itself is checked by sweep_config_error, this
// only reads two integers (bounded, so nothing overflows an int).
bool parse_bit_range(const std::string& s, int& lo, int& hi) {
  const std::size_t dots = s.find("..");
  long long a = 0, b = 0;
  if (dots == std::string::npos) {
    if (!parse_count(s, 0, 1000000000, a)) return false;
    b = a;
  } else if (!parse_count(s.substr(0, dots), 0, 1000000000, a) || !parse_count(s.substr(dots + 2), 0, 1000000000, b)) {
    return false;
  }
  lo = static_cast<int>(a);
  hi = static_cast<int>(b);
  return true;
}

constexpr const char* kMe = "fcstudy sweep";

}  // namespace

int sweep_command(const Args& args) {
  SweepConfig config;
  std::string families = kDefaultFamilies, output;
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string a = args[i], v;
    bool has_value = false;
    if (a.size() > 2 && a[0] == '-' && a[1] == '-' && a.find('=') != std::string::npos) {  // --opt=value
      v = a.substr(a.find('=') + 1);
      a = a.substr(0, a.find('='));
      has_value = true;
    }
    if (a == "--help" || a == "-h") {
      std::fputs(kHelp, stdout);
      return kExitOk;
    }
    if (a != "--kernel" && a != "--bits" && a != "--step" && a != "--family" && a != "--families" && a != "--n" &&
        a != "--seed" && a != "--threads" && a != "-o" && a != "--output") {
      std::fprintf(stderr, "%s: unknown option '%s' (see --help)\n", kMe, a.c_str());
      return kExitBadInput;
    }
    if (!has_value) {
      if (i + 1 >= args.size()) {
        std::fprintf(stderr, "%s: %s needs a value (see --help)\n", kMe, a.c_str());
        return kExitBadInput;
      }
      v = args[++i];
    }
    long long x = 0;
    if (a == "--kernel") {
      config.kernel = v;
    } else if (a == "--bits") {
      if (!parse_bit_range(v, config.bits_lo, config.bits_hi)) {
        std::fprintf(stderr, "%s: bad value '%s' for --bits: LO..HI (integers, 2 <= LO <= HI <= 100000) or B\n", kMe,
                     v.c_str());
        return kExitBadInput;
      }
    } else if (a == "--step") {
      if (!parse_count(v, 1, 100000, x)) {
        std::fprintf(stderr, "%s: bad value '%s' for --step: an integer from 1 to 100000\n", kMe, v.c_str());
        return kExitBadInput;
      }
      config.bits_step = static_cast<int>(x);
    } else if (a == "--family" || a == "--families") {
      families = v;
    } else if (a == "--n") {
      if (!parse_count(v, 1, 1000000, x)) {
        std::fprintf(stderr, "%s: bad value '%s' for --n: an integer from 1 to 1000000\n", kMe, v.c_str());
        return kExitBadInput;
      }
      config.n = static_cast<std::uint64_t>(x);
    } else if (a == "--seed") {
      if (!parse_count(v, 0, 0x7fffffffffffffffLL, x)) {
        std::fprintf(stderr, "%s: bad value '%s' for --seed: a non-negative integer\n", kMe, v.c_str());
        return kExitBadInput;
      }
      config.seed = static_cast<std::uint64_t>(x);
    } else if (a == "--threads") {
      if (!parse_count(v, 0, 1024, x)) {
        std::fprintf(stderr, "%s: bad value '%s' for --threads: an integer from 0 (every core) to 1024\n", kMe,
                     v.c_str());
        return kExitBadInput;
      }
      config.threads = static_cast<int>(x);
    } else {
      if (v.empty()) {
        std::fprintf(stderr, "%s: empty directory name for %s\n", kMe, a.c_str());
        return kExitBadInput;
      }
      output = v;
    }
  }
  std::string why;
  const auto specs = parse_family_list(families, &why);
  if (!specs) {
    std::fprintf(stderr, "%s: bad --family: %s\n", kMe, why.c_str());
    return kExitBadInput;
  }
  config.families = *specs;
  why = sweep_config_error(config);
  if (!why.empty()) {
    std::fprintf(stderr, "%s: %s\n", kMe, why.c_str());
    return kExitBadInput;
  }

  Progress progress("sweep (grasps, every precision each)", config.n * config.families.size());
  const SweepResult result =
      run_precision_sweep(config, [&](std::uint64_t done, std::uint64_t) { progress.update(done); });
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

}  // namespace fc::cli
