#include "cli/options.hpp"

#include <charconv>
#include <cmath>

#include "corpus/rational_text.hpp"
#include "kernels/n/registry_n.hpp"

namespace fc::cli {

namespace {

// The name refusals use: the first of CLI11's comma-separated spellings.
std::string first_name(const std::string& names) { return names.substr(0, names.find(',')); }

std::string quoted(const std::string& text) { return "'" + text + "'"; }

}  // namespace

CLI::Option* add_value(CLI::App& app, const std::string& names, const std::string& type, const std::string& help,
                       ValueReader read) {
  const std::string name = first_name(names);
  CLI::Option* option = app.add_option(
      names,
      [name, read = std::move(read)](const CLI::results_t& results) {
        // One value an occurrence; the last occurrence wins, as it always did.
        const std::string& text = results.back();
        const std::string why = read(text);
        if (why.empty()) return true;
        // The refusal names the value as given, whatever the reader said.
        if (why.find(quoted(text)) == std::string::npos)
          throw CLI::ValidationError(name, "bad value " + quoted(text) + ": " + why);
        throw CLI::ValidationError(name, why);
      },
      help);
  option->type_name(type)->type_size(1)->expected(1)->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  return option;
}

std::optional<std::uint64_t> parse_integer(std::string_view text, std::uint64_t lo, std::uint64_t hi) {
  // from_chars alone would take a leading '-' for signed types and stops at
  // the first non-digit; insisting on digits only refuses "-1", "+1", "5x",
  // " 5", "0x10" alike.
  if (text.empty()) return std::nullopt;
  for (char c : text)
    if (c < '0' || c > '9') return std::nullopt;
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || v < lo || v > hi) return std::nullopt;
  return v;
}

std::string integer_refusal(const std::string& text, std::uint64_t lo, std::uint64_t hi) {
  return quoted(text) + " is not an integer from " + std::to_string(lo) + " to " + std::to_string(hi);
}

CLI::Option* add_seed(CLI::App& app, std::uint64_t& into, const std::string& what) {
  return add_integer(app, "--seed", into, 0, std::numeric_limits<std::uint64_t>::max(),
                     what + " (default " + std::to_string(into) + ")", "S");
}

CLI::Option* add_threads(CLI::App& app, int& into) {
  return add_integer(app, "--threads", into, 0, 1024,
                     "worker threads, 0 = every core (default " + std::to_string(into) + "; under MPI, the rank's share of them)", "T");
}

CLI::Option* add_path(CLI::App& app, const std::string& names, std::string& into, const std::string& type,
                      const std::string& help) {
  return add_value(app, names, type, help, [&into, type](const std::string& text) {
    if (text.empty()) return std::string("'' is not a ") + (type == "DIR" ? "directory" : "file") + " name";
    into = text;
    return std::string();
  });
}

namespace {

std::string kernel_refusal(const std::string& name) {
  return "unknown kernel " + quoted(name) + " (known: " + kernel_names() + ")";
}

}  // namespace

CLI::Option* add_kernel(CLI::App& app, const std::string& names, std::string& into, const std::string& help) {
  return add_value(app, names, "NAME", help, [&into](const std::string& text) {
    if (!find_kernel(text)) return kernel_refusal(text);
    into = text;
    return std::string();
  });
}

CLI::Option* add_any_kernel(CLI::App& app, const std::string& names, std::string& into, const std::string& help) {
  return add_value(app, names, "NAME", help, [&into](const std::string& text) {
    if (!find_kernel(text) && !find_n_kernel(text))
      return "unknown kernel " + quoted(text) + " (known: " + kernel_names() +
             "; for any number of contacts: " + names_of(n_kernel_catalog()) + ")";
    into = text;
    return std::string();
  });
}

CLI::Option* add_integer_list(CLI::App& app, const std::string& names, std::vector<std::size_t>& into,
                              std::uint64_t lo, std::uint64_t hi, const std::string& help) {
  return add_value(app, names, "LIST", help, [&into, lo, hi](const std::string& text) {
    std::vector<std::size_t> list;
    for (const std::string& item : split_commas(text)) {
      const auto v = parse_integer(item, lo, hi);
      if (!v) return integer_refusal(item, lo, hi);
      list.push_back(static_cast<std::size_t>(*v));
    }
    into = std::move(list);
    return std::string();
  });
}

CLI::Option* add_kernel_list(CLI::App& app, const std::string& names, std::vector<std::string>& into,
                             const std::string& help) {
  return add_value(app, names, "LIST", help, [&into](const std::string& text) {
    std::vector<std::string> list = split_commas(text);
    for (const std::string& k : list)
      if (!find_kernel(k)) return kernel_refusal(k);
    into = std::move(list);
    return std::string();
  });
}

CLI::Option* add_precision(CLI::App& app, const std::string& names, PrecisionChoice& into, const std::string& help) {
  return add_value(app, names, "P", help, [&into](const std::string& text) {
    std::string why;
    const auto p = parse_precision(text, &why);
    if (!p) return why;
    into = *p;
    return std::string();
  });
}

CLI::Option* add_family_list(CLI::App& app, const std::string& names, std::vector<FamilySpec>& into,
                             const std::string& help) {
  return add_value(app, names, "LIST", help, [&into](const std::string& text) {
    std::string why;
    const auto list = parse_family_list(text, &why);
    if (!list) return why;
    into = *list;
    return std::string();
  });
}

namespace {

// "" or why the token is not an exact rational > 0.
std::string read_positive_rational(const std::string& text, mpq_class& into) {
  std::string why;
  const auto q = parse_rational(text, &why);
  if (!q) return quoted(text) + " is not an exact number: " + why;
  if (*q <= 0) return quoted(text) + " is not > 0";
  into = *q;
  return std::string();
}

}  // namespace

CLI::Option* add_positive_rational(CLI::App& app, const std::string& names, mpq_class& into, const std::string& help) {
  return add_value(app, names, "Q", help,
                   [&into](const std::string& text) { return read_positive_rational(text, into); });
}

CLI::Option* add_positive_rational_list(CLI::App& app, const std::string& names, std::vector<mpq_class>& into,
                                        const std::string& help) {
  return add_value(app, names, "LIST", help, [&into](const std::string& text) {
    std::vector<mpq_class> list;
    for (const std::string& t : split_commas(text)) {
      list.emplace_back();
      const std::string why = read_positive_rational(t, list.back());
      if (!why.empty()) return why;
    }
    into = std::move(list);
    return std::string();
  });
}

CLI::Option* add_positive_double(CLI::App& app, const std::string& names, double& into, const std::string& help) {
  return add_value(app, names, "E", help, [&into](const std::string& text) {
    mpq_class q;
    const std::string why = read_positive_rational(text, q);
    if (!why.empty()) return why;
    const double d = q.get_d();
    if (!(d > 0) || !std::isfinite(d)) return quoted(text) + " is not a positive number within the range of double";
    into = d;
    return std::string();
  });
}

std::vector<std::string> split_commas(std::string_view text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    out.emplace_back(text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) return out;
    start = comma + 1;
  }
}

}  // namespace fc::cli
