// wrong_KERNEL.svg: one grasp a kernel gets wrong, drawn on the object with
// its friction cones and in NS's force-dual plane about contact 0, with the
// dual points, hull and segment NS itself computes (kernels/ns/).
#include "reports/figures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "corpus/test_objects.hpp"
#include "kernels/cone_grasp.hpp"
#include "kernels/error_cause.hpp"
#include "kernels/hull_exact.hpp"
#include "kernels/ns/dual_plane.hpp"
#include "kernels/ns/ns.hpp"
#include "predicates/orient.hpp"
#include "predicates/sign.hpp"
#include "reports/figure_parts.hpp"
#include "reports/study_measures.hpp"
#include "support/triples.hpp"

namespace fc {

using namespace figure;

namespace {

using DualPoint = PaperDualPlane::Point<double>;

// A panel of the figure: its frame and the drawing area inside it.
struct Panel {
  double px, py, pw, ph;
  double ix() const { return px + 10; }
  double iy() const { return py + 24; }
  double iw() const { return pw - 20; }
  double ih() const { return ph - 34; }
};

std::string verdict_text(bool force_closure) { return force_closure ? "force closure" : "not force closure"; }

// Left: the object, the three contacts and their friction cones.
void draw_grasp_panel(Svg& svg, const CaseResult& c, const ConeGrasp<double>& cg, const Panel& at) {
  Box box;
  const auto pts = case_outline(c, box);
  const double diameter = case_diameter(box);
  box.pad(0.1);
  svg.rect(at.px, at.py, at.pw, at.ph, stroke("#999999"));
  svg.text(at.px + 6, at.py + 16, "the grasp: contacts 0, 1, 2 and their friction cones", text_style(11));
  const View v = View::fit(box.xmin, box.xmax, box.ymin, box.ymax, at.ix(), at.iy(), at.iw(), at.ih());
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

struct NamedDual {
  DualPoint p;
  int tau_sign;  // 0: at infinity
  std::string name;
};

// All six dual points about contact 0, by NS's own mapping (steps 1 and 3,
// PaperDualPlane): contact 0's edges u, v at infinity, and each edge of the
// other two contacts at (fx/tau, fy/tau), or at infinity for zero torque.
// ns_dual_configuration sorts the same points into hull and segment but does
// not say which wrench each is; here they keep their names.
std::vector<NamedDual> dual_points_about_contact_0(const ConeGrasp<double>& cg) {
  const ConeContact<double>& o = cg.c[0];
  std::vector<NamedDual> out = {{PaperDualPlane::at_infinity(o.lx, o.ly), 0, "u"},
                                {PaperDualPlane::at_infinity(o.rx, o.ry), 0, "v"}};
  for (int k = 1; k < 3; ++k) {
    const ConeContact<double>& cc = cg.c[k];
    const double dx = cc.x - o.x, dy = cc.y - o.y;
    const double edge[2][2] = {{cc.lx, cc.ly}, {cc.rx, cc.ry}};
    for (int s = 0; s < 2; ++s) {
      const double tau = cross2(dx, dy, edge[s][0], edge[s][1]);
      const int tau_sign = sign(tau);
      out.push_back({PaperDualPlane::dual_point(edge[s][0], edge[s][1], tau, tau_sign), tau_sign,
                     std::to_string(k) + (s == 0 ? "l" : "r")});
    }
  }
  return out;
}

// Where the drawing puts a point at infinity d: far along a ray towards d
// (a few panel sizes, so that the renderer's fixed-point range is never
// approached), from a finite point.
struct FarPoints {
  double far;
  SvgPoint towards(SvgPoint from, const DualPoint& d) const {
    const double l = std::hypot(d.x, d.y);
    return {from.first + far * d.x / l, from.second - far * d.y / l};
  }
};

// Step 5's picture: the four-point hull (an unbounded one cut off far away)
// and the segment.
void draw_hull_and_segment(Svg& svg, const NsDualConfiguration<DualPoint>& config, const DualHull& h, const View& v,
                           const FarPoints& far) {
  auto finite_px = [&](const DualPoint& p) { return v.P(p.x, p.y); };
  const SvgPoint centre{v.cx, v.cy};
  if (h.kind == DualHull::Kind::Polygon) {
    // Each vertex at infinity becomes two far points, on the rays from its
    // two neighbours (the view centre for a neighbour itself at infinity).
    std::vector<SvgPoint> poly;
    for (int m = 0; m < h.count; ++m) {
      const DualPoint& p = config.hull[h.vertex[m]];
      if (!p.infinite) {
        poly.push_back(finite_px(p));
        continue;
      }
      const DualPoint& prev = config.hull[h.vertex[(m + h.count - 1) % h.count]];
      const DualPoint& next = config.hull[h.vertex[(m + 1) % h.count]];
      poly.push_back(far.towards(prev.infinite || h.count < 2 ? centre : finite_px(prev), p));
      poly.push_back(far.towards(next.infinite || h.count < 2 ? centre : finite_px(next), p));
    }
    if (poly.size() >= 3) {
      SvgStyle s = stroke("#1f4e9a", 1.5, "#9ecae1", 1);
      s.opacity = 0.6;
      svg.polygon(poly, s);
    } else if (poly.size() == 2) {
      svg.line(poly[0].first, poly[0].second, poly[1].first, poly[1].second, stroke("#1f4e9a", 3));
    }
  }
  const DualPoint& s0 = config.segment[0];
  const DualPoint& s1 = config.segment[1];
  if (!(s0.infinite && s1.infinite)) {
    const SvgPoint a = s0.infinite ? far.towards(finite_px(s1), s0) : finite_px(s0);
    const SvgPoint b = s1.infinite ? far.towards(finite_px(s0), s1) : finite_px(s1);
    svg.line(a.first, a.second, b.first, b.second, stroke("#c0392b", 2.2));
  }
}

// Points at infinity: arrows that end at the panel's border in their direction.
void draw_points_at_infinity(Svg& svg, const std::vector<NamedDual>& duals, const View& v, const Panel& at) {
  for (const NamedDual& d : duals) {
    if (!d.p.infinite) continue;
    const double l = std::hypot(d.p.x, d.p.y);
    const double ux = d.p.x / l, uy = -d.p.y / l;  // pixel direction (y down)
    double t = std::numeric_limits<double>::infinity();
    if (ux > 0) t = std::min(t, (at.ix() + at.iw() - v.cx) / ux);
    if (ux < 0) t = std::min(t, (at.ix() - v.cx) / ux);
    if (uy > 0) t = std::min(t, (at.iy() + at.ih() - v.cy) / uy);
    if (uy < 0) t = std::min(t, (at.iy() - v.cy) / uy);
    const double ex = v.cx + (t - 3) * ux, ey = v.cy + (t - 3) * uy;
    svg.arrow(ex - 40 * ux, ey - 40 * uy, ex, ey, stroke("#6a3d9a", 2));
    svg.text(ex - 54 * ux, ey - 54 * uy + 4, d.name + "\u221e", text_style(12, "middle", true));
  }
}

// "grouping 2+2, hull: polygon": what steps 2, 4 and 5 found.
std::string grouping_caption(const NsDualConfiguration<DualPoint>& config) {
  const char* group = "";
  switch (config.grouping) {
    case NsGrouping::OneSided: return "one-sided torques: no hull, not force closure";
    case NsGrouping::TwoTwo: group = "grouping 2+2"; break;
    case NsGrouping::ThreeOne: group = "grouping 3+1"; break;
    case NsGrouping::OneThree: group = "grouping 1+3"; break;
  }
  const char* kinds[] = {"polygon", "whole plane", "line", "half-plane", "strip"};
  return std::string(group) + ", hull: " + kinds[static_cast<int>(four_point_hull(config.hull).kind)];
}

// Right: NS's force-dual plane about contact 0.
void draw_dual_panel(Svg& svg, const ConeGrasp<double>& cg, const Panel& at) {
  svg.rect(at.px, at.py, at.pw, at.ph, stroke("#999999"));
  svg.text(at.px + 6, at.py + 16, "force-dual plane about contact 0 (NS, double)", text_style(11));
  const auto config = ns_dual_configuration<PaperDualPlane>(cg, 0);
  const std::vector<NamedDual> duals = dual_points_about_contact_0(cg);
  Box box;
  for (const NamedDual& d : duals)
    if (!d.p.infinite) box.add(d.p.x, d.p.y);
  if (box.empty()) box.add(-1, -1), box.add(1, 1);
  box.pad(0.2);
  const View v = View::fit(box.xmin, box.xmax, box.ymin, box.ymax, at.ix(), at.iy(), at.iw(), at.ih());

  svg.begin_clipped_group(at.ix(), at.iy(), at.iw(), at.ih());
  if (config.grouping != NsGrouping::OneSided)
    draw_hull_and_segment(svg, config, four_point_hull(config.hull), v, FarPoints{4 * (at.iw() + at.ih())});
  for (const NamedDual& d : duals) {
    if (d.p.infinite) continue;
    const SvgPoint p = v.P(d.p.x, d.p.y);
    svg.circle(p.first, p.second, 4, d.tau_sign > 0 ? filled("#222222") : stroke("#222222", 1.5, "white"));
    svg.text(p.first + 6, p.second - 5, d.name, text_style(11));
  }
  svg.end_group();
  draw_points_at_infinity(svg, duals, v, at);
  svg.text(at.px + at.pw - 6, at.py + 16, grouping_caption(config), text_style(11, "end"));
}

}  // namespace

Svg wrong_grasp_figure(const CaseResult& c, const std::string& kernel, std::uint64_t triple) {
  const auto ijk = triple_at(static_cast<std::size_t>(c.n), triple);
  const Grasp g = triple_grasp(c.contacts, ijk[0], ijk[1], ijk[2]);
  const bool exact = hull_exact_force_closure(g);
  const ErrorCause cause = error_cause(g, exact);
  const ConeGrasp<double> cg = to_cone_grasp<double>(g);
  const bool ns_double = ns_force_closure<PaperDualPlane>(cg);

  const double pw = 420, ph = 420, top = 88;
  Svg svg(2 * pw + 30, top + ph + 84);
  svg.text(svg.width() / 2, 22,
           kernel_label(kernel) + " errs on " + c.object + ", mu = " + c.mu_text() + ", contacts #" +
               std::to_string(ijk[0]) + ", #" + std::to_string(ijk[1]) + ", #" + std::to_string(ijk[2]),
           text_style(15, "middle", true));
  svg.text(svg.width() / 2, 42,
           "exact: " + verdict_text(exact) + "; " + kernel_label(kernel) + " in double: " + verdict_text(!exact) +
               "; exact verdict of the rounded input: " +
               verdict_text(cause == ErrorCause::InputRounding ? !exact : exact) + " (" +
               (cause == ErrorCause::InputRounding ? "input rounding" : "arithmetic") + " error)",
           text_style(11, "middle"));
  svg.text(svg.width() / 2, 58, "NS in double on the same grasp: " + verdict_text(ns_double),
           text_style(11, "middle"));
  draw_grasp_panel(svg, c, cg, Panel{10, top, pw, ph});
  draw_dual_panel(svg, cg, Panel{pw + 20, top, pw, ph});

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

}  // namespace fc
