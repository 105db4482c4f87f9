#include "app/io/plan_io.h"
#include "geometry/input_error.h"
#include "planner/clm_planner.h"
#include "test_data.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace clm {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(PlanFile, RoundTripIsExactOnEveryScenario) {
  for (const auto& file : test::scenario_files()) {
    Scenario sc = test::load_scenario(file);
    sc.horizon = 150;  // include hover legs
    const Plan plan = ClmPlanner().plan(sc);
    const Plan back = read_plan(parse_json(plan_json(plan).dump(), "plan"), sc.path);
    EXPECT_EQ(back, plan) << sc.name;
    EXPECT_EQ(back.traversals, plan.traversals) << sc.name;
    EXPECT_EQ(back.planner, "clm");
  }
}

TEST(PlanFile, CommandWritesAPlanThatReadsBackToThePlannersPlan) {
  const std::string scenario = std::string(CLM_DATA_DIR) + "/spiral.json";
  const auto out = test::write_temp_file("spiral_plan.json", "");
  const auto r = test::run_clm({"plan", scenario, "-o", out.string(), "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const Scenario sc = test::load_scenario(scenario);
  EXPECT_EQ(read_plan(parse_json(slurp(out), "plan"), sc.path), ClmPlanner().plan(sc));
  // Reading it back through the command gives the same report, to the byte.
  const auto again = test::run_clm({"plan", scenario, "--plan", out.string(), "--json"});
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(again.out, r.out);
  const auto report = nlohmann::json::parse(r.out);
  EXPECT_EQ(report["plan"]["traversals"], ClmPlanner().plan(sc).traversals.size());
}

struct BadPlan {
  const char* name;
  std::string legs;
  std::string field;
};
void PrintTo(const BadPlan& c, std::ostream* os) { *os << c.name; }

class MalformedPlan : public ::testing::TestWithParam<BadPlan> {};

TEST_P(MalformedPlan, ExitsTwoNamingTheLeg) {
  const auto file = test::write_temp_file(std::string(GetParam().name) + "_plan.json", R"({"legs": )" + GetParam().legs + "}");
  const auto r = test::run_clm({"plan", std::string(CLM_DATA_DIR) + "/straight.json", "--plan", file.string()});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(r.out.empty());
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(GetParam().field), std::string::npos) << r.err;
}

INSTANTIATE_TEST_SUITE_P(
    Plans, MalformedPlan,
    ::testing::Values(
        BadPlan{"gap", R"([{"line": {"from": [0, 0], "to": [1, 0]}}, {"line": {"from": [2, 0], "to": [3, 0]}}])", "legs[1]"},
        BadPlan{"not_circular", R"([{"arc": {"center": [0, 0], "from": [1, 0], "to": [0, 2], "ccw": true}}])", "legs[0].arc"},
        BadPlan{"zero_length", R"([{"line": {"from": [0, 0], "to": [0, 0]}}])", "legs[0]"},
        BadPlan{"two_kinds", R"([{"line": {"from": [0, 0], "to": [1, 0]}, "hover": {}}])", "legs[0]"},
        BadPlan{"hover_off_path", R"([{"line": {"from": [0, 0], "to": [1, 0]}}, {"hover": {"until_known": {"piece": 3, "at": 0}}}])",
                "legs[1].hover.until_known.piece"},
        BadPlan{"hover_beyond_piece", R"([{"line": {"from": [0, 0], "to": [1, 0]}}, {"hover": {"until_known": {"piece": 0, "at": 5000}}}])",
                "legs[1].hover.until_known.at"},
        BadPlan{"ccw_not_bool", R"([{"arc": {"center": [0, 0], "from": [1, 0], "to": [0, 1], "ccw": 1}}])", "legs[0].arc.ccw"},
        BadPlan{"unknown_field", R"([{"line": {"from": [0, 0], "to": [1, 0], "speed": 3}}])", "legs[0].line.speed"},
        BadPlan{"no_moving_leg", R"([])", "legs"},
        BadPlan{"inexact_point", R"([{"line": {"from": [0, 0], "to": ["x", 0]}}])", "legs[0].line.to[0]"}),
    [](const ::testing::TestParamInfo<BadPlan>& info) { return std::string(info.param.name); });

TEST(PlanFile, ArcAnglesFollowTheDirection) {
  const ArcLeg ccw{{0, 0}, {1, 0}, {0, 1}, true}, cw{{0, 0}, {1, 0}, {0, 1}, false};
  const Interval half_pi = Interval::pi() / Interval(Rational(2));
  EXPECT_TRUE((arc_angle(ccw) - half_pi).contains(0));
  EXPECT_TRUE((arc_angle(cw) - Interval(Rational(3)) * half_pi).contains(0));
  EXPECT_TRUE((arc_angle(ArcLeg{{0, 0}, {1, 0}, {-1, 0}, false}) - Interval::pi()).contains(0));
}

}  // namespace
}  // namespace clm
