// The line machinery every corpus reader shares (`.grasps`, `.grasps3`; the
// input contract: docs/input.md): one record a line, `#` starts a comment to
// the end of the line, blank and comment-only lines are ignored, tokens are
// separated by spaces or tabs, a line may end in CRLF, a UTF-8 byte order
// mark at the very start of a file is skipped, and a NUL byte or invalid
// UTF-8 anywhere in a line (comments included) makes the line bad. Every bad
// line becomes one ReadError naming `file:line: reason`; nothing is silently
// skipped. Kept in one place so that the readers cannot drift apart in what
// they accept or in how their messages read.
#pragma once

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <functional>
#include <istream>
#include <new>
#include <ostream>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace fc {

struct ReadError {
  std::string file;
  std::size_t line;  // 1-based; 0 for an error about the whole file
  std::string reason;
  // "file:line: reason", or "file: reason" when line is 0.
  std::string message() const;
};

// One grasp line or one bad line of a file, in file order.
struct ReadEntry {
  std::size_t line_number;
  bool is_grasp;      // chooses the vector `index` points into:
  std::size_t index;  // the result's grasps if is_grasp, else its errors
};

namespace line_reader {

struct Token {
  std::string_view text;
  std::size_t column;  // 1-based byte column in the line as the file has it
};

// Checks one line (without its newline; a trailing CR is allowed) and splits
// it into tokens. `column_base` is the number of bytes before `line` in the
// file's line (the byte order mark), so columns are the file's. A NUL byte or
// invalid UTF-8 gives nullopt and the reason in *why; a blank or comment-only
// line gives an empty vector.
std::optional<std::vector<Token>> split_line(std::string_view line, std::size_t column_base,
                                             std::string* why);
// As split_line, into `tokens` (cleared first; its capacity is reused, so a
// parser that keeps one vector per thread allocates nothing per line).
bool split_line_into(std::string_view line, std::size_t column_base, std::vector<Token>& tokens,
                     std::string* why);

// Offset of the first byte that does not start a well-formed UTF-8 sequence
// (overlong forms, surrogates and code points above U+10FFFF are rejected),
// or npos when all of `s` is valid.
std::size_t first_invalid_utf8(std::string_view s);

// A token as a message shows it: quoted, at most 40 bytes, cut on a
// character boundary, control bytes escaped so a message stays one line.
std::string quote(std::string_view token);

// Whether a first token made of letters names a line kind (one this reader
// may not know: an extension from a newer writer, or a typo) rather than a
// bad number; nan and inf are numbers the number parser names itself.
bool is_unknown_keyword(std::string_view token);

// "wrong number of tokens: found F<where>, expected V (<layout>) or V+1
// (with the expected verdict 0 or 1)".
std::string wrong_token_count(std::size_t found, const std::string& where, std::size_t values,
                              const std::string& layout);

// "bad number in token N (<field>, column C) '<text>': <reason>".
std::string bad_number(std::size_t token_number, const std::string& field, const Token& t,
                       const std::string& reason);

// The optional last token, the exact verdict: strictly the characters 0 or 1
// (a verdict, not a number to round). False, with the reason in *why, for
// anything else.
bool parse_expected_verdict(const Token& t, std::size_t token_number, bool* verdict,
                            std::string* why);

// The lines of a stream in chunks, for readers that parse many lines at once
// (in parallel: corpus/stream_reader.hpp). Line numbers are 1-based, the byte
// order mark is removed from line 1 (column_base says how many bytes went),
// the trailing CR is kept for split_line. getline grows its string as needed,
// so a line of any length is read whole, in time linear in its length; the
// strings of a chunk keep their capacity for the next one.
class LineChunker {
 public:
  explicit LineChunker(std::istream& in) : in_(in) {}
  // Reads the next lines: up to max_lines, fewer at the end of the stream or
  // once the chunk holds max_bytes. Returns how many (0: the stream is done).
  std::size_t next(std::size_t max_lines, std::size_t max_bytes = SIZE_MAX);
  std::size_t size() const { return count_; }
  std::size_t line_number(std::size_t i) const { return first_ + i; }
  std::string_view line(std::size_t i) const {
    return std::string_view(lines_[i]).substr(column_base(i));
  }
  std::size_t column_base(std::size_t i) const { return first_ + i == 1 ? bom_ : 0; }
  std::size_t lines_read() const { return first_ + count_ - 1; }
  std::uint64_t bytes_read() const { return bytes_; }  // newlines included
  // Whether the stream failed (not just ended); meaningful once next() gave 0.
  bool read_error() const { return in_.bad(); }

