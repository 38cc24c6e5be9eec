#include "corpus/line_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <filesystem>

namespace fc {

std::string ReadError::message() const {
  if (line == 0) return file + ": " + reason;
  return file + ":" + std::to_string(line) + ": " + reason;
}

namespace line_reader {
namespace {

constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";
constexpr std::size_t kQuoteLimit = 40;  // bytes of a bad token shown in a message

// Tokens are separated by spaces and tabs only; everything from '#' on is a
// comment, even directly after a token ("1#note" is the token "1").
void tokenize(std::string_view line, std::size_t column_base, std::vector<Token>& tokens) {
  tokens.clear();
  std::size_t i = 0;
  const std::size_t end = std::min(line.find('#'), line.size());
  while (i < end) {
    while (i < end && (line[i] == ' ' || line[i] == '\t')) ++i;
    if (i == end) break;
    const std::size_t start = i;
    while (i < end && line[i] != ' ' && line[i] != '\t') ++i;
    tokens.push_back({line.substr(start, i - start), column_base + start + 1});
  }
}

}  // namespace

std::size_t first_invalid_utf8(std::string_view s) {
  auto cont = [&](std::size_t i) {
    return i < s.size() && (static_cast<unsigned char>(s[i]) & 0xC0) == 0x80;
  };
  std::size_t i = 0;
  while (i < s.size()) {
    // Eight ASCII bytes at a time (no high bit set): the common case.
    if (i + 8 <= s.size()) {
      std::uint64_t word;
      std::memcpy(&word, s.data() + i, sizeof word);
      if ((word & 0x8080808080808080ULL) == 0) {
        i += 8;
        continue;
      }
    }
    const auto b = static_cast<unsigned char>(s[i]);
    if (b < 0x80) {
      ++i;
      continue;
    }
    std::size_t length = 0;
    unsigned char lo = 0x80, hi = 0xBF;  // allowed range of the second byte
    if (b >= 0xC2 && b <= 0xDF) {
      length = 2;
    } else if (b >= 0xE0 && b <= 0xEF) {
      length = 3;
      if (b == 0xE0) lo = 0xA0;  // overlong
      if (b == 0xED) hi = 0x9F;  // UTF-16 surrogates
    } else if (b >= 0xF0 && b <= 0xF4) {
      length = 4;
      if (b == 0xF0) lo = 0x90;  // overlong
      if (b == 0xF4) hi = 0x8F;  // above U+10FFFF
    } else {
      return i;
    }
    if (i + 1 >= s.size()) return i;
    const auto second = static_cast<unsigned char>(s[i + 1]);
    if (second < lo || second > hi) return i;
    for (std::size_t k = 2; k < length; ++k)
      if (!cont(i + k)) return i;
    i += length;
  }
  return std::string_view::npos;
}

std::optional<std::vector<Token>> split_line(std::string_view line, std::size_t column_base,
                                             std::string* why) {
  std::optional<std::vector<Token>> tokens(std::in_place);
  if (!split_line_into(line, column_base, *tokens, why)) tokens.reset();
  return tokens;
}

bool split_line_into(std::string_view line, std::size_t column_base, std::vector<Token>& tokens,
                     std::string* why) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);  // CRLF
  // Checked over the whole line, comment included: a NUL or a broken byte
  // means the file is not the text it claims to be.
  if (const std::size_t nul = line.find('\0'); nul != std::string_view::npos) {
    if (why) *why = "NUL byte at column " + std::to_string(column_base + nul + 1);
    return false;
  }
  if (const std::size_t bad = first_invalid_utf8(line); bad != std::string_view::npos) {
    if (why) *why = "invalid UTF-8 at column " + std::to_string(column_base + bad + 1);
    return false;
  }
  tokenize(line, column_base, tokens);
  return true;
}

