// The subcommands of `fcstudy`; each takes the arguments after its name and
// returns the process exit status (0 success, 1 failure, 2 bad input/usage).
#pragma once

#include <string>
#include <vector>

namespace fc::cli {

using Args = std::vector<std::string>;

int classify_command(const Args& args);
int bench_command(const Args& args);
int kernels_command(const Args& args);
int reproduce_command(const Args& args);
int corpus_command(const Args& args);
int fuzz_command(const Args& args);
int fuzz_report_command(const Args& args);  // `fcstudy fuzz report`
int sweep_command(const Args& args);

// Exit statuses shared by every subcommand.
constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;

}  // namespace fc::cli
