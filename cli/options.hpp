// The kinds of option value every subcommand shares, on top of CLI11: each
// (a count in a range, a seed, a thread count, a kernel name, a precision, a
// rational, a comma-separated list, a path) is read and checked here once,
// so every command accepts the same spellings and refuses them alike. A
// refusal is a CLI::ValidationError "OPTION: 'VALUE' is not ...", which the
// command line (cli/command_line.hpp) prints as one line with exit status 2.
//
// The rules, the same for every command:
//   - integers are decimal digits only (no sign, no spaces, no 0x) and are
//     checked against their range while parsing;
//   - a count is >= 1 wherever 0 would mean nothing to do;
//   - --threads 0 means every core (the default), 1..1024 that many;
//   - kernel and precision names are the exact lowercase names `fcstudy
//     kernels` prints, looked up with kernels/registry.hpp;
//   - a file or directory name may not be empty;
//   - given twice, an option's last value wins.
#pragma once

#include <gmpxx.h>

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "corpus/degenerate_corpus.hpp"
#include "kernels/registry.hpp"

namespace fc::cli {

// Reads an option's text into its variable; returns "" on success, else why
// the text is refused (a phrase naming the text, e.g. "'5x' is not ...").
using ValueReader = std::function<std::string(const std::string& text)>;

// The one way options with a value are added: `names` as CLI11 spells them
// ("--n", "-o,--output"; the first one names the option in refusals), `type`
// the placeholder --help shows (N, FILE, LIST), `help` what the option means
// and its default.
CLI::Option* add_value(CLI::App& app, const std::string& names, const std::string& type, const std::string& help,
                       ValueReader read);

// Decimal digits only, in [lo, hi]; nullopt for anything else.
std::optional<std::uint64_t> parse_integer(std::string_view text, std::uint64_t lo, std::uint64_t hi);
// "'TEXT' is not an integer from LO to HI".
std::string integer_refusal(const std::string& text, std::uint64_t lo, std::uint64_t hi);

// An integer option in [lo, hi] stored into `into` (hi must fit its type).
template <class Int>
CLI::Option* add_integer(CLI::App& app, const std::string& names, Int& into, std::uint64_t lo, std::uint64_t hi,
                         const std::string& help, const std::string& type = "N") {
  static_assert(std::is_integral_v<Int>, "an integer option stores into an integer");
  if (hi > static_cast<std::uint64_t>(std::numeric_limits<Int>::max()))
    throw std::logic_error("add_integer: the range of " + names + " does not fit its variable");
  return add_value(app, names, type, help, [&into, lo, hi](const std::string& text) {
    const auto v = parse_integer(text, lo, hi);
    if (!v) return integer_refusal(text, lo, hi);
    into = static_cast<Int>(*v);
    return std::string();
  });
}

// --seed S: any 64-bit unsigned integer.
CLI::Option* add_seed(CLI::App& app, std::uint64_t& into, const std::string& what = "sampling seed");
// --threads T: 0 (every core, the default) to 1024.
CLI::Option* add_threads(CLI::App& app, int& into);
// A file or directory name; `type` is FILE or DIR. Refuses an empty name.
CLI::Option* add_path(CLI::App& app, const std::string& names, std::string& into, const std::string& type,
                      const std::string& help);
// A kernel name from the catalogue, exactly as `fcstudy kernels` prints it.
CLI::Option* add_kernel(CLI::App& app, const std::string& names, std::string& into, const std::string& help);
// The same, or a kernel of the N-contact catalogue (kernels/n/registry_n.hpp):
// for commands that classify every line kind.
CLI::Option* add_any_kernel(CLI::App& app, const std::string& names, std::string& into, const std::string& help);
// A comma-separated list of catalogue kernel names.
CLI::Option* add_kernel_list(CLI::App& app, const std::string& names, std::vector<std::string>& into,
                             const std::string& help);
// A precision as parse_precision reads it (double, ..., mpfr:BITS).
CLI::Option* add_precision(CLI::App& app, const std::string& names, PrecisionChoice& into, const std::string& help);
// A comma-separated list of corpus families as parse_family_list reads it.
CLI::Option* add_family_list(CLI::App& app, const std::string& names, std::vector<FamilySpec>& into,
                             const std::string& help);
// An exact rational > 0 (corpus/rational_text.hpp's spellings).
CLI::Option* add_positive_rational(CLI::App& app, const std::string& names, mpq_class& into, const std::string& help);
// A comma-separated list of exact rationals, each > 0.
CLI::Option* add_positive_rational_list(CLI::App& app, const std::string& names, std::vector<mpq_class>& into,
                                        const std::string& help);
// A finite number > 0 (read as an exact rational, then rounded to double).
CLI::Option* add_positive_double(CLI::App& app, const std::string& names, double& into, const std::string& help);

// A comma-separated list of integers, each from lo to hi ("3,4,8").
CLI::Option* add_integer_list(CLI::App& app, const std::string& names, std::vector<std::size_t>& into,
                              std::uint64_t lo, std::uint64_t hi, const std::string& help);

// "a,b,c" -> {"a", "b", "c"}; "" -> {""}.
std::vector<std::string> split_commas(std::string_view text);

}  // namespace fc::cli
