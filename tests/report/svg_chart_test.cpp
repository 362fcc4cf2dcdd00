// Charts against the data they plot: radar vertices at the indices, one marker per point with its value, one cell
// per grid value.
#include "report/svg_chart.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>

namespace glab {
namespace {

std::vector<std::string> all(const std::string& text, const std::string& pattern) {
  std::vector<std::string> out;
  const std::regex re(pattern);
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it)
    out.push_back((*it)[1]);
  return out;
}

TEST(SvgChart, RadarVerticesAreTheIndicesOnTheirAxes) {
  RadarChart c;
  c.axes = {"S", "R", "C", "W"};
  c.series = {{"top", "#f00", {}, {1.0, 0.5, 0.25, 0.0}, {}, {}}};
  const std::string svg = svg_radar_chart(c);
  const auto polygons = all(svg, "class=\"radar\" points=\"([^\"]*)\"");
  ASSERT_EQ(polygons.size(), 1u);
  std::vector<double> xy;
  for (const auto& v : all(polygons[0], "([-0-9.]+)")) xy.push_back(std::stod(v));
  ASSERT_EQ(xy.size(), 8u);
  // Axis 0 points up from the centre, axis 1 right: value 1 on axis 0 is one radius above the centre.
  EXPECT_NEAR(xy[0], kRadarCentreX, 0.06);
  EXPECT_NEAR(xy[1], kRadarCentreY - kRadarRadius, 0.06);
  EXPECT_NEAR(xy[2], kRadarCentreX + kRadarRadius * 0.5, 0.06);
  EXPECT_NEAR(xy[3], kRadarCentreY, 0.06);
  EXPECT_NEAR(xy[4], kRadarCentreX, 0.06);
  EXPECT_NEAR(xy[5], kRadarCentreY + kRadarRadius * 0.25, 0.06);
  EXPECT_NEAR(xy[6], kRadarCentreX, 0.06);  // value 0: the centre
  EXPECT_NEAR(xy[7], kRadarCentreY, 0.06);
}

TEST(SvgChart, LineChartHasOneMarkerPerValueWithItsHoverValue) {
  LineChart c;
  c.title = "Q(cut_depth)";
  c.x_label = "cut_depth (m)";
  c.series = {{"Q", "#000", {0, 0.01, 0.02}, {0.1, NAN, 0.3}, {0.05, NAN, 0.2}, {0.2, NAN, 0.4}},
              {"S", "#f00", {0, 0.01, 0.02}, {0.5, 0.6, 0.7}, {}, {}}};
  const std::string svg = svg_line_chart(c);
  const auto ys = all(svg, "class=\"point\"[^>]*data-y=\"([^\"]*)\"");
  EXPECT_EQ(ys, (std::vector<std::string>{"0.1", "0.3", "0.5", "0.6", "0.7"}));  // the NaN is a gap
  EXPECT_NE(svg.find("<title>Q: 0.3 at 0.02 [0.2, 0.4]</title>"), std::string::npos);
  EXPECT_NE(svg.find("cut_depth (m)"), std::string::npos);
  // Higher values are drawn higher: y pixels decrease as the value grows.
  const auto cy = all(svg, "class=\"point\" cx=\"[^\"]*\" cy=\"([^\"]*)\"");
  ASSERT_EQ(cy.size(), 5u);
  EXPECT_GT(std::stod(cy[2]), std::stod(cy[3]));
  EXPECT_GT(std::stod(cy[3]), std::stod(cy[4]));
}

TEST(SvgChart, GridsHaveOneCellPerValue) {
  Heatmap m;
  m.x = {0, 45, 90};
  m.y = {-30, 30};
  m.z = {{0.1, 0.2, 0.3}, {0.4, NAN, 0.6}};
  m.value_label = "A";
  const std::string svg = svg_heatmap(m);
  EXPECT_EQ(all(svg, "(class=\"cell\")").size(), 6u);
  EXPECT_NE(svg.find("no value"), std::string::npos);
  ClassMap k;
  k.x = {-0.01, 0, 0.01};
  k.y = {0};
  k.cls = {{"aligned", "misaligned", "dropped"}};
  const std::string map = svg_class_map(k);
  EXPECT_EQ(all(map, "(class=\"cell\")").size(), 3u);
  for (const char* c : {"aligned", "misaligned", "dropped"})
    EXPECT_NE(map.find("fill=\"" + class_color(c) + "\"><title>"), std::string::npos) << c;
  EXPECT_NE(class_color("aligned"), class_color("dropped"));
}

}  // namespace
}  // namespace glab
