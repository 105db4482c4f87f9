#include "app/io/report_json.h"

namespace clm {

nlohmann::json interval_json(const Interval& x) {
  return {{"lo", x.lo_decimal()}, {"hi", x.hi_decimal()}, {"approx", x.approx()}};
}

nlohmann::json exact_json(const Rational& q) { return to_exact_string(q); }

nlohmann::json point_json(const Point2& p) { return nlohmann::json::array({to_exact_string(p.x), to_exact_string(p.y)}); }

nlohmann::json path_report_json(const Path& path) {
  nlohmann::json out = {{"length", interval_json(path.length())},
                        {"pieces", path.piece_count()},
                        {"start", point_json(path.start_frame().point)},
                        {"heading", point_json(path.start_frame().tangent)}};
  const auto r = path.min_radius();
  out["min_radius"] = r ? exact_json(*r) : nlohmann::json(nullptr);
  nlohmann::json snapped = nlohmann::json::array();
  for (std::size_t i = 0; i < path.piece_count(); ++i) {
    if (!path.is_arc(i) || !path.arc(i).requested_degrees) continue;
    const Interval used = Interval(Rational(360)) * atan(Interval(path.arc(i).tan_half)) / Interval::pi();
    snapped.push_back({{"piece", i},
                       {"requested_deg", exact_json(*path.arc(i).requested_degrees)},
                       {"tan_half", exact_json(path.arc(i).tan_half)},
                       {"used_deg", interval_json(used)}});
  }
  out["snapped_arcs"] = snapped;
  return out;
}

nlohmann::json certainty_json(Certainty c) {
  if (c == Certainty::undecided) return kUndecided;
  return c == Certainty::yes;
}

nlohmann::json plan_report_json(const Plan& plan, const PlanBounds& bounds) {
  return {{"planner", plan.planner},
          {"traversals", bounds.traversals},
          {"legs", plan.legs.size()},
          {"length", interval_json(bounds.length)},
          {"lower_bound", interval_json(bounds.lower_bound)},
          {"ratio", interval_json(bounds.ratio)},
          {"wait_time", interval_json(bounds.wait_time)},
          {"theorem2", {{"ratio_at_most_2", certainty_json(bounds.ratio_at_most_two)}}}};
}

nlohmann::json team_report_json(const TeamPlan& team, const TeamBounds& bounds) {
  if (team.size() == 1) return plan_report_json(team.uavs.front(), bounds.uavs.front());
  nlohmann::json out = plan_report_json(Plan{.planner = team.planner}, bounds.total);
  std::size_t legs = 0;
  nlohmann::json uavs = nlohmann::json::array();
  for (std::size_t j = 0; j < team.size(); ++j) {
    legs += bounds.legs[j];
    uavs.push_back({{"uav", j},
                    {"legs", bounds.legs[j]},
                    {"traversals", bounds.uavs[j].traversals},
                    {"length", interval_json(bounds.uavs[j].length)},
                    {"wait_time", interval_json(bounds.uavs[j].wait_time)}});
  }
  out["legs"] = legs;
  out["uavs"] = uavs;
  out["min_separation"] = bounds.min_separation ? interval_json(*bounds.min_separation) : nlohmann::json(nullptr);
  return out;
}

nlohmann::json team_timeline_json(const TeamPlan& team, const Scenario& scenario) {
  std::vector<PathPosition> traversals;
  for (const auto& plan : team.uavs) traversals.insert(traversals.end(), plan.traversals.begin(), plan.traversals.end());
  std::sort(traversals.begin(), traversals.end());
  const DeadlineTimeline deadline = deadline_timeline(scenario, traversals);
  if (team.size() == 1) return timeline_json(team.uavs.front(), uav_timeline(team.uavs.front(), scenario), deadline);
  nlohmann::json out = timeline_json(Plan{}, UavTimeline{}, deadline);
  out.erase("uav");
  nlohmann::json uavs = nlohmann::json::array();
  for (const auto& plan : team.uavs) uavs.push_back(timeline_json(plan, uav_timeline(plan, scenario), deadline)["uav"]);
  out["uavs"] = uavs;
  return out;
}

nlohmann::json timeline_json(const Plan& plan, const UavTimeline& uav, const DeadlineTimeline& deadline) {
  static const char* kinds[] = {"line", "arc", "hover"};
  nlohmann::json legs = nlohmann::json::array();
  for (std::size_t i = 0; i < plan.legs.size(); ++i) {
    legs.push_back({{"leg", i},
                    {"kind", kinds[plan.legs[i].index()]},
                    {"start", interval_json(uav.legs[i].start)},
                    {"end", interval_json(uav.legs[i].end)}});
  }
  nlohmann::json junctions = nlohmann::json::array(), traversals = nlohmann::json::array();
  for (const auto& t : deadline.junction_times) junctions.push_back(interval_json(t));
  for (const auto& t : deadline.traversal_times) traversals.push_back(interval_json(t));
  return {{"uav", {{"legs", legs}, {"end_time", interval_json(uav.end_time)}, {"hover_time", interval_json(uav.hover_time)}}},
          {"deadline",
           {{"t0", interval_json(deadline.t0)},
            {"t_end", interval_json(deadline.t_end)},
            {"junctions", junctions},
            {"traversals", traversals}}}};
}

nlohmann::json corridor_json(const AreaLemmaResult& lemma) {
  nlohmann::json overlaps = nlohmann::json::array();
  for (const auto& [i, j] : lemma.overlapping_pieces) overlaps.push_back({i, j});
  return {{"area", interval_json(lemma.area)},
          {"d_times_w", interval_json(lemma.d_times_w)},
          {"area_minus_dw", interval_json(lemma.area_minus_dw)},
          {"overlap", !lemma.overlapping_pieces.empty()},
          {"overlapping_pieces", overlaps}};
}

nlohmann::json spatial_json(const SpatialResult& r) {
  nlohmann::json gaps = nlohmann::json::array();
  for (const auto& g : r.gaps) {
    gaps.push_back({{"witness", point_json(g.witness)},
                    {"area", interval_json(g.area)},
                    {"s_range", {interval_json(g.s_range[0]), interval_json(g.s_range[1])}}});
  }
  nlohmann::json out = {{"gap_free", certainty_json(r.gap_free)}, {"gap_area", interval_json(r.gap_area)}, {"gaps", gaps}};
  if (!r.reason.empty()) out["reason"] = r.reason;
  return out;
}

nlohmann::json temporal_json(const TemporalResult& r) {
  nlohmann::json out = {{"status", status_name(r.status)},
                        {"coverage_percent", interval_json(r.coverage_percent)},
                        {"late_area", interval_json(r.late_area)},
                        {"never_area", interval_json(r.never_area)},
                        {"timely", certainty_json(r.timely)},
                        {"first_failure", nullptr},
                        {"cells_evaluated", r.cell_evaluations}};
  if (r.first_failure) {
    out["first_failure"] = {{"time", interval_json(r.first_failure->time)}, {"witness", point_json(r.first_failure->witness)}};
  }
  if (!r.reason.empty()) out["reason"] = r.reason;
  return out;
}

nlohmann::json verify_report_json(const Scenario& scenario, const TeamPlan& plan, const VerifyReport& report) {
  nlohmann::json out = {{"scenario", scenario.name},
                        {"path", path_report_json(scenario.path)},
                        {"corridor", corridor_json(report.corridor)},
                        {"plan", team_report_json(plan, report.plan)},
                        {"spatial", spatial_json(report.spatial)}};
  if (report.temporal) out["temporal"] = temporal_json(*report.temporal);
  return out;
}

namespace {

nlohmann::json bracket_json(const MinSpeedResult& r) {
  if (!r.bracket) return nullptr;
  return {{"lo", exact_json(r.bracket->lo)}, {"hi", exact_json(r.bracket->hi)}};
}

}  // namespace

nlohmann::json min_speed_report_json(const Scenario& scenario, const TeamPlan& plan, const MinSpeedResult& complete,
                                     const MinSpeedResult& timely, const SpeedLowerBound& lower) {
  nlohmann::json report = {{"scenario", scenario.name},
                           {"planner", plan.planner},
                           {"complete", bracket_json(complete)},
                           {"timely", bracket_json(timely)},
                           {"reason", complete.reason.empty() ? nlohmann::json(nullptr) : nlohmann::json(complete.reason)}};
  if (!timely.reason.empty()) report["timely_reason"] = timely.reason;
  report["any_plan_lower_bound"] = interval_json(lower.bound);
  std::optional<Interval> ratio;
  if (complete.bracket && lower.bound.is_certainly_positive()) ratio = Interval(complete.bracket->hi) / lower.bound;
  report["ratio_to_lower_bound"] = ratio ? interval_json(*ratio) : nlohmann::json(nullptr);
  return report;
}

nlohmann::json timeline_report_json(const Scenario& scenario, const std::vector<TimelineEvent>& events) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& e : events) {
    list.push_back({{"event", e.event},
                    {"time", interval_json(e.time)},
                    {"deadline_s", interval_json(e.deadline_s)},
                    {"failure_area", interval_json(e.failure.total)},
                    {"late_area", interval_json(e.failure.late)},
                    {"never_area", interval_json(e.failure.never)}});
  }
  return {{"scenario", scenario.name}, {"events", list}};
}

}  // namespace clm
