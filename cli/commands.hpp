// The subcommands of `fcstudy`: each command file adds its command (options,
// help, and the action that runs once the line is parsed) to the command
// line. The action returns the process exit status: 0 success, 1 failure,
// 2 bad input or usage.
#pragma once

#include <string>

#include "cli/command_line.hpp"

namespace fc::cli {

void add_classify_command(CommandLine& cli);
void add_classify3d_command(CommandLine& cli);
void add_bench3d_command(CommandLine& cli);
void add_kernels_command(CommandLine& cli);
void add_bench_command(CommandLine& cli);
void add_reproduce_command(CommandLine& cli);
void add_reproduce3d_command(CommandLine& cli);
// The 3D quick study (`reproduce3d --quick`) into out_dir, its cache in
// out_dir/cache unless !cache (reproduce --quick --no-cache): `reproduce
// --quick` runs it after the 2D one.
int reproduce3d_quick(const std::string& out_dir, int threads, bool figures, bool cache);
void add_corpus_command(CommandLine& cli);
void add_corpus3d_commands(CommandLine& cli, CLI::App& corpus);  // `corpus families3`, `corpus gen3d`
void add_corpus3d_command(CommandLine& cli);                      // `corpus3d objects | sample | triples`
void add_fuzz_command(CommandLine& cli);
void add_fuzz_report_command(CommandLine& cli, CLI::App& fuzz);  // `fcstudy fuzz report`
void add_sweep_command(CommandLine& cli);

}  // namespace fc::cli
