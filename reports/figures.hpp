// The study's figures, as SVG (support/svg.hpp):
//   1. objects.svg         each object with its sampled contacts and inward normals
//   2. time_ratio.svg      each kernel's time as % of NS, mean over the objects, per mu
//   3. errors.svg          each kernel's error count per object, per mu (log scale)
//   4. wrong_KERNEL.svg    for each kernel that errs, one of its wrong grasps drawn
//                          twice: on the object with its three friction cones, and
//                          in NS's force-dual plane about contact 0 (dual points
//                          (fx/tau, fy/tau), points at infinity as arrows at the
//                          border, the hull of the four same-sign points and the
//                          segment, exactly as ns_dual_configuration gives them)
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "reports/study.hpp"
#include "support/svg.hpp"

namespace fc {

Svg objects_figure(const StudyResult& r);
Svg time_ratio_figure(const StudyResult& r);
Svg errors_figure(const StudyResult& r);
// `triple` is a triple index of case `c` on which `kernel` disagrees with the
// exact verdict.
Svg wrong_grasp_figure(const CaseResult& c, const std::string& kernel, std::uint64_t triple);

// Writes the figures into `dir` (created if needed); returns the paths.
// Throws std::runtime_error if a file cannot be written.
std::vector<std::string> write_figures(const StudyResult& r, const std::string& dir);

}  // namespace fc
