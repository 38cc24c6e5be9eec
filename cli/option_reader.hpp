// The walk over a subcommand's options that every newer subcommand shares:
// flags without a value, options with one, and the same messages for an
// unknown option, a missing value and a bad value, so that all commands
// refuse alike (exit status 2, one line on stderr naming the command).
#pragma once

#include <cstdio>
#include <initializer_list>
#include <string>

#include "cli/commands.hpp"

namespace fc::cli {

class OptionReader {
 public:
  // Reads args[first], args[first + 1], ...; `me` names the command in messages.
  OptionReader(const Args& args, std::size_t first, const char* me) : args_(args), i_(first), me_(me) {}

  // Advances to the next option: true with name() (and value(), for one of
  // `valued`) set; false at the end or on a refusal (then failed()). --help
  // and -h are always known: help() tells.
  bool next(std::initializer_list<const char*> flags, std::initializer_list<const char*> valued) {
    if (i_ >= args_.size()) return false;
    name_ = args_[i_++];
    value_.clear();
    if (name_ == "--help" || name_ == "-h") return true;
    for (const char* f : flags)
      if (name_ == f) return true;
    for (const char* v : valued)
      if (name_ == v) {
        if (i_ >= args_.size()) return refuse(name_ + " needs a value (see --help)");
        value_ = args_[i_++];
        return true;
      }
    return refuse("unknown option '" + name_ + "' (see --help)");
  }

  const std::string& name() const { return name_; }
  const std::string& value() const { return value_; }
  bool is(const char* option) const { return name_ == option; }
  bool help() const { return name_ == "--help" || name_ == "-h"; }
  bool failed() const { return failed_; }

  // Prints "me: bad value 'V' for NAME: what" and returns the exit status.
  int bad_value(const std::string& what) const {
    std::fprintf(stderr, "%s: bad value '%s' for %s: %s\n", me_, value_.c_str(), name_.c_str(), what.c_str());
    return kExitBadInput;
  }
  // Prints "me: message" and returns the exit status of bad usage.
  int usage_error(const std::string& message) const {
    std::fprintf(stderr, "%s: %s\n", me_, message.c_str());
    return kExitBadInput;
  }

 private:
  bool refuse(const std::string& message) {
    usage_error(message);
    failed_ = true;
    return false;
  }

  const Args& args_;
  std::size_t i_;
  const char* me_;
  std::string name_, value_;
  bool failed_ = false;
};

}  // namespace fc::cli
