// The 3D study's figures (SVG, support/svg.hpp), in the 2D figures' style:
//   objects3d.svg         each object as a shaded projection of its mesh, with
//                         its contacts (front-facing ones) and their normals;
//   time_ratios3d.svg     each method's Table V time over ns double, per object;
//   pruning_funnel3d.svg  pairs, kept pairs, candidate, tested and
//                         force-closure triples of Table VI, per object;
//   wrong3d_METHOD.svg    for each method that errs, one wrong triple drawn in
//                         3D with its cones and in its contact plane with the
//                         planar slices of the cones.
#pragma once

#include <string>
#include <vector>

#include "reports/3d/study3d.hpp"

namespace fc {

// Writes the figures into `dir` (created if needed); returns their paths.
std::vector<std::string> write_figures3d(const Study3Result& r, const std::string& dir);

}  // namespace fc
