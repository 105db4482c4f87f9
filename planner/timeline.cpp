#include "planner/timeline.h"

#include <algorithm>

namespace clm {

Interval max_of(const Interval& a, const Interval& b) {
  return Interval(std::max(a.lo_rational(), b.lo_rational()), std::max(a.hi_rational(), b.hi_rational()));
}

Interval time_known(const Scenario& scenario, const Interval& s) {
  if (!scenario.horizon) return Interval();
  const Rational& h = *scenario.horizon;
  if (s.hi_rational() <= h) return Interval();  // known from the start
  // s_dl(t) = 0 until t0, so arc length beyond H becomes known only after t0.
  const Interval after = Interval(scenario.f / scenario.v_gv) + (s - Interval(h)) / Interval(scenario.v_gv);
  if (s.lo_rational() > h) return after;
  return hull(Interval(), after);  // s straddles H: known at once or just after t0
}

UavTimeline uav_timeline(const Plan& plan, const Scenario& scenario) {
  UavTimeline out;
  Interval now;
  const Interval v(scenario.v_uav);
  for (const auto& leg : plan.legs) {
    LegTiming timing{now, now};
    if (const auto* hover = std::get_if<HoverLeg>(&leg)) {
      const Interval release = time_known(scenario, scenario.path.arc_length_at(hover->until_known));
      const Interval wait = max_of(Interval(), release - now);
      timing.end = now + wait;
      out.hover_time += wait;
    } else {
      timing.end = now + leg_length(leg) / v;
    }
    now = timing.end;
    out.legs.push_back(timing);
  }
  out.end_time = now;
  return out;
}

DeadlineTimeline deadline_timeline(const Scenario& scenario, const std::vector<PathPosition>& traversals) {
  DeadlineTimeline out;
  const Interval v(scenario.v_gv);
  out.t0 = Interval(scenario.f / scenario.v_gv);
  out.t_end = out.t0 + scenario.path.length() / v;
  for (std::size_t i = 0; i < scenario.path.piece_count(); ++i) {
    out.junction_times.push_back(out.t0 + scenario.path.arc_length_at({i, 0}) / v);
  }
  out.junction_times.push_back(out.t_end);
  for (const auto& s : traversals) out.traversal_times.push_back(out.t0 + scenario.path.arc_length_at(s) / v);
  return out;
}

}  // namespace clm
