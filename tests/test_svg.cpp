// reports/svg and reports/figures: the writer produces well-formed SVG
// (balanced tags, escaped text, no NaN), axes map values as stated, and the
// study's figures, drawn from a small real run, are well-formed documents
// holding the elements they are made of.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "corpus/test_objects.hpp"
#include "reports/figures.hpp"
#include "reports/study.hpp"
#include "support/svg.hpp"
#include "test_support.hpp"

namespace {

struct XmlCheck {
  bool ok = true;
  std::string error;
  std::map<std::string, int> elements;  // how many of each start tag
};

// A parse-light XML check: every tag closes in order, attribute values are
// quoted, '<' and '&' in text only as markup or entities.
XmlCheck check_xml(const std::string& s) {
  XmlCheck r;
  std::vector<std::string> stack;
  std::size_t i = 0;
  auto fail = [&](const std::string& why) {
    r.ok = false;
    r.error = why + " at offset " + std::to_string(i);
    return r;
  };
  while (i < s.size()) {
    if (s[i] == '&') {
      const std::size_t semi = s.find(';', i);
      if (semi == std::string::npos) return fail("unterminated entity");
      const std::string ent = s.substr(i, semi - i + 1);
      if (ent != "&amp;" && ent != "&lt;" && ent != "&gt;" && ent != "&quot;" && ent != "&apos;")
        return fail("unknown entity " + ent);
      i = semi + 1;
      continue;
    }
    if (s[i] != '<') {
      ++i;
      continue;
    }
    if (s.compare(i, 4, "<!--") == 0) {
      const std::size_t end = s.find("-->", i + 4);
      if (end == std::string::npos) return fail("unterminated comment");
      i = end + 3;
      continue;
    }
    if (s.compare(i, 2, "<?") == 0) {
      const std::size_t end = s.find("?>", i);
      if (end == std::string::npos) return fail("unterminated declaration");
      i = end + 2;
      continue;
    }
    // A tag: scan to its '>' outside quoted attribute values.
    std::size_t j = i + 1;
    char quote = 0;
    for (; j < s.size(); ++j) {
      if (quote) {
        if (s[j] == quote) quote = 0;
        else if (s[j] == '<') return fail("'<' inside an attribute value");
      } else if (s[j] == '"' || s[j] == '\'') {
        quote = s[j];
      } else if (s[j] == '>') {
        break;
      } else if (s[j] == '<') {
        return fail("'<' inside a tag");
      }
    }
    if (j >= s.size()) return fail("unterminated tag");
    std::string tag = s.substr(i + 1, j - i - 1);
    i = j + 1;
    if (!tag.empty() && tag[0] == '/') {
      const std::string name = tag.substr(1);
      if (stack.empty() || stack.back() != name) return fail("unbalanced </" + name + ">");
      stack.pop_back();
      continue;
    }
    const bool self_closing = !tag.empty() && tag.back() == '/';
    const std::string name = tag.substr(0, tag.find_first_of(" \t\n/"));
    if (name.empty()) return fail("empty tag name");
    ++r.elements[name];
    if (!self_closing) stack.push_back(name);
  }
  if (!stack.empty()) {
    i = s.size();
    return fail("unclosed <" + stack.back() + ">");
  }
  return r;
}

}  // namespace

TEST_CASE("svg: the checker itself rejects malformed documents", "[svg]") {
  CHECK(check_xml("<a><b/></a>").ok);
  CHECK_FALSE(check_xml("<a><b></a>").ok);
  CHECK_FALSE(check_xml("<a>x < y</a>").ok);
  CHECK_FALSE(check_xml("<a>fish & chips</a>").ok);
  CHECK_FALSE(check_xml("<a>").ok);
}

TEST_CASE("svg: every element, escaped text, well-formed", "[svg]") {
  fc::Svg svg(200, 100);
  svg.line(0, 0, 10, 10);
  svg.polyline({{0, 0}, {5, 5}, {10, 0}});
  svg.polygon({{0, 0}, {5, 5}, {10, 0}}, fc::SvgStyle{"red", 2, "#00ff00", 0.5, "4 2"});
  svg.circle(50, 50, 3);
  svg.rect(10, 10, -5, 20);  // negative width: normalised
  fc::SvgTextStyle ts;
  ts.rotate = -90;
  ts.anchor = "middle";
  svg.text(20, 20, "a<b & \"c\" > 'd'", ts);
  svg.arrow(0, 0, 30, 40);
  svg.begin_clipped_group(0, 0, 100, 100);
  svg.begin_group("translate(1 2)");
  svg.circle(1, 1, 1);
  svg.end_group();
  svg.end_group();
  svg.comment("two -- dashes");
  const std::string s = svg.str();

  const XmlCheck x = check_xml(s);
  INFO(x.error);
  REQUIRE(x.ok);
  CHECK(s.rfind("<?xml", 0) == 0);
  CHECK_THAT(s, Catch::Contains("xmlns=\"http://www.w3.org/2000/svg\""));
  CHECK(s.size() >= 7);
  CHECK(s.substr(s.size() - 7) == "</svg>\n");
  CHECK(x.elements.at("svg") == 1);
  CHECK(x.elements.at("line") == 2);  // the line and the arrow's shaft
  CHECK(x.elements.at("polyline") == 1);
  CHECK(x.elements.at("polygon") == 2);  // the polygon and the arrow's head
  CHECK(x.elements.at("circle") == 2);
  CHECK(x.elements.at("rect") == 3);  // background, the rect, the clip rectangle
  CHECK(x.elements.at("text") == 1);
  CHECK(x.elements.at("g") == 2);
  CHECK(x.elements.at("clipPath") == 1);
  CHECK_THAT(s, Catch::Contains("a&lt;b &amp; &quot;c&quot; &gt; &apos;d&apos;"));
  CHECK_THAT(s, Catch::Contains("<rect x=\"5\" y=\"10\" width=\"5\" height=\"20\""));
  CHECK_THAT(s, Catch::Contains("stroke-dasharray=\"4 2\""));
  CHECK_THAT(s, Catch::Contains("rotate(-90 20 20)"));
  CHECK_THAT(s, Catch::Contains("clip-path=\"url(#clip1)\""));
  CHECK(s.find("--") == s.find("<!--") + 2);  // the comment's own "--" was broken up
}