 private:
  std::istream& in_;
  std::vector<std::string> lines_;
  std::size_t first_ = 1, count_ = 0, bom_ = 0;
  std::uint64_t bytes_ = 0;
};

// Calls on_line(number, line, column_base) for every line of `in`, as
// LineChunker reads them. Returns the number of lines; *read_error tells
// whether the stream failed (not just ended).
std::size_t for_each_line(std::istream& in,
                          const std::function<void(std::size_t, std::string_view, std::size_t)>& on_line,
                          bool* read_error);

// The one error about a whole stream a reader adds after its lines: the
// stream failed ("read error after line N"), or it had no grasp line and no
// bad line ("no grasps"); nullopt otherwise.
std::optional<ReadError> whole_stream_error(const std::string& name, bool read_error, std::size_t lines,
                                            std::size_t grasp_and_bad_lines);

// Opens `path` for reading in binary (CRLF is the reader's business). False,
// with a one-line reason in *why, for a missing file, a directory, no
// permission.
bool open_corpus_file(const std::string& path, std::ifstream& in, std::string* why);

// Writes `text` as comment lines: each of its lines prefixed by "# " ("#"
// alone for an empty line); nothing for an empty text.
void write_comment(std::ostream& out, const std::string& text);

// The whole-stream loop of a reader. `parse(line, column_base, &why, &blank)`
// returns the line's grasp or nullopt (a blank line, or a bad one with its
// reason); a std::bad_alloc inside it makes the line bad ("out of memory").
// `Result` has `grasps` (elements built from {grasp, line number}), `errors`
// (ReadError) and `entries` (ReadEntry), as the readers' ReadResult types.
// After the lines: one line-0 error if the stream failed, or if the file has
// no grasp line and no bad line at all ("no grasps").
template <class Result, class Parse>
Result read_lines(std::istream& in, const std::string& name, Parse parse) {
  Result r;
  bool read_error = false;
  const std::size_t lines = for_each_line(
      in,
      [&](std::size_t number, std::string_view line, std::size_t column_base) {
        std::string why;
        bool blank = false;
        decltype(parse(line, column_base, &why, &blank)) g;
        try {
          g = parse(line, column_base, &why, &blank);
        } catch (const std::bad_alloc&) {
          why = "out of memory";
        }
        if (blank) return;
        if (g) {
          r.entries.push_back({number, true, r.grasps.size()});
          r.grasps.push_back({std::move(*g), number});
        } else {
          r.entries.push_back({number, false, r.errors.size()});
          r.errors.push_back({name, number, std::move(why)});
        }
      },
      &read_error);
  if (std::optional<ReadError> e = whole_stream_error(name, read_error, lines, r.entries.size()))
    r.errors.push_back(std::move(*e));
  return r;
}

// A reader's file entry point: `read(stream, path)` on the opened file, or a
// Result holding the one line-0 error that says why it could not be opened.
template <class Result, class Read>
Result read_file(const std::string& path, Read read) {
  std::ifstream in;
  std::string why;
  if (!open_corpus_file(path, in, &why)) {
    Result r;
    r.errors.push_back({path, 0, std::move(why)});
    return r;
  }
  return read(in, path);
}

}  // namespace line_reader
}  // namespace fc
