#include "test_data.h"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

namespace clm {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool is_well_formed_xml(const std::filesystem::path& file) {
  return std::system(("xmllint --noout '" + file.string() + "' 2>/dev/null").c_str()) == 0;
}

/// The text of layer `id` (between its <g> and the next layer).
std::string layer(const std::string& svg, const std::string& id) {
  const auto start = svg.find("<g id=\"" + id + "\">");
  if (start == std::string::npos) return "";
  const auto end = svg.find("</g>", start);
  return svg.substr(start, end - start);
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

TEST(RenderCommand, SvgHasTheLayersAndCountsOfThePlan) {
  const auto out = test::write_temp_file("r400.svg", "");
  const auto r = test::run_clm({"render", std::string(CLM_DATA_DIR) + "/r400.json", "--at", "150", "-o", out.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_TRUE(is_well_formed_xml(out));
  const std::string svg = slurp(out);
  for (const char* id : {"corridor", "mapped", "failed", "gaps", "path", "plan", "traversals", "vehicle", "scale", "legend"}) {
    EXPECT_NE(svg.find(std::string("<g id=\"") + id + "\">"), std::string::npos) << id;
  }
  EXPECT_EQ(count(layer(svg, "traversals"), "<text"), 24u);  // r400 plain CLM has 24 traversals
  EXPECT_EQ(count(layer(svg, "gaps"), "<circle"), 10u);      // and 10 gaps, one witness each
  EXPECT_GE(count(layer(svg, "plan"), "marker-end"), 24u);   // every leg has an arrow
  EXPECT_NE(layer(svg, "corridor").find(" A "), std::string::npos) << "arcs must be SVG arcs";
  // Every circle and text lies within the viewBox.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(svg, m, std::regex("viewBox=\"([-0-9.]+) ([-0-9.]+) ([-0-9.]+) ([-0-9.]+)\"")));
  const double x0 = std::stod(m[1]), y0 = std::stod(m[2]), x1 = x0 + std::stod(m[3]), y1 = y0 + std::stod(m[4]);
  const std::regex point("<(?:circle cx|text x)=\"([-0-9.]+)\" (?:cy|y)=\"([-0-9.]+)\"");
  int points = 0;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), point); it != std::sregex_iterator(); ++it, ++points) {
    const double x = std::stod((*it)[1]), y = std::stod((*it)[2]);
    EXPECT_TRUE(x >= x0 && x <= x1 && y >= y0 && y <= y1) << x << ", " << y;
  }
  EXPECT_GT(points, 30);
}

TEST(RenderCommand, LateAreaIsDrawnWhenTheUavIsSlow) {
  const auto out = test::write_temp_file("slow.svg", "");
  const auto r = test::run_clm({"render", std::string(CLM_DATA_DIR) + "/straight.json", "--v-uav", "15", "--at", "200", "-o",
                                out.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(layer(slurp(out), "failed").find("<path"), std::string::npos) << "expired, unmapped area missing";
}

TEST(RenderCommand, PngThroughRsvgConvert) {
  if (std::system("command -v rsvg-convert >/dev/null 2>&1") != 0) GTEST_SKIP() << "rsvg-convert not installed";
  const auto out = test::write_temp_file("r200.png", "");
  const auto r = test::run_clm({"render", std::string(CLM_DATA_DIR) + "/r200.json", "-o", out.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp(out).substr(1, 3), "PNG");
}

TEST(RenderCommand, BadInputExitsTwo) {
  const auto no_output = test::run_clm({"render", std::string(CLM_DATA_DIR) + "/r200.json"});
  EXPECT_EQ(no_output.status, 2);
  EXPECT_NE(no_output.err.find("-o"), std::string::npos);
  const auto bad_time = test::run_clm({"render", std::string(CLM_DATA_DIR) + "/r200.json", "--at", "-3", "-o", "/tmp/x.svg"});
  EXPECT_EQ(bad_time.status, 2);
  EXPECT_NE(bad_time.err.find("--at"), std::string::npos);
}

TEST(SweepPlot, CoverageAgainstSpeedWithOneLinePerScenario) {
  const auto plot = test::write_temp_file("plot.svg", "");
  const auto r = test::run_clm({"sweep", std::string(CLM_DATA_DIR) + "/straight.json", std::string(CLM_DATA_DIR) + "/r200.json",
                                "--speeds", "36:40:2", "--tol", "1", "--planner", "clm-certified", "--plot", plot.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_TRUE(is_well_formed_xml(plot));
  const std::string svg = slurp(plot);
  EXPECT_EQ(count(layer(svg, "series"), "<path"), 2u);
  EXPECT_NE(svg.find("UAV speed v_uav (m/s)"), std::string::npos);
  EXPECT_NE(svg.find("coverage (%)"), std::string::npos);
  EXPECT_NE(svg.find("(w/f) v_gv = 20.00 m/s"), std::string::npos);
  EXPECT_EQ(count(layer(svg, "least-speeds"), "<circle"), 2u);
}

}  // namespace
}  // namespace clm
