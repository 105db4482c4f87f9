#include "app/command_line.h"
#include "app/commands.h"
#include "app/io/plan_io.h"
#include "app/io/report_json.h"
#include "app/io/scenario_reader.h"
#include "app/io/status_text.h"
#include "planner/planner.h"
#include "planner/timeline.h"
#include "proofs/certified_planners.h"
#include "proofs/plan_bounds.h"

namespace clm::app {

namespace {

void print_plan_text(const Scenario& scenario, const TeamBounds& team, std::ostream& out) {
  const PlanBounds& b = team.total;
  out << "scenario: " << scenario.name << "\n";
  out << "path: " << scenario.path.piece_count() << " pieces, length d in " << scenario.path.length().text() << "\n";
  out << "plan: " << b.traversals << " traversals" << (team.uavs.size() > 1 ? " by " + std::to_string(team.uavs.size()) + " UAVs" : "")
      << "\n";
  for (std::size_t j = 0; team.uavs.size() > 1 && j < team.uavs.size(); ++j) {
    out << "  UAV " << j << ": " << team.uavs[j].traversals << " traversals, length in " << team.uavs[j].length.text() << "\n";
  }
  if (team.min_separation) out << "  least distance between two UAVs in " << team.min_separation->text() << " m\n";
  out << "  length          in " << b.length.text() << "\n";
  out << "  lower bound (w/f) d in " << b.lower_bound.text() << "\n";
  out << "  ratio           in " << b.ratio.text() << "\n";
  out << "  hover time      in " << b.wait_time.text() << " s\n";
  out << "Theorem 2 (ratio <= 2): " << verdict_name(b.ratio_at_most_two) << "\n";
}

/// What a searching planner certified (least-speed, max-coverage).
void print_claims_text(const PlanClaims& claims, std::ostream& out) {
  if (claims.empty()) return;
  if (claims.complete_at) out << "certified complete at " << to_exact_string(*claims.complete_at) << " m/s\n";
  if (claims.coverage_percent && claims.coverage_at) {
    out << "certified coverage at " << to_exact_string(*claims.coverage_at) << " m/s in ["
        << to_exact_string(claims.coverage_percent->first) << ", " << to_exact_string(claims.coverage_percent->second) << "] %\n";
  }
  if (!claims.searched.empty()) out << "searched: " << claims.searched << "\n";
  if (!claims.best.empty()) out << "best: " << claims.best << "\n";
  if (!claims.fallback.empty()) out << "fallback: " << claims.fallback << "\n";
}

}  // namespace

int run_plan(const std::vector<std::string>& args, std::ostream& out) {
  CommandLine cl("clm plan SCENARIO [--plan FILE] [-o plan.json] [--jobs N] [--json]", args);
  cl.add_option("output,o", "write the plan file here");
  cl.add_option("jobs", "worker processes for the certification of least-speed and max-coverage (default 1)");
  add_scenario_inputs(cl, "read this plan file (checked exactly) instead of planning");
  cl.parse(1);
  auto [scenario, plan] = read_scenario_inputs(cl);
  // Every team plan clm writes is certified: the searching planners did it
  // themselves, the fixed strategies are certified here at v_uav.
  if (!cl.option("plan")) {
    CertifiedPlanningOptions options;
    options.workers = jobs_option(cl);
    certify_uncertified_team(scenario, plan, options);
  }
  const TeamBounds bounds = team_bounds(plan, scenario);
  if (cl.flag("json")) {
    const nlohmann::json report = {{"scenario", scenario.name},
                                   {"path", path_report_json(scenario.path)},
                                   {"plan", team_report_json(plan, bounds)},
                                   {"timeline", team_timeline_json(plan, scenario)}};
    out << report.dump(2) << "\n";
  } else {
    print_plan_text(scenario, bounds, out);
    for (const Plan& uav : plan.uavs) print_claims_text(uav.claims, out);
    print_claims_text(plan.claims, out);
  }
  if (const auto file = cl.option("output")) write_file_atomically(*file, team_plan_json(plan).dump(2) + "\n");
  return 0;
}

}  // namespace clm::app
