// A tiny SVG 1.1 writer for the study's figures: lines, polylines, polygons,
// circles, rectangles, text, groups with clipping, and axes with linear or
// logarithmic scales. No dependencies; the output is a standalone document
// that browsers, rsvg-convert and ImageMagick render.
//
// Coordinates are pixels, y downwards (SVG's convention); Axis maps data
// values to pixels. An element with a non-finite coordinate is dropped (and
// counted in skipped()), so a NaN never reaches the file.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace fc {

struct SvgStyle {
  std::string stroke = "black";  // "none" for no outline
  double stroke_width = 1;
  std::string fill = "none";
  double opacity = 1;        // applies to fill and stroke
  std::string dash;          // stroke-dasharray, e.g. "4 2"
};

struct SvgTextStyle {
  double size = 12;
  std::string anchor = "start";  // start, middle, end
  std::string fill = "black";
  bool bold = false;
  double rotate = 0;  // degrees, about the anchor point
  std::string family = "sans-serif";
};

using SvgPoint = std::pair<double, double>;

class Svg {
 public:
  Svg(double width, double height);

  double width() const { return width_; }
  double height() const { return height_; }

  void line(double x1, double y1, double x2, double y2, const SvgStyle& s = {});
  void polyline(const std::vector<SvgPoint>& pts, const SvgStyle& s = {});
  void polygon(const std::vector<SvgPoint>& pts, const SvgStyle& s = {});
  void circle(double cx, double cy, double r, const SvgStyle& s = {});
  void rect(double x, double y, double w, double h, const SvgStyle& s = {});
  void text(double x, double y, const std::string& content, const SvgTextStyle& s = {});
  // An arrow from (x1, y1) to (x2, y2) with a filled head at the end.
  void arrow(double x1, double y1, double x2, double y2, const SvgStyle& s = {}, double head = 8);

  // Groups nest; a clipped group shows only what lies in the rectangle.
  void begin_group(const std::string& transform = "");
  void begin_clipped_group(double x, double y, double w, double h);
  void end_group();
  void comment(const std::string& text);

  std::size_t skipped() const { return skipped_; }
  // The document; throws std::logic_error if a group is still open.
  std::string str() const;
  // Writes str() to `path`; false on an I/O error.
  bool save(const std::string& path) const;

  static std::string escape(const std::string& text);  // & < > " '
  static std::string number(double v);                  // short fixed form

 private:
  static std::string style_attrs(const SvgStyle& s);
  static std::string points_attr(const std::vector<SvgPoint>& pts);
  bool finite(std::initializer_list<double> v);

  double width_, height_;
  std::string defs_, body_;
  int open_groups_ = 0;
  int clip_ids_ = 0;
  std::size_t skipped_ = 0;
};

// A scale from data values [lo, hi] to pixels [px_lo, px_hi] (px_hi may be
// smaller than px_lo, as for a y axis). log: base 10, lo > 0.
struct Axis {
  double lo = 0, hi = 1;
  double px_lo = 0, px_hi = 1;
  bool log = false;

  double operator()(double v) const;
  // Round tick values inside [lo, hi]: powers of ten for a log axis, 1-2-5
  // steps (about `target` of them) for a linear one.
  std::vector<double> ticks(int target = 6) const;
};

// A tick label: 1, 2.5, 10, 1k, 20k, 1M ...
std::string tick_label(double v);

// Draws an x axis line at pixel row y_px with ticks and labels (labels below).
void draw_x_axis(Svg& svg, const Axis& x, double y_px, const std::string& title);
// Draws a y axis line at pixel column x_px with ticks, labels and grid lines
// across to x_right.
void draw_y_axis(Svg& svg, const Axis& y, double x_px, double x_right, const std::string& title);

}  // namespace fc
