#include "reports/figures.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "reports/figure_parts.hpp"
#include "reports/study_measures.hpp"
#include "support/output_dir.hpp"
#include "support/text_formats.hpp"

namespace fc {

using namespace figure;

namespace {

const char* const kObjectColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                      "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
const char* const kMuColours[] = {"#4477aa", "#ee6677", "#228833", "#ccbb44", "#66ccee", "#aa3377"};

const char* object_colour(std::size_t i) { return kObjectColours[i % 10]; }
const char* mu_colour(std::size_t i) { return kMuColours[i % 6]; }

void draw_object_panel(Svg& svg, const CaseResult& c, double px, double py, double pw, double ph) {
  Box box;
  const auto pts = case_outline(c, box);
  const double diameter = case_diameter(box);
  box.pad(0.08);
  const View v = View::fit(box.xmin, box.xmax, box.ymin, box.ymax, px, py + 22, pw, ph - 22);
  svg.text(px + pw / 2, py + 14, c.object + " (" + std::to_string(c.contacts.size()) + " contacts)",
           text_style(13, "middle", true));
  std::vector<SvgPoint> poly;
  for (const auto& [x, y] : pts) poly.push_back(v.P(x, y));
  if (!poly.empty()) svg.polygon(poly, stroke("#333333", 1.2, "#f2f2f2"));
  for (const Contact& k : c.contacts) {
    const double x = k.x.get_d(), y = k.y.get_d();
    double nx = 0, ny = 0;
    if (k.form == Contact::Form::Normal) {
      nx = k.nx.get_d(), ny = k.ny.get_d();
    } else {  // the cone's bisector
      const double lx = k.lx.get_d(), ly = k.ly.get_d(), rx = k.rx.get_d(), ry = k.ry.get_d();
      const double ll = std::hypot(lx, ly), rl = std::hypot(rx, ry);
      nx = lx / ll + rx / rl, ny = ly / ll + ry / rl;
    }
    const double len = std::hypot(nx, ny);
    const double L = 0.06 * diameter;
    if (len > 0) svg.line(v.X(x), v.Y(y), v.X(x + L * nx / len), v.Y(y + L * ny / len), stroke("#2a6fb0", 0.8));
    svg.circle(v.X(x), v.Y(y), 1.8, filled("#c0392b"));
  }
}

// The first case of each object, in order.
std::vector<const CaseResult*> one_case_per_object(const StudyResult& r) {
  std::vector<const CaseResult*> out;
  for (const std::string& o : r.objects())
    for (const CaseResult& c : r.cases)
      if (c.object == o) {
        out.push_back(&c);
        break;
      }
  return out;
}

}  // namespace

Svg objects_figure(const StudyResult& r) {
  const auto cs = one_case_per_object(r);
  const int cols = static_cast<int>(std::min<std::size_t>(3, std::max<std::size_t>(1, cs.size())));
  const int rows = static_cast<int>((cs.size() + cols - 1) / cols);
  const double pw = 300, ph = 300, top = 40;
  Svg svg(cols * pw + 20, top + std::max(1, rows) * ph + 30);
  svg.text(svg.width() / 2, 24, "Test objects, sampled contacts (red) and inward normals (blue), seed " +
                                    std::to_string(r.seed), text_style(15, "middle", true));
  for (std::size_t i = 0; i < cs.size(); ++i) {
    const double px = 10 + (i % cols) * pw, py = top + (i / cols) * ph;
    draw_object_panel(svg, *cs[i], px + 8, py + 4, pw - 16, ph - 12);
  }
  return svg;
}

Svg time_ratio_figure(const StudyResult& r) {
  const auto mus = r.mus();
  std::vector<std::string> kernels = r.kernel_names;
  const double left = 80, right = 20, top = 50, bottom = 90;
  const double group = std::max(60.0, 24.0 * mus.size() + 20);
  const double plot_w = group * std::max<std::size_t>(1, kernels.size());
  const double plot_h = 320;
  Svg svg(left + plot_w + right, top + plot_h + bottom);
  svg.text(svg.width() / 2, 24, "Running time as % of NS, mean over the objects (log scale)",
           text_style(15, "middle", true));
  double hi = 100;
  for (const mpq_class& mu : mus)
    for (const std::string& k : kernels) {
      const double m = mean_pct_of_ns(r, mu, k);
      if (std::isfinite(m)) hi = std::max(hi, m);
    }
  double lo = 100;
  for (const mpq_class& mu : mus)
    for (const std::string& k : kernels) {
      const double m = mean_pct_of_ns(r, mu, k);
      if (std::isfinite(m) && m > 0) lo = std::min(lo, m);
    }
  Axis y;
  y.log = true;
  y.lo = std::pow(10.0, std::floor(std::log10(lo)) - (lo >= 100 ? 1 : 0));
  y.hi = std::pow(10.0, std::ceil(std::log10(hi * 1.5)));
  y.px_lo = top + plot_h;
  y.px_hi = top;
  draw_y_axis(svg, y, left, left + plot_w, "time / time of NS (%)");
  svg.line(left, top + plot_h, left + plot_w, top + plot_h);
  const double bar = (group - 20) / std::max<std::size_t>(1, mus.size());
  for (std::size_t k = 0; k < kernels.size(); ++k) {
    const double gx = left + k * group + 10;
    for (std::size_t m = 0; m < mus.size(); ++m) {
      const double v = mean_pct_of_ns(r, mus[m], kernels[k]);
      if (!std::isfinite(v) || v <= 0) continue;
      const double x = gx + m * bar, top_px = y(v);
      svg.rect(x, top_px, bar - 2, y.px_lo - top_px, filled(mu_colour(m)));
      SvgTextStyle t = text_style(9, "middle");
      svg.text(x + (bar - 2) / 2, top_px - 3, tick_label(std::round(v)), t);
    }
    SvgTextStyle t = text_style(11, "end");
    t.rotate = -35;
    svg.text(gx + group / 2 - 8, top + plot_h + 16, kernel_label(kernels[k]), t);
  }
  for (std::size_t m = 0; m < mus.size(); ++m) {
    const double lx = left + 10 + m * 150, ly = svg.height() - 18;
    svg.rect(lx, ly - 10, 12, 12, filled(mu_colour(m)));
    svg.text(lx + 16, ly, "mu = " + mus[m].get_str(), text_style(11));
  }
  return svg;
}

Svg errors_figure(const StudyResult& r) {
  const auto mus = r.mus();
  const auto objects = r.objects();
  const auto& kernels = r.kernel_names;
  const double left = 80, right = 20, top = 50, panel_h = 260, gap = 100;
  const double group = std::max(60.0, 8.0 * objects.size() + 16);
  const double plot_w = std::max(group * std::max<std::size_t>(1, kernels.size()), 330.0);
  const std::size_t per_row = std::max<std::size_t>(1, static_cast<std::size_t>(plot_w / 120));
  const double legend = 20 + 16.0 * ((objects.size() + per_row - 1) / per_row);
  Svg svg(left + plot_w + right, top + mus.size() * (panel_h + gap) + legend);
  svg.text(svg.width() / 2, 24, "Errors against the exact reference per kernel and object (scale: log10(1 + errors))",
           text_style(15, "middle", true));
  std::uint64_t max_err = 0;
  for (const CaseResult& c : r.cases)
    for (const KernelCaseResult& k : c.kernels) max_err = std::max(max_err, k.errors);
  const double top_decade = std::max(1.0, std::ceil(std::log10(1.0 + static_cast<double>(max_err))));
  for (std::size_t m = 0; m < mus.size(); ++m) {
    const double py = top + m * (panel_h + gap) + 30;
    svg.text(left, py - 16, "mu = " + mus[m].get_str(), text_style(13, "start", true));
    Axis y;  // linear in log10(1 + errors)
    y.lo = 0;
    y.hi = std::log10(1 + std::pow(10.0, top_decade));
    y.px_lo = py + panel_h;
    y.px_hi = py;
    SvgStyle grid = stroke("#dddddd");
    for (int d = 0; d <= static_cast<int>(top_decade); ++d) {
      const double v = std::pow(10.0, d) - (d == 0 ? 1 : 0);  // 0, 10, 100, ...
      const double p = y(std::log10(1 + v));
      svg.line(left, p, left + plot_w, p, grid);
      svg.line(left - 4, p, left, p);
      svg.text(left - 6, p + 3.5, tick_label(v), text_style(10, "end"));
    }
    SvgTextStyle yt = text_style(12, "middle");
    yt.rotate = -90;
    svg.text(left - 42, py + panel_h / 2, "errors", yt);
    svg.line(left, py, left, py + panel_h);
    svg.line(left, py + panel_h, left + plot_w, py + panel_h);
    const double bar = (group - 16) / std::max<std::size_t>(1, objects.size());
    bool any = false;
    for (std::size_t k = 0; k < kernels.size(); ++k) {
      const double gx = left + k * group + 8;
      for (std::size_t o = 0; o < objects.size(); ++o) {
        const CaseResult* c = r.find_case(objects[o], mus[m]);
        const KernelCaseResult* kr = c ? c->kernel(kernels[k]) : nullptr;
        if (!kr || kr->errors == 0) continue;
        any = true;
        const double x = gx + o * bar, tp = y(std::log10(1.0 + kr->errors));
        svg.rect(x, tp, std::max(1.0, bar - 1), y.px_lo - tp, filled(object_colour(o)));
        SvgTextStyle t = text_style(8, "start");
        t.rotate = -90;
        svg.text(x + bar / 2 + 3, tp - 2, tick_label(static_cast<double>(kr->errors)), t);
      }
      SvgTextStyle t = text_style(11, "end");
      t.rotate = -35;
      svg.text(gx + group / 2 - 6, py + panel_h + 16, kernel_label(kernels[k]), t);
    }
    if (!any) svg.text(left + plot_w / 2, py + panel_h / 2, "no kernel errs at this mu", text_style(13, "middle"));
  }
  for (std::size_t o = 0; o < objects.size(); ++o) {
    const double lx = left + (o % per_row) * 120;
    const double ly = svg.height() - legend + 16 + 16.0 * (o / per_row);
    svg.rect(lx, ly - 10, 10, 10, filled(object_colour(o)));
    svg.text(lx + 14, ly, objects[o], text_style(10));
  }
  return svg;
}

std::vector<std::string> write_figures(const StudyResult& r, const std::string& dir) {
  OutputDir out(dir);
  out.write("objects.svg", objects_figure(r).str());
  out.write("time_ratio.svg", time_ratio_figure(r).str());
  out.write("errors.svg", errors_figure(r).str());
  for (const std::string& k : r.kernel_names) {
    // The first case in which the kernel errs, its first kept example.
    for (const CaseResult& c : r.cases) {
      const KernelCaseResult* kr = c.kernel(k);
      if (!kr || kr->wrong_examples.empty()) continue;
      std::string file;
      for (char ch : ascii_lower(k)) file += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
      out.write("wrong_" + file + ".svg", wrong_grasp_figure(c, k, kr->wrong_examples.front()).str());
      break;
    }
  }
  return out.written();
}

}  // namespace fc
