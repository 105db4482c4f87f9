#pragma once
/// \file Report values as JSON: enclosures and exact numbers.

#include "app/io/status_text.h"
#include "geometry/interval.h"
#include "geometry/path.h"
#include "planner/timeline.h"
#include "proofs/plan_bounds.h"
#include "proofs/failure_timeline.h"
#include "proofs/min_speed.h"
#include "proofs/speed_lower_bound.h"
#include "proofs/verify_report.h"

#include <nlohmann/json.hpp>

namespace clm {

/// {"lo": "decimal", "hi": "decimal", "approx": number}, rounded outward.
nlohmann::json interval_json(const Interval& x);
/// An exact rational as a string ("p/q" or a terminating decimal).
nlohmann::json exact_json(const Rational& q);
/// An exact point as ["x", "y"].
nlohmann::json point_json(const Point2& p);
/// The "path" part of the report: length, piece count, least radius, and
/// the angle each snapped arc actually uses.
nlohmann::json path_report_json(const Path& path);
/// A certified yes/no as true/false, or "undecided".
nlohmann::json certainty_json(Certainty c);
/// The "plan" part of the report plus the Theorem 2 verdict.
nlohmann::json plan_report_json(const Plan& plan, const PlanBounds& bounds);
/// The same for a team: a team of one exactly as plan_report_json; K > 1
/// with the totals, "uavs" (each UAV's legs, traversals, length, hover
/// time) and "min_separation".
nlohmann::json team_report_json(const TeamPlan& team, const TeamBounds& bounds);
/// The UAV and deadline timelines, every time an enclosure.
nlohmann::json timeline_json(const Plan& plan, const UavTimeline& uav, const DeadlineTimeline& deadline);
/// A team's timelines: a team of one exactly as timeline_json; K > 1 with
/// "uavs": [each UAV's "legs", "end_time", "hover_time"].
nlohmann::json team_timeline_json(const TeamPlan& team, const Scenario& scenario);
/// The report's parts.
nlohmann::json corridor_json(const AreaLemmaResult& lemma);
nlohmann::json spatial_json(const SpatialResult& r);
nlohmann::json temporal_json(const TemporalResult& r);
/// What `clm min-speed --json` prints: {"scenario", "planner", "complete":
/// {"lo", "hi"} | null, "timely": ..., "reason", "timely_reason"?}.
/// With "any_plan_lower_bound" and "ratio_to_lower_bound" (complete hi over it).
nlohmann::json min_speed_report_json(const Scenario& scenario, const TeamPlan& plan, const MinSpeedResult& complete,
                                     const MinSpeedResult& timely, const SpeedLowerBound& lower);
/// What `clm timeline --json` prints: {"scenario", "events": [...]}.
nlohmann::json timeline_report_json(const Scenario& scenario, const std::vector<TimelineEvent>& events);
/// The whole report `clm verify --json` prints.
nlohmann::json verify_report_json(const Scenario& scenario, const TeamPlan& plan, const VerifyReport& report);


}  // namespace clm
