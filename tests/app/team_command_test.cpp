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

const std::string kR400 = std::string(CLM_DATA_DIR) + "/r400.json";
const std::string kStraight = std::string(CLM_DATA_DIR) + "/straight.json";

TEST(TeamCommand, ATeamOfOneReportsDigitForDigitAsTheSingleUav) {
  const auto single = test::write_temp_file("single.json", "");
  ASSERT_EQ(test::run_clm({"plan", kR400, "-o", single.string()}).status, 0);
  nlohmann::json file = nlohmann::json::parse(slurp(single));
  const nlohmann::json team = {{"planner", file["planner"]}, {"uavs", {{{"legs", file["legs"]}, {"traversals", file["traversals"]}}}}};
  const auto team_file = test::write_temp_file("team_of_one.json", team.dump());
  const auto from_planner = test::run_clm({"verify", kR400, "--v-uav", "60", "--json"});
  const auto from_single = test::run_clm({"verify", kR400, "--v-uav", "60", "--json", "--plan", single.string()});
  const auto from_team = test::run_clm({"verify", kR400, "--v-uav", "60", "--json", "--plan", team_file.string(), "--uavs", "1"});
  ASSERT_EQ(from_team.status, 0) << from_team.err;
  EXPECT_EQ(from_planner.out, from_single.out);
  EXPECT_EQ(from_single.out, from_team.out);
}

TEST(TeamCommand, ATeamPlanFileRoundTrips) {
  const auto file = test::write_temp_file("team.json", "");
  ASSERT_EQ(test::run_clm({"plan", kStraight, "--uavs", "2", "-o", file.string()}).status, 0);
  const auto j = nlohmann::json::parse(slurp(file));
  ASSERT_EQ(j["uavs"].size(), 2u);
  const auto planned = test::run_clm({"verify", kStraight, "--uavs", "2", "--json"});
  const auto read_back = test::run_clm({"verify", kStraight, "--uavs", "2", "--json", "--plan", file.string()});
  ASSERT_EQ(read_back.status, 0) << read_back.err;
  EXPECT_EQ(planned.out, read_back.out);
  const auto report = nlohmann::json::parse(planned.out);
  EXPECT_EQ(report["plan"]["uavs"].size(), 2u);
  EXPECT_EQ(report["plan"]["min_separation"]["lo"], "200");
  EXPECT_EQ(report["temporal"]["status"], "complete");  // lanes of 200 m need 10 m/s; the scenario flies 25
}

TEST(TeamCommand, EveryTeamPlanFileIsCertifiedAtTheScenariosSpeed) {
  // A fixed strategy's team: certified by `clm plan` at v_uav (straight
  // flies 25 m/s; two lanes need 10), the claim the verifier's own verdict.
  const auto file = test::write_temp_file("certified_team.json", "");
  ASSERT_EQ(test::run_clm({"plan", kStraight, "--uavs", "2", "--planner", "clm-balanced", "-o", file.string()}).status, 0);
  const auto j = nlohmann::json::parse(slurp(file));
  ASSERT_TRUE(j.contains("coverage")) << j.dump();
  EXPECT_EQ(j["coverage"]["v_uav"], "25");
  EXPECT_EQ(j["complete_at"], "25");
  EXPECT_EQ(j["coverage"]["percent"]["hi"], "100");
  const auto report = nlohmann::json::parse(test::run_clm({"verify", kStraight, "--uavs", "2", "--json", "--plan", file.string()}).out);
  EXPECT_EQ(report["temporal"]["status"], "complete");
  // Below the lanes' speed the claim is the coverage enclosure, without complete_at.
  ASSERT_EQ(test::run_clm({"plan", kStraight, "--uavs", "2", "--v-uav", "6", "-o", file.string()}).status, 0);
  const auto slow = nlohmann::json::parse(slurp(file));
  EXPECT_FALSE(slow.contains("complete_at"));
  ASSERT_TRUE(slow.contains("coverage"));
  const auto slow_report =
      nlohmann::json::parse(test::run_clm({"verify", kStraight, "--uavs", "2", "--v-uav", "6", "--json", "--plan", file.string()}).out);
  EXPECT_EQ(slow_report["temporal"]["status"], "failed");
}

TEST(TeamCommand, BadTeamFilesExitTwoNamingTheUavAndLeg) {
  const std::string a = R"({"line": {"from": [0, -50], "to": [0, 50]}})", b = R"({"line": {"from": [10, -50], "to": [10, 50]}})";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"uavs": [{"legs": [)" + a + R"(]}, {"legs": []}]})", "uavs[1].legs"},
      {R"({"uavs": [{"legs": [)" + a + R"(]}, {"legs": [)" + b + "," + a + R"(]}]})", "uavs[1].legs[1]"},
      {R"({"uavs": []})", "uavs"},
      {R"({"uavs": [{"legs": [)" + a + R"(], "speed": 3}]})", "uavs[0].speed"},
  };
  for (const auto& [text, field] : cases) {
    const auto file = test::write_temp_file("bad_team.json", text);
    const auto r = test::run_clm({"verify", kStraight, "--uavs", "2", "--plan", file.string(), "--spatial-only"});
    EXPECT_EQ(r.status, 2) << text;
    EXPECT_TRUE(r.out.empty());
    EXPECT_NE(r.err.find(field + ":"), std::string::npos) << r.err;
  }
  // A team file of two UAVs for a scenario of one.
  const auto two = test::write_temp_file("two.json", R"({"uavs": [{"legs": [)" + a + R"(]}, {"legs": [)" + b + R"(]}]})");
  const auto r = test::run_clm({"verify", kStraight, "--plan", two.string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("uavs: the plan file has 2 UAV(s), the scenario 1"), std::string::npos) << r.err;
  EXPECT_EQ(test::run_clm({"verify", kStraight, "--uavs", "0"}).status, 2);
  EXPECT_EQ(test::run_clm({"verify", kStraight, "--uavs", "1.5"}).status, 2);
}

TEST(TeamCommand, MinUavsFindsTheLeastTeam) {
  // Lanes of w/K on the 3000 m line: K = 2 needs 10 m/s, K = 3 about 5.6.
  // (One strategy named: the default list ends with max-coverage's search, minutes here.)
  const auto r = test::run_clm({"min-uavs", kStraight, "--v-uav", "8", "--max", "4", "--planner", "clm-certified", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["complete"], true);
  EXPECT_EQ(j["uavs"], 3);
  EXPECT_EQ(j["coverage_percent"]["lo"], "100");
  const auto none = nlohmann::json::parse(test::run_clm({"min-uavs", kStraight, "--v-uav", "3", "--max", "2", "--planner", "clm-certified", "--json"}).out);
  EXPECT_EQ(none["complete"], false);
  EXPECT_EQ(none["uavs"], 2);
}

TEST(TeamCommand, RenderDrawsOneColourPerUav) {
  const auto svg = test::write_temp_file("team.svg", "");
  ASSERT_EQ(test::run_clm({"render", kR400, "--uavs", "3", "--planner", "clm-certified", "-o", svg.string()}).status, 0);
  const std::string text = slurp(svg);
  for (const char* label : {"UAV 0", "UAV 1", "UAV 2"}) EXPECT_NE(text.find(label), std::string::npos) << label;
}

}  // namespace
}  // namespace clm
