#include "reports/sweep_writers.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "reports/sweep_labels.hpp"
#include "support/text_formats.hpp"

namespace fc {

namespace {

// Colours of the lines (Paul Tol's bright and muted schemes, distinguishable
// in print and by most colour-blind readers); dashes after the first ten.
const char* const kLineColours[] = {"#4477aa", "#ee6677", "#228833", "#ccbb44", "#66ccee",
                                    "#aa3377", "#332288", "#117733", "#882255", "#999933"};

}  // namespace

Svg sweep_figure(const SweepResult& r) {
  const double left = 80, top = 64, plot_w = 560, plot_h = 340, legend_w = 270;
  const double zero_gap = 26;  // the row for zero errors sits this far below the log part
  const double zero_row = top + plot_h + zero_gap;
  const double x_axis_row = zero_row + 16;
  const double legend_bottom = top + 32.0 * static_cast<double>(r.families.size()) + 20;
  Svg svg(left + plot_w + 30 + legend_w, std::max(x_axis_row + 60, legend_bottom));

  SvgTextStyle title;
  title.size = 15;
  title.anchor = "middle";
  title.bold = true;
  svg.text((left + plot_w) / 2 + 20, 24,
           r.config.kernel + " under mpfr:BITS: error rate against the exact verdict", title);
  SvgTextStyle sub;
  sub.size = 11;
  sub.anchor = "middle";
  svg.text((left + plot_w) / 2 + 20, 42,
           thousands(r.config.n) + " grasps a family, seed " + std::to_string(r.config.seed) +
               "; log scale, no errors on the row marked 0",
           sub);

  // Percent: the least nonzero rate, a decade below, up to the largest.
  double min_pct = 100, max_pct = 0;
  for (const SweepFamilyResult& f : r.families)
    for (const SweepPoint& p : f.points)
      if (p.errors > 0) {
        min_pct = std::min(min_pct, 100 * p.error_rate());
        max_pct = std::max(max_pct, 100 * p.error_rate());
      }
  if (max_pct == 0) min_pct = max_pct = 1;
  Axis y;
  y.log = true;
  y.hi = std::min(100.0, std::pow(10.0, std::ceil(std::log10(max_pct) - 1e-12)));
  y.lo = std::min(std::pow(10.0, std::floor(std::log10(min_pct) + 1e-12)), y.hi / 10);
  y.px_lo = top + plot_h;
  y.px_hi = top;
  Axis x;
  x.lo = r.bits.empty() ? 0 : r.bits.front();
  x.hi = r.bits.empty() ? 1 : r.bits.back();
  x.px_lo = left;
  x.px_hi = left + plot_w;

  draw_y_axis(svg, y, left, left + plot_w, "error rate (%)");
  // The zero row, below a break in the log axis.
  SvgStyle grid;
  grid.stroke = "#dddddd";
  svg.line(left, zero_row, left + plot_w, zero_row, grid);
  svg.line(left - 4, zero_row, left, zero_row);
  SvgStyle brk;
  brk.dash = "3 3";
  brk.stroke = "#888888";
  svg.line(left, top + plot_h, left, x_axis_row, brk);
  SvgTextStyle zl;
  zl.size = 10;
  zl.anchor = "end";
  svg.text(left - 6, zero_row + 3.5, "0", zl);
  draw_x_axis(svg, x, x_axis_row, "bits of precision (mpfr:BITS)");

  const bool markers = r.bits.size() <= 24;
  const double lx = left + plot_w + 30;
  SvgTextStyle legend;
  legend.size = 11;
  svg.text(lx, top - 4, "family, and what its curve does", legend);
  for (std::size_t i = 0; i < r.families.size(); ++i) {
    const SweepFamilyResult& f = r.families[i];
    SvgStyle line;
    line.stroke = kLineColours[i % 10];
    line.stroke_width = 1.8;
    if (i >= 10) line.dash = i % 2 ? "6 3" : "2 2";
    std::vector<SvgPoint> pts;
    for (const SweepPoint& p : f.points) pts.emplace_back(x(p.bits), p.errors > 0 ? y(100 * p.error_rate()) : zero_row);
    svg.comment("family " + f.name);
    svg.polyline(pts, line);
    if (markers) {
      SvgStyle dot;
      dot.stroke = "none";
      dot.fill = line.stroke;
      for (const SvgPoint& p : pts) svg.circle(p.first, p.second, 2.5, dot);
    }
    // Two lines an entry: the family, then what its curve does.
    const double ly = top + 16 + 32.0 * static_cast<double>(i);
    svg.line(lx, ly - 4, lx + 26, ly - 4, line);
    SvgTextStyle name = legend;
    name.bold = true;
    svg.text(lx + 32, ly, f.name, name);
    SvgTextStyle what = legend;
    what.size = 10;
    what.fill = "#444444";
    svg.text(lx + 32, ly + 13, curve_label(f), what);
  }
  return svg;
}

}  // namespace fc
