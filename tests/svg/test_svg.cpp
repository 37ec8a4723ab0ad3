// SPDX-License-Identifier: MIT
#include <cspace/error.hpp>
#include <cspace/scene_io.hpp>
#include <cspace/svg.hpp>

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <regex>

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
  EXPECT_EQ(count(svg, ">start</text>"), 1u);
  EXPECT_EQ(count(svg, ">goal</text>"), 1u);
  EXPECT_NE(svg.find("units</text>"), std::string::npos);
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
