// fcstudy fuzz report: every kernel x precision x family against the exact
// reference (fuzz/fuzz_report.hpp), as tables on stdout and files in -o DIR.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.hpp"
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
    "  --precisions  default: double,interval,filtered,exact (mpfr:BITS also works)\n"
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
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      std::fputs(kHelp, stdout);
      return kExitOk;
    }
    if (a == "--no-timing") {
      c.time_filter = false;
      continue;
    }
    if (a != "--kernels" && a != "--precisions" && a != "--family" && a != "--n" && a != "--seed" &&
        a != "--threads" && a != "-o" && a != "--output") {
      std::fprintf(stderr, "%s: unknown option '%s' (see --help)\n", me, a.c_str());
      return kExitBadInput;
    }
    if (i + 1 >= args.size()) {
      std::fprintf(stderr, "%s: %s needs a value (see --help)\n", me, a.c_str());
      return kExitBadInput;
    }
    const std::string& v = args[++i];
    std::string why;
    long long x = 0;
    auto bad = [&](const std::string& what) {
      std::fprintf(stderr, "%s: bad value '%s' for %s: %s\n", me, v.c_str(), a.c_str(), what.c_str());
      return kExitBadInput;
    };
    if (a == "--kernels") {
      c.kernels = split(v);
      for (const std::string& k : c.kernels)
        if (!find_kernel(k)) return bad("unknown kernel '" + k + "' (see fcstudy kernels)");
    } else if (a == "--precisions") {
      c.precisions.clear();
      for (const std::string& p : split(v)) {
        const auto choice = parse_precision(p, &why);
        if (!choice) return bad(why);
        if (choice->kind == PrecisionChoice::Kind::Mpfr) return bad("the report takes double, interval, filtered, exact");
        c.precisions.push_back(choice->kind);
      }
    } else if (a == "--family") {
      const auto f = parse_family_list(v, &why);
      if (!f) return bad(why);
      c.families = *f;
    } else if (a == "--n") {
      if (!parse_count(v, 1, 10000000, x)) return bad("an integer from 1 to 10000000");
      c.n = static_cast<std::uint64_t>(x);
    } else if (a == "--seed") {
      if (!parse_count(v, 0, 0x7fffffffffffffffLL, x)) return bad("a non-negative integer");
      c.seed = static_cast<std::uint64_t>(x);
    } else if (a == "--threads") {
      if (!parse_count(v, 1, 1024, x)) return bad("an integer from 1 to 1024");
      c.threads = static_cast<int>(x);
    } else {
      if (v.empty()) return bad("a directory name");
      dir = v;
    }
  }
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
