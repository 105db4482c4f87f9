#include "proofs/failure_timeline.h"

#include "proofs/plan_swaths.h"
#include "proofs/spatial_verifier.h"

#include <algorithm>

namespace clm {

namespace {

/// Rational bounds of the deadline's arc length over times in `time`.
std::pair<Rational, Rational> deadline_range(const Scenario& scenario, const Interval& time) {
  const Rational t0 = scenario.f / scenario.v_gv;
  const auto s_at = [&](const Rational& t) { return std::max(Rational(0), Rational(scenario.v_gv * (t - t0))); };
  return {s_at(time.lo_rational()), s_at(time.hi_rational())};
}

}  // namespace

FailureArea failure_area_at(const Corridor& corridor, const Scenario& scenario, const MappedAtTime& mapped,
                            const Region& mapped_final, const Interval& time) {
  const Path& path = corridor.path();
  const auto [s_lo, s_hi] = deadline_range(scenario, time);
  // A(s_dl) from inside and outside (s_dl = min(d, ...): both clamp to the path).
  const Region expired_inside = corridor.prefix(position_at_most(path, s_lo));
  const Region expired_outside = corridor.prefix(position_at_least(path, s_hi));
  const Box all = corridor.bounding_box();
  const Region mapped_inside = mapped.at_most(time.lo_rational(), all);
  const Region mapped_outside = mapped.containing(time.hi_rational(), all);
  FailureArea out;
  out.total = hull(expired_inside.minus(mapped_outside).area().value(), expired_outside.minus(mapped_inside).area().value());
  out.never = hull(expired_inside.minus(mapped_final).area().value(), expired_outside.minus(mapped_final).area().value());
  out.late = hull(expired_inside.intersected(mapped_final).minus(mapped_outside).area().value(),
                  expired_outside.intersected(mapped_final).minus(mapped_inside).area().value());
  return out;
}

std::vector<TimelineEvent> failure_timeline(const Corridor& corridor, const TeamPlan& team, const Scenario& scenario) {
  const PlanSwaths swaths(team, scenario.f);
  const MappedAtTime mapped(team, scenario, swaths);
  const Region mapped_final = swaths.joined();
  std::vector<PathPosition> traversals;
  for (const auto& plan : team.uavs) traversals.insert(traversals.end(), plan.traversals.begin(), plan.traversals.end());
  std::sort(traversals.begin(), traversals.end());
  traversals.erase(std::unique(traversals.begin(), traversals.end()), traversals.end());
  const DeadlineTimeline deadline = deadline_timeline(scenario, traversals);
  std::vector<TimelineEvent> events;
  const auto add = [&](std::string name, const Interval& t) { events.push_back({std::move(name), t, Interval(), {}}); };
  add("t0", deadline.t0);
  for (std::size_t j = 0; j < mapped.uav_count(); ++j) {
    const std::string uav = team.size() == 1 ? "" : "uav " + std::to_string(j) + " ";
    for (std::size_t i = 0; i < mapped.timeline(j).legs.size(); ++i) {
      add(uav + "leg " + std::to_string(i) + " start", mapped.timeline(j).legs[i].start);
      add(uav + "leg " + std::to_string(i) + " end", mapped.timeline(j).legs[i].end);
    }
  }
  for (std::size_t i = 1; i + 1 < deadline.junction_times.size(); ++i) {
    add("deadline at junction " + std::to_string(i), deadline.junction_times[i]);
  }
  for (std::size_t k = 0; k < deadline.traversal_times.size(); ++k) {
    add("deadline at traversal " + std::to_string(k), deadline.traversal_times[k]);
  }
  add("t_end", deadline.t_end);
  std::stable_sort(events.begin(), events.end(),
                   [](const TimelineEvent& a, const TimelineEvent& b) { return a.time.approx() < b.time.approx(); });
  const Rational t0 = scenario.f / scenario.v_gv;
  for (auto& e : events) {
    // s_dl = min(d, max(0, v_gv (t - t0))).
    const Interval s = Interval(scenario.v_gv) * (e.time - Interval(t0));
    const Interval& d = corridor.path().length();
    e.deadline_s = Interval(std::max(Rational(0), std::min(s.lo_rational(), d.lo_rational())),
                            std::max(Rational(0), std::min(s.hi_rational(), d.hi_rational())));
    e.failure = failure_area_at(corridor, scenario, mapped, mapped_final, e.time);
  }
  return events;
}

}  // namespace clm
