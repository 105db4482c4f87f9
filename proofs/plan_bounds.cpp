#include "proofs/plan_bounds.h"

#include "planner/timeline.h"

namespace clm {

PlanBounds plan_bounds(const Plan& plan, const Scenario& scenario) {
  PlanBounds out;
  out.traversals = plan.traversals.size();
  out.length = plan_length(plan);
  out.lower_bound = Interval(scenario.w / scenario.f) * scenario.path.length();
  out.ratio = out.length / out.lower_bound;
  out.wait_time = uav_timeline(plan, scenario).hover_time;
  const Rational two(2);
  if (out.ratio.hi_rational() <= two) {
    out.ratio_at_most_two = Certainty::yes;
  } else if (out.ratio.lo_rational() > two) {
    out.ratio_at_most_two = Certainty::no;
  }
  return out;
}

}  // namespace clm
