#include "test_data.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

namespace clm {
namespace {

const std::string kStraight = std::string(CLM_DATA_DIR) + "/straight.json";

TEST(SweepCommand, TableRowsPerSpeedAndLeastSpeedBetweenTheClosedFormsNeighbours) {
  const auto r = test::run_clm({"sweep", kStraight, "--speeds", "20:26:3", "--jobs", "2", "--tol", "1", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["rows"].size(), 3u);
  EXPECT_EQ(j["rows"][0]["v_uav"], "20");
  EXPECT_EQ(j["rows"][0]["status"], "failed");
  EXPECT_EQ(j["rows"][2]["status"], "complete");
  // 70/3 = 23.33 m/s is the least complete speed (proofs/straight_min_speed.md).
  EXPECT_EQ(j["rows"][1]["status"], "failed");  // 23 < 70/3
  EXPECT_EQ(j["least_speeds"][0]["least_complete_speed"], "26");
  EXPECT_NE(r.err.find("3/3"), std::string::npos) << "progress bar on stderr: " << r.err;
}

TEST(SweepCommand, WorkerProcessesGiveTheRowsOfOneProcess) {
  const std::string r400 = std::string(CLM_DATA_DIR) + "/r400.json";
  const auto one = test::run_clm({"sweep", kStraight, r400, "--speeds", "22:26:2", "--tol", "1", "--json"});
  const auto three = test::run_clm({"sweep", kStraight, r400, "--speeds", "22:26:2", "--tol", "1", "--jobs", "3", "--json"});
  ASSERT_EQ(one.status, 0) << one.err;
  ASSERT_EQ(three.status, 0) << three.err;
  EXPECT_EQ(nlohmann::json::parse(three.out), nlohmann::json::parse(one.out));
  EXPECT_EQ(nlohmann::json::parse(three.out)["rows"].size(), 6u);
}

TEST(SweepCommand, ShardsMergeToTheWholeSweep) {
  const auto whole = test::run_clm({"sweep", kStraight, "--speeds", "20:30:5", "--tol", "1", "--json"});
  const auto a = test::run_clm({"sweep", kStraight, "--speeds", "20:30:5", "--tol", "1", "--shard", "0/2", "--json"});
  const auto b = test::run_clm({"sweep", kStraight, "--speeds", "20:30:5", "--tol", "1", "--shard", "1/2", "--json"});
  ASSERT_EQ(whole.status, 0);
  ASSERT_EQ(a.status, 0);
  ASSERT_EQ(b.status, 0);
  const auto fa = test::write_temp_file("shard_a.json", a.out), fb = test::write_temp_file("shard_b.json", b.out);
  const auto merged = test::run_clm({"sweep-merge", fa.string(), fb.string(), "--json"});
  ASSERT_EQ(merged.status, 0) << merged.err;
  EXPECT_EQ(nlohmann::json::parse(merged.out), nlohmann::json::parse(whole.out));
}

TEST(SweepCommand, BadSpeedsAndShardsExitTwo) {
  for (const std::vector<std::string>& bad : {std::vector<std::string>{"sweep", kStraight, "--speeds", "30:20:1"},
                                              {"sweep", kStraight, "--speeds", "20-30"},
                                              {"sweep", kStraight, "--speeds", "20:30:1", "--shard", "2/2"},
                                              {"sweep", kStraight, "--speeds", "20:30:1", "--jobs", "0"},
                                              {"sweep", kStraight}}) {
    const auto r = test::run_clm(bad);
    EXPECT_EQ(r.status, 2) << bad.back() << ": " << r.err;
    EXPECT_TRUE(r.out.empty());
  }
}

}  // namespace
}  // namespace clm
