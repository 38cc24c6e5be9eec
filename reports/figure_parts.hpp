// What the study's figures share: text and line styles, a data-to-pixel
// view with equal scales, a bounding box, and a case's object outline
// (namespace fc::figure: generic names, for the figure files only).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "reports/study.hpp"
#include "support/svg.hpp"

namespace fc::figure {

SvgTextStyle text_style(double size, const std::string& anchor = "start", bool bold = false);
SvgStyle stroke(const std::string& colour, double width = 1, const std::string& fill = "none", double opacity = 1);
SvgStyle filled(const std::string& colour, double opacity = 1);

// Data -> pixels with equal scales on both axes, y up, the box fitted into
// the panel [px, px + pw] x [py, py + ph].
struct View {
  double x0 = 0, y0 = 0, scale = 1;  // data point (x0, y0) -> pixel (cx, cy)
  double cx = 0, cy = 0;
  double px = 0, py = 0, pw = 1, ph = 1;

  static View fit(double xmin, double xmax, double ymin, double ymax, double px, double py, double pw, double ph) {
    View v;
    v.px = px, v.py = py, v.pw = pw, v.ph = ph;
    double dx = xmax - xmin, dy = ymax - ymin;
    if (!(dx > 0)) dx = 1;
    if (!(dy > 0)) dy = 1;
    v.scale = std::min(pw / dx, ph / dy);
    v.x0 = (xmin + xmax) / 2;
    v.y0 = (ymin + ymax) / 2;
    v.cx = px + pw / 2;
    v.cy = py + ph / 2;
    return v;
  }
  double X(double x) const { return cx + (x - x0) * scale; }
  double Y(double y) const { return cy - (y - y0) * scale; }
  SvgPoint P(double x, double y) const { return {X(x), Y(y)}; }
};

struct Box {
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  void add(double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    xmin = std::min(xmin, x), xmax = std::max(xmax, x);
    ymin = std::min(ymin, y), ymax = std::max(ymax, y);
  }
  bool empty() const { return !(xmax >= xmin); }
  void pad(double f) {
    const double dx = std::max(xmax - xmin, 1e-12), dy = std::max(ymax - ymin, 1e-12);
    const double d = std::max(dx, dy);
    xmin -= f * d, xmax += f * d, ymin -= f * d, ymax += f * d;
  }
};

// The outline of the case's object (if it is one of the test objects), its
// points and its contacts added to `box`.
std::vector<std::pair<double, double>> case_outline(const CaseResult& c, Box& box);

// The diagonal of a box: the length the figures scale normals and cones to.
double case_diameter(const Box& b);

}  // namespace fc::figure
