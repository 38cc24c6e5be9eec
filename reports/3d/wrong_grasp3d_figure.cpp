#include "reports/3d/wrong_grasp3d_figure.hpp"

#include <cmath>

#include "kernels/3d/evaluate3.hpp"
#include "kernels/3d/ns3.hpp"
#include "kernels/3d/reduction3.hpp"
#include "kernels/3d/wrenches6.hpp"
#include "reports/3d/projection3d.hpp"
#include "reports/figure_parts.hpp"

namespace fc {

using namespace figure;

namespace {

const char* const kContactColours[] = {"#d62728", "#2ca02c", "#1f77b4"};

const char* case_name(Reduction3Case c) {
  switch (c) {
    case Reduction3Case::CollinearContacts: return "collinear contacts";
    case Reduction3Case::ConeMissesPlane: return "a cone misses the contact plane";
    case Reduction3Case::ConeTangentToPlane: return "a cone is tangent to the contact plane";
    case Reduction3Case::ConeTouchesPlane: return "a cone touches the contact plane";
    case Reduction3Case::Planar: return "planar";
  }
  return "";
}

void draw_3d(Svg& svg, const Object3Input& o, const Grasp3& g, const Method5& m, int facets, double px, double py,
             double pw, double ph) {
  const Projection pr;
  Box box;
  std::vector<Vec3> v;
  for (const Vec3Q& q : o.mesh.vertices) v.push_back(to_vec(q)), box.add(pr.x(v.back()), pr.y(v.back()));
  const double diameter = case_diameter(box);
  box.pad(0.08);
  const View view = View::fit(box.xmin, box.xmax, box.ymin, box.ymax, px, py, pw, ph);
  auto P = [&](const Vec3& p) { return view.P(pr.x(p), pr.y(p)); };
  for (const auto& t : o.mesh.triangles) {
    const Vec3 n = cross(sub(v[t[1]], v[t[0]]), sub(v[t[2]], v[t[0]]));
    if (dot(n, pr.towards) <= 0) continue;
    svg.polygon({P(v[t[0]]), P(v[t[1]]), P(v[t[2]])}, stroke("#cccccc", 0.3, "#eeeeee", 0.5));
  }
  std::vector<SvgPoint> tri;
  for (const Contact3& c : g.contacts) tri.push_back(P(to_vec(c.p)));
  svg.polygon(tri, stroke("#555555", 1, "#ffd27f", 0.35));
  const double L = 0.25 * diameter;
  for (int i = 0; i < 3; ++i) {
    const Contact3& c = g.contacts[i];
    const Vec3 p = to_vec(c.p), n = unit(to_vec(c.n));
    const double mu = c.mu.get_d();
    Vec3 a = unit(cross(n, std::fabs(n[0]) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0}));
    const Vec3 b = cross(n, a);
    std::vector<SvgPoint> rim;
    for (int k = 0; k < 48; ++k) {
      const double t = 2 * M_PI * k / 48;
      rim.push_back(P(add(p, scale(add(n, scale(add(scale(a, std::cos(t)), scale(b, std::sin(t))), mu)), L))));
    }
    svg.polygon(rim, stroke(kContactColours[i], 1, kContactColours[i], 0.15));
    for (int k = 0; k < 48; k += 12) svg.line(P(p).first, P(p).second, rim[k].first, rim[k].second, stroke(kContactColours[i], 0.8));
    if (m.name != "ns") {
      SvgStyle dashed = stroke("#333333", 0.6);
      dashed.dash = "3 2";
      for (const Vec3d& e : inscribed_pyramid_edges(to_vec3d(c.n), nearest_double(c.mu), facets)) {
        const Vec3 q = add(p, scale(Vec3{e[0], e[1], e[2]}, L));
        svg.line(P(p).first, P(p).second, P(q).first, P(q).second, dashed);
      }
    }
    svg.circle(P(p).first, P(p).second, 3, filled(kContactColours[i]));
  }
}

void draw_plane(Svg& svg, const Grasp3& g, double px, double py, double pw, double ph) {
  const Reduction3<double> red = reduce3(to_grasp3_view<double>(g));
  if (red.kase != Reduction3Case::Planar) {
    svg.text(px + pw / 2, py + ph / 2, std::string("no planar test: ") + case_name(red.kase),
             text_style(12, "middle"));
    return;
  }
  // Planar coordinates are scaled by |u| (x) and |u||m| (y): undone here.
  const Vec3 u = sub(to_vec(g.contacts[1].p), to_vec(g.contacts[0].p));
  const Vec3 w = sub(to_vec(g.contacts[2].p), to_vec(g.contacts[0].p));
  const double su = norm(u), sv = norm(u) * norm(cross(u, w));
  Box box;
  std::array<std::pair<double, double>, 3> pt;
  for (int i = 0; i < 3; ++i) {
    const PlanarSlice<double>& s = (*red.slices)[i];
    pt[i] = {s.x / su, s.y / sv};
    box.add(pt[i].first, pt[i].second);
  }
  const double d = case_diameter(box);
  box.pad(0.35);
  const View view = View::fit(box.xmin, box.xmax, box.ymin, box.ymax, px, py, pw, ph);
  svg.polygon({view.P(pt[0].first, pt[0].second), view.P(pt[1].first, pt[1].second), view.P(pt[2].first, pt[2].second)},
              stroke("#555555", 1, "#ffd27f", 0.35));
  for (int i = 0; i < 3; ++i) {
    const PlanarSlice<double>& s = (*red.slices)[i];
    double e[2][2];
    if (s.with_root()) {
      const double r = std::sqrt(s.disc);
      e[0][0] = s.lx + r * s.rx, e[0][1] = s.ly + r * s.ry, e[1][0] = s.lx - r * s.rx, e[1][1] = s.ly - r * s.ry;
    } else {
      e[0][0] = s.lx, e[0][1] = s.ly, e[1][0] = s.rx, e[1][1] = s.ry;
    }
    std::vector<SvgPoint> wedge = {view.P(pt[i].first, pt[i].second)};
    for (auto& edge : e) {
      const double x = edge[0] / su, y = edge[1] / sv, l = std::hypot(x, y);
      if (!(l > 0)) continue;
      wedge.push_back(view.P(pt[i].first + 0.3 * d * x / l, pt[i].second + 0.3 * d * y / l));
    }
    svg.polygon(wedge, stroke(kContactColours[i], 1, kContactColours[i], 0.25));
    svg.circle(wedge[0].first, wedge[0].second, 3, filled(kContactColours[i]));
  }
}

}  // namespace

