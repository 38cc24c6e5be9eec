// The loop `fcstudy classify` and `fcstudy classify3d` share: read every
// file first (a bad line anywhere means no verdict anywhere, unless
// --keep-going, which prints '!' for it), then one verdict character a grasp
// line, in input order, with a progress line on long inputs and the
// --stats counters on stderr. `Reader` is the file kind's reader
// (read_grasps / read_grasps3 and their _file forms), `Classifier` the bound
// kernel (Classifier / Classifier3); both kinds' results have the same shape.
#pragma once

#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/progress.hpp"
#include "corpus/line_reader.hpp"
#include "kernels/registry.hpp"

namespace fc::cli {

struct ClassifyRun {
  const char* me;  // "classify", "classify3d": names the command in messages
  bool stats = false;
  bool keep_going = false;
  std::string kernel, precision;  // for --stats
};

template <class ReadStream, class ReadFile, class Classifier>
int classify_files(const ClassifyRun& run, const std::vector<std::string>& files, ReadStream read_stream,
                   ReadFile read_file, Classifier& classifier) {
  if (files.empty()) {
    std::fprintf(stderr, "fcstudy %s: no input (name files, or - for standard input)\n", run.me);
    return kExitBadInput;
  }
  using Result = decltype(read_file(files.front()));
  std::vector<Result> inputs;
  bool any_error = false;
  std::uint64_t total = 0;
  for (const std::string& f : files) {
    inputs.push_back(f == "-" ? read_stream(std::cin, "<stdin>") : read_file(f));
    any_error = any_error || !inputs.back().ok();
    total += inputs.back().grasps.size();
  }
  for (const Result& r : inputs)
    for (const ReadError& e : r.errors) std::fprintf(stderr, "%s\n", e.message().c_str());
  if (any_error && !run.keep_going) return kExitBadInput;

  Progress progress(run.me, total);
  std::string out;
  std::uint64_t done = 0;
  for (std::size_t f = 0; f < inputs.size(); ++f) {
    const Result& r = inputs[f];
    for (const ReadEntry& e : r.entries) {
      if (!e.is_grasp) {
        out += "!\n";
        continue;
      }
      Verdict v;
      try {
        v = classifier.classify(r.grasps[e.index].grasp);
      } catch (const std::invalid_argument& refused) {  // a line kind the kernel does not take
        std::fflush(stdout);
        std::fprintf(stderr, "%s:%zu: %s\n", files[f] == "-" ? "<stdin>" : files[f].c_str(), e.line_number,
                     refused.what());
        return kExitBadInput;
      }
      out += verdict_char(v);
      out += '\n';
      if ((++done & 0x3fff) == 0) progress.update(done);
      if (out.size() > (1u << 16)) {
        std::fwrite(out.data(), 1, out.size(), stdout);
        out.clear();
      }
    }
  }
  std::fwrite(out.data(), 1, out.size(), stdout);
  std::fflush(stdout);
  if (total > 0x3fff) progress.update(done);
  progress.finish();

  if (run.stats) {
    const ClassifyStats& s = classifier.stats();
    std::fprintf(stderr, "kernel=%s\nprecision=%s\ngrasps=%llu\nforce_closure=%llu\nundecided=%llu\n",
                 run.kernel.c_str(), run.precision.c_str(), static_cast<unsigned long long>(s.grasps),
                 static_cast<unsigned long long>(s.force_closure), static_cast<unsigned long long>(s.undecided));
    std::fprintf(stderr, "filter_fallbacks=%llu\nlibrary_precision_errors=%llu\n",
                 static_cast<unsigned long long>(s.filter.fallbacks),
                 static_cast<unsigned long long>(s.library_precision_errors));
  }
  return any_error ? kExitBadInput : kExitOk;
}

}  // namespace fc::cli
