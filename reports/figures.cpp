#include "reports/figures.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "corpus/test_objects.hpp"
#include "kernels/cone_grasp.hpp"
#include "kernels/error_cause.hpp"
#include "kernels/hull_exact.hpp"
#include "kernels/ns/ns.hpp"
#include "reports/study_output.hpp"

namespace fc {

namespace {

const char* const kObjectColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                      "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
const char* const kMuColours[] = {"#4477aa", "#ee6677", "#228833", "#ccbb44", "#66ccee", "#aa3377"};

const char* object_colour(std::size_t i) { return kObjectColours[i % 10]; }
const char* mu_colour(std::size_t i) { return kMuColours[i % 6]; }

std::string lower(const std::string& s) {
  std::string out = s;
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

SvgTextStyle text_style(double size, const std::string& anchor = "start", bool bold = false) {
  SvgTextStyle t;
  t.size = size;
  t.anchor = anchor;
  t.bold = bold;
  return t;
}

SvgStyle stroke(const std::string& colour, double width = 1, const std::string& fill = "none", double opacity = 1) {
  SvgStyle s;
  s.stroke = colour;
  s.stroke_width = width;
  s.fill = fill;
  s.opacity = opacity;
  return s;
}

SvgStyle filled(const std::string& colour, double opacity = 1) {
  SvgStyle s;
  s.stroke = "none";
  s.fill = colour;
  s.opacity = opacity;
  return s;
}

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

// The outline (if the case is one of the test objects) and its box.
std::vector<std::pair<double, double>> case_outline(const CaseResult& c, Box& box) {
  std::vector<std::pair<double, double>> pts;
  if (const TestObject* o = find_test_object(c.object)) pts = outline(*o, 400);
  for (const auto& [x, y] : pts) box.add(x, y);
  for (const Contact& k : c.contacts) box.add(k.x.get_d(), k.y.get_d());
  return pts;
}

double case_diameter(const Box& b) { return std::hypot(b.xmax - b.xmin, b.ymax - b.ymin); }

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

Svg wrong_grasp_figure(const CaseResult& c, const std::string& kernel, std::uint64_t triple) {
  const auto ijk = triple_at(static_cast<std::size_t>(c.n), triple);
  const Grasp g = triple_grasp(c.contacts, ijk[0], ijk[1], ijk[2]);
  const bool exact = hull_exact_force_closure(g);
  const ErrorCause cause = error_cause(g, exact);
  const ConeGrasp<double> cg = to_cone_grasp<double>(g);
  const bool ns_double = ns_force_closure<PaperDualPlane>(cg);

  const double pw = 420, ph = 420, top = 88;
  Svg svg(2 * pw + 30, top + ph + 84);
  auto verdict = [](bool f) { return std::string(f ? "force closure" : "not force closure"); };
  svg.text(svg.width() / 2, 22, kernel_label(kernel) + " errs on " + c.object + ", mu = " + c.mu_text() + ", contacts #" +
                                    std::to_string(ijk[0]) + ", #" + std::to_string(ijk[1]) + ", #" +
                                    std::to_string(ijk[2]),
           text_style(15, "middle", true));
  svg.text(svg.width() / 2, 42,
           "exact: " + verdict(exact) + "; " + kernel_label(kernel) + " in double: " + verdict(!exact) +
               "; exact verdict of the rounded input: " +
               verdict(cause == ErrorCause::InputRounding ? !exact : exact) + " (" +
               (cause == ErrorCause::InputRounding ? "input rounding" : "arithmetic") + " error)",
           text_style(11, "middle"));
  svg.text(svg.width() / 2, 58, "NS in double on the same grasp: " + verdict(ns_double), text_style(11, "middle"));

  // Left: the object, the three contacts and their friction cones.
  {
    Box box;
    const auto pts = case_outline(c, box);
    const double diameter = case_diameter(box);
    box.pad(0.1);
    const double px = 10, py = top;
    svg.rect(px, py, pw, ph, stroke("#999999"));
    svg.text(px + 6, py + 16, "the grasp: contacts 0, 1, 2 and their friction cones", text_style(11));
    const View v = View::fit(box.xmin, box.xmax, box.ymin, box.ymax, px + 10, py + 24, pw - 20, ph - 34);
    std::vector<SvgPoint> poly;
    for (const auto& [x, y] : pts) poly.push_back(v.P(x, y));
    if (!poly.empty()) svg.polygon(poly, stroke("#333333", 1.2, "#f2f2f2"));
    const char* colours[] = {"#d62728", "#2ca02c", "#1f77b4"};
    for (int k = 0; k < 3; ++k) {
      const ConeContact<double>& cc = cg.c[k];
      const double L = 0.22 * diameter;
      const double ll = std::hypot(cc.lx, cc.ly), rl = std::hypot(cc.rx, cc.ry);
      const SvgPoint p = v.P(cc.x, cc.y);
      const SvgPoint a = v.P(cc.x + L * cc.lx / ll, cc.y + L * cc.ly / ll);
      const SvgPoint b = v.P(cc.x + L * cc.rx / rl, cc.y + L * cc.ry / rl);
      svg.polygon({p, a, b}, filled(colours[k], 0.25));
      svg.line(p.first, p.second, a.first, a.second, stroke(colours[k], 1.2));
      svg.line(p.first, p.second, b.first, b.second, stroke(colours[k], 1.2));
      svg.circle(p.first, p.second, 3.5, filled(colours[k]));
      svg.text(p.first + 6, p.second - 6, std::to_string(k), text_style(13, "start", true));
    }
  }

  // Right: NS's force-dual plane about contact 0.
  {
    const double px = pw + 20, py = top;
    svg.rect(px, py, pw, ph, stroke("#999999"));
    svg.text(px + 6, py + 16, "force-dual plane about contact 0 (NS, double)", text_style(11));
    const auto config = ns_dual_configuration<PaperDualPlane>(cg, 0);
    using P = FlaggedPoint<double>;

    // All six dual points: contact 0's two at infinity, the others'.
    struct Dual {
      P p;
      int sign;  // of tau; 0 = at infinity
      std::string name;
    };
    std::vector<Dual> duals = {{{cg.c[0].lx, cg.c[0].ly, true}, 0, "u"}, {{cg.c[0].rx, cg.c[0].ry, true}, 0, "v"}};
    for (int k = 1; k < 3; ++k) {
      const ConeContact<double>& cc = cg.c[k];
      const double dx = cc.x - cg.c[0].x, dy = cc.y - cg.c[0].y;
      const double e[2][2] = {{cc.lx, cc.ly}, {cc.rx, cc.ry}};
      for (int s = 0; s < 2; ++s) {
        const double tau = dx * e[s][1] - dy * e[s][0];
        const std::string name = std::to_string(k) + (s == 0 ? "l" : "r");
        if (tau == 0) {
          duals.push_back({{e[s][0], e[s][1], true}, 0, name});
        } else {
          duals.push_back({{e[s][0] / tau, e[s][1] / tau, false}, tau > 0 ? 1 : -1, name});
        }
      }
    }
    Box box;
    for (const Dual& d : duals)
      if (!d.p.infinite) box.add(d.p.x, d.p.y);
    if (box.empty()) box.add(-1, -1), box.add(1, 1);
    box.pad(0.2);
    const double ix = px + 10, iy = py + 24, iw = pw - 20, ih = ph - 34;
    const View v = View::fit(box.xmin, box.xmax, box.ymin, box.ymax, ix, iy, iw, ih);
    // A point at infinity d is drawn where a ray towards d from a finite
    // neighbour leaves the picture by far (a few panel sizes, so that the
    // renderer's fixed-point range is never approached).
    const double far = 4 * (iw + ih);
    auto finite_px = [&](const P& p) { return v.P(p.x, p.y); };
    auto towards = [&](SvgPoint from, const P& d) -> SvgPoint {
      const double l = std::hypot(d.x, d.y);
      return {from.first + far * d.x / l, from.second - far * d.y / l};
    };
    const SvgPoint centre{v.cx, v.cy};

    svg.begin_clipped_group(ix, iy, iw, ih);
    if (config.grouping != NsGrouping::OneSided) {
      const DualHull h = four_point_hull(config.hull);
      if (h.kind == DualHull::Kind::Polygon) {
        // An unbounded hull: each vertex at infinity becomes two far points,
        // on the rays from its two neighbours (the view centre for a
        // neighbour that is itself at infinity).
        std::vector<SvgPoint> poly;
        for (int m = 0; m < h.count; ++m) {
          const P& p = config.hull[h.vertex[m]];
          if (!p.infinite) {
            poly.push_back(finite_px(p));
            continue;
          }
          const P& prev = config.hull[h.vertex[(m + h.count - 1) % h.count]];
          const P& next = config.hull[h.vertex[(m + 1) % h.count]];
          poly.push_back(towards(prev.infinite || h.count < 2 ? centre : finite_px(prev), p));
          poly.push_back(towards(next.infinite || h.count < 2 ? centre : finite_px(next), p));
        }
        if (poly.size() >= 3) {
          SvgStyle s = stroke("#1f4e9a", 1.5, "#9ecae1", 1);
          s.opacity = 0.6;
          svg.polygon(poly, s);
        } else if (poly.size() == 2) {
          svg.line(poly[0].first, poly[0].second, poly[1].first, poly[1].second, stroke("#1f4e9a", 3));
        }
      }
      const P& s0 = config.segment[0];
      const P& s1 = config.segment[1];
      if (!(s0.infinite && s1.infinite)) {
        const SvgPoint a = s0.infinite ? towards(finite_px(s1), s0) : finite_px(s0);
        const SvgPoint b = s1.infinite ? towards(finite_px(s0), s1) : finite_px(s1);
        svg.line(a.first, a.second, b.first, b.second, stroke("#c0392b", 2.2));
      }
    }
    for (const Dual& d : duals) {
      if (d.p.infinite) continue;
      const SvgPoint p = v.P(d.p.x, d.p.y);
      svg.circle(p.first, p.second, 4, d.sign > 0 ? filled("#222222") : stroke("#222222", 1.5, "white"));
      svg.text(p.first + 6, p.second - 5, d.name, text_style(11));
    }
    svg.end_group();
    // Points at infinity: arrows that end at the border in their direction.
    for (const Dual& d : duals) {
      if (!d.p.infinite) continue;
      const double l = std::hypot(d.p.x, d.p.y);
      const double ux = d.p.x / l, uy = -d.p.y / l;  // pixel direction (y down)
      double t = std::numeric_limits<double>::infinity();
      if (ux > 0) t = std::min(t, (ix + iw - v.cx) / ux);
      if (ux < 0) t = std::min(t, (ix - v.cx) / ux);
      if (uy > 0) t = std::min(t, (iy + ih - v.cy) / uy);
      if (uy < 0) t = std::min(t, (iy - v.cy) / uy);
      const double ex = v.cx + (t - 3) * ux, ey = v.cy + (t - 3) * uy;
      svg.arrow(ex - 40 * ux, ey - 40 * uy, ex, ey, stroke("#6a3d9a", 2));
      svg.text(ex - 54 * ux, ey - 54 * uy + 4, d.name + "\u221e", text_style(12, "middle", true));
    }
    std::string grouping;
    switch (config.grouping) {
      case NsGrouping::OneSided: grouping = "one-sided torques: no hull, not force closure"; break;
      case NsGrouping::TwoTwo: grouping = "grouping 2+2"; break;
      case NsGrouping::ThreeOne: grouping = "grouping 3+1"; break;
      case NsGrouping::OneThree: grouping = "grouping 1+3"; break;
    }
    if (config.grouping != NsGrouping::OneSided) {
      const DualHull h = four_point_hull(config.hull);
      const char* kinds[] = {"polygon", "whole plane", "line", "half-plane", "strip"};
      grouping += std::string(", hull: ") + kinds[static_cast<int>(h.kind)];
    }
    svg.text(px + pw - 6, py + 16, grouping, text_style(11, "end"));
  }
  const double ly = top + ph + 20;
  const char* const legend[] = {
      "Right: dual points (fx/tau, fy/tau) of the wrenches about contact 0; filled: tau > 0, hollow: tau < 0.",
      "Arrows: points at infinity (zero torque); u, v are contact 0's cone edges. Blue: the hull of the four",
      "same-sign points; red: the segment NS tests against its relative interior (ns_dual_configuration,",
      "four_point_hull). Both panels show the grasp as a double build sees it (every input number rounded).",
  };
  for (int l = 0; l < 4; ++l) svg.text(10, ly + 15 * l, legend[l], text_style(11));
  return svg;
}

std::vector<std::string> write_figures(const StudyResult& r, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create " + dir + ": " + ec.message());
  std::vector<std::string> written;
  auto save = [&](const Svg& svg, const std::string& name) {
    const std::string path = (std::filesystem::path(dir) / name).string();
    if (!svg.save(path)) throw std::runtime_error("cannot write " + path);
    written.push_back(path);
  };
  save(objects_figure(r), "objects.svg");
  save(time_ratio_figure(r), "time_ratio.svg");
  save(errors_figure(r), "errors.svg");
  for (const std::string& k : r.kernel_names) {
    // The first case in which the kernel errs, its first kept example.
    for (const CaseResult& c : r.cases) {
      const KernelCaseResult* kr = c.kernel(k);
      if (!kr || kr->wrong_examples.empty()) continue;
      std::string file;
      for (char ch : lower(k)) file += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
      save(wrong_grasp_figure(c, k, kr->wrong_examples.front()), "wrong_" + file + ".svg");
      break;
    }
  }
  return written;
}

}  // namespace fc
