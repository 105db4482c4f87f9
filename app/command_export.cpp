/// \file `clm export`: a plan as an autopilot mission (QGroundControl .plan
/// or QGC WPL 110), or a scenario's results as GeoJSON.

#include "app/command_line.h"
#include "app/commands.h"
#include "app/geo/geojson_export.h"
#include "app/geo/mission.h"
#include "app/geo/mission_model.h"
#include "app/io/number_text.h"
#include "app/io/plan_io.h"
#include "app/io/report_json.h"
#include "app/io/scenario_reader.h"
#include "app/io/status_text.h"
#include "geometry/input_error.h"
#include "geometry/rotation.h"
#include "planner/planner.h"
#include "proofs/spatial_verifier.h"

#include <sstream>

namespace clm::app {

namespace {

double to_double(const Rational& q) { return q.convert_to<double>(); }

/// Mission margins tried in turn, metres: the plan is made for a footprint
/// 2 m smaller than f, so neighbouring swaths overlap by 2 m and reach m
/// beyond the corridor, which absorbs the millimetre rounding of waypoints.
const std::vector<Rational> kMargins = {Rational(0), Rational(5, 1000), Rational(2, 100)};

/// One try at a team's missions (a team of one: one mission).
struct MissionAttempt {
  Rational margin;
  TeamPlan plan;
  std::vector<geo::Mission> missions;  // UAV j's
  std::vector<std::string> texts;
  geo::TeamMissionModel model;
  SpatialResult spatial;       // the missions read back
  SpatialResult plan_spatial;  // the plan itself
};

MissionAttempt attempt(const Scenario& scenario, const TeamPlan& plan, const Rational& margin, const geo::LocalFrame& frame,
                       const std::string& format, double altitude, const geo::ChordOptions& chords, const std::string& note) {
  MissionAttempt a{margin, plan, {}, {}, {}, {}, {}};
  std::vector<geo::MissionModel> models;
  for (std::size_t j = 0; j < plan.size(); ++j) {
    a.missions.push_back(geo::mission_from_plan(plan.uavs[j], scenario, frame, altitude, chords));
    const geo::Mission& mission = a.missions.back();
    const std::string uav_note = plan.size() == 1 ? note : note + "; UAV " + std::to_string(j) + " of a team of " + std::to_string(plan.size());
    a.texts.push_back(format == "qgc" ? geo::qgc_plan_text(mission, uav_note) : geo::wpl_text(mission));
    // Read back exactly as `clm verify --mission` will.
    const geo::ReadMission back = geo::read_mission_text(a.texts.back(), "exported mission", frame);
    std::size_t k = 0;
    for (const auto& item : back.items) {
      while (k < mission.items.size() && mission.items[k].kind == geo::MissionItem::Kind::speed) ++k;
      if (k >= mission.items.size() || !(mission.items[k].local == item.local)) {
        throw std::logic_error("export: a waypoint does not read back onto its millimetre");
      }
      ++k;
    }
    models.push_back(geo::mission_model(back, scenario));
  }
  a.model = geo::team_mission_model(std::move(models), {});
  a.spatial = geo::verify_mission(a.model, scenario, geo::MissionParts::spatial_only).spatial;
  const Corridor corridor(scenario.path, scenario.w);
  a.plan_spatial = verify_spatial(corridor, plan, scenario.f);
  return a;
}

/// Where UAV j's mission goes: `file` itself for a team of one, else
/// `file` with "-uav<j>" before its extension (m.plan -> m-uav0.plan, ...).
std::filesystem::path uav_file(const std::filesystem::path& file, std::size_t j, std::size_t uavs) {
  if (uavs == 1) return file;
  return file.parent_path() / (file.stem().string() + "-uav" + std::to_string(j) + file.extension().string());
}


}  // namespace

int run_export(const std::vector<std::string>& args, std::ostream& out) {
  CommandLine cl("clm export SCENARIO [--plan FILE] --format qgc|wpl|geojson [--alt 120] [--sagitta 0.5] [--at T] [--json] -o FILE",
                 args);
  cl.add_option("output,o", "the file to write");
  cl.add_option("format", "qgc (QGroundControl .plan), wpl (QGC WPL 110 text) or geojson");
  cl.add_option("alt", "mission altitude above home, m (default 120)");
  cl.add_option("sagitta", "largest distance between an arc and its chords, m (default 0.5)");
  cl.add_option("at", "GeoJSON: time T of the expired-unmapped region, s (default just after t_end)");
  add_scenario_inputs(cl, "export this plan file instead of the scenario's planner's plan");
  cl.parse(1);
  const auto output = cl.option("output");
  if (!output) throw InputError("-o", "required: where to write the file");
  const auto format = cl.option("format");
  if (!format || (*format != "qgc" && *format != "wpl" && *format != "geojson")) {
    throw InputError("--format", "must be qgc, wpl or geojson");
  }
  geo::ChordOptions chords;
  if (const auto s = cl.option("sagitta")) {
    chords.sagitta = parse_rational_text(*s, "--sagitta");
    // Waypoints are rounded to the millimetre: finer chords only multiply them.
    if (chords.sagitta < Rational(1, 100)) throw InputError("--sagitta", "must be >= 0.01 m");
  }
  double altitude = 120;
  if (const auto a = cl.option("alt")) {
    const Rational alt = parse_rational_text(*a, "--alt");
    if (alt <= 0 || alt > 10000) throw InputError("--alt", "must lie in (0, 10000] m");
    altitude = to_double(alt);
  }
  const Scenario scenario = read_scenario_file(cl.positional(0), cl.overrides());
  const std::optional<GeoOrigin> origin = read_scenario_geo(cl.positional(0));

  if (*format == "geojson") {
    const TeamPlan plan = plan_from_file_or_planner(scenario, cl.option("plan"));
    const Rational t0 = scenario.f / scenario.v_gv;
    const Interval t_end = Interval(t0) + scenario.path.length() / Interval(scenario.v_gv);
    Rational t = simplest_rational_between(t_end.hi_rational(), t_end.hi_rational() + Rational(1, 1000000));
    if (const auto at = cl.option("at")) {
      t = parse_rational_text(*at, "--at");
      if (t < 0) throw InputError("--at", "must be >= 0");
    }
    const std::string text = geo::geojson_text(scenario, origin, plan, t, std::min(to_double(chords.sagitta), 0.05));
    write_file_atomically(*output, text);
    out << "wrote " << *output << " (GeoJSON, " << (origin ? "WGS84" : "local frame in metres: the scenario has no \"geo\"")
        << ", expired-unmapped region at t = " << to_exact_string(t) << " s)\n";
    return 0;
  }

  if (!origin) {
    throw InputError(cl.positional(0) + ": geo", "missing: a mission needs the scenario's WGS84 origin (\"geo\": {\"lat\", \"lon\"}, "
                                                 "as clm import-route writes); --format geojson exports the local frame");
  }
  const geo::LocalFrame frame({to_double(origin->lat), to_double(origin->lon)});
  std::ostringstream note;
  note << "clm mission for scenario " << scenario.name << ": arcs flown as chords within " << to_exact_string(chords.sagitta)
       << " m of the arc (inscribed inside path curves, tangent outside them), waypoints on the local frame's millimetre grid";
  std::vector<MissionAttempt> attempts;
  if (const auto plan_file = cl.option("plan")) {
    attempts.push_back(attempt(scenario, plan_from_file_or_planner(scenario, plan_file), 0, frame, *format, altitude, chords, note.str()));
  } else {
    for (const Rational& margin : kMargins) {
      Scenario smaller = scenario;
      smaller.f = scenario.f - 2 * margin;
      const std::string margin_note = margin == 0 ? note.str()
                                                  : note.str() + "; planned for a footprint " + to_exact_string(2 * margin) +
                                                        " m below f, so the rounding cannot open gaps";
      attempts.push_back(attempt(scenario, make_planner(scenario.planner)->plan_team(smaller), margin, frame, *format, altitude,
                                 chords, margin_note));
      if (attempts.back().spatial.gap_free == Certainty::yes) break;
    }
  }
  const MissionAttempt& chosen = attempts.back();
  const MissionAttempt& first = attempts.front();
  const std::size_t uavs = chosen.missions.size();
  std::vector<std::string> files;
  for (std::size_t j = 0; j < uavs; ++j) {
    files.push_back(uav_file(*output, j, uavs).string());
    write_file_atomically(files.back(), chosen.texts[j]);
  }

  struct Counts {
    std::size_t waypoints = 0, loiters = 0, arc_legs = 0, chord_legs = 0, irrational_legs = 0;
    Interval chord_deviation;
  };
  const auto count = [&](std::size_t j) {
    Counts c;
    const geo::Mission& m = chosen.missions[j];
    for (const auto& item : m.items) {
      c.waypoints += item.kind == geo::MissionItem::Kind::waypoint;
      c.loiters += item.kind == geo::MissionItem::Kind::loiter;
    }
    c.arc_legs = m.arc_legs;
    c.chord_legs = m.chord_legs;
    c.chord_deviation = m.chord_deviation;
    c.irrational_legs = chosen.model.uavs[j].irrational_legs;
    return c;
  };
  Counts total;
  std::vector<Counts> each;
  for (std::size_t j = 0; j < uavs; ++j) {
    each.push_back(count(j));
    total.waypoints += each.back().waypoints;
    total.loiters += each.back().loiters;
    total.arc_legs += each.back().arc_legs;
    total.chord_legs += each.back().chord_legs;
    total.irrational_legs += each.back().irrational_legs;
    total.chord_deviation = j == 0 ? each.back().chord_deviation : hull(total.chord_deviation, each.back().chord_deviation);
  }
  // What chords and rounding lose: the missions' gap area beyond the plan's.
  const Interval first_loss = first.spatial.gap_area - first.plan_spatial.gap_area;
  if (cl.flag("json")) {
    nlohmann::json tried = nlohmann::json::array();
    for (const auto& a : attempts) {
      tried.push_back({{"margin", exact_json(a.margin)},
                       {"plan_gap_area", interval_json(a.plan_spatial.gap_area)},
                       {"mission_gap_free", certainty_json(a.spatial.gap_free)},
                       {"mission_gap_area", interval_json(a.spatial.gap_area)}});
    }
    nlohmann::json report = {{"file", files.front()},
                             {"format", *format == "qgc" ? "QGC plan" : "QGC WPL 110"},
                             {"waypoints", total.waypoints},
                             {"loiters", total.loiters},
                             {"arc_legs", total.arc_legs},
                             {"chord_legs", total.chord_legs},
                             {"sagitta", exact_json(chords.sagitta)},
                             {"chord_deviation", interval_json(total.chord_deviation)},
                             {"margin", exact_json(chosen.margin)},
                             {"legs_of_irrational_length", total.irrational_legs},
                             {"gap_free", certainty_json(chosen.spatial.gap_free)},
                             {"gap_area", interval_json(chosen.spatial.gap_area)},
                             {"chord_and_rounding_loss", interval_json(first_loss)},
                             {"attempts", tried}};
    if (uavs > 1) {
      report.erase("file");
      report["files"] = files;
      nlohmann::json list = nlohmann::json::array();
      for (std::size_t j = 0; j < uavs; ++j) {
        list.push_back({{"file", files[j]},
                        {"waypoints", each[j].waypoints},
                        {"loiters", each[j].loiters},
                        {"arc_legs", each[j].arc_legs},
                        {"chord_legs", each[j].chord_legs},
                        {"legs_of_irrational_length", each[j].irrational_legs}});
      }
      report["uavs"] = list;
    }
    out << report.dump(2) << "\n";
  } else {
    for (std::size_t j = 0; j < uavs; ++j) {
      out << "wrote " << files[j] << " (" << (*format == "qgc" ? "QGroundControl plan" : "QGC WPL 110")
          << (uavs > 1 ? ", UAV " + std::to_string(j) : "") << "): " << each[j].waypoints << " waypoints, " << each[j].loiters
          << " loiters, " << each[j].arc_legs << " arc legs as " << each[j].chord_legs << " chords within "
          << each[j].chord_deviation.hi_decimal(6) << " m of the arcs\n";
    }
    out << "coverage lost to chords and millimetre rounding (plan as planned): " << first_loss.text(6) << " m^2 (plan gaps "
        << first.plan_spatial.gap_area.text(6) << ", mission gaps " << first.spatial.gap_area.text(6) << ")\n";
    if (attempts.size() > 1 || chosen.margin > 0) {
      out << "margin: planned for f - " << to_exact_string(2 * chosen.margin) << " m (tried";
      for (const auto& a : attempts) out << " " << to_exact_string(a.margin) << ": gap-free " << certainty_name(a.spatial.gap_free) << ";";
      out << ")\n";
    }
    out << (uavs > 1 ? "missions" : "mission") << " read back and verified: gap-free " << certainty_name(chosen.spatial.gap_free)
        << ", uncovered area in " << chosen.spatial.gap_area.text(6) << " m^2"
        << (chosen.spatial.reason.empty() ? "" : " (" + chosen.spatial.reason + ")") << "\n";
  }
  return 0;
}

}  // namespace clm::app
