// SPDX-License-Identifier: MIT
#include <cspace/error.hpp>
#include <cspace/scene_io.hpp>
#include <cspace/svg.hpp>

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <array>
#include <regex>
#include <string>
#include <vector>

namespace cspace {
namespace {

// xmllint --noout exits 0 only for well-formed XML.
bool well_formed(const std::string& svg) {
  // One file per test: ctest runs the tests of this suite in parallel.
  const std::string path = testing::TempDir() + "/cspace_" +
                           testing::UnitTest::GetInstance()->current_test_info()->name() + ".svg";
  std::ofstream(path) << svg;
  const std::string command = std::string(CSPACE_XMLLINT) + " --noout " + path + " 2>/dev/null";
  return std::system(command.c_str()) == 0;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto i = text.find(what); i != std::string::npos; i = text.find(what, i + 1)) ++n;
  return n;
}

TEST(Svg, XmllintRejectsBrokenXmlSoTheCheckCanFail) {
  EXPECT_FALSE(well_formed("<svg><g></svg>"));
}

TEST(Svg, SceneDrawingIsWellFormedAndHasEveryLayer) {
  const Scene scene = read_scene_file(std::string(CSPACE_DATA_DIR) + "/narrow-gap.scene");
  const std::string svg = draw_scene(scene).str();
  EXPECT_TRUE(well_formed(svg)) << svg;
  for (const char* id : {"bounds", "obstacles", "robots", "markers", "labels", "scale-bar"}) {
    EXPECT_NE(svg.find(std::string("<g id=\"") + id + "\">"), std::string::npos) << id;
  }
  EXPECT_EQ(count(svg, "<title>left</title>"), 1u);
  EXPECT_EQ(count(svg, "<title>right</title>"), 1u);
  // Once as a label, once in the legend.
  EXPECT_EQ(count(svg, ">start</text>"), 2u);
  EXPECT_EQ(count(svg, ">goal</text>"), 2u);
  EXPECT_NE(svg.find("units</text>"), std::string::npos);
  // The legend names every kind drawn.
  for (const char* entry : {">workspace bounds</text>", ">obstacle</text>", ">robot &apos;box&apos; at start and goal</text>"}) {
    EXPECT_EQ(count(svg, entry), 1u) << entry;
  }
}

// The x, y and font size of every <text> of the labels layer.
struct PlacedText {
  double x, y, size;
  std::string text;
};
std::vector<PlacedText> labels_of(const std::string& svg) {
  std::vector<PlacedText> out;
  const auto begin = svg.find("<g id=\"labels\">");
  const auto end = svg.find("</g>", begin);
  const std::regex text("<text x=\"([-0-9.]+)\" y=\"([-0-9.]+)\" font-size=\"([0-9.]+)\"[^>]*>([^<]*)</text>");
  const std::string layer = svg.substr(begin, end - begin);
  for (std::sregex_iterator i(layer.begin(), layer.end(), text), e; i != e; ++i) {
    out.push_back({std::stod((*i)[1]), std::stod((*i)[2]), std::stod((*i)[3]), (*i)[4]});
  }
  return out;
}

TEST(Svg, LabelsAtOnePointAreMovedApart) {
  SvgCanvas canvas(Box2{{0, 0}, {10, 10}}, 400.0);
  for (int i = 0; i < 12; ++i) canvas.label({5, 5}, "label " + std::to_string(i), 12.0, i % 2 == 0);
  const std::vector<PlacedText> labels = labels_of(canvas.str());
  ASSERT_EQ(labels.size(), 12u);
  // Boxes from the same width rule the canvas uses (0.6 em a letter): no two may overlap.
  auto box = [](const PlacedText& t, bool centred) {
    const double w = 0.6 * t.size * static_cast<double>(t.text.size());
    const double left = centred ? t.x - w / 2 : t.x;
    return std::array<double, 4>{left, t.y - t.size, left + w, t.y + 0.25 * t.size};
  };
  for (std::size_t i = 0; i < labels.size(); ++i) {
    for (std::size_t j = i + 1; j < labels.size(); ++j) {
      const auto a = box(labels[i], i % 2 == 0), b = box(labels[j], j % 2 == 0);
      const bool overlap = a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3];
      EXPECT_FALSE(overlap) << labels[i].text << " and " << labels[j].text;
    }
  }
  // The first keeps its own spot (centred on the point: x = 30 + 5 * 40).
  EXPECT_DOUBLE_EQ(labels[0].x, 230.0);
}

// Crossing-number test in doubles, independent of the code under test.
bool inside(const std::vector<Point2>& ring, const Point2& p) {
  bool in = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    if ((ring[i].y() > p.y()) != (ring[j].y() > p.y()) &&
        p.x() < (ring[j].x() - ring[i].x()) * (p.y() - ring[i].y()) / (ring[j].y() - ring[i].y()) + ring[i].x()) {
      in = !in;
    }
  }
  return in;
}

