#include "reports/figure_parts.hpp"

#include "corpus/test_objects.hpp"

namespace fc::figure {

SvgTextStyle text_style(double size, const std::string& anchor, bool bold) {
  SvgTextStyle t;
  t.size = size;
  t.anchor = anchor;
  t.bold = bold;
  return t;
}

SvgStyle stroke(const std::string& colour, double width, const std::string& fill, double opacity) {
  SvgStyle s;
  s.stroke = colour;
  s.stroke_width = width;
  s.fill = fill;
  s.opacity = opacity;
  return s;
}

SvgStyle filled(const std::string& colour, double opacity) {
  SvgStyle s;
  s.stroke = "none";
  s.fill = colour;
  s.opacity = opacity;
  return s;
}

std::vector<std::pair<double, double>> case_outline(const CaseResult& c, Box& box) {
  std::vector<std::pair<double, double>> pts;
  if (const TestObject* o = find_test_object(c.object)) pts = outline(*o, 400);
  for (const auto& [x, y] : pts) box.add(x, y);
  for (const Contact& k : c.contacts) box.add(k.x.get_d(), k.y.get_d());
  return pts;
}

double case_diameter(const Box& b) { return std::hypot(b.xmax - b.xmin, b.ymax - b.ymin); }

}  // namespace fc::figure
