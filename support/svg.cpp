#include "support/svg.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace fc {

Svg::Svg(double width, double height) : width_(width), height_(height) {}

std::string Svg::escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        // Control characters are not allowed in XML 1.0 (tab, LF, CR are).
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') {
          out += ' ';
        } else {
          out += c;
        }
    }
  }
  return out;
}

std::string Svg::number(double v) {
  if (!std::isfinite(v)) return "0";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  std::string s = buf;
  // Trim trailing zeros: 12.50 -> 12.5, 3.00 -> 3.
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

bool Svg::finite(std::initializer_list<double> v) {
  for (double d : v)
    if (!std::isfinite(d)) {
      ++skipped_;
      return false;
    }
  return true;
}

std::string Svg::style_attrs(const SvgStyle& s) {
  std::string a = " stroke=\"" + escape(s.stroke) + "\"";
  if (s.stroke != "none") a += " stroke-width=\"" + number(s.stroke_width) + "\"";
  a += " fill=\"" + escape(s.fill) + "\"";
  if (s.opacity != 1) a += " opacity=\"" + number(s.opacity) + "\"";
  if (!s.dash.empty()) a += " stroke-dasharray=\"" + escape(s.dash) + "\"";
  return a;
}

std::string Svg::points_attr(const std::vector<SvgPoint>& pts) {
  std::string a;
  for (const SvgPoint& p : pts) {
    if (!a.empty()) a += ' ';
    a += number(p.first) + "," + number(p.second);
  }
  return a;
}

void Svg::line(double x1, double y1, double x2, double y2, const SvgStyle& s) {
  if (!finite({x1, y1, x2, y2})) return;
  body_ += "<line x1=\"" + number(x1) + "\" y1=\"" + number(y1) + "\" x2=\"" + number(x2) + "\" y2=\"" +
           number(y2) + "\"" + style_attrs(s) + "/>\n";
}

void Svg::polyline(const std::vector<SvgPoint>& pts, const SvgStyle& s) {
  for (const SvgPoint& p : pts)
    if (!finite({p.first, p.second})) return;
  body_ += "<polyline points=\"" + points_attr(pts) + "\"" + style_attrs(s) + "/>\n";
}

void Svg::polygon(const std::vector<SvgPoint>& pts, const SvgStyle& s) {
  for (const SvgPoint& p : pts)
    if (!finite({p.first, p.second})) return;
  body_ += "<polygon points=\"" + points_attr(pts) + "\"" + style_attrs(s) + "/>\n";
}

void Svg::circle(double cx, double cy, double r, const SvgStyle& s) {
  if (!finite({cx, cy, r})) return;
  body_ += "<circle cx=\"" + number(cx) + "\" cy=\"" + number(cy) + "\" r=\"" + number(r) + "\"" + style_attrs(s) +
           "/>\n";
}

void Svg::rect(double x, double y, double w, double h, const SvgStyle& s) {
  if (!finite({x, y, w, h})) return;
  if (w < 0) x += w, w = -w;
  if (h < 0) y += h, h = -h;
  body_ += "<rect x=\"" + number(x) + "\" y=\"" + number(y) + "\" width=\"" + number(w) + "\" height=\"" +
           number(h) + "\"" + style_attrs(s) + "/>\n";
}

void Svg::text(double x, double y, const std::string& content, const SvgTextStyle& s) {
  if (!finite({x, y, s.rotate, s.size})) return;
  std::string a = "<text x=\"" + number(x) + "\" y=\"" + number(y) + "\" font-family=\"" + escape(s.family) +
                  "\" font-size=\"" + number(s.size) + "\" fill=\"" + escape(s.fill) + "\"";
  if (s.anchor != "start") a += " text-anchor=\"" + escape(s.anchor) + "\"";
  if (s.bold) a += " font-weight=\"bold\"";
  if (s.rotate != 0) a += " transform=\"rotate(" + number(s.rotate) + " " + number(x) + " " + number(y) + ")\"";
  body_ += a + ">" + escape(content) + "</text>\n";
}

void Svg::arrow(double x1, double y1, double x2, double y2, const SvgStyle& s, double head) {
  if (!finite({x1, y1, x2, y2, head})) return;
  const double dx = x2 - x1, dy = y2 - y1, len = std::hypot(dx, dy);
  if (len == 0) return;
  const double ux = dx / len, uy = dy / len;
  const double bx = x2 - head * ux, by = y2 - head * uy;  // base of the head
  line(x1, y1, bx, by, s);
  SvgStyle h = s;
  h.fill = s.stroke;
  h.stroke = "none";
  polygon({{x2, y2}, {bx - 0.45 * head * uy, by + 0.45 * head * ux}, {bx + 0.45 * head * uy, by - 0.45 * head * ux}},
          h);
}

void Svg::begin_group(const std::string& transform) {
  ++open_groups_;
  body_ += transform.empty() ? "<g>\n" : "<g transform=\"" + escape(transform) + "\">\n";
}

void Svg::begin_clipped_group(double x, double y, double w, double h) {
  const std::string id = "clip" + std::to_string(++clip_ids_);
  defs_ += "<clipPath id=\"" + id + "\"><rect x=\"" + number(x) + "\" y=\"" + number(y) + "\" width=\"" + number(w) +
           "\" height=\"" + number(h) + "\"/></clipPath>\n";
  ++open_groups_;
  body_ += "<g clip-path=\"url(#" + id + ")\">\n";
}

void Svg::end_group() {
  if (open_groups_ == 0) throw std::logic_error("Svg::end_group without begin_group");
  --open_groups_;
  body_ += "</g>\n";
}

void Svg::comment(const std::string& text) {
  std::string t = text;
  for (std::size_t p; (p = t.find("--")) != std::string::npos;) t.replace(p, 2, "- -");
  if (!t.empty() && t.back() == '-') t += ' ';
  body_ += "<!-- " + t + " -->\n";
}

std::string Svg::str() const {
  if (open_groups_ != 0) throw std::logic_error("Svg::str with an open group");
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + number(width_) + "\" height=\"" +
         number(height_) + "\" viewBox=\"0 0 " + number(width_) + " " + number(height_) + "\">\n";
  if (!defs_.empty()) out += "<defs>\n" + defs_ + "</defs>\n";
  out += "<rect x=\"0\" y=\"0\" width=\"" + number(width_) + "\" height=\"" + number(height_) +
         "\" fill=\"white\"/>\n";
  out += body_;
  out += "</svg>\n";
  return out;
}

bool Svg::save(const std::string& path) const {
  std::ofstream out(path, std::ios::binary);
  out << str();
  out.close();
  return static_cast<bool>(out);
}

double Axis::operator()(double v) const {
  double a = lo, b = hi, x = v;
  if (log) {
    a = std::log10(lo);
    b = std::log10(hi);
    x = v > 0 ? std::log10(v) : a;
  }
  if (b == a) return (px_lo + px_hi) / 2;
  return px_lo + (x - a) / (b - a) * (px_hi - px_lo);
}

std::vector<double> Axis::ticks(int target) const {
  std::vector<double> out;
  if (!(hi > lo)) return {lo};
  if (log) {
    for (double p = std::pow(10.0, std::floor(std::log10(lo))); p <= hi * 1.0000001; p *= 10)
      if (p >= lo * 0.9999999) out.push_back(p);
    return out;
  }
  const double raw = (hi - lo) / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  for (double t = std::ceil(lo / step) * step; t <= hi + step * 1e-9; t += step)
    out.push_back(std::fabs(t) < step * 1e-9 ? 0 : t);
  return out;
}

std::string tick_label(double v) {
  char buf[32];
  const double a = std::fabs(v);
  auto fmt = [&](double x, const char* suffix) {
    if (std::fabs(x - std::round(x)) < 1e-9) {
      std::snprintf(buf, sizeof buf, "%.0f%s", x, suffix);
    } else {
      std::snprintf(buf, sizeof buf, "%.3g%s", x, suffix);
    }
    return std::string(buf);
  };
  if (a >= 1e6) return fmt(v / 1e6, "M");
  if (a >= 1e3) return fmt(v / 1e3, "k");
  return fmt(v, "");
}

void draw_x_axis(Svg& svg, const Axis& x, double y_px, const std::string& title) {
  svg.line(x.px_lo, y_px, x.px_hi, y_px);
  SvgTextStyle ts;
  ts.size = 10;
  ts.anchor = "middle";
  for (double t : x.ticks()) {
    const double px = x(t);
    svg.line(px, y_px, px, y_px + 4);
    svg.text(px, y_px + 15, tick_label(t), ts);
  }
  if (!title.empty()) {
    ts.size = 12;
    svg.text((x.px_lo + x.px_hi) / 2, y_px + 32, title, ts);
  }
}

void draw_y_axis(Svg& svg, const Axis& y, double x_px, double x_right, const std::string& title) {
  svg.line(x_px, y.px_lo, x_px, y.px_hi);
  SvgTextStyle ts;
  ts.size = 10;
  ts.anchor = "end";
  SvgStyle grid;
  grid.stroke = "#dddddd";
  for (double t : y.ticks()) {
    const double py = y(t);
    if (x_right > x_px) svg.line(x_px, py, x_right, py, grid);
    svg.line(x_px - 4, py, x_px, py);
    svg.text(x_px - 6, py + 3.5, tick_label(t), ts);
  }
  if (!title.empty()) {
    ts.size = 12;
    ts.anchor = "middle";
    ts.rotate = -90;
    svg.text(x_px - 42, (y.px_lo + y.px_hi) / 2, title, ts);
  }
}

}  // namespace fc
