#include "app/command_line.h"
#include "app/geo/mission_model.h"
#include "app/commands.h"
#include "app/io/plan_io.h"
#include "app/io/report_json.h"
#include "app/io/scenario_reader.h"
#include "app/io/status_text.h"
#include "planner/planner.h"
#include "proofs/area_lemma.h"
#include "proofs/plan_bounds.h"
#include "proofs/spatial_verifier.h"
#include "proofs/temporal_verifier.h"
#include "proofs/verify_report.h"
#include "app/io/number_text.h"
#include "geometry/input_error.h"

namespace clm::app {

namespace {

void print_temporal_text(const TemporalResult& r, std::ostream& out) {
  out << "temporal: " << status_name(r.status) << ", coverage in " << r.coverage_percent.text(9) << " %, late area in "
      << r.late_area.text(9) << " m^2, never in " << r.never_area.text(9) << " m^2, timely: "
      << certainty_name(r.timely) << "\n";
  if (r.first_failure) {
    out << "  first failure at t in " << r.first_failure->time.text(9) << " s, point (" << to_exact_string(r.first_failure->witness.x)
        << ", " << to_exact_string(r.first_failure->witness.y) << ")\n";
  }
  if (!r.reason.empty()) out << "  (" << r.reason << ")\n";
}

void print_verify_text(const Scenario& scenario, const AreaLemmaResult& lemma, const TeamBounds& team,
                       const SpatialResult& spatial, std::ostream& out) {
  const PlanBounds& bounds = team.total;
  out << "scenario: " << scenario.name << "\n";
  out << "path: " << scenario.path.piece_count() << " pieces, length d in " << lemma.length.text() << "\n";
  out << "corridor: area(C) in " << lemma.area.text() << ", area(C) - d*w in " << lemma.area_minus_dw.text()
      << (lemma.overlapping_pieces.empty() ? "" : " (pieces overlap)") << "\n";
  out << "plan: " << bounds.traversals << " traversals" << (team.uavs.size() > 1 ? " by " + std::to_string(team.uavs.size()) + " UAVs" : "")
      << ", length in " << bounds.length.text() << ", ratio to (w/f) d in " << bounds.ratio.text() << "\n";
  if (team.min_separation) out << "  least distance between two UAVs in " << team.min_separation->text() << " m\n";
  out << "spatial: ";
  if (spatial.gap_free == Certainty::undecided) {
    out << "undecided (" << spatial.reason << ")\n";
    return;
  }
  out << (spatial.gap_free == Certainty::yes ? "gap-free (certified)" : "GAPS") << ", uncovered area in "
      << spatial.gap_area.text() << "\n";
  for (std::size_t i = 0; i < spatial.gaps.size(); ++i) {
    const Gap& g = spatial.gaps[i];
    out << "  gap " << i << ": area in " << g.area.text() << ", witness (" << to_exact_string(g.witness.x) << ", "
        << to_exact_string(g.witness.y) << "), s from " << g.s_range[0].text(9) << " to " << g.s_range[1].text(9) << "\n";
  }
}

/// The missions read back, one per UAV, and their team model.
struct MissionInputs {
  std::vector<std::string> files;
  std::vector<geo::ReadMission> read;
  geo::TeamMissionModel team;
};

/// The scenario and the plan of line legs the autopilot missions fly (one
/// `--mission` per UAV, in UAV order; as many as the scenario's uavs).
ScenarioInputs mission_inputs(const CommandLine& cl, std::optional<MissionInputs>& missions) {
  if (cl.option("plan")) throw InputError("--mission", "give either --plan or --mission, not both");
  Scenario scenario = read_scenario_file(cl.positional(0), cl.overrides());
  const auto origin = read_scenario_geo(cl.positional(0));
  if (!origin) throw InputError(cl.positional(0) + ": geo", "missing: a mission is read in WGS84 and needs the scenario's origin");
  MissionInputs in;
  in.files = cl.option_list("mission");
  if (in.files.size() != scenario.uavs) {
    throw InputError("--mission", "given " + std::to_string(in.files.size()) + " time(s), the scenario has " +
                                      std::to_string(scenario.uavs) + " UAV(s): give one mission per UAV, in UAV order (or set --uavs " +
                                      std::to_string(in.files.size()) + ")");
  }
  const geo::LocalFrame frame({origin->lat.convert_to<double>(), origin->lon.convert_to<double>()});
  std::vector<geo::MissionModel> models;
  for (const auto& file : in.files) {
    in.read.push_back(geo::read_mission_file(file, frame));
    models.push_back(geo::mission_model(in.read.back(), scenario));
  }
  in.team = geo::team_mission_model(std::move(models), in.files);
  TeamPlan plan = in.team.plan;
  missions = std::move(in);
  return {std::move(scenario), std::move(plan)};
}

nlohmann::json mission_json(const std::string& file, const geo::ReadMission& mission, const geo::MissionModel& model) {
  nlohmann::json out = {{"file", file},
                        {"format", mission.format},
                        {"waypoints", model.waypoints},
                        {"legs", model.legs},
                        {"legs_of_irrational_length", model.irrational_legs},
                        {"loiters", model.loiters},
                        {"speed", exact_json(model.speed)},
                        {"speed_from", mission.speed ? "mission" : "scenario"},
                        {"footprint_margin", exact_json(model.epsilon)},
                        {"ignored_items", mission.ignored}};
  if (model.timing_unmodelled) out["timing_unmodelled"] = *model.timing_unmodelled;
  return out;
}

void print_mission_text(const std::string& file, const geo::ReadMission& mission, const geo::MissionModel& model,
                        const std::string& who, std::ostream& out) {
  out << who << file << " (" << mission.format << "), " << model.waypoints << " waypoints, " << model.legs << " line legs ("
      << model.irrational_legs << " of irrational length: footprint bracketed by +-" << to_exact_string(2 * model.epsilon)
      << " m), speed " << to_exact_string(model.speed) << " m/s from the " << (mission.speed ? "mission" : "scenario")
      << (mission.ignored.empty() ? "" : ", ignored items: " + std::to_string(mission.ignored.size())) << "\n";
}

}  // namespace

int run_verify(const std::vector<std::string>& args, std::ostream& out) {
  CommandLine cl("clm verify SCENARIO [--plan plan.json | [--mission FILE]...] [--spatial-only] [--tol PP] [--max-cells N] [--jobs N] [--json]", args);
  add_scenario_inputs(cl, "verify this plan file instead of the scenario's planner's plan");
  cl.add_flag("spatial-only", "skip the temporal part");
  cl.add_option("tol", "largest width of the coverage-percent enclosure, percentage points (default 0.001)");
  cl.add_option("max-cells", "most corridor cells the temporal part evaluates before it reports what it has (default 100000)");
  cl.add_option("jobs", "worker processes that narrow the coverage enclosure (default 1)");
  cl.add_list_option("mission", "verify this autopilot mission (QGroundControl .plan or QGC WPL 110) instead of a plan; a team: once per UAV, in UAV order");
  cl.parse(1);
  TemporalOptions options;
  if (const auto jobs = cl.option("jobs")) options.workers = parse_whole_number(*jobs, "--jobs", 1, 64);
  if (const auto cells = cl.option("max-cells")) options.max_cell_evaluations = parse_whole_number(*cells, "--max-cells", 1, 100000000);
  if (const auto tol = cl.option("tol")) {
    options.tolerance_percent = parse_rational_text(*tol, "--tol");
    if (options.tolerance_percent <= 0) throw InputError("--tol", "must be > 0");
  }
  std::optional<MissionInputs> missions;
  const auto [scenario, plan] = cl.option_list("mission").empty() ? read_scenario_inputs(cl) : mission_inputs(cl, missions);
  VerifyReport report;
  if (missions) {
    // The missions' own verification (bracketed footprints), in the report's shape.
    report.corridor = check_area_lemma(Corridor(scenario.path, scenario.w));
    report.plan = team_bounds(plan, geo::model_scenario(missions->team, scenario));
    geo::MissionVerification v = geo::verify_mission(missions->team, scenario,
                                                         cl.flag("spatial-only") ? geo::MissionParts::spatial_only
                                                                                 : geo::MissionParts::spatial_and_temporal,
                                                         options);
    report.spatial = std::move(v.spatial);
    report.temporal = std::move(v.temporal);
  } else {
    report = verify(scenario, plan, {.spatial_only = cl.flag("spatial-only"), .temporal = options});
  }
  if (cl.flag("json")) {
    nlohmann::json json = verify_report_json(scenario, plan, report);
    if (missions && missions->files.size() == 1) {
      json["mission"] = mission_json(missions->files[0], missions->read[0], missions->team.uavs[0]);
    } else if (missions) {
      nlohmann::json list = nlohmann::json::array();
      for (std::size_t j = 0; j < missions->files.size(); ++j) {
        list.push_back(mission_json(missions->files[j], missions->read[j], missions->team.uavs[j]));
      }
      json["missions"] = list;
    }
    out << json.dump(2) << "\n";
  } else {
    if (missions) {
      const std::size_t k = missions->files.size();
      for (std::size_t j = 0; j < k; ++j) {
        print_mission_text(missions->files[j], missions->read[j], missions->team.uavs[j],
                           k == 1 ? "mission: " : "mission of UAV " + std::to_string(j) + ": ", out);
      }
      if (missions->team.timing_unmodelled && !cl.flag("spatial-only")) {
        out << "temporal: not verified (" << *missions->team.timing_unmodelled << ")\n";
      }
    }
    print_verify_text(scenario, report.corridor, report.plan, report.spatial, out);
    if (report.temporal) print_temporal_text(*report.temporal, out);
  }
  return 0;
}

}  // namespace clm::app
