// The finding files of a campaign: every disagreement as a .grasps line with
// its exact expected verdict, followed by a tag comment that says where it
// came from and what the build said:
//
//   x1 y1 nx1 ny1 ... mu 0  # found family=near index=123 got=1 .
//   x1 y1 nx1 ny1 ... mu 0  # shrunk family=near index=123 got=1 bits=812->96 .
//
// The files are ordinary .grasps files (fcstudy classify reads them, the tag
// is a comment); those of a spatial campaign are .grasps3 files
// (disagreements.grasps3, shrunk.grasps3: fcstudy classify3d reads them),
// with the same tags. The final " ." marks a complete line: a line cut short by a
// kill has none, and readers drop it (it is found again on resume).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "corpus/grasp.hpp"
#include "kernels/evaluate.hpp"

namespace fc {

struct FindingTag {
  std::string kind;    // "found" or "shrunk"
  std::string family;  // FamilySpec::name()
  std::uint64_t index = 0;
  Verdict got = Verdict::Undecided;
  std::string extra;   // e.g. "bits=812->96", or ""
};

// One line, ending in '\n'. g.expected must be set (the exact verdict).
std::string format_finding(const Grasp& g, const FindingTag& tag);
// The same for a grasp line of either dimension (with its exact verdict, no newline).
std::string format_finding(const std::string& grasp_line, const FindingTag& tag);

struct FindingLine {
  std::string text;  // the whole line, without its newline
  FindingTag tag;
};

// The complete tagged lines of a finding file, in file order; comment
// lines, blank lines and incomplete lines are skipped. A missing file has
// none. Throws std::runtime_error if the file exists but cannot be read.
std::vector<FindingLine> read_findings(const std::string& path);
// The same, a line counting as a grasp line iff is_grasp_line(line) (for
// the lines of another dimension than the planar .grasps).
std::vector<FindingLine> read_findings(const std::string& path,
                                       const std::function<bool(std::string_view)>& is_grasp_line);

}  // namespace fc
