#include "app/command_line.h"
#include "app/commands.h"
#include "app/io/number_text.h"
#include "app/io/report_json.h"
#include "geometry/input_error.h"
#include "proofs/min_speed.h"
#include "proofs/speed_lower_bound.h"

namespace clm::app {

namespace {

const Rational kLeastTolerance(1, 1000000000);

std::string bracket_text(const MinSpeedResult& r) {
  if (!r.bracket) return "none (" + r.reason + ")";
  std::string out = "fails at " + to_exact_string(r.bracket->lo) + " m/s, holds at " + to_exact_string(r.bracket->hi) + " m/s";
  if (!r.reason.empty()) out += " (" + r.reason + ")";
  return out;
}

}  // namespace

int run_min_speed(const std::vector<std::string>& args, std::ostream& out) {
  CommandLine cl("clm min-speed SCENARIO [--plan FILE] [--tol 0.01] [--json]", args);
  cl.add_option("tol", "largest width hi - lo of each bracket, m/s (default 0.01)");
  add_scenario_inputs(cl, "use this plan file instead of the scenario's planner's plan");
  cl.parse(1);
  Rational tolerance(1, 100);
  if (const auto tol = cl.option("tol")) {
    tolerance = parse_rational_text(*tol, "--tol");
    // Each halving of a bracket is one verification: 1e-300 would ask for
    // a thousand of them.
    if (tolerance < kLeastTolerance) throw InputError("--tol", "must be at least 1e-9 m/s (each halving of a bracket is a verification)");
  }
  const auto [scenario, plan] = read_scenario_inputs(cl);
  const Corridor corridor(scenario.path, scenario.w);
  const SpatialResult spatial = verify_spatial(corridor, plan, scenario.f);
  const MinSpeedResult complete = min_speed(corridor, plan, scenario, spatial, SpeedCriterion::complete, tolerance);
  const MinSpeedResult timely = min_speed(corridor, plan, scenario, spatial, SpeedCriterion::timely, tolerance);
  // The least speed any plan could need (proofs/speed_lower_bound.md), and
  // this plan's certified complete speed over it.
  const SpeedLowerBound lower = speed_lower_bound(corridor, scenario);
  std::optional<Interval> ratio;
  if (complete.bracket && lower.bound.is_certainly_positive()) ratio = Interval(complete.bracket->hi) / lower.bound;
  if (cl.flag("json")) {
    out << min_speed_report_json(scenario, plan, complete, timely, lower).dump(2) << "\n";
  } else {
    out << "scenario: " << scenario.name << " (planner " << plan.planner << ")\n";
    out << "least complete speed: " << bracket_text(complete) << "\n";
    out << "least timely speed:   " << bracket_text(timely) << "\n";
    out << "no plan is complete below " << lower.bound.text() << " m/s (area rate)";
    if (ratio) out << "; complete-at / bound in " << ratio->text();
    out << "\n";
  }
  return 0;
}

}  // namespace clm::app