TEST(Svg, LabelPointsLieInsideNonConvexAndHoledPolygons) {
  // A U (box centre in the gap), a C, a thin L, and a square with a big hole (centre in the hole).
  const std::vector<std::vector<Point2>> shapes = {
      {{0, 0}, {6, 0}, {6, 6}, {4, 6}, {4, 2}, {2, 2}, {2, 6}, {0, 6}},
      {{0, 0}, {5, 0}, {5, 1}, {1, 1}, {1, 4}, {5, 4}, {5, 5}, {0, 5}},
      {{0, 0}, {10, 0}, {10, 0.1}, {0.1, 0.1}, {0.1, 10}, {0, 10}},
      {{0, 0}, {4, 0}, {4, 4}, {0, 4}}};
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    const std::vector<std::vector<Point2>> holes =
        k == 3 ? std::vector<std::vector<Point2>>{{{0.5, 0.5}, {0.5, 3.5}, {3.5, 3.5}, {3.5, 0.5}}}
               : std::vector<std::vector<Point2>>{};
    const Point2 p = label_point(shapes[k], holes);
    EXPECT_TRUE(inside(shapes[k], p)) << k << ": " << p.transpose();
    for (const auto& h : holes) EXPECT_FALSE(inside(h, p)) << k << ": " << p.transpose();
  }
  // In the U, the label stands in the wide base, away from its edges.
  const Point2 u = label_point(shapes[0], {});
  EXPECT_NEAR(u.y(), 1.0, 1e-9);
  EXPECT_NEAR(u.x(), 3.0, 1e-9);
  EXPECT_THROW(label_point({}, {}), InvalidArgument);
}

TEST(Svg, NamesInCrowdedObstaclesStayOnTheirObstacleAndFit) {
  // 10 x 10 unit squares 1.2 apart with long names: names that would overlap may move, but only
  // within their own square, and shrink (then shorten) to fit its width.
  SvgCanvas canvas(Box2{{-1, -1}, {13, 13}}, 800.0);
  std::vector<std::array<double, 4>> squares_px;  // x0, y0, x1, y1 in pixels
  const double scale = 800.0 / 14.0;
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 10; ++j) {
      const double x = 1.2 * i, y = 1.2 * j;
      canvas.label_inside({{x, y}, {x + 1, y}, {x + 1, y + 1}, {x, y + 1}}, {},
                          "obstacle_" + std::to_string(i) + "_" + std::to_string(j) + (i == 3 ? "_with_a_much_longer_name" : ""));
      squares_px.push_back({30 + (x + 1) * scale, 30 + (13 - y - 1) * scale, 30 + (x + 2) * scale, 30 + (13 - y) * scale});
    }
  }
  const std::vector<PlacedText> labels = labels_of(canvas.str());
  ASSERT_EQ(labels.size(), 100u);
  for (std::size_t k = 0; k < labels.size(); ++k) {
    const auto& q = squares_px[k];
    const double cx = labels[k].x, cy = labels[k].y - labels[k].size / 3;  // the label's centre
    EXPECT_TRUE(cx > q[0] && cx < q[2] && cy > q[1] && cy < q[3]) << labels[k].text << " at " << cx << ", " << cy;
    // It fits its square: 0.6 em a letter at its size.
    EXPECT_LE(0.6 * labels[k].size * static_cast<double>(labels[k].text.size() - (labels[k].text.find("\u2026") != std::string::npos ? 2 : 0)),
              (q[2] - q[0]) * 1.01) << labels[k].text;  // sizes are printed to 0.01 px
  }
  EXPECT_NE(labels[30].text.find("\u2026"), std::string::npos) << labels[30].text;  // shortened
}

TEST(Svg, TitleAndLegendAreDrawnAndLegendEntriesAreNotRepeated) {
  SvgCanvas canvas(Box2{{0, 0}, {1, 1}}, 200.0);
  const Point2 before = canvas.size_px();
  canvas.title("app: a <scene>");
  canvas.legend(SvgSwatch::area, SvgStyle{"red", "black", 1, 0.5, ""}, "obstacle");
  canvas.legend(SvgSwatch::line, SvgStyle{"none", "green", 2, 1, ""}, "path, length 3");
  canvas.legend(SvgSwatch::marker, SvgStyle{"blue", "white", 1, 1, ""}, "start");
  canvas.legend(SvgSwatch::area, SvgStyle{"red", "black", 1, 0.5, ""}, "obstacle");
  const std::string svg = canvas.str();
  EXPECT_TRUE(well_formed(svg)) << svg;
  EXPECT_EQ(count(svg, "<title>app: a &lt;scene&gt;</title>"), 1u);
  EXPECT_EQ(count(svg, ">app: a &lt;scene&gt;</text>"), 1u);
  EXPECT_EQ(count(svg, ">obstacle</text>"), 1u);
  EXPECT_EQ(count(svg, ">path, length 3</text>"), 1u);
  EXPECT_EQ(count(svg, ">start</text>"), 1u);
  // The title and the legend make the picture taller, not narrower.
  EXPECT_GT(canvas.size_px().y(), before.y() + 28);
  EXPECT_EQ(canvas.size_px().x(), before.x());
  EXPECT_NE(svg.find("height=\"" + std::to_string(static_cast<int>(canvas.size_px().y()))), std::string::npos);
}

