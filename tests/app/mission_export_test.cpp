#include "test_data.h"

#include "app/geo/mission_model.h"
#include "geometry/input_error.h"

#include <GeographicLib/LocalCartesian.hpp>
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <array>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

namespace clm {
namespace {

/// The paper's straight and r400 paths, placed on the earth.
const std::string kGeo = R"("geo": {"lat": 47.95, "lon": 0.2})";
std::string scenario(const std::string& pieces, const std::string& extra = "") {
  return R"({"name": "t", )" + kGeo + R"(, "path": {"pieces": )" + pieces +
         R"(}, "w": 400, "f": 100, "v_gv": 5, "v_uav": 25)" + extra + "}";
}
const std::string kStraight = R"([{"line": 1000}])";
const std::string kR400 = R"([{"line": 200}, {"arc": {"radius": 400, "turn": "left", "angle_deg": 180}}, {"line": 200}])";

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Runs a shell command, returning its stdout (for ogrinfo).
std::string run_shell(const std::string& command) {
  std::array<char, 4096> buffer{};
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return out;
  while (fgets(buffer.data(), buffer.size(), pipe.get())) out += buffer.data();
  return out;
}

TEST(ExportMission, QgcPlanHasTheDocumentedFields) {
  const auto s = test::write_temp_file("qgc_r400.json", scenario(kR400));
  const auto plan = test::write_temp_file("r400.plan", "");
  const auto r = test::run_clm({"export", s.string(), "--planner", "clm-certified", "--format", "qgc", "--alt", "80", "-o", plan.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(plan));
  EXPECT_EQ(j["fileType"], "Plan");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["groundStation"], "QGroundControl");
  for (const char* k : {"geoFence", "rallyPoints", "mission"}) EXPECT_TRUE(j[k].is_object()) << k;
  const auto& m = j["mission"];
  EXPECT_EQ(m["version"], 2);
  for (const char* k : {"cruiseSpeed", "hoverSpeed", "firmwareType", "globalPlanAltitudeMode"}) EXPECT_TRUE(m[k].is_number()) << k;
  ASSERT_TRUE(m["plannedHomePosition"].is_array());
  EXPECT_EQ(m["plannedHomePosition"].size(), 3u);
  ASSERT_TRUE(m["items"].is_array());
  ASSERT_GT(m["items"].size(), 24u);  // 24 traversals, each at least two waypoints
  int id = 1;
  std::map<int, int> commands;
  for (const auto& item : m["items"]) {
    EXPECT_EQ(item["type"], "SimpleItem");
    EXPECT_EQ(item["autoContinue"], true);
    EXPECT_EQ(item["doJumpId"], id++);
    ASSERT_TRUE(item["params"].is_array());
    EXPECT_EQ(item["params"].size(), 7u);
    EXPECT_TRUE(item["frame"].is_number_integer());
    commands[item["command"].get<int>()]++;
    if (item["command"] == 16) {
      EXPECT_EQ(item["frame"], 3);  // relative to home
      EXPECT_NEAR(item["params"][4].get<double>(), 47.95, 0.02);
      EXPECT_NEAR(item["params"][5].get<double>(), 0.2, 0.02);
      EXPECT_EQ(item["params"][6], 80);
    }
  }
  EXPECT_EQ(m["items"][0]["command"], 178);  // speed first
  EXPECT_EQ(m["items"][0]["params"][1], 25);
  EXPECT_EQ(commands[178], 1);
  EXPECT_GT(commands[16], 48);
  EXPECT_NE(j["clm"]["note"].get<std::string>().find("chords within 0.5 m"), std::string::npos);
}

TEST(ExportMission, HoversBecomeTimedLoitersAndReadBack) {
  // A 100 m horizon makes a fast UAV wait for the path.
  const auto s = test::write_temp_file("loiter.json", scenario(kStraight, R"(, "horizon": 100)"));
  const auto wpl = test::write_temp_file("loiter.waypoints", "");
  const auto r = test::run_clm({"export", s.string(), "--v-uav", "60", "--format", "wpl", "-o", wpl.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string text = slurp(wpl);
  ASSERT_EQ(text.rfind("QGC WPL 110\n", 0), 0u);
  std::istringstream lines(text);
  std::string line;
  std::getline(lines, line);
  int loiters = 0, index = 0;
  while (std::getline(lines, line)) {
    EXPECT_EQ(std::count(line.begin(), line.end(), '\t'), 11) << line;
    std::istringstream fields(line);
    int i = -1, current = -1, frame = -1, command = -1;
    fields >> i >> current >> frame >> command;
    EXPECT_EQ(i, index++);
    if (command == 19) {
      double seconds = 0;
      fields >> seconds;
      EXPECT_GT(seconds, 0);
      ++loiters;
    }
  }
  EXPECT_GT(loiters, 0);
  const auto v = test::run_clm({"verify", s.string(), "--v-uav", "60", "--mission", wpl.string(), "--json"});
  ASSERT_EQ(v.status, 0) << v.err;
  const auto j = nlohmann::json::parse(v.out);
  EXPECT_EQ(j["mission"]["loiters"], loiters);
  EXPECT_EQ(j["spatial"]["gap_free"], true);
  EXPECT_EQ(j["temporal"]["status"], "complete");

  // The first loiter edited to 100 s and the others to 0 (as in
  // QGroundControl): the mission falls behind the vehicle, and verify says
  // so. (Loiters that end after the whole path is known have no hover in
  // the model: the temporal part is then not verified.)
  std::istringstream again(text);
  std::string edited;
  bool done = false;
  while (std::getline(again, line)) {
    std::vector<std::string> fields;
    std::istringstream split(line);
    for (std::string f; std::getline(split, f, '\t');) fields.push_back(f);
    if (fields.size() == 12 && fields[3] == "19") {
      fields[4] = done ? "0" : "100";
      done = true;
    }
    for (std::size_t k = 0; k < fields.size(); ++k) edited += (k ? "\t" : "") + fields[k];
    edited += "\n";
  }
  ASSERT_TRUE(done);
  const auto late = test::write_temp_file("loiter_late.waypoints", edited);
  const auto l = test::run_clm({"verify", s.string(), "--v-uav", "60", "--mission", late.string(), "--json"});
  ASSERT_EQ(l.status, 0) << l.err;
  const auto k = nlohmann::json::parse(l.out);
  EXPECT_EQ(k["spatial"]["gap_free"], true);
  ASSERT_TRUE(k.contains("temporal")) << k["mission"].dump();
  EXPECT_EQ(k["temporal"]["status"], "failed");
}

TEST(ExportMission, StraightAndR400MissionsOfTheCertifiedPlanVerifyGapFree) {
  for (const auto& [name, pieces] : {std::pair{"straight", kStraight}, std::pair{"r400", kR400}}) {
    const auto s = test::write_temp_file(std::string("m_") + name + ".json", scenario(pieces));
    const auto plan = test::write_temp_file(std::string(name) + ".plan", "");
    // At 60 m/s the certified plan is complete on both (at 25 m/s it falls behind on r400).
    const auto e = test::run_clm({"export", s.string(), "--planner", "clm-certified", "--v-uav", "60", "--format", "qgc", "--json",
                                  "-o", plan.string()});
    ASSERT_EQ(e.status, 0) << e.err;
    const auto report = nlohmann::json::parse(e.out);
    EXPECT_EQ(report["gap_free"], true) << name;
    const auto v = test::run_clm({"verify", s.string(), "--mission", plan.string(), "--json"});
    ASSERT_EQ(v.status, 0) << v.err;
    const auto j = nlohmann::json::parse(v.out);
    EXPECT_EQ(j["spatial"]["gap_free"], true) << name;
    EXPECT_EQ(j["temporal"]["status"], "complete") << name;
    if (std::string(name) == "straight") {
      // Every waypoint of the straight plan is on the millimetre grid: no margin, exact legs.
      EXPECT_EQ(report["margin"], "0");
      EXPECT_EQ(j["mission"]["legs_of_irrational_length"], 0);
    } else {
      // Rounding the r400 waypoints opens slivers unless the plan overlaps a little.
      EXPECT_NE(report["margin"], "0");
      EXPECT_EQ(report["attempts"][0]["mission_gap_free"], false);
      EXPECT_GT(std::stod(report["chord_and_rounding_loss"]["lo"].get<std::string>()), 0);
      EXPECT_GT(j["mission"]["legs_of_irrational_length"].get<int>(), 0);
    }
  }
}

TEST(ExportMission, ChordsKeepReachingTheCorridorEdgeTheArcReached) {
  // Plain CLM on r400 covers parts of the inner edge only with its inner
  // transits: inscribed chords keep that (the mission loses nothing:
  // measured -0.03 m^2), tangent ones would lose 18.5 m^2 there.
  const auto s = test::write_temp_file("chords_r400.json", scenario(kR400));
  const auto plan = test::write_temp_file("chords_r400.plan", "");
  const auto e = test::run_clm({"export", s.string(), "--format", "qgc", "--json", "-o", plan.string()});
  ASSERT_EQ(e.status, 0) << e.err;
  const auto report = nlohmann::json::parse(e.out);
  EXPECT_LT(std::fabs(report["chord_and_rounding_loss"]["approx"].get<double>()), 1.0) << report.dump();
  EXPECT_EQ(report["gap_free"], false);  // plain CLM leaves its slivers, mission or not
  EXPECT_EQ(report["attempts"].size(), 3u);
}

TEST(ExportMission, ChordsStayWithinTheSagittaOfTheirArcs) {
  // Plain CLM on r400 flies its transits as arcs about the path's centre
  // (200, 400). Read the waypoints back with GeographicLib itself; a chord
  // ab of an arc of radius rho about c (inscribed: rho = |a - c|, tangent:
  // rho = its distance from c, or a half chord between) lies within
  // max |p - c| - min |p - c| over the chord of that arc.
  const auto s = test::write_temp_file("sagitta_r400.json", scenario(kR400));
  const auto plan = test::write_temp_file("sagitta_r400.plan", "");
  const double sagitta = 0.2;
  const auto e = test::run_clm({"export", s.string(), "--format", "qgc", "--sagitta", "0.2", "-o", plan.string()});
  ASSERT_EQ(e.status, 0) << e.err;
  const GeographicLib::LocalCartesian frame(47.95, 0.2, 0);
  std::vector<std::array<double, 2>> points;
  const auto mission = nlohmann::json::parse(slurp(plan));  // kept: a loop over a temporary's member would dangle
  for (const auto& item : mission["mission"]["items"]) {
    if (item["command"] != 16) continue;
    double x = 0, y = 0, z = 0;
    frame.Forward(item["params"][4].get<double>(), item["params"][5].get<double>(), 0, x, y, z);
    points.push_back({x, y});
  }
  const double cx = 200, cy = 400;
  int chords = 0;
  double worst = 0;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const auto [ax, ay] = points[i];
    const auto [bx, by] = points[i + 1];
    const double da = std::hypot(ax - cx, ay - cy), db = std::hypot(bx - cx, by - cy);
    if (ax < 200.5 || bx < 200.5 || std::fabs(da - db) > 1 || std::hypot(bx - ax, by - ay) < 0.01) continue;  // not an arc's chord
    const double t = std::clamp(((cx - ax) * (bx - ax) + (cy - ay) * (by - ay)) / ((bx - ax) * (bx - ax) + (by - ay) * (by - ay)), 0.0, 1.0);
    const double nearest = std::hypot(ax + t * (bx - ax) - cx, ay + t * (by - ay) - cy);
    worst = std::max(worst, std::max(da, db) - nearest);
    ++chords;
  }
  EXPECT_GT(chords, 50);  // 75 chords of 20 arc legs
  EXPECT_LE(worst, sagitta + 0.002) << "millimetre rounding moves a chord by at most 1.5 mm";
  EXPECT_GT(worst, sagitta / 2) << "the fewest chords: some come close to the sagitta";
}

TEST(VerifyMission, ABracketedMissionIsNeverReportedFailedFromItsSmallerModel) {
  // Passes exactly f apart (gap-free, bracketed): the smaller model fails,
  // which says nothing about the mission.
  const Scenario s{"passes", Path({0, 0}, {1, 0}, {LinePiece{1000}}), 400, 100, 5, 25, 0, std::nullopt, "clm", Side::right};
  geo::ReadMission mission;
  const std::vector<std::pair<long, long>> waypoints = {{0, -150}, {1000, -150}, {0, -50}, {1000, -50},
                                                        {0, 50},   {1000, 50},   {0, 150}, {1000, 150}};
  for (const auto& [x, y] : waypoints) {
    geo::MissionItem item;
    item.local = {x, y};
    mission.items.push_back(item);
  }
  const geo::MissionVerification v = geo::verify_mission(geo::mission_model(mission, s), s, geo::MissionParts::spatial_and_temporal);
  ASSERT_TRUE(v.temporal);
  EXPECT_EQ(v.temporal->status, TemporalStatus::undecided) << v.temporal->reason;
  EXPECT_FALSE(v.temporal->first_failure);
}

TEST(ExportMission, AMissionWithGapsIsCertifiedToHaveThem) {
  // Two traversals of the straight corridor, hand-written in WPL.
  const auto s = test::write_temp_file("gappy.json", scenario(kStraight));
  const auto wpl = test::write_temp_file("gappy.waypoints",
                                         "QGC WPL 110\n"
                                         "0\t1\t0\t16\t0\t0\t0\t0\t47.95\t0.2\t0\t1\n"
                                         "1\t0\t3\t16\t0\t0\t0\t0\t47.9486\t0.2007\t120\t1\n"
                                         "2\t0\t3\t16\t0\t0\t0\t0\t47.9514\t0.2007\t120\t1\n"
                                         "3\t0\t3\t16\t0\t0\t0\t0\t47.9514\t0.2027\t120\t1\n"
                                         "4\t0\t3\t16\t0\t0\t0\t0\t47.9486\t0.2027\t120\t1\n");
  const auto v = test::run_clm({"verify", s.string(), "--mission", wpl.string(), "--spatial-only", "--json"});
  ASSERT_EQ(v.status, 0) << v.err;
  const auto j = nlohmann::json::parse(v.out);
  EXPECT_EQ(j["spatial"]["gap_free"], false);
  EXPECT_FALSE(j["spatial"]["gaps"].empty());
  EXPECT_GT(j["mission"]["legs_of_irrational_length"].get<int>(), 0);
}

/// Four passes along a 1000 m corridor (w = 400) at y = -150, -50, 50, 150,
/// joined by diagonal legs of irrational length, with footprint f.
Certainty passes_gap_free(const Rational& f) {
  const Scenario s{"passes", Path({0, 0}, {1, 0}, {LinePiece{1000}}), 400, f, 5, 25, 0, std::nullopt, "clm",
                   Side::right};
  geo::ReadMission mission;
  const auto waypoint = [&](long x, long y) {
    geo::MissionItem item;
    item.local = {x, y};
    mission.items.push_back(item);
  };
  waypoint(0, -150), waypoint(1000, -150), waypoint(0, -50), waypoint(1000, -50);
  waypoint(0, 50), waypoint(1000, 50), waypoint(0, 150), waypoint(1000, 150);
  const geo::MissionModel model = geo::mission_model(mission, s);
  EXPECT_EQ(model.irrational_legs, 3u);
  return geo::verify_mission(model, s, geo::MissionParts::spatial_only).spatial.gap_free;
}

TEST(VerifyMission, LegsOfIrrationalLengthAreBracketedBothWays) {
  // Passes exactly f apart: gap-free, but only a footprint 2e-6 m smaller
  // can be built exactly, and it leaves slivers: undecided, never "yes".
  EXPECT_EQ(passes_gap_free(100), Certainty::undecided);
  // 1e-7 m too narrow: real slivers, thinner than the brackets see.
  EXPECT_EQ(passes_gap_free(Rational(999999999, 10000000)), Certainty::undecided);
  // 1e-5 m too narrow: slivers the larger footprint still leaves, certified.
  EXPECT_EQ(passes_gap_free(Rational(9999999, 100000)), Certainty::no);
  // 1 mm of overlap: certified gap-free through the smaller footprint.
  EXPECT_EQ(passes_gap_free(Rational(1001, 10)), Certainty::yes);
}

TEST(ExportMission, NoGeoMeansNoMissionButLocalGeoJson) {
  const std::string local = R"({"name": "t", "path": {"pieces": [{"line": 300}]}, "w": 400, "f": 100, "v_gv": 5, "v_uav": 25})";
  const auto s = test::write_temp_file("nogeo.json", local);
  const auto out = std::filesystem::temp_directory_path() / "clm_nogeo.plan";
  std::filesystem::remove(out);
  const auto r = test::run_clm({"export", s.string(), "--format", "qgc", "-o", out.string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("geo"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  const auto g = test::write_temp_file("nogeo.geojson", "");
  ASSERT_EQ(test::run_clm({"export", s.string(), "--format", "geojson", "-o", g.string()}).status, 0);
  const auto j = nlohmann::json::parse(slurp(g));
  EXPECT_EQ(j["clm_frame"], "local");
  EXPECT_NE(j["clm_note"].get<std::string>().find("not WGS84"), std::string::npos);
  const auto v = test::run_clm({"verify", s.string(), "--mission", g.string()});
  EXPECT_EQ(v.status, 2);
  EXPECT_NE(v.err.find("geo"), std::string::npos);
}

TEST(ExportGeoJson, OgrinfoReadsTheFeaturesAndTheirGeometryTypes) {
  // Plain CLM on r400 leaves 10 inner-edge slivers: gaps and witnesses appear.
  const auto s = test::write_temp_file("gj_r400.json", scenario(kR400));
  const auto g = test::write_temp_file("r400.geojson", "");
  const auto r = test::run_clm({"export", s.string(), "--format", "geojson", "--v-uav", "20", "--at", "150", "-o", g.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string info = run_shell("ogrinfo -ro -al -so '" + g.string() + "' 2>&1");
  ASSERT_NE(info.find("using driver `GeoJSON' successful"), std::string::npos) << "ogrinfo (Debian gdal-bin) missing? " << info;
  const auto j = nlohmann::json::parse(slurp(g));
  const std::size_t features = j["features"].size();
  EXPECT_NE(info.find("Feature Count: " + std::to_string(features)), std::string::npos) << info;
  EXPECT_NE(info.find("EPSG\",4326"), std::string::npos) << "WGS84";
  // Geometry types as ogrinfo reads them, per kind.
  const std::string all = run_shell("ogrinfo -ro -al '" + g.string() + "' 2>&1");
  std::map<std::string, int> types;
  std::istringstream lines(all);
  for (std::string line; std::getline(lines, line);) {
    for (const char* type : {"MULTIPOLYGON", "LINESTRING", "POINT"}) {
      if (line.rfind(std::string("  ") + type + " ", 0) == 0) types[type]++;
    }
  }
  std::map<std::string, int> kinds;
  for (const auto& f : j["features"]) kinds[f["properties"]["kind"].get<std::string>()]++;
  EXPECT_EQ(kinds["corridor"], 1);
  EXPECT_EQ(kinds["path"], 1);
  EXPECT_EQ(kinds["gaps"], 1);
  EXPECT_EQ(kinds["gap_witness"], 10);
  EXPECT_EQ(kinds["expired_unmapped"], 1);
  EXPECT_EQ(types["MULTIPOLYGON"], kinds["corridor"] + kinds["gaps"] + kinds["expired_unmapped"]);
  EXPECT_EQ(types["LINESTRING"], kinds["path"] + kinds["leg"]);
  EXPECT_EQ(types["POINT"], kinds["gap_witness"]);
}

/// The test's straight corridor, placed at kGeo.
const geo::LocalFrame& frame_at_geo() {
  static const geo::LocalFrame frame({47.95, 0.2});
  return frame;
}

/// Whether reading `text` as a mission fails with an InputError whose text
/// holds `what` (any other outcome, including another exception, fails).
::testing::AssertionResult is_refused(const std::string& text, const std::string& what) {
  try {
    geo::read_mission_text(text, "m", frame_at_geo());
    return ::testing::AssertionFailure() << "accepted: " << text;
  } catch (const InputError& e) {
    if (std::string(e.what()).find(what) == std::string::npos) return ::testing::AssertionFailure() << e.what();
    return ::testing::AssertionSuccess();
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "not an input error: " << e.what();
  }
}

std::string wpl_line(int index, int frame, const std::string& command, const std::string& p1, const std::string& p2,
                     const std::string& lat, const std::string& lon) {
  return std::to_string(index) + "\t0\t" + std::to_string(frame) + "\t" + command + "\t" + p1 + "\t" + p2 + "\t0\t0\t" + lat +
         "\t" + lon + "\t120\t1\n";
}

TEST(ReadMission, RefusesWhatItCannotModelNamingTheItem) {
  const std::string head = "QGC WPL 110\n" + wpl_line(0, 0, "16", "0", "0", "47.95", "0.2");
  const std::string wp1 = wpl_line(1, 3, "16", "0", "0", "47.95", "0.2");
  // Positions must be latitude and longitude: MAV_FRAME_LOCAL_NED (1) is metres.
  EXPECT_TRUE(is_refused(head + wpl_line(1, 1, "16", "0", "0", "10", "20"), "line 3.frame: MAV_FRAME 1 is not a global frame"));
  EXPECT_TRUE(is_refused(head + wpl_line(1, 3, "1e300", "0", "0", "47.95", "0.2"), "line 3 command"));
  EXPECT_TRUE(is_refused(head + wpl_line(1, 3, "16.5", "0", "0", "47.95", "0.2"), "line 3 command: must be a whole number"));
  EXPECT_TRUE(is_refused(head + wpl_line(1, 3, "16", "0", "0", "x", "0.2"), "line 3 field 9"));
  EXPECT_TRUE(is_refused(head + wpl_line(1, 3, "16", "0", "0", "91", "0.2"), "latitude"));
  EXPECT_TRUE(is_refused(head + wpl_line(1, 3, "178", "7", "20", "0", "0") + wp1, "speed type"));
  EXPECT_TRUE(is_refused(head + wpl_line(1, 3, "178", "1", "0", "0", "0") + wp1, "speed must be > 0"));
  EXPECT_TRUE(is_refused(head + wpl_line(1, 3, "31", "0", "0", "47.95", "0.2"), "MAV_CMD 31 is not supported"));
  // QGroundControl plans: wrong JSON types are named, never thrown through.
  EXPECT_TRUE(is_refused(R"({"fileType": 7, "mission": {"items": []}})", "fileType"));
  const auto plan = [](const std::string& item) {
    return R"({"fileType": "Plan", "mission": {"items": [)" + item + "]}}";
  };
  EXPECT_TRUE(is_refused(plan(R"({"type": 3, "command": 16, "frame": 3, "params": [0,0,0,0,47.95,0.2,120]})"), "items[0].type"));
  EXPECT_TRUE(is_refused(plan(R"({"type": "SimpleItem", "command": 4294967312, "frame": 3, "params": [0,0,0,0,47.95,0.2,120]})"),
                         "items[0].command: must be a whole number"));
  EXPECT_TRUE(is_refused(plan(R"({"type": "SimpleItem", "command": 16, "frame": 8, "params": [0,0,0,0,47.95,0.2,120]})"),
                         "items[0].frame: MAV_FRAME 8"));
  EXPECT_TRUE(is_refused(plan(R"({"type": "SimpleItem", "command": 16, "params": [0,0,0,0,47.95,0.2,120]})"), "items[0].frame"));
  EXPECT_TRUE(is_refused(plan(R"({"type": "ComplexItem", "complexItemType": "survey"})"), "ComplexItem"));
  // Accepted: climb speeds are ignored, -1 keeps the speed, terrain frames are global.
  const auto m = geo::read_mission_text(head + wpl_line(1, 2, "178", "2", "3", "0", "0") + wpl_line(2, 2, "178", "1", "-1", "0", "0") +
                                            wpl_line(3, 10, "16", "0", "0", "47.95", "0.2"),
                                        "m", frame_at_geo());
  EXPECT_FALSE(m.speed);
  EXPECT_EQ(m.ignored.size(), 1u);
}

TEST(VerifyMission, BadMissionFilesExitTwoWithOneLine) {
  const auto s = test::write_temp_file("bad_missions.json", scenario(kStraight));
  const std::string head = "QGC WPL 110\n" + wpl_line(0, 0, "16", "0", "0", "47.95", "0.2") + wpl_line(1, 3, "16", "0", "0", "47.95", "0.2");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {head + wpl_line(2, 3, "16", "0", "0", "91", "0.2"), "line 4 latitude: must lie in [-90, 90]"},
      {head + wpl_line(2, 3, "16", "0", "0", "47.95", "-181"), "line 4 longitude: must lie in [-180, 180]"},
      {head + wpl_line(2, 7, "16", "0", "0", "47.95", "0.3"), "line 4.frame: MAV_FRAME 7"},
      {head, "needs at least two distinct waypoints"},
      {R"({"fileType": "Plan", "mission": {"items": [{"type": "SimpleItem", "command": 16, "frame": 3, "params": 5}]}})", "params"}};
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const auto file = test::write_temp_file("bad_mission_" + std::to_string(k) + ".waypoints", cases[k].first);
    const auto r = test::run_clm({"verify", s.string(), "--mission", file.string()});
    EXPECT_EQ(r.status, 2) << k << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << k;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << k << ": " << r.err;
    EXPECT_NE(r.err.find(file.string()), std::string::npos) << k << ": the file is named: " << r.err;
    EXPECT_NE(r.err.find(cases[k].second), std::string::npos) << k << ": " << r.err;
  }
}

TEST(ReadMission, ASpeedChangeAfterTheFirstLegMustKeepTheSpeed) {
  const Scenario s = test::load_scenario(test::write_temp_file("speeds.json", scenario(kStraight)));
  const std::string head = "QGC WPL 110\n" + wpl_line(0, 0, "16", "0", "0", "47.95", "0.2") +
                           wpl_line(1, 3, "16", "0", "0", "47.95", "0.2") + wpl_line(2, 3, "178", "1", "30", "0", "0") +
                           wpl_line(3, 3, "16", "0", "0", "47.95", "0.201");
  // Set at the first waypoint (as QGroundControl writes a waypoint's speed): before any leg.
  EXPECT_EQ(geo::mission_model(geo::read_mission_text(head, "m", frame_at_geo()), s).speed, 30);  // the scenario says 25
  const auto same = geo::read_mission_text(head + wpl_line(4, 3, "178", "1", "30", "0", "0") +
                                               wpl_line(5, 3, "16", "0", "0", "47.95", "0.202"),
                                           "m", frame_at_geo());
  EXPECT_EQ(same.late_speeds.size(), 1u);
  EXPECT_NO_THROW(geo::mission_model(same, s));
  const auto faster = geo::read_mission_text(head + wpl_line(4, 3, "178", "1", "35", "0", "0") +
                                                 wpl_line(5, 3, "16", "0", "0", "47.95", "0.202"),
                                             "m", frame_at_geo());
  try {
    geo::mission_model(faster, s);
    ADD_FAILURE() << "a mid-mission speed change was modelled";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("m: line 6.params[1]: sets 35 m/s after the first leg, where 30 m/s (from the mission)"), std::string::npos) << e.what();
  }
}

TEST(VerifyMission, AMissionTooLongForTheFootprintMarginIsAnInputError) {
  // 20000 km of legs of irrational length: the model's drift (up to 3e-12
  // of the length) would exceed its 1e-6 m margin.
  const Scenario s{"far", Path({0, 0}, {1, 0}, {LinePiece{1000}}), 400, 100, 5, 25, 0, std::nullopt, "clm", Side::right};
  geo::ReadMission mission;
  mission.source = "far.plan";
  for (long k = 0; k <= 20; ++k) {
    geo::MissionItem item;
    item.local = {k % 2 == 0 ? 0 : 1000000, k * k + k + 1};
    mission.items.push_back(item);
  }
  try {
    geo::mission_model(mission, s);
    ADD_FAILURE() << "modelled";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("far.plan: its 20 legs total"), std::string::npos) << e.what();
  }
}

TEST(ExportMission, ATeamGetsOneMissionPerUavAndIsVerifiedAsOne) {
  // Two lanes of 200 m on the straight corridor: one mission file each.
  const auto s = test::write_temp_file("team_straight.json", scenario(kStraight, R"(, "uavs": 2)"));
  const auto dir = std::filesystem::temp_directory_path() / "clm_team_missions";
  std::filesystem::create_directories(dir);
  const auto out = dir / "team.plan";
  const auto e = test::run_clm({"export", s.string(), "--format", "qgc", "--json", "-o", out.string()});
  ASSERT_EQ(e.status, 0) << e.err;
  const auto report = nlohmann::json::parse(e.out);
  const std::string uav0 = (dir / "team-uav0.plan").string(), uav1 = (dir / "team-uav1.plan").string();
  ASSERT_EQ(report["files"], nlohmann::json({uav0, uav1}));
  EXPECT_EQ(report["uavs"].size(), 2u);
  EXPECT_EQ(report["gap_free"], true);
  EXPECT_FALSE(std::filesystem::exists(out));
  for (const auto& f : {uav0, uav1}) EXPECT_EQ(nlohmann::json::parse(slurp(f))["fileType"], "Plan") << f;
  EXPECT_NE(nlohmann::json::parse(slurp(uav1))["clm"]["note"].get<std::string>().find("UAV 1 of a team of 2"), std::string::npos);

  const auto v = test::run_clm({"verify", s.string(), "--mission", uav0, "--mission", uav1, "--json"});
  ASSERT_EQ(v.status, 0) << v.err;
  const auto j = nlohmann::json::parse(v.out);
  EXPECT_EQ(j["missions"].size(), 2u);
  EXPECT_EQ(j["plan"]["uavs"].size(), 2u);
  EXPECT_EQ(j["spatial"]["gap_free"], true);
  EXPECT_EQ(j["temporal"]["status"], "complete");
  // One lane alone leaves the other unmapped.
  const auto one = test::run_clm({"verify", s.string(), "--uavs", "1", "--mission", uav0, "--spatial-only", "--json"});
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_EQ(nlohmann::json::parse(one.out)["spatial"]["gap_free"], false);
  // As many missions as UAVs, and one speed for the team.
  const auto missing = test::run_clm({"verify", s.string(), "--mission", uav0});
  EXPECT_EQ(missing.status, 2);
  EXPECT_TRUE(missing.out.empty());
  EXPECT_NE(missing.err.find("--mission: given 1 time(s), the scenario has 2 UAV(s)"), std::string::npos) << missing.err;
  auto faster = nlohmann::json::parse(slurp(uav1));
  faster["mission"]["items"][0]["params"][1] = 30;
  const auto faster_file = test::write_temp_file("team-uav1-faster.plan", faster.dump());
  const auto mixed = test::run_clm({"verify", s.string(), "--mission", uav0, "--mission", faster_file.string()});
  EXPECT_EQ(mixed.status, 2);
  EXPECT_NE(mixed.err.find("flies at 30 m/s, UAV 0's mission at 25 m/s"), std::string::npos) << mixed.err;

  // GeoJSON: every leg names its UAV.
  const auto g = test::write_temp_file("team.geojson", "");
  ASSERT_EQ(test::run_clm({"export", s.string(), "--format", "geojson", "-o", g.string()}).status, 0);
  std::map<int, int> legs_of;
  const auto collection = nlohmann::json::parse(slurp(g));
  for (const auto& f : collection["features"]) {
    if (f["properties"]["kind"] == "leg") legs_of[f["properties"]["uav"].get<int>()]++;
  }
  EXPECT_EQ(legs_of.size(), 2u);
  EXPECT_GT(legs_of[0], 0);
  EXPECT_GT(legs_of[1], 0);
}

}  // namespace
}  // namespace clm
