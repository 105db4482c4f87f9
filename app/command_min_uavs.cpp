#include "app/command_line.h"
#include "app/commands.h"
#include "app/io/number_text.h"
#include "app/io/plan_io.h"
#include "app/io/report_json.h"
#include "app/io/status_text.h"
#include "geometry/input_error.h"
#include "planner/planner.h"
#include "proofs/certified_planners.h"
#include "proofs/min_separation.h"
#include "proofs/spatial_verifier.h"
#include "proofs/temporal_verifier.h"

namespace clm::app {

namespace {

/// The team strategies tried when no --planner is given, in this order: the
/// three fixed ones first (one plan each, cheap), then max-coverage's search
/// at V (it verifies its best few candidates; complete means 100 %).
const std::vector<std::string> kTeamPlanners = {"clm-certified", "clm-balanced", "clm-interleaved", "max-coverage"};

struct Attempt {
  std::size_t uavs = 0;
  std::string planner;
  std::string status;  ///< "complete", "failed", "gaps", "undecided", or why it could not plan
};

nlohmann::json attempt_json(const Attempt& a) { return {{"uavs", a.uavs}, {"planner", a.planner}, {"status", a.status}}; }

}  // namespace

int run_min_uavs(const std::vector<std::string>& args, std::ostream& out) {
  CommandLine cl("clm min-uavs SCENARIO [--v-uav V] [--max 16] [--planner P] [--jobs N] [--tol PP] [-o plan.json] [--json]", args);
  cl.add_option("max", "most UAVs tried (default 16)");
  cl.add_option("jobs", "worker processes for max-coverage's certification (default 1)");
  cl.add_option("output,o", "write the plan found (or the largest team tried) here");
  cl.add_option("tol", "width of the coverage enclosure reported when no team is complete, percentage points (default 0.01)");
  cl.add_flag("json", "print the result as JSON");
  cl.add_scenario_overrides();
  cl.parse(1);
  const std::size_t most = cl.option("max") ? parse_whole_number(*cl.option("max"), "--max", 1, kMostUavs) : 16;
  TemporalOptions coverage_options;
  coverage_options.tolerance_percent = Rational(1, 100);
  if (const auto tol = cl.option("tol")) {
    coverage_options.tolerance_percent = parse_rational_text(*tol, "--tol");
    if (coverage_options.tolerance_percent <= 0) throw InputError("--tol", "must be > 0");
  }
  ScenarioOverrides overrides = cl.overrides();
  const bool chosen = overrides.count("planner") > 0;
  Scenario scenario = read_scenario_file(cl.positional(0), overrides);
  const std::vector<std::string> planners = chosen ? std::vector<std::string>{scenario.planner} : kTeamPlanners;
  const Corridor corridor(scenario.path, scenario.w);
  CertifiedPlanningOptions planning_options;
  planning_options.workers = jobs_option(cl);

  std::vector<Attempt> attempts;
  std::optional<TeamPlan> found;
  TeamPlan last;
  for (std::size_t k = 1; k <= most && !found; ++k) {
    scenario.uavs = k;
    for (const auto& name : planners) {
      Attempt a{k, name, ""};
      try {
        check_plan_size_bound(scenario);
        TeamPlan team = make_any_planner(name, planning_options)->plan_team(scenario);
        const SpatialResult spatial = verify_spatial(corridor, team, scenario.f);
        if (spatial.gap_free != Certainty::yes) {
          a.status = spatial.gap_free == Certainty::no ? "gaps" : kUndecided;
        } else {
          TemporalOptions options;
          options.status_only = true;
          const TemporalResult r = verify_temporal(corridor, team, scenario, spatial, options);
          a.status = status_name(r.status);
        }
        last = team;
        if (a.status == "complete") found = std::move(team);
      } catch (const InputError& e) {
        a.status = e.what();
      }
      attempts.push_back(a);
      if (found) break;
    }
  }
  const TeamPlan& result = found ? *found : last;
  if (result.uavs.empty()) throw InputError("--planner", "no team plan could be made (" + attempts.back().status + ")");
  scenario.uavs = result.size();
  const SpatialResult spatial = verify_spatial(corridor, result, scenario.f);
  const TemporalResult temporal = verify_temporal(corridor, result, scenario, spatial, coverage_options);
  const auto separation = min_separation(result, scenario);
  if (const auto file = cl.option("output")) write_file_atomically(*file, team_plan_json(result).dump(2) + "\n");
  if (cl.flag("json")) {
    nlohmann::json tried = nlohmann::json::array();
    for (const auto& a : attempts) tried.push_back(attempt_json(a));
    out << nlohmann::json{{"scenario", scenario.name},
                          {"v_uav", exact_json(scenario.v_uav)},
                          {"complete", found.has_value()},
                          {"uavs", result.size()},
                          {"planner", result.planner},
                          {"coverage_percent", interval_json(temporal.coverage_percent)},
                          {"min_separation", separation ? interval_json(*separation) : nlohmann::json(nullptr)},
                          {"tried", tried}}
               .dump(2)
        << "\n";
    return 0;
  }
  out << "scenario: " << scenario.name << ", v_uav = " << to_exact_string(scenario.v_uav) << " m/s\n";
  if (found) {
    out << "least team certified complete: " << result.size() << " UAV(s), planner " << result.planner << "\n";
  } else {
    out << "no team of up to " << most << " UAVs is certified complete; " << result.size() << " UAVs (" << result.planner
        << ") map " << temporal.coverage_percent.text(9) << " % in time\n";
  }
  if (separation) out << "least distance between two UAVs in " << separation->text() << " m\n";
  return 0;
}

}  // namespace clm::app
