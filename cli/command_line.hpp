// The command line as one CLI11 tree: `fcstudy`, its subcommands and theirs,
// each added by its command file, parsed once; then the action of the last
// subcommand given runs. Every refusal is one line on stderr, "fcstudy CMD:
// why", with exit status 2 (CLI11's own multi-line error and usage dump is
// not printed); --help prints that command's options and exits 0.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <map>
#include <memory>
#include <string>

namespace fc::cli {

// Exit statuses shared by every subcommand.
constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;

class CommandLine {
 public:
  CommandLine(const std::string& description, const std::string& footer, const std::string& version);

  CLI::App& root() { return root_; }

  // A subcommand of `parent` with the settings every command shares.
  // `summary` is its line in the parent's --help, `description` the first
  // paragraph of its own, `footer` the text after the options (what the
  // output means, exit statuses).
  CLI::App* add_command(CLI::App& parent, const std::string& name, const std::string& summary,
                        const std::string& description, const std::string& footer = "");

  // What runs when `command` is the last subcommand given; returns the exit status.
  void on_run(const CLI::App* command, std::function<int()> action);

  // Parses, then runs the action; returns the exit status.
  int run(int argc, const char* const* argv);

  // "fcstudy corpus gen": the last subcommand given, with its parents.
  std::string command_name() const;

 private:
  const CLI::App* last_command() const;

  CLI::App root_;
  std::shared_ptr<class HelpFormatter> formatter_;
  std::map<const CLI::App*, std::function<int()>> actions_;
};

}  // namespace fc::cli
