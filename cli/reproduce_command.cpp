// fcstudy reproduce: the paper's Tables I-IV (and figures) on our nine test
// objects. The work is in reports/ (run_study and its writers); this file
// parses options, draws the progress line and prints the tables.
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/option_values.hpp"
#include "corpus/rational_text.hpp"
#include "corpus/test_objects.hpp"
#include "reports/study.hpp"
#include "reports/study_output.hpp"

namespace fc::cli {

namespace {

// --quick: contacts per object. Measured on the 2-core reference machine
// (see README / the reproduce report): the default quick run, both mus, all
// nine objects and every catalogued kernel, with an empty cache.
constexpr int kQuickN = 60;

const char* const kHelp =
    "usage: fcstudy reproduce [--quick] [--out DIR] [--objects a,b,...] [--mu 1120/6351,3/4]\n"
    "                         [--n 200] [--seed 1] [--kernels ns,bm,...] [--threads T]\n"
    "                         [--cache DIR | --no-cache] [--repeat R] [--no-figures]\n"
    "\n"
    "Reproduces the paper's Sec. 4.2 study (Tables I-IV): for each test object and\n"
    "friction coefficient, n contacts are sampled exactly (seeded), every triple of\n"
    "them is tested by every kernel that runs in double (timed, all threads), and\n"
    "each verdict is compared with the exact reference (hull-exact on the exact\n"
    "grasp). Errors are split into input rounding (the exact verdict of the grasp\n"
    "rounded to double already differs) and arithmetic.\n"
    "\n"
    "  --quick          n = 60 contacts per object (34,220 triples): minutes, not hours\n"
    "                   (an explicit --n wins)\n"
    "  --out DIR        where tables.md, comparison.md, results.csv, results.json and\n"
    "                   figures/*.svg go (default reports/out)\n"
    "  --objects LIST   comma-separated names or letters (default all nine; see\n"
    "                   `fcstudy corpus objects`)\n"
    "  --mu LIST        friction coefficients, exact rationals (default 1120/6351,3/4)\n"
    "  --n N            contacts per object (default 200, the paper's: 1,313,400 triples)\n"
    "  --seed S         sampling seed (default 1)\n"
    "  --kernels LIST   kernels to time (default every kernel with a double build, the\n"
    "                   paper's NS, BM, LLC, GJK, Liu, ZC, ZW first); ns is always added\n"
    "                   as the baseline of the time ratios\n"
    "  --threads T      threads for every parallel loop (default: all cores)\n"
    "  --cache DIR      exact-verdict cache (default reports/out/cache); files are\n"
    "                   validated on load and rebuilt if they do not match\n"
    "  --no-cache       compute every exact verdict, keep none\n"
    "  --repeat R       time each kernel R times, keep the best (default 1)\n"
    "  --no-figures     skip the SVG figures\n"
    "\n"
    "The tables are printed on stdout and written under --out; progress goes to\n"
    "stderr. Counts are deterministic for given options; times are not.\n";

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

// One status line on a terminal, redrawn in place (stage, done/total, rate,
// time left for the stage); log lines are printed above it. Nothing on a
// pipe or file, so logs stay clean.
class ProgressLine {
 public:
  ProgressLine() : enabled_(isatty(STDERR_FILENO)) {}

  void update(const StudyProgress& p) {
    if (!enabled_) return;
    const std::string label = "[" + std::to_string(p.case_index + 1) + "/" + std::to_string(p.case_count) + "] " +
                              p.object + " mu=" + p.mu + " " + p.stage;
    const auto now = Clock::now();
    if (label != label_) {  // a new stage
      label_ = label;
      start_ = now;
    }
    if (now - drawn_ < std::chrono::milliseconds(150)) return;
    drawn_ = now;
    const double secs = std::chrono::duration<double>(now - start_).count();
    const double rate = secs > 0 ? p.done / secs : 0;
    const double left = rate > 0 ? (p.total - p.done) / rate : 0;
    std::fprintf(stderr, "\r\x1b[K%s: %llu/%llu (%.0f/s, %.0f s left)", label.c_str(),
                 static_cast<unsigned long long>(p.done), static_cast<unsigned long long>(p.total), rate, left);
    std::fflush(stderr);
    shown_ = true;
  }
  // Prints a line above the status line.
  void log(const std::string& line) {
    std::fprintf(stderr, "%s%s\n", shown_ ? "\r\x1b[K" : "", line.c_str());
    shown_ = false;
  }
  void finish() {
    if (shown_) std::fputs("\r\x1b[K", stderr);
    shown_ = false;
  }

