// fcstudy fuzz report: every kernel x precision x family against the exact
// reference (fuzz/fuzz_report.hpp), as tables on stdout and files in -o DIR.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/option_reader.hpp"
#include "cli/option_values.hpp"
#include "cli/progress.hpp"
#include "fuzz/fuzz_report.hpp"

namespace fc::cli {

namespace {

const char* const kHelp =
    "usage: fcstudy fuzz report [--kernels K[,K...]] [--precisions P[,P...]] [--family F[,F...]]\n"
    "                           [--n 1000] [--seed 1] [--threads T] [--no-timing] [-o DIR]\n"
    "\n"
    "Runs every build (each kernel in each precision it supports among those\n"
    "asked for) on n grasps of every family and counts its disagreements with\n"
    "the exact reference (hull-exact), per family. For the filtered builds it\n"
    "adds the share of grasps that fell back to exact arithmetic and, for the\n"
    "templated kernels, the cost of the filtered build over the double build on\n"
    "that family (prepared inputs, one thread).\n"
    "  --kernels     default: every kernel but hull-exact (see fcstudy kernels)\n"
    "  --precisions  default: double,interval,filtered,exact (those four only)\n"
    "  --family      default: all\n"
    "  --no-timing   skip the filtered-vs-double timing\n"
    "  -o DIR        also write fuzz_report.md, .csv, .json and .svg there\n"
    "The Markdown report goes to stdout.\n";

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = s.find(',', start);
    out.push_back(s.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

}  // namespace

int fuzz_report_command(const Args& args) {
  const char* me = "fcstudy fuzz report";
  FuzzReportConfig c;
  std::string dir;
  OptionReader o(args, 1, me);
  while (o.next({"--no-timing"}, {"--kernels", "--precisions", "--family", "--n", "--seed", "--threads", "-o", "--output"})) {
    const std::string& v = o.value();
    std::string why;
    long long x = 0;
    if (o.help()) {
      std::fputs(kHelp, stdout);
      return kExitOk;
    } else if (o.is("--no-timing")) {
      c.time_filter = false;
    } else if (o.is("--kernels")) {
      c.kernels = split(v);
      for (const std::string& k : c.kernels)
        if (!find_kernel(k)) return o.bad_value("unknown kernel '" + k + "' (see fcstudy kernels)");
    } else if (o.is("--precisions")) {
      c.precisions.clear();
      for (const std::string& p : split(v)) {
        const auto choice = parse_precision(p, &why);
        if (!choice) return o.bad_value(why);
        if (choice->kind == PrecisionChoice::Kind::Mpfr)
          return o.bad_value("the report takes double, interval, filtered, exact");
        c.precisions.push_back(choice->kind);
      }
    } else if (o.is("--family")) {
      const auto f = parse_family_list(v, &why);
      if (!f) return o.bad_value(why);
      c.families = *f;
    } else if (o.is("--n")) {
      if (!parse_count(v, 1, 10000000, x)) return o.bad_value("an integer from 1 to 10000000");
      c.n = static_cast<std::uint64_t>(x);
    } else if (o.is("--seed")) {
      if (!parse_count(v, 0, 0x7fffffffffffffffLL, x)) return o.bad_value("a non-negative integer");
      c.seed = static_cast<std::uint64_t>(x);
    } else if (o.is("--threads")) {
      if (!parse_count(v, 1, 1024, x)) return o.bad_value("an integer from 1 to 1024");
      c.threads = static_cast<int>(x);
    } else {
      if (v.empty()) return o.bad_value("a directory name");
      dir = v;
    }
  }
  if (o.failed()) return kExitBadInput;
  std::unique_ptr<Progress> bar;
  FuzzReport r;
  try {
    r = run_fuzz_report(c, [&](const std::string&, std::size_t done, std::size_t total) {
      if (!bar) bar = std::make_unique<Progress>("fuzz report", total);
      bar->update(done);
    });
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "%s: %s\n", me, e.what());
    return kExitBadInput;
  }
  write_fuzz_report_markdown(std::cout, r);
  if (!dir.empty()) {
    try {
      for (const std::string& p : write_fuzz_report(r, dir)) std::fprintf(stderr, "%s: wrote %s\n", me, p.c_str());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: %s\n", me, e.what());
      return kExitFailure;
    }
  }
  return kExitOk;
}

}  // namespace fc::cli
