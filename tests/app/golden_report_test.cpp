// Golden reports: `clm verify data/S.json --json` (the scenario's own
// planner and speed, one process) against data/ref/S.json, byte for byte,
// for every data/ scenario. A change to any figure, witness or cell count
// shows here first; data/README.md says how to regenerate the files.
//
// The files are not trusted for being the program's own output: the second
// test checks each file's figures against the independent point model of
// tests/support/first_cover_oracle.h on a grid (late, never-mapped and
// mapped-in-time areas within the grid's stated error), and its plan
// length against a float sum over the planner's legs.

#include "planner/planner.h"
#include "support/first_cover_oracle.h"
#include "support/grid_estimate.h"
#include "test_data.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace clm {
namespace {

namespace fs = std::filesystem;
using oracle::FirstCoverOracle;
using oracle::Verdict;

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

fs::path golden_of(const fs::path& scenario) { return fs::path(CLM_DATA_DIR) / "ref" / scenario.filename(); }

std::vector<std::string> scenario_names() {
  std::vector<std::string> out;
  for (const auto& file : test::scenario_files()) out.push_back(file.stem().string());
  return out;
}

fs::path scenario_file(const std::string& name) { return fs::path(CLM_DATA_DIR) / (name + ".json"); }

class GoldenReport : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenReport, VerifyPrintsTheCheckedReport) {
  const fs::path scenario = scenario_file(GetParam());
  ASSERT_TRUE(fs::exists(golden_of(scenario))) << "no golden report " << golden_of(scenario) << " (data/README.md)";
  const auto r = test::run_clm({"verify", scenario.string(), "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, slurp(golden_of(scenario))) << "the report of " << scenario << " differs from its golden file";
}

double lo_of(const nlohmann::json& enclosure) { return std::stod(enclosure.at("lo").get<std::string>()); }
double hi_of(const nlohmann::json& enclosure) { return std::stod(enclosure.at("hi").get<std::string>()); }

/// Late (1), never mapped (2) or neither (0), by the model.
int late_or_never(Verdict v) { return v == Verdict::late ? 1 : (v == Verdict::never ? 2 : 0); }
int in_corridor(const FirstCoverOracle& model, double x, double y) {
  return model.first_arc_length(x, y).has_value() ? 1 : 0;
}

/// Does [lo, hi] meet [estimate - error, estimate + error]?
::testing::AssertionResult agrees(const std::string& what, const nlohmann::json& certified, double estimate, double error) {
  if (lo_of(certified) <= estimate + error && hi_of(certified) >= estimate - error) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << what << ": golden [" << certified.at("lo").get<std::string>() << ", "
                                       << certified.at("hi").get<std::string>() << "], grid " << estimate << " +- " << error;
}

TEST_P(GoldenReport, FiguresAgreeWithAnIndependentModel) {
  const fs::path scenario = scenario_file(GetParam());
  ASSERT_TRUE(fs::exists(golden_of(scenario)));
  const auto golden = nlohmann::json::parse(slurp(golden_of(scenario)));
  const Scenario sc = test::load_scenario(scenario);
  const TeamPlan plan = make_planner(sc.planner)->plan_team(sc);
  const FirstCoverOracle model(sc, plan);

  // The grid: step h, offset from the integers so that no grid point falls
  // on a rational vertex of the plan.
  const double h = 1.0;
  const auto bounds = model.bounds();
  const double x0 = std::floor(bounds[0]) + 0.5317 * h, y0 = std::floor(bounds[1]) + 0.2791 * h;
  const long nx = static_cast<long>(std::ceil((bounds[2] - x0) / h)) + 1;
  const long ny = static_cast<long>(std::ceil((bounds[3] - y0) / h)) + 1;
  const oracle::KindOf failure = [&](double x, double y) { return late_or_never(model.verdict(x, y)); };
  const oracle::KindOf corridor = [&](double x, double y) { return in_corridor(model, x, y); };
  const oracle::GridAreas failed = oracle::estimate_areas(failure, oracle::kinds_on_grid(failure, x0, y0, nx, ny, h), x0, y0, nx, ny, h);
  const oracle::GridAreas area = oracle::estimate_areas(corridor, oracle::kinds_on_grid(corridor, x0, y0, nx, ny, h), x0, y0, nx, ny, h);

  const auto& temporal = golden.at("temporal");
  EXPECT_TRUE(agrees("corridor area", golden.at("corridor").at("area"), area.first, area.first_error));
  EXPECT_TRUE(agrees("late area", temporal.at("late_area"), failed.first, failed.first_error));
  EXPECT_TRUE(agrees("never-mapped area", temporal.at("never_area"), failed.second, failed.second_error));
  EXPECT_TRUE(agrees("gap area", golden.at("spatial").at("gap_area"), failed.second, failed.second_error));
  const double mapped_in_time = area.first - failed.first - failed.second;
  const double mapped_error = area.first_error + failed.first_error + failed.second_error;
  const double lo = 100 * (mapped_in_time - mapped_error) / (area.first + area.first_error);
  const double hi = 100 * (mapped_in_time + mapped_error) / (area.first - area.first_error);
  EXPECT_TRUE(agrees("coverage percent", temporal.at("coverage_percent"), (lo + hi) / 2, (hi - lo) / 2));
  EXPECT_EQ(temporal.at("status") == "complete", failed.first + failed.second <= failed.first_error + failed.second_error)
      << "status " << temporal.at("status") << ", grid late " << failed.first << ", never " << failed.second;

  // Plan length: a float sum over the legs, away from the verifier's
  // interval arithmetic.
  double length = 0;
  for (const Plan& p : plan.uavs) {
    for (const Leg& leg : p.legs) {
      if (const auto* line = std::get_if<LineLeg>(&leg)) {
        length += std::hypot((line->to - line->from).x.convert_to<double>(), (line->to - line->from).y.convert_to<double>());
      } else if (const auto* arc = std::get_if<ArcLeg>(&leg)) {
        const double ux = (arc->from - arc->center).x.convert_to<double>(), uy = (arc->from - arc->center).y.convert_to<double>();
        const double vx = (arc->to - arc->center).x.convert_to<double>(), vy = (arc->to - arc->center).y.convert_to<double>();
        double turn = std::atan2(ux * vy - uy * vx, ux * vx + uy * vy);
        if (!arc->ccw) turn = -turn;
        if (turn < 0) turn += 2 * M_PI;
        length += std::hypot(ux, uy) * turn;
      }
    }
  }
  EXPECT_TRUE(agrees("plan length", golden.at("plan").at("length"), length, 1e-6 * length));
  std::cout << GetParam() << ": late " << failed.first << " +- " << failed.first_error << ", never " << failed.second << " +- "
            << failed.second_error << ", corridor " << area.first << " +- " << area.first_error << " m^2\n";
}

INSTANTIATE_TEST_SUITE_P(DataScenarios, GoldenReport, ::testing::ValuesIn(scenario_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace clm
