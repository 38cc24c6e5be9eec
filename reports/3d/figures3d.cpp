#include "reports/3d/figures3d.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "reports/3d/projection3d.hpp"
#include "reports/3d/study3d_output.hpp"
#include "reports/3d/wrong_grasp3d_figure.hpp"
#include "reports/figure_parts.hpp"
#include "support/output_dir.hpp"

namespace fc {

using namespace figure;

namespace {

const char* const kColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2"};

std::string grey(double level) {
  char buf[16];
  const int g = static_cast<int>(std::lround(60 + 180 * std::clamp(level, 0.0, 1.0)));
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", g, g, std::min(255, g + 12));
  return buf;
}

void draw_object(Svg& svg, const Object3Input& o, double px, double py, double pw, double ph) {
  const Projection pr;
  std::vector<Vec3> v;
  Box box;
  for (const Vec3Q& q : o.mesh.vertices) {
    v.push_back(to_vec(q));
    box.add(pr.x(v.back()), pr.y(v.back()));
  }
  const double diameter = case_diameter(box);
  box.pad(0.06);
  const View view = View::fit(box.xmin, box.xmax, box.ymin, box.ymax, px, py + 22, pw, ph - 22);
  svg.text(px + pw / 2, py + 14,
           o.name + " (" + std::to_string(o.mesh.triangles.size()) + " triangles, " +
               std::to_string(o.contacts.size()) + " contacts)",
           text_style(12, "middle", true));
  // Front faces, far to near (painter's order).
  struct Face {
    double depth;
    std::uint32_t f;
    double shade;
  };
  std::vector<Face> faces;
  std::vector<std::uint8_t> front(o.mesh.triangles.size(), 0);
  for (std::uint32_t f = 0; f < o.mesh.triangles.size(); ++f) {
    const auto& t = o.mesh.triangles[f];
    const Vec3 n = cross(sub(v[t[1]], v[t[0]]), sub(v[t[2]], v[t[0]]));
    if (dot(n, pr.towards) <= 0) continue;
    front[f] = 1;
    faces.push_back({pr.depth(scale(add(add(v[t[0]], v[t[1]]), v[t[2]]), 1.0 / 3)), f, pr.shade(n)});
  }
  std::sort(faces.begin(), faces.end(), [](const Face& a, const Face& b) { return a.depth < b.depth; });
  for (const Face& f : faces) {
    const auto& t = o.mesh.triangles[f.f];
    std::vector<SvgPoint> pts;
    for (int k = 0; k < 3; ++k) pts.push_back(view.P(pr.x(v[t[k]]), pr.y(v[t[k]])));
    const std::string g = grey(f.shade);
    svg.polygon(pts, stroke(g, 0.3, g));
  }
  for (const SurfaceContact3& c : o.contacts) {
    if (c.face >= front.size() || !front[c.face]) continue;
    const Vec3 p = to_vec(c.p), n = unit(to_vec(c.n));
    const Vec3 q = add(p, scale(n, -0.05 * diameter));  // the normal drawn outward, from the surface
    svg.line(view.X(pr.x(p)), view.Y(pr.y(p)), view.X(pr.x(q)), view.Y(pr.y(q)), stroke("#2a6fb0", 0.7));
    svg.circle(view.X(pr.x(p)), view.Y(pr.y(p)), 1.5, filled("#c0392b"));
  }
}

Svg objects_figure(const Study3Result& r) {
  const std::size_t n = std::max<std::size_t>(1, r.objects.size());
  const int cols = static_cast<int>(std::min<std::size_t>(3, n));
  const int rows = static_cast<int>((n + cols - 1) / cols);
  const double pw = 320, ph = 320, top = 40;
  Svg svg(cols * pw + 20, top + rows * ph + 20);
  svg.text(svg.width() / 2, 24, "3D objects (shaded projection), front-facing contacts (red) with outward normals",
           text_style(14, "middle", true));
  for (std::size_t i = 0; i < r.objects.size(); ++i)
    draw_object(svg, r.objects[i], 10 + (i % cols) * pw + 6, top + (i / cols) * ph, pw - 12, ph - 8);
  return svg;
}

// Bars on a log axis, one group per label, one bar per series.
Svg log_bars(const std::string& title, const std::string& axis_title, const std::vector<std::string>& groups,
             const std::vector<std::string>& series, const std::vector<std::vector<double>>& values) {
  const double left = 80, right = 20, top = 50, plot_h = 300, bottom = 90;
  const double group = std::max(60.0, 18.0 * series.size() + 20);
  const double plot_w = group * std::max<std::size_t>(1, groups.size());
  Svg svg(std::max(left + plot_w + right, 160.0 * series.size() + 40), top + plot_h + bottom);
  svg.text(svg.width() / 2, 24, title, text_style(14, "middle", true));
  double lo = INFINITY, hi = 0;
  for (const auto& row : values)
    for (double x : row)
      if (std::isfinite(x) && x > 0) lo = std::min(lo, x), hi = std::max(hi, x);
  if (!(hi > 0)) lo = 1, hi = 10;
  Axis y;
  y.log = true;
  y.lo = std::pow(10.0, std::floor(std::log10(lo)));
  y.hi = std::pow(10.0, std::ceil(std::log10(hi * 1.5)));
  y.px_lo = top + plot_h;
  y.px_hi = top;
  draw_y_axis(svg, y, left, left + plot_w, axis_title);
  svg.line(left, top + plot_h, left + plot_w, top + plot_h);
  const double bar = (group - 20) / std::max<std::size_t>(1, series.size());
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const double gx = left + g * group + 10;
    for (std::size_t s = 0; s < series.size(); ++s) {
      const double x = values[g][s];
      if (!std::isfinite(x) || x <= 0) continue;
      const double top_px = y(x);
      svg.rect(gx + s * bar, top_px, bar - 2, y.px_lo - top_px, filled(kColours[s % 7]));
    }
    SvgTextStyle t = text_style(11, "end");
    t.rotate = -30;
    svg.text(gx + group / 2 - 8, top + plot_h + 16, groups[g], t);
  }
  for (std::size_t s = 0; s < series.size(); ++s) {
    const double lx = 20 + s * 160, ly = svg.height() - 14;
    svg.rect(lx, ly - 10, 12, 12, filled(kColours[s % 7]));
    svg.text(lx + 16, ly, series[s], text_style(11));
  }
  return svg;
}

Svg time_ratio_figure(const Study3Result& r) {
  std::vector<std::string> groups, series;
  for (const Table5Row& row : r.table5) groups.push_back(row.object);
  const Table5Row& first = r.table5.front();
  for (const Method5& m : first.methods)
    if (!(m.name == "ns" && m.precision == "double")) series.push_back(m.name == "ns" ? "ns " + m.precision : m.name);
  std::vector<std::vector<double>> values;
  for (const Table5Row& row : r.table5) {
    values.emplace_back();
    for (const Method5& m : row.methods)
      if (!(m.name == "ns" && m.precision == "double")) values.back().push_back(ratio_to_ns_double(row, m));
  }
  return log_bars("Table V: time of each method / time of ns double (log scale)", "time ratio", groups, series,
                  values);
}

Svg funnel_figure(const Study3Result& r) {
  std::vector<std::string> groups;
  const std::vector<std::string> series = {"pairs", "kept pairs", "triples", "candidates", "tested (# exec)",
                                           "force closure"};
  std::vector<std::vector<double>> values;
  for (const Table6Row& row : r.table6) {
    groups.push_back(row.object);
    const PrunedRun& p = row.pruned_filtered;
    values.push_back({double(row.pairs), double(p.kept_pairs), double(row.triples), double(p.candidate_triples),
                      double(p.tested_triples), double(p.force_closure)});
  }
  return log_bars("Table VI: the pruning funnel (log scale)", "count", groups, series, values);
}

}  // namespace

std::vector<std::string> write_figures3d(const Study3Result& r, const std::string& dir) {
  OutputDir out(dir);
  out.write("objects3d.svg", objects_figure(r).str());
  if (!r.table5.empty()) out.write("time_ratios3d.svg", time_ratio_figure(r).str());
  if (!r.table6.empty()) out.write("pruning_funnel3d.svg", funnel_figure(r).str());
  // One wrong grasp per erring method: the first object where it errs.
  if (!r.table5.empty())
    for (std::size_t m = 0; m < r.table5.front().methods.size(); ++m) {
      for (std::size_t i = 0; i < r.table5.size() && i < r.objects.size(); ++i) {
        const Method5& method = r.table5[i].methods[m];
        if (method.wrong.empty()) continue;
        const std::string name = method.name == "ns" ? "ns-" + method.precision : method.name;
        out.write("wrong3d_" + name + ".svg",
                  wrong_grasp3d_figure(r.objects[i], r.options.mu, method, r.options.t5.facets).str());
        break;
      }
    }
  return out.written();
}

}  // namespace fc
