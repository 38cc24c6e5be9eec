// fcstudy: git-style front end. Only wiring lives here; the work is in the
// library (kernels/, corpus/, ...), the options in each command's file.
#include <cstdio>
#include <exception>
#include <string>

#include "cli/commands.hpp"
#include "predicates/config.hpp"

namespace {

const char* const kDescription = "Exact-arithmetic robustness study of three-contact force-closure tests.";

const char* const kFooter =
    "  fcstudy <command> --help   options of one command\n"
    "  fcstudy --version          version and build choices\n"
    "\n"
    "Input: .grasps files, one grasp a line (x y nx ny for three contacts, then mu);\n"
    "every number is an exact rational. See README.md.";

}  // namespace

int main(int argc, char** argv) {
  const std::string version = std::string("fcstudy ") + FC_VERSION +
                              " (default precision of fc::force_closure: " + FC_DEFAULT_PRECISION_NAME + ")";
  fc::cli::CommandLine cli(kDescription, kFooter, version);
  // In the order the overview lists them.
  fc::cli::add_reproduce_command(cli);
  fc::cli::add_reproduce3d_command(cli);
  fc::cli::add_classify_command(cli);
  fc::cli::add_classify3d_command(cli);
  fc::cli::add_corpus_command(cli);
  fc::cli::add_corpus3d_command(cli);
  fc::cli::add_fuzz_command(cli);
  fc::cli::add_sweep_command(cli);
  fc::cli::add_kernels_command(cli);
  fc::cli::add_bench_command(cli);
  fc::cli::add_bench3d_command(cli);
  try {
    return cli.run(argc, argv);
  } catch (const std::exception& e) {
    // A failure while working (a file that cannot be written, ...), not a usage error.
    std::fprintf(stderr, "%s: %s\n", cli.command_name().c_str(), e.what());
    return fc::cli::kExitFailure;
  }
}
