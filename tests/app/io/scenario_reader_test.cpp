// Reading a scenario: every field exact as written, the defaults the file
// format states, command-line overrides (whose errors name the flag), and
// the refusals, each naming its field.

#include "app/io/scenario_reader.h"
#include "geometry/input_error.h"
#include "input_error_text.h"

#include <gtest/gtest.h>

namespace clm {
namespace {

const std::string kPath = R"("path": {"start": [0, 0], "heading": [1, 0], "pieces": [{"line": 1000}]})";

Scenario read(const std::string& fields, const ScenarioOverrides& overrides = {}) {
  return read_scenario(parse_json("{" + kPath + (fields.empty() ? "" : ", ") + fields + "}", "s.json"), overrides);
}

using test::error_of;

const std::string kRequired = R"("w": 400, "f": 100, "v_gv": 5, "v_uav": 25)";

TEST(ScenarioReader, EveryFieldExactAsWritten) {
  const Scenario s = read(R"("name": "n", "w": "801/2", "f": 99.5, "v_gv": 4.25, "v_uav": "77/3", "d_map": 12.5,
                             "horizon": 150, "planner": "clm-certified", "start_side": "left", "uavs": 3)");
  EXPECT_EQ(s.name, "n");
  EXPECT_EQ(s.w, Rational(801, 2));
  EXPECT_EQ(s.f, Rational(199, 2));
  EXPECT_EQ(s.v_gv, Rational(17, 4));
  EXPECT_EQ(s.v_uav, Rational(77, 3));
  EXPECT_EQ(s.d_map, Rational(25, 2));
  EXPECT_EQ(s.horizon, std::optional<Rational>(150));
  EXPECT_EQ(s.planner, "clm-certified");
  EXPECT_EQ(s.start_side, Side::left);
  EXPECT_EQ(s.uavs, 3u);
  EXPECT_EQ(s.path.piece_count(), 1u);
  EXPECT_TRUE(s.path.length().contains(1000));
}

TEST(ScenarioReader, Defaults) {
  const Scenario s = read(kRequired);
  EXPECT_EQ(s.name, "");
  EXPECT_EQ(s.d_map, 0);
  EXPECT_EQ(s.horizon, std::nullopt);
  EXPECT_EQ(s.planner, "clm");
  EXPECT_EQ(s.start_side, Side::right);
  EXPECT_EQ(s.uavs, 1u);
  EXPECT_EQ(read(kRequired + R"(, "horizon": "full")").horizon, std::nullopt);
}

TEST(ScenarioReader, OverridesReplaceFieldsAndNameTheirFlag) {
  const Scenario s = read(kRequired, {{"v_uav", "30"}, {"horizon", "full"}, {"f", "1/3"}});
  EXPECT_EQ(s.v_uav, 30);
  EXPECT_EQ(s.f, Rational(1, 3));
  EXPECT_EQ(read(kRequired + R"(, "horizon": 20)", {{"horizon", "full"}}).horizon, std::nullopt);
  // A field the file lacks may come from its flag alone.
  EXPECT_EQ(read(R"("w": 400, "f": 100, "v_gv": 5)", {{"v_uav", "7"}}).v_uav, 7);
  EXPECT_EQ(error_of([&] { read(kRequired, {{"v_uav", "-1"}}); }), "--v-uav: must be > 0");
  EXPECT_EQ(error_of([&] { read(kRequired, {{"f", "500"}}); }),
            "--f: footprint f = 500 must be below the corridor width w = 400 (from w; f >= w is the paper's trivial case)");
  EXPECT_EQ(error_of([&] { read(kRequired, {{"speed", "3"}}); }), "--speed: not a scenario field");
  EXPECT_EQ(override_flag("start_side"), "--start-side");
}

TEST(ScenarioReader, RefusalsNameTheField) {
  EXPECT_EQ(error_of([] { read(R"("w": 400, "f": 100, "v_gv": 5)"); }), "v_uav: required field is missing");
  EXPECT_EQ(error_of([] { read(kRequired + R"(, "d_map": -1)"); }), "d_map: must be >= 0");
  EXPECT_EQ(error_of([] { read(kRequired + R"(, "horizon": 0)"); }), "horizon: must be > 0");
  EXPECT_EQ(error_of([] { read(kRequired + R"(, "start_side": "up")"); }), "start_side: must be \"left\" or \"right\"");
  EXPECT_EQ(error_of([] { read(kRequired + R"(, "uavs": 1.5)"); }), "uavs: must be a whole number of UAVs from 1 to 64");
  EXPECT_EQ(error_of([] { read(kRequired + R"(, "uavs": 65)"); }), "uavs: must be a whole number of UAVs from 1 to 64");
  EXPECT_EQ(error_of([] { read(kRequired + R"(, "speed": 3)"); }), "speed: unknown field");
  EXPECT_EQ(error_of([] { read(kRequired + R"(, "name": 3)"); }), "name: must be a string, not a number");
  EXPECT_EQ(error_of([] { read(R"("w": 100, "f": 100, "v_gv": 5, "v_uav": 25)"); }),
            "f: footprint f = 100 must be below the corridor width w = 100 (from w; f >= w is the paper's trivial case)");
  EXPECT_EQ(error_of([] { read(kRequired + R"(, "planner": "nope")"); }).rfind("planner: unknown planner 'nope' (known: clm, ", 0), 0u);
  // The path is read under "path" and checked against w.
  EXPECT_EQ(error_of([] {
              read_scenario(parse_json(R"({"w": 400, "f": 100, "v_gv": 5, "v_uav": 25})", "s.json"), {});
            }),
            "path: required field is missing");
}

TEST(ScenarioReader, GeoIsCheckedAndReadSeparately) {
  EXPECT_EQ(error_of([] { read(kRequired + R"(, "geo": {"lat": 91, "lon": 0})"); }), "geo.lat: must lie in [-90, 90] (decimal degrees)");
  EXPECT_EQ(error_of([] { read(kRequired + R"(, "geo": {"lat": 0, "lon": -180.5})"); }),
            "geo.lon: must lie in [-180, 180] (decimal degrees)");
  EXPECT_NO_THROW(read(kRequired + R"(, "geo": {"lat": "47.5", "lon": 8.25})"));
}

TEST(ScenarioReader, FileNameIsTheDefaultName) {
  const Scenario s = read_scenario_file(std::string(CLM_DATA_DIR) + "/straight.json", {});
  EXPECT_EQ(s.name, "straight");
  EXPECT_EQ(s.v_uav, 25);
  EXPECT_EQ(s.horizon, std::nullopt);
  EXPECT_FALSE(read_scenario_geo(std::string(CLM_DATA_DIR) + "/straight.json").has_value());
  const auto geo = read_scenario_geo(std::string(CLM_DATA_DIR) + "/routes/lemans_w80.json");
  ASSERT_TRUE(geo.has_value());
  EXPECT_EQ(geo->lat, Rational(47951649874LL, 1000000000LL));
  EXPECT_EQ(geo->lon, Rational(206558027LL, 1000000000LL));
}

}  // namespace
}  // namespace clm