 private:
  using Clock = std::chrono::steady_clock;
  bool enabled_;
  bool shown_ = false;
  std::string label_;
  Clock::time_point start_{}, drawn_{};
};

}  // namespace

int reproduce_command(const Args& args) {
  StudyOptions options;
  options.cache_dir = "reports/out/cache";
  std::string out_dir = "reports/out";
  bool quick = false, n_given = false, figures = true;
  std::vector<std::string> kernel_names;
  const char* const me = "fcstudy reproduce";

  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string* {
      if (i + 1 >= args.size()) {
        std::fprintf(stderr, "%s: %s needs a value (see --help)\n", me, a.c_str());
        return nullptr;
      }
      return &args[++i];
    };
    auto bad = [&](const std::string& v, const char* what) {
      std::fprintf(stderr, "%s: bad value '%s' for %s: %s\n", me, v.c_str(), a.c_str(), what);
      return kExitBadInput;
    };
    long long x = 0;
    if (a == "--help" || a == "-h") {
      std::fputs(kHelp, stdout);
      return kExitOk;
    } else if (a == "--quick") {
      quick = true;
    } else if (a == "--no-figures") {
      figures = false;
    } else if (a == "--no-cache") {
      options.cache_dir.clear();
    } else if (a == "--out" || a == "--cache" || a == "--objects" || a == "--mu" || a == "--n" || a == "--seed" ||
               a == "--kernels" || a == "--threads" || a == "--repeat") {
      const std::string* v = value();
      if (!v) return kExitBadInput;
      if (a == "--out") {
        if (v->empty()) return bad(*v, "empty directory");
        out_dir = *v;
      } else if (a == "--cache") {
        if (v->empty()) return bad(*v, "empty directory");
        options.cache_dir = *v;
      } else if (a == "--objects") {
        options.objects.clear();
        for (const std::string& name : split_list(*v)) {
          if (!find_test_object(name)) {
            std::string known;
            for (const TestObject& o : test_objects()) known += (known.empty() ? "" : ", ") + o.name;
            std::fprintf(stderr, "%s: unknown object '%s' (known: %s; a letter or the short name also works)\n", me,
                         name.c_str(), known.c_str());
            return kExitBadInput;
          }
          options.objects.push_back(name);
        }
      } else if (a == "--mu") {
        options.mus.clear();
        for (const std::string& t : split_list(*v)) {
          std::string why;
          const auto q = parse_rational(t, &why);
          if (!q) return bad(t, why.c_str());
          if (*q <= 0) return bad(t, "a friction coefficient must be > 0");
          options.mus.push_back(*q);
        }
      } else if (a == "--n") {
        if (!parse_count(*v, 3, 5000, x)) return bad(*v, "an integer from 3 to 5000");
        options.n = static_cast<int>(x);
        n_given = true;
      } else if (a == "--seed") {
        if (!parse_count(*v, 0, 0x7fffffffffffffffLL, x)) return bad(*v, "a non-negative integer");
        options.seed = static_cast<std::uint64_t>(x);
      } else if (a == "--kernels") {
        kernel_names = split_list(*v);
      } else if (a == "--threads") {
        if (!parse_count(*v, 1, 1024, x)) return bad(*v, "an integer from 1 to 1024");
        options.threads = static_cast<int>(x);
      } else if (a == "--repeat") {
        if (!parse_count(*v, 1, 100, x)) return bad(*v, "an integer from 1 to 100");
        options.timing_passes = static_cast<int>(x);
      }
    } else {
      std::fprintf(stderr, "%s: unknown option '%s' (see --help)\n", me, a.c_str());
      return kExitBadInput;
    }
  }
  if (quick && !n_given) options.n = kQuickN;
  if (!kernel_names.empty()) {
    bool has_ns = false;
    for (const std::string& k : kernel_names) has_ns = has_ns || k == "ns" || k == "NS" || k == "Ns";
    if (!has_ns && find_kernel("ns")) kernel_names.insert(kernel_names.begin(), "ns");
    try {
      options.kernels = study_kernels(kernel_names);
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "%s: %s\n", me, e.what());
      return kExitBadInput;
    }
  }

  ProgressLine progress;
  StudyCallbacks callbacks;
  callbacks.progress = [&](const StudyProgress& p) { progress.update(p); };
  callbacks.log = [&](const std::string& line) { progress.log(line); };

  StudyResult result;
  try {
    result = run_study(options, callbacks);
    progress.finish();
  } catch (const std::invalid_argument& e) {
    progress.finish();
    std::fprintf(stderr, "%s: %s\n", me, e.what());
    return kExitBadInput;
  }

  std::ostringstream tables;
  write_markdown_tables(tables, result);
  write_comparison_text(tables, result);
  std::fputs(tables.str().c_str(), stdout);
  std::fflush(stdout);

  const OutputFiles files = write_study_outputs(result, out_dir, figures);
  for (const std::string& f : files.written) std::fprintf(stderr, "wrote %s\n", f.c_str());
  const StudyCounters& c = result.counters;
  std::fprintf(stderr,
               "reproduce: %zu cases, %d contacts each, %d thread%s, %.1f s; exact evaluations %llu, cache hits "
               "%llu, misses %llu, rebuilt %llu; rounded-input evaluations %llu\n",
               result.cases.size(), result.n, result.threads, result.threads == 1 ? "" : "s", result.wall_s,
               static_cast<unsigned long long>(c.exact_evaluations), static_cast<unsigned long long>(c.cache_hits),
               static_cast<unsigned long long>(c.cache_misses), static_cast<unsigned long long>(c.cache_rebuilds),
               static_cast<unsigned long long>(c.rounded_evaluations));
  return kExitOk;
}

}  // namespace fc::cli
