// A corpus file read as a stream of chunks whose lines are parsed in
// parallel, each line's outcome handed over in file order. The meaning of a
// line is the per-line parser's (the same one read_grasps and read_grasps3
// call, docs/input.md); only the memory differs: a chunk's lines and grasps
// at a time instead of the whole file's, so a caller that keeps a verdict
// byte per line (fcstudy classify) reads a file of any length in bounded
// memory. The whole-stream error ("no grasps", "read error after line N")
// comes last, exactly as the collecting readers add it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <istream>
#include <new>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "corpus/line_reader.hpp"
#include "support/parallel.hpp"

namespace fc {

// One grasp line or one bad line (blank lines are not handed over). The
// outcomes of a chunk are reused for the next one, so a parser that writes
// into `grasp` in place reuses its memory.
template <class G>
struct LineOutcome {
  std::size_t line_number = 0;  // 1-based
  bool is_grasp = false;        // else a bad line
  G grasp;                      // a grasp line's grasp (unspecified for a bad line)
  std::string why;              // a bad line's reason
  bool blank = false;           // internal: blank lines are skipped
};

struct StreamOptions {
  int threads = 0;                   // 0: every hardware thread
  std::size_t chunk_lines = 1 << 14;  // a chunk's lines at most ...
  std::size_t chunk_bytes = 16 << 20;  // ... and its bytes (a line of 1 GB is still one chunk)
};

struct StreamSummary {
  std::size_t lines = 0;       // every line of the stream, blank ones included
  std::size_t grasps = 0;      // grasp lines
  std::size_t bad_lines = 0;
  std::uint64_t bytes = 0;     // read so far
  // The one error about the whole stream (line 0), if any, as
  // line_reader::whole_stream_error gives it.
  std::optional<ReadError> stream_error;
};

// Reads `in` to its end. `parse(line, column_base, G& out, &why, &blank)`,
// true for a grasp line, is the per-line parser (parse_grasp_file_line,
// parse_grasp3_file_line; it must be safe to call from several threads at
// once on different grasps, as they are); a std::bad_alloc in it
// makes that line bad ("out of memory"), as in line_reader::read_lines.
// `on_line(LineOutcome<G>&)` is called on the calling thread for each grasp
// line and bad line, in file order (it may move the grasp out); `on_chunk(
// const StreamSummary&)` after each chunk, for progress. The summary's
// stream_error is set once the stream is done. `on_parsed(outcomes, n)`, if
// given, sees a chunk's n outcomes once they are all parsed and before any
// is handed to on_line (blank lines included, marked): the place for work on
// the whole chunk at once, such as classifying its grasps as one batch.
struct NoParsedHook {
  template <class Outcome>
  void operator()(std::vector<Outcome>&, std::size_t) const {}
};

template <class G, class Parse, class OnLine, class OnChunk, class OnParsed = NoParsedHook>
StreamSummary stream_lines(std::istream& in, const std::string& name, Parse parse, OnLine on_line,
                           OnChunk on_chunk, const StreamOptions& options = {}, OnParsed on_parsed = {}) {
  constexpr std::size_t kBlock = 64;  // lines a parallel item parses: the OpenMP overhead stays small
  const int threads = resolve_thread_count(options.threads);
  line_reader::LineChunker chunker(in);
  std::vector<LineOutcome<G>> outcomes;
  StreamSummary summary;
  while (const std::size_t n = chunker.next(options.chunk_lines, options.chunk_bytes)) {
    if (outcomes.size() < n) outcomes.resize(n);
    parallel_sum((n + kBlock - 1) / kBlock, threads, [&](std::size_t block) -> std::uint64_t {
      const std::size_t end = std::min(n, (block + 1) * kBlock);
      for (std::size_t i = block * kBlock; i < end; ++i) {
        LineOutcome<G>& o = outcomes[i];
        o.line_number = chunker.line_number(i);
        o.why.clear();
        o.blank = false;
        try {
          o.is_grasp = parse(chunker.line(i), chunker.column_base(i), o.grasp, &o.why, &o.blank);
        } catch (const std::bad_alloc&) {
          o.is_grasp = false;
          o.blank = false;
          o.why = "out of memory";
        }
      }
      return 0;
    });
    on_parsed(outcomes, n);
    for (std::size_t i = 0; i < n; ++i) {
      LineOutcome<G>& o = outcomes[i];
      if (o.blank) continue;
      ++(o.is_grasp ? summary.grasps : summary.bad_lines);
      on_line(o);
    }
    summary.lines = chunker.lines_read();
    summary.bytes = chunker.bytes_read();
    on_chunk(static_cast<const StreamSummary&>(summary));
  }
  summary.lines = chunker.lines_read();
  summary.stream_error = line_reader::whole_stream_error(name, chunker.read_error(), summary.lines,
                                                         summary.grasps + summary.bad_lines);
  return summary;
}

}  // namespace fc