std::string quote(std::string_view token) {
  std::size_t cut = token.size();
  if (cut > kQuoteLimit) {
    cut = kQuoteLimit;
    while (cut > 0 && (static_cast<unsigned char>(token[cut]) & 0xC0) == 0x80) --cut;
  }
  std::string out = "'";
  for (std::size_t i = 0; i < cut; ++i) {
    const auto u = static_cast<unsigned char>(token[i]);
    if (u < 0x20 || u == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", u);
      out += buf;
    } else {
      out += token[i];
    }
  }
  out += cut < token.size() ? "'... (" + std::to_string(token.size()) + " bytes)" : "'";
  return out;
}

bool is_unknown_keyword(std::string_view t) {
  auto letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
  if (t.empty() || !letter(t[0])) return false;
  for (char c : t)
    if (!letter(c) && !(c >= '0' && c <= '9') && c != '_') return false;
  std::string lowered(t);
  for (char& c : lowered)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  for (const char* word : {"nan", "inf", "infinity", "snan", "qnan"})
    if (lowered == word) return false;
  return true;
}

std::string wrong_token_count(std::size_t found, const std::string& where, std::size_t values,
                              const std::string& layout) {
  return "wrong number of tokens: found " + std::to_string(found) + where + ", expected " +
         std::to_string(values) + " (" + layout + ") or " + std::to_string(values + 1) +
         " (with the expected verdict 0 or 1)";
}

std::string bad_number(std::size_t token_number, const std::string& field, const Token& t,
                       const std::string& reason) {
  return "bad number in token " + std::to_string(token_number) + " (" + field + ", column " +
         std::to_string(t.column) + ") " + quote(t.text) + ": " + reason;
}

bool parse_expected_verdict(const Token& t, std::size_t token_number, bool* verdict,
                            std::string* why) {
  if (t.text != "0" && t.text != "1") {
    if (why)
      *why = "expected verdict (token " + std::to_string(token_number) + ", column " +
             std::to_string(t.column) + ") must be 0 or 1, got " + quote(t.text);
    return false;
  }
  *verdict = t.text == "1";
  return true;
}

std::size_t LineChunker::next(std::size_t max_lines, std::size_t max_bytes) {
  first_ += count_;
  count_ = 0;
  std::size_t bytes = 0;
  while (count_ < max_lines && bytes < max_bytes) {
    if (lines_.size() == count_) lines_.emplace_back();
    std::string& line = lines_[count_];
    if (!std::getline(in_, line)) break;
    if (first_ + count_ == 1 && std::string_view(line).substr(0, kByteOrderMark.size()) == kByteOrderMark)
      bom_ = kByteOrderMark.size();
    bytes += line.size() + 1;
    ++count_;
  }
  bytes_ += bytes;
  return count_;
}

std::size_t for_each_line(std::istream& in,
                          const std::function<void(std::size_t, std::string_view, std::size_t)>& on_line,
                          bool* read_error) {
  LineChunker lines(in);
  while (lines.next(1)) on_line(lines.line_number(0), lines.line(0), lines.column_base(0));
  if (read_error) *read_error = lines.read_error();
  return lines.lines_read();
}

std::optional<ReadError> whole_stream_error(const std::string& name, bool read_error, std::size_t lines,
                                            std::size_t grasp_and_bad_lines) {
  if (read_error) return ReadError{name, 0, "read error after line " + std::to_string(lines)};
  if (grasp_and_bad_lines == 0) return ReadError{name, 0, "no grasps"};
  return std::nullopt;
}

void write_comment(std::ostream& out, const std::string& text) {
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string_view line = std::string_view(text).substr(start, end - start);
    out << (line.empty() ? "#" : "# ") << line << '\n';
    start = end + 1;
  }
}

bool open_corpus_file(const std::string& path, std::ifstream& in, std::string* why) {
  std::error_code ec;
  // An ifstream opens a directory and then reads it as empty, which would
  // come out as "no grasps"; say what is really wrong.
  if (std::filesystem::is_directory(path, ec)) {
    if (why) *why = "cannot read: is a directory";
    return false;
  }
  errno = 0;
  in.open(path, std::ios::binary);
  if (!in.is_open()) {
    if (why) *why = std::string("cannot open: ") + (errno ? std::strerror(errno) : "unknown error");
    return false;
  }
  return true;
}

}  // namespace line_reader
}  // namespace fc
