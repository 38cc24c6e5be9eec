#include "cli/command_line.hpp"

#include <cstdio>
#include <sstream>

namespace fc::cli {

namespace {

// The help flag every command has, and the column the help text starts in.
constexpr const char* kHelpFlag = "-h,--help";
constexpr std::size_t kHelpColumn = 26;

// Should a CLI11 message hold a line break, it is folded: one line is what
// scripts and people grep.
std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

}  // namespace

// CLI11's help layout with three changes: a blank line between the
// description and the usage line, a command's one-line summary (not its whole
// description) in its parent's list of commands, and options shown with
// their placeholder only.
class HelpFormatter : public CLI::Formatter {
 public:
  std::map<const CLI::App*, std::string> summaries;

  std::string make_usage(const CLI::App* app, std::string name) const override {
    return "\n" + CLI::Formatter::make_usage(app, std::move(name));
  }
  // Only the value's placeholder: required options, defaults and exclusions
  // are said in each option's description, in words.
  std::string make_option_opts(const CLI::Option* opt) const override {
    // (A positional's name is its placeholder already.)
    const bool shown = !opt->get_positional() && opt->get_type_size() != 0 && !opt->get_type_name().empty();
    return shown ? " " + opt->get_type_name() : std::string();
  }
  std::string make_subcommand(const CLI::App* sub) const override {
    const auto summary = summaries.find(sub);
    std::stringstream out;
    CLI::detail::format_help(out, sub->get_display_name(true),
                             summary == summaries.end() ? sub->get_description() : summary->second, get_column_width());
    return out.str();
  }
};

CommandLine::CommandLine(const std::string& description, const std::string& footer, const std::string& version)
    : root_(description, "fcstudy"), formatter_(std::make_shared<HelpFormatter>()) {
  formatter_->column_width(kHelpColumn);
  root_.formatter(formatter_);  // before any command is added: they inherit it
  root_.set_help_flag(kHelpFlag, "print this help and exit");
  root_.set_version_flag("--version", version, "print the version and build choices and exit");
  root_.footer(footer);
  root_.require_subcommand(1);  // also stops a command's arguments from being read as another command
  root_.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
}

CLI::App* CommandLine::add_command(CLI::App& parent, const std::string& name, const std::string& summary,
                                   const std::string& description, const std::string& footer) {
  CLI::App* app = parent.add_subcommand(name, description);
  formatter_->summaries[app] = summary;
  app->footer(footer);
  // A command with commands of its own takes at most one of them, so that
  // what follows it (a file named `report`, say) is not read as another.
  parent.require_subcommand(parent.get_parent() ? 0 : 1, 1);
  return app;
}

void CommandLine::on_run(const CLI::App* command, std::function<int()> action) {
  actions_[command] = std::move(action);
}

const CLI::App* CommandLine::last_command() const {
  const CLI::App* app = &root_;
  while (!app->get_subcommands().empty()) app = app->get_subcommands().front();
  return app;
}

std::string CommandLine::command_name() const {
  std::string name;
  for (const CLI::App* app = last_command(); app; app = app->get_parent())
    name = app->get_name() + (name.empty() ? "" : " " + name);
  return name;
}

int CommandLine::run(int argc, const char* const* argv) {
  if (argc < 2) {  // no command: the overview, as a usage error
    std::fputs(root_.help().c_str(), stderr);
    return kExitBadInput;
  }
  if (std::string(argv[1]) == "help") {
    std::fputs(root_.help().c_str(), stdout);
    return kExitOk;
  }
  try {
    root_.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::fputs(root_.help().c_str(), stdout);  // the help of the last command given
    return kExitOk;
  } catch (const CLI::CallForAllHelp&) {
    std::fputs(root_.help("", CLI::AppFormatMode::All).c_str(), stdout);
    return kExitOk;
  } catch (const CLI::CallForVersion& e) {
    std::puts(e.what());
    return kExitOk;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return kExitOk;
    // An unknown option or a stray argument is reported first, whatever CLI11
    // stopped at (it checks values and required options before extras): a
    // mistyped option name explains the rest. CLI11 words it "The following
    // argument was not expected"; name the first one, and whether it looked
    // like an option.
    const std::vector<std::string> extra = root_.remaining(true);
    if (!extra.empty()) {
      const std::string& first = extra.front();
      const bool option = first.size() > 1 && first[0] == '-';
      const char* what = option                     ? "unknown option"
                         : last_command() == &root_ ? "unknown command"
                                                    : "unexpected argument";
      std::fprintf(stderr, "%s: %s '%s' (see --help)\n", command_name().c_str(), what, first.c_str());
    } else {
      std::fprintf(stderr, "%s: %s\n", command_name().c_str(), one_line(e.what()).c_str());
    }
    return kExitBadInput;
  }
  const auto action = actions_.find(last_command());
  if (action == actions_.end()) {  // a command that only groups others (corpus), given alone
    std::string names;
    for (const CLI::App* sub : last_command()->get_subcommands({}))
      names += (names.empty() ? "" : ", ") + sub->get_name();
    std::fprintf(stderr, "%s: a subcommand is required (%s; see --help)\n", command_name().c_str(), names.c_str());
    return kExitBadInput;
  }
  return action->second();
}

}  // namespace fc::cli