Svg wrong_grasp3d_figure(const Object3Input& object, const mpq_class& mu, const Method5& method, int facets) {
  const Triple3& t = method.wrong.front();
  const std::vector<Contact3> contacts = circular_contacts(object, mu);
  Grasp3 g;
  g.contacts = {contacts[t[0]], contacts[t[1]], contacts[t[2]]};
  const bool fc = evaluate3<precision::Exact>(Ns3Kernel{}, g) == Verdict::ForceClosure;
  Svg svg(820, 440);
  const std::string who = method.name == "ns" ? "ns " + method.precision : method.name;
  svg.text(410, 22,
           who + " on " + object.name + ", contacts " + std::to_string(t[0]) + ", " + std::to_string(t[1]) + ", " +
               std::to_string(t[2]) + ": exact " + (fc ? "force closure" : "not force closure") + ", " + who +
               " says the opposite (" + (method.wrong_given.front() ? "linearization / input" : "arithmetic") + ")",
           text_style(12, "middle", true));
  svg.text(205, 44, "in space: cones (solid), the pyramid the method was given (dashed)", text_style(10, "middle"));
  svg.text(615, 44, "in the contact plane: the slices of the cones", text_style(10, "middle"));
  draw_3d(svg, object, g, method, facets, 10, 54, 390, 376);
  draw_plane(svg, g, 420, 54, 390, 376);
  return svg;
}

}  // namespace fc
