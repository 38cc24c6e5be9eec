#include "fuzz/findings_file.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "corpus/grasps_io.hpp"
#include "support/integer_text.hpp"

namespace fc {

namespace {

const char* const kTagStart = "  # ";
const char* const kTagEnd = " .";

// "key=value" -> value, if the token has that key.
bool value_of(const std::string& token, const char* key, std::string& value) {
  const std::size_t n = std::strlen(key);
  if (token.size() <= n || token.compare(0, n, key) != 0 || token[n] != '=') return false;
  value = token.substr(n + 1);
  return true;
}

bool parse_tag(const std::string& line, FindingTag& tag) {
  if (line.size() < 2 || line.compare(line.size() - 2, 2, kTagEnd) != 0) return false;
  const std::size_t start = line.rfind(kTagStart);
  if (start == std::string::npos) return false;
  std::istringstream in(line.substr(start + std::strlen(kTagStart)));
  std::string kind, family, index, got, token;
  in >> kind >> family >> index >> got;
  std::string v;
  if ((kind != "found" && kind != "shrunk") || !value_of(family, "family", tag.family) ||
      !value_of(index, "index", v))
    return false;
  const std::optional<std::uint64_t> parsed_index = parse_integer<std::uint64_t>(v);
  if (!parsed_index) return false;
  tag.index = *parsed_index;
  if (!value_of(got, "got", v) || v.size() != 1) return false;
  tag.got = v == "1" ? Verdict::ForceClosure : v == "0" ? Verdict::NotForceClosure : Verdict::Undecided;
  tag.kind = kind;
  tag.extra.clear();
  while (in >> token && token != ".") tag.extra += (tag.extra.empty() ? "" : " ") + token;
  return token == ".";
}

}  // namespace

std::string format_finding(const Grasp& g, const FindingTag& tag) {
  std::ostringstream line;
  write_grasp_line(line, g);
  std::string text = line.str();
  if (!text.empty() && text.back() == '\n') text.pop_back();
  return format_finding(text, tag);
}

std::string format_finding(const std::string& grasp_line, const FindingTag& tag) {
  std::string text = grasp_line;
  text += kTagStart + tag.kind + " family=" + tag.family + " index=" + std::to_string(tag.index) +
          " got=" + verdict_char(tag.got);
  if (!tag.extra.empty()) text += " " + tag.extra;
  return text + kTagEnd + "\n";
}

std::vector<FindingLine> read_findings(const std::string& path) {
  return read_findings(path, [](std::string_view line) { return parse_grasp_line(line).has_value(); });
}

std::vector<FindingLine> read_findings(const std::string& path,
                                       const std::function<bool(std::string_view)>& is_grasp_line) {
  std::vector<FindingLine> out;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (errno == ENOENT) return out;
    throw std::runtime_error("cannot read " + path + ": " + std::strerror(errno));
  }
  std::string line;
  while (std::getline(in, line)) {
    FindingLine f;
    if (!parse_tag(line, f.tag) || !is_grasp_line(line)) continue;
    f.text = std::move(line);
    out.push_back(std::move(f));
  }
  if (in.bad()) throw std::runtime_error("error reading " + path);
  return out;
}

}  // namespace fc
