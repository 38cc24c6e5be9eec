// fcstudy: git-style front end. Only wiring lives here; the work is in the
// library (kernels/, corpus/, ...).
#include <cstdio>
#include <exception>
#include <string>

#include "cli/commands.hpp"
#include "predicates/config.hpp"

namespace {

const char* const kUsage =
    "usage: fcstudy <command> [options]\n"
    "\n"
    "Exact-arithmetic robustness study of three-contact force-closure tests.\n"
    "\n"
    "commands:\n"
    "  reproduce  the paper's study: nine objects, every triple, Tables I-IV, figures\n"
    "  classify   one verdict a grasp line: 1 force closure, 0 not, ? undecided\n"
    "  corpus     the test objects and the degenerate families: list, sample, generate\n"
    "  fuzz       differential campaigns of a build against the exact reference\n"
    "  sweep      NS under mpfr at each precision in a range: error rate against exact\n"
    "  kernels    list the force-closure tests, their sources and precisions\n"
    "  bench      time every kernel on seeded generic grasps (ns per test, ratios)\n"
    "\n"
    "  fcstudy <command> --help   options of one command\n"
    "  fcstudy --version          version and build choices\n"
    "\n"
    "Input: .grasps files, one grasp a line (x y nx ny for three contacts, then mu);\n"
    "every number is an exact rational. See README.md.\n";

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fputs(kUsage, stderr);
    return fc::cli::kExitBadInput;
  }
  const std::string command = argv[1];
  fc::cli::Args args(argv + 2, argv + argc);
  if (command == "--help" || command == "-h" || command == "help") {
    std::fputs(kUsage, stdout);
    return fc::cli::kExitOk;
  }
  if (command == "--version") {
    std::printf("fcstudy %s (default precision of fc::force_closure: %s)\n", FC_VERSION,
                FC_DEFAULT_PRECISION_NAME);
    return fc::cli::kExitOk;
  }
  try {
    if (command == "classify") return fc::cli::classify_command(args);
    if (command == "kernels") return fc::cli::kernels_command(args);
    if (command == "bench") return fc::cli::bench_command(args);
    if (command == "reproduce") return fc::cli::reproduce_command(args);
    if (command == "corpus") return fc::cli::corpus_command(args);
    if (command == "fuzz") return fc::cli::fuzz_command(args);
    if (command == "sweep") return fc::cli::sweep_command(args);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fcstudy %s: %s\n", command.c_str(), e.what());
    return fc::cli::kExitFailure;
  }
  std::fprintf(stderr, "fcstudy: unknown command '%s'\n\n%s", command.c_str(), kUsage);
  return fc::cli::kExitBadInput;
}