TEST_CASE("svg: non-finite coordinates drop the element, never reach the file", "[svg]") {
  fc::Svg svg(10, 10);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  svg.line(0, 0, nan, 1);
  svg.circle(std::numeric_limits<double>::infinity(), 0, 1);
  svg.polygon({{0, 0}, {nan, 0}, {1, 1}});
  svg.circle(1, 1, 1);
  CHECK(svg.skipped() == 3);
  const std::string s = svg.str();
  CHECK(check_xml(s).ok);
  CHECK(s.find("nan") == std::string::npos);
  CHECK(s.find("inf") == std::string::npos);
  CHECK(check_xml(s).elements.at("circle") == 1);
}

TEST_CASE("svg: an open group is an error, numbers are short", "[svg]") {
  fc::Svg svg(10, 10);
  svg.begin_group();
  CHECK_THROWS_AS(svg.str(), std::logic_error);
  svg.end_group();
  CHECK_THROWS_AS(svg.end_group(), std::logic_error);
  CHECK(fc::Svg::number(3.0) == "3");
  CHECK(fc::Svg::number(12.5) == "12.5");
  CHECK(fc::Svg::number(-0.001) == "0");
  CHECK(fc::Svg::number(1.234567) == "1.23");
}

TEST_CASE("svg: axes map linear and log scales", "[svg]") {
  fc::Axis lin{0, 10, 100, 200, false};
  CHECK(lin(0) == Approx(100));
  CHECK(lin(5) == Approx(150));
  CHECK(lin(10) == Approx(200));
  const auto lt = lin.ticks(5);
  REQUIRE(!lt.empty());
  CHECK(lt.front() == Approx(0));
  CHECK(lt.back() == Approx(10));
  fc::Axis lg{10, 10000, 300, 0, true};  // y axis: pixels grow downwards
  CHECK(lg(10) == Approx(300));
  CHECK(lg(100) == Approx(200));
  CHECK(lg(10000) == Approx(0));
  CHECK(lg.ticks() == std::vector<double>{10, 100, 1000, 10000});
  CHECK(fc::tick_label(1500) == "1.5k");
  CHECK(fc::tick_label(2000000) == "2M");
  CHECK(fc::tick_label(10) == "10");
}

TEST_CASE("figures: the study's SVGs are well-formed and hold their parts", "[svg][study]") {
  fc::StudyOptions o;
  o.objects = {"h-hexagon", "f"};
  o.mus = {mpq_class(3, 4)};
  o.n = 7;
  o.min_timing_s = 0;
  o.kernels = fc::study_kernels({"ns", "ns-hom"});
  const fc::StudyResult r = fc::run_study(o);

  const XmlCheck objects = check_xml(fc::objects_figure(r).str());
  REQUIRE(objects.ok);
  CHECK(objects.elements.at("polygon") == 2);  // two outlines
  CHECK(objects.elements.at("circle") == 2 * 7);  // the contacts
  const XmlCheck times = check_xml(fc::time_ratio_figure(r).str());
  REQUIRE(times.ok);
  CHECK(times.elements.at("rect") >= 1 + 2);  // background and one bar per kernel
  const XmlCheck errors = check_xml(fc::errors_figure(r).str());
  REQUIRE(errors.ok);
  CHECK(errors.elements.at("text") >= 3);

  // A wrong-grasp figure for a triple of the hexagon, whichever verdict it has:
  // both panels, the three contacts, the dual points and the arrows at infinity.
  const std::string w = fc::wrong_grasp_figure(r.cases[0], "ns", 0).str();
  const XmlCheck wrong = check_xml(w);
  INFO(wrong.error);
  REQUIRE(wrong.ok);
  CHECK(wrong.elements.at("circle") >= 3 + 1);
  CHECK(wrong.elements.at("clipPath") == 1);
  CHECK_THAT(w, Catch::Contains("u\u221e") && Catch::Contains("v\u221e") && Catch::Contains("force-dual plane"));
}
