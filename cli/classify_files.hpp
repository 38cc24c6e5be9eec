// The loop `fcstudy classify` and `fcstudy classify3d` share: every file is
// read (a bad line anywhere means no verdict anywhere, unless --keep-going,
// which prints '!' for it), then one verdict character a grasp line is
// printed, in input order, with a progress line on long inputs and the
// --stats counters on stderr. Errors go to stderr as they are found, in file
// order, each file's whole-file error (if any) after its lines.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <utility>
#include <vector>

#include "cli/commands.hpp"
#include "cli/progress.hpp"
#include "corpus/line_reader.hpp"
#include "corpus/stream_reader.hpp"
#include "kernels/batch/force_closure_batch.hpp"
#include "kernels/registry.hpp"

namespace fc::cli {

struct ClassifyRun {
  const char* me;  // "classify", "classify3d": names the command in messages
  bool stats = false;
  bool keep_going = false;
  std::string kernel, precision;  // for --stats
  // Verdicts computed by the reading threads, one copy of the classifier
  // each (the planar kernels are pure functions of the grasp, as the fuzz
  // campaigns already rely on); else on the calling thread, in file order.
  bool parallel_verdicts = false;
  // Planar grasps only: the three-contact grasps of each parsed chunk are
  // classified as batches (kernels/batch/force_closure_batch.hpp), in
  // parallel slices; N-contact lines still go one at a time. The verdicts are
  // the one-grasp ones; only the speed differs.
  bool batch_verdicts = false;
};

// The --stats counters of several classifiers together.
inline void add_stats(ClassifyStats& into, const ClassifyStats& s) {
  into.grasps += s.grasps;
  into.force_closure += s.force_closure;
  into.undecided += s.undecided;
  into.filter.evaluations += s.filter.evaluations;
  into.filter.fallbacks += s.filter.fallbacks;
  into.library_precision_errors += s.library_precision_errors;
}

// The batch slice of a chunk: the three-contact grasps among outcomes[begin,
// end) classified at once, their verdicts written back and marked.
template <class Outcome>
void classify_slice(const ClassifyRun& run, const PrecisionChoice& precision, std::vector<Outcome>& outcomes,
                    std::size_t begin, std::size_t end, ClassifyStats& stats) {
  std::vector<const Grasp*> grasps;
  std::vector<std::size_t> where;
  for (std::size_t i = begin; i < end; ++i) {
    Outcome& o = outcomes[i];
    o.grasp.batched = false;
    if (o.blank || !o.is_grasp || o.grasp.grasp.many) continue;
    grasps.push_back(&o.grasp.grasp);
    where.push_back(i);
  }
  std::vector<Verdict> verdicts(grasps.size());
  force_closure(Span<const Grasp* const>(grasps.data(), grasps.size()), Span<Verdict>(verdicts), run.kernel,
                precision, &stats);
  for (std::size_t k = 0; k < where.size(); ++k) {
    outcomes[where[k]].grasp.verdict = verdicts[k];
    outcomes[where[k]].grasp.batched = true;
  }
}

// `G` is the file kind's grasp (Grasp, Grasp3), `parse` its per-line parser
// (parse_grasp_file_line, parse_grasp3_file_line), `classifier` the bound
// kernel (Classifier, Classifier3), copied per thread for parallel verdicts.
// Files stream through corpus/stream_reader.hpp, lines parsed
// in parallel; what is kept until the end, for the all-or-nothing rule, is
// one verdict byte a line ('!' for a bad one), never the grasps. After the
// first bad line without --keep-going nothing will be printed, so the rest is
// read for its errors only.
template <class G, class Parse, class Classifier>
int classify_files(const ClassifyRun& run, const std::vector<std::string>& files, Parse parse,
                   const Classifier& classifier) {
  if (files.empty()) {
    std::fprintf(stderr, "fcstudy %s: no input (name files, or - for standard input)\n", run.me);
    return kExitBadInput;
  }
  std::uint64_t total_bytes = 0;  // the progress line counts bytes: lines are not known before reading
  for (const std::string& f : files) {
    std::error_code ec;
    if (f != "-")
      if (const auto size = std::filesystem::file_size(f, ec); !ec) total_bytes += size;
  }
  Progress progress(run.me, total_bytes);
  std::uint64_t bytes_before = 0;  // of the files done
  bool any_error = false;
  std::string verdicts;  // one byte a grasp or bad line, in input order

  StreamOptions options;
  options.threads = resolve_thread_count(0);
  std::vector<Classifier> classifiers(run.parallel_verdicts ? options.threads : 1, classifier);
  struct Classified {
    G grasp;
    Verdict verdict = Verdict::Undecided;
    bool batched = false;  // verdict set by the chunk's batch
  };
  const bool batch = run.batch_verdicts && std::is_same<G, Grasp>::value;
  std::vector<ClassifyStats> batch_stats(options.threads);
  // Whether verdicts are still wanted: not after a bad line without
  // --keep-going. Read by the parsing threads, written only between chunks.
  bool wanted = true;
  // A kernel that does not take a line's kind (a three-contact kernel on an
  // N-contact line) throws std::invalid_argument: that line is then a bad
  // line of this run, under the same all-or-nothing rule as a bad token.
  auto classify_line = [](Classifier& c, Classified& out, std::string* why) {
    try {
      out.verdict = c.classify(out.grasp);
      return true;
    } catch (const std::invalid_argument& refused) {
      if (why) *why = refused.what();
      return false;
    }
  };
  auto parse_and_classify = [&](std::string_view line, std::size_t column_base, Classified& out,
                                std::string* why, bool* blank) {
    out.batched = false;
    if (!parse(line, column_base, out.grasp, why, blank)) return false;
    if (run.parallel_verdicts && !batch && wanted) return classify_line(classifiers[omp_get_thread_num()], out, why);
    return true;
  };
  // The chunk's slices, one batch each, in parallel.
  auto classify_chunk = [&](auto& outcomes, std::size_t n) {
    if constexpr (std::is_same<G, Grasp>::value) {
      if (!batch || !wanted) return;
      constexpr std::size_t kSlice = 2048;
      parallel_sum((n + kSlice - 1) / kSlice, options.threads, [&](std::size_t s) -> std::uint64_t {
        classify_slice(run, classifiers[0].precision(), outcomes, s * kSlice, std::min(n, (s + 1) * kSlice),
                       batch_stats[omp_get_thread_num()]);
        return 0;
      });
    }
  };
  auto report = [&](const ReadError& e) {
    progress.log(e.message());
    any_error = true;
    wanted = run.keep_going;
  };
  for (const std::string& f : files) {
    const std::string name = f == "-" ? "<stdin>" : f;
    std::ifstream file;
    std::string why;
    if (f != "-" && !line_reader::open_corpus_file(f, file, &why)) {
      report({f, 0, std::move(why)});
      continue;
    }
    std::istream& in = f == "-" ? std::cin : file;
    const StreamSummary s = stream_lines<Classified>(
        in, name, parse_and_classify,
        [&](LineOutcome<Classified>& o) {
          if (!o.is_grasp) {
            report({name, o.line_number, std::move(o.why)});
            verdicts += '!';
          } else if (!wanted) {
            verdicts += '-';  // never printed: the run prints nothing
          } else if (o.grasp.batched || (run.parallel_verdicts && !batch)) {
            verdicts += verdict_char(o.grasp.verdict);
          } else if (std::string refused; classify_line(classifiers[0], o.grasp, &refused)) {
            verdicts += verdict_char(o.grasp.verdict);
          } else {
            report({name, o.line_number, std::move(refused)});
            verdicts += '!';
          }
        },
        [&](const StreamSummary& so_far) { progress.update(bytes_before + so_far.bytes); }, options,
        classify_chunk);
    bytes_before += s.bytes;
    if (s.stream_error) report(*s.stream_error);
  }
  if (total_bytes > 0) progress.update(total_bytes);
  progress.finish();
  if (any_error && !run.keep_going) return kExitBadInput;

  std::string out;
  for (std::size_t i = 0; i < verdicts.size(); ++i) {
    out += verdicts[i];
    out += '\n';
    if (out.size() > (1u << 16)) {
      std::fwrite(out.data(), 1, out.size(), stdout);
      out.clear();
    }
  }
  std::fwrite(out.data(), 1, out.size(), stdout);
  std::fflush(stdout);

  if (run.stats) {
    ClassifyStats s;
    for (const Classifier& c : classifiers) add_stats(s, c.stats());
    for (const ClassifyStats& b : batch_stats) add_stats(s, b);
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