TEST(Svg, PanelsMakeOneDocumentWithDistinctLayerIds) {
  std::vector<SvgCanvas> panels;
  for (int k = 0; k < 3; ++k) {
    SvgCanvas c(Box2{{0, 0}, {1, 1}}, 100.0);
    c.title("heading " + std::to_string(90 * k));
    c.marker(SvgLayer::markers, {0.5, 0.5}, 2.0, SvgStyle{});
    panels.push_back(c);
  }
  const std::string svg = svg_panels(panels, 2, "three headings");
  EXPECT_TRUE(well_formed(svg)) << svg;
  EXPECT_EQ(count(svg, "<g id=\"panel-"), 3u);
  for (const char* id : {"p1-markers", "p2-markers", "p3-markers"}) EXPECT_EQ(count(svg, std::string("\"") + id + "\""), 1u);
  EXPECT_EQ(count(svg, ">heading 180</text>"), 1u);
  EXPECT_EQ(count(svg, "<title>three headings</title>"), 1u);
  // Two columns: the third panel starts a second row.
  const double w = panels[0].size_px().x();
  EXPECT_NE(svg.find("id=\"panel-2\" transform=\"translate(" + std::to_string(w).substr(0, std::to_string(w).find('.') + 3)),
            std::string::npos) << svg;
  EXPECT_THROW(svg_panels({}, 2), InvalidArgument);
}

TEST(Svg, YAxisPointsUpAndTheViewBoxFollowsTheBounds) {
  SvgCanvas canvas(Box2{{0, 0}, {10, 5}}, 100.0);  // 10 px per unit, 30 px margins
  canvas.marker(SvgLayer::markers, {0, 0}, 2.0, SvgStyle{});
  canvas.marker(SvgLayer::markers, {10, 5}, 2.0, SvgStyle{});
  const std::string svg = canvas.str();
  EXPECT_TRUE(well_formed(svg));
  EXPECT_NE(svg.find("viewBox=\"0 0 160.00 110.00\""), std::string::npos) << svg;
  // World (0, 0) is the lower-left corner, (10, 5) the upper-right.
  EXPECT_NE(svg.find("cx=\"30.00\" cy=\"80.00\""), std::string::npos) << svg;
  EXPECT_NE(svg.find("cx=\"130.00\" cy=\"30.00\""), std::string::npos) << svg;
  EXPECT_THROW(SvgCanvas(Box2{{0, 0}, {0, 1}}), InvalidArgument);
}

TEST(Svg, EveryItemKindLandsInItsLayerAndTextIsEscaped) {
  SvgCanvas canvas(Box2{{0, 0}, {1, 1}});
  canvas.polygon(SvgLayer::cobstacles, {{0, 0}, {1, 0}, {0, 1}}, {{{0.1, 0.1}, {0.2, 0.1}, {0.1, 0.2}}},
                 SvgStyle{}, "Q<A>");
  canvas.polygon(SvgLayer::overlaps, {{0, 0}, {1, 0}, {0, 1}}, {}, SvgStyle{});
  canvas.segment(SvgLayer::graph_edges, {0, 0}, {1, 1}, SvgStyle{});
  canvas.polyline(SvgLayer::paths, {{0, 0}, {0.5, 0.5}, {1, 0}}, SvgStyle{});
  canvas.robot(Polygon{{{Decimal(0), Decimal(0)}, {Decimal(1), Decimal(0)}, {Decimal(0), Decimal(1)}}},
               Pose2{{0.5, 0.5}, 1.0}, SvgStyle{});
  canvas.label({0.5, 0.5}, "a & b < \"c\" 'd'\x01");
  const std::string svg = canvas.str();
  EXPECT_TRUE(well_formed(svg)) << svg;
  EXPECT_NE(svg.find("<title>Q&lt;A&gt;</title>"), std::string::npos);
  EXPECT_NE(svg.find("a &amp; b &lt; &quot;c&quot; &apos;d&apos;\xEF\xBF\xBD"), std::string::npos);  // U+FFFD for the control byte
  // Layers are painted in their fixed order whatever the order of the calls.
  const std::regex order("cobstacles[\\s\\S]*overlaps[\\s\\S]*graph-edges[\\s\\S]*paths[\\s\\S]*robots");
  EXPECT_TRUE(std::regex_search(svg, order));
  EXPECT_EQ(count(svg, "<path "), 3u);
  EXPECT_EQ(count(svg, "<polyline "), 1u);
  EXPECT_EQ(count(svg, "<line "), 2u);  // the edge and the scale bar
}

TEST(Svg, NamesThatNeedEscapingStayWellFormed) {
  const Scene scene = parse_scene("rect a&b<c> 0 0 1 1\nrect \"q\" 2 2 1 1\n");
  const std::string svg = draw_scene(scene).str();
  EXPECT_TRUE(well_formed(svg)) << svg;
  EXPECT_NE(svg.find("a&amp;b&lt;c&gt;"), std::string::npos);
}

}  // namespace
}  // namespace cspace
