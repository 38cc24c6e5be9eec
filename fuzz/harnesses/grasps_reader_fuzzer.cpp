// libFuzzer harness: the `.grasps` reader never crashes and rejects cleanly.
// The bytes are a whole file, read by read_grasps, and each of its
// lines is also given to parse_grasp_line. Required, beyond no crash and no
// undefined behaviour:
//
//  - every line is exactly one of: a grasp, blank, or an error whose reason
//    is non-empty and one line long;
//  - read_grasps reports the same lines as parse_grasp_line, in file order,
//    with the same grasps and reasons, and a "no grasps" error exactly when
//    the file has no grasp line and no bad line;
//  - every accepted grasp survives the round trip: write_grasp_line gives one
//    line, parsing it gives the identical grasp (exact equality of every
//    number, the contact forms and the expected verdict), and writing that
//    again gives the identical text.
//
// A violation prints what went wrong and aborts, which libFuzzer reports as a
// crash and saves as an input to reproduce it with.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "corpus/grasp.hpp"
#include "corpus/grasps_io.hpp"
#include "fuzz/harnesses/plain_gmp_allocator.hpp"

namespace {

constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";
constexpr const char* kFileName = "fuzz.grasps";

[[noreturn]] void violation(const std::string& what, std::size_t line_number) {
  std::fprintf(stderr, "\n*** grasps_reader_fuzzer: line %zu: %s\n", line_number, what.c_str());
  std::abort();
}

void require(bool ok, const std::string& what, std::size_t line_number) {
  if (!ok) violation(what, line_number);
}

// A line or reason as a message shows it: a token may be 100000 bytes long.
std::string shown(std::string_view text) {
  constexpr std::size_t kShown = 300;
  if (text.size() <= kShown) return std::string(text);
  return std::string(text.substr(0, kShown)) + "... (" + std::to_string(text.size()) + " bytes)";
}

bool same_contact(const fc::Contact& a, const fc::Contact& b) {
  return a.form == b.form && a.x == b.x && a.y == b.y && a.nx == b.nx && a.ny == b.ny && a.mu == b.mu &&
         a.lx == b.lx && a.ly == b.ly && a.rx == b.rx && a.ry == b.ry;
}

bool same_grasp(const fc::Grasp& a, const fc::Grasp& b) {
  for (int i = 0; i < 3; ++i)
    if (!same_contact(a.contacts[i], b.contacts[i])) return false;
  return a.expected == b.expected;
}

std::string written_line(const fc::Grasp& g) {
  std::ostringstream out;
  fc::write_grasp_line(out, g);
  return out.str();
}

void check_round_trip(const fc::Grasp& g, std::size_t line_number) {
  const std::string text = written_line(g);
  require(!text.empty() && text.back() == '\n' && text.find('\n') == text.size() - 1,
          "write_grasp_line did not write exactly one line: " + shown(text), line_number);
  std::string why;
  const std::optional<fc::Grasp> again = fc::parse_grasp_line(std::string_view(text).substr(0, text.size() - 1), &why);
  require(again.has_value(), "the written line does not read back (" + why + "): " + shown(text), line_number);
  require(same_grasp(g, *again), "the written line reads back as another grasp: " + shown(text), line_number);
  require(written_line(*again) == text, "writing the grasp read back gives other text than: " + shown(text), line_number);
}

// The lines std::getline gives: split at '\n'; a final '\n' ends the last
// line rather than starting an empty one.
std::vector<std::string_view> lines_of(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  fc::fuzz::use_plain_allocator_for_gmp();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::istringstream in(text);
  const fc::ReadResult r = fc::read_grasps(in, kFileName);

  std::size_t entry = 0, bad_lines = 0;
  const std::vector<std::string_view> lines = lines_of(text);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::size_t number = i + 1;
    std::string_view line = lines[i];
    // The reader skips a byte order mark at the start of the file only; its
    // columns then count the mark, so reasons on that line are not compared.
    const bool after_mark = number == 1 && line.substr(0, kByteOrderMark.size()) == kByteOrderMark;
    if (after_mark) line.remove_prefix(kByteOrderMark.size());

    std::string why = "(untouched)";
    bool blank = true;
    const std::optional<fc::Grasp> g = fc::parse_grasp_line(line, &why, &blank);
    if (g) {
      require(!blank, "a grasp line is also called blank", number);
    } else if (blank) {
      require(why.empty(), "a blank line comes with a reason: " + shown(why), number);
      continue;
    } else {
      require(!why.empty() && why != "(untouched)", "a bad line has no reason", number);
      require(why.find('\n') == std::string::npos && why.find('\r') == std::string::npos,
              "a reason spans more than one line: " + shown(why), number);
    }

    require(entry < r.entries.size(), "read_grasps lost this line", number);
    const fc::ReadEntry& e = r.entries[entry++];
    require(e.line_number == number, "read_grasps reports line " + std::to_string(e.line_number) + " here", number);
    require(e.is_grasp == g.has_value(), "read_grasps and parse_grasp_line disagree on accepting it", number);
    if (g) {
      require(e.index < r.grasps.size() && r.grasps[e.index].line_number == number &&
                  same_grasp(r.grasps[e.index].grasp, *g),
              "read_grasps holds another grasp for this line", number);
      check_round_trip(*g, number);
    } else {
      ++bad_lines;
      require(e.index < r.errors.size(), "read_grasps points to no error", number);
      const fc::ReadError& err = r.errors[e.index];
      require(err.line == number && err.file == kFileName && !err.reason.empty(),
              "read_grasps holds another error for this line", number);
      require(after_mark || err.reason == why,
              "read_grasps gives reason '" + shown(err.reason) + "', parse_grasp_line '" + shown(why) + "'", number);
      require(err.message() == std::string(kFileName) + ":" + std::to_string(number) + ": " + err.reason,
              "an error message is not file:line: reason", number);
    }
  }
  require(entry == r.entries.size(), "read_grasps reports more lines than the file has", 0);
  const bool no_lines = r.entries.empty();
  require(r.errors.size() == bad_lines + (no_lines ? 1 : 0), "read_grasps has unexpected errors", 0);
  if (no_lines)
    require(r.errors.back().line == 0 && r.errors.back().reason == "no grasps", "an empty file is not 'no grasps'", 0);
  require(r.ok() == (bad_lines == 0 && !no_lines), "ok() disagrees with the errors", 0);
  return 0;
}
