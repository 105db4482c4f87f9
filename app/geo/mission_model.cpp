#include "app/geo/mission_model.h"

#include "app/io/number_text.h"
#include "geometry/input_error.h"
#include "geometry/quadratic_root.h"
#include "geometry/rotation.h"
#include "planner/timeline.h"

namespace clm::geo {

namespace {

/// Footprint margin of the bracketing models, metres, and how much slower
/// than the mission the model that maps no more flies.
const Rational kEpsilon(1, 1000000);
const Rational kSlower(1, 1000000000);

/// How far the model strays from the mission, accumulated exactly.
struct Drift {
  Rational offsets = 0;        // sum of |model waypoint - waypoint|
  Rational largest_tilt = 0;   // largest |across| / length of a leg
};

/// One leg from the model's position `from` towards the waypoint `to`:
/// exactly there when |to - from| is rational, else along the rational
/// direction within 1e-12 rad of it, ending at the foot of `to` on that line
/// (within |across| of `to`; the next leg starts there, so offsets do not
/// accumulate in position). Returns where the model is.
Point2 add_line(Plan& plan, const Point2& from, const Point2& to, MissionModel& model, Drift& drift) {
  const Vec2 d = to - from;
  ++model.legs;
  if (exact_sqrt(squared_length(d))) {
    plan.legs.push_back(LineLeg{from, to});
    return to;
  }
  const Interval angle = atan2(Interval(d.y), Interval(d.x));
  const Interval degrees = angle * Interval(Rational(180)) / Interval::pi();
  const Rotation r = snap_heading(degrees.lo_rational());
  const Vec2 u{r.cos, r.sin};
  const Rational along = dot(d, u), across = cross(u, d);  // d = along u + across n(u)
  if (along <= 0) throw std::logic_error("mission leg: rational direction points backwards");
  const Rational offset = across < 0 ? Rational(-across) : across;
  drift.offsets += offset;
  drift.largest_tilt = std::max(drift.largest_tilt, Rational(offset / along));
  const Point2 end = from + along * u;
  plan.legs.push_back(LineLeg{from, end});
  return end;
}

}  // namespace

MissionModel mission_model(const ReadMission& mission, const Scenario& scenario) {
  MissionModel model;
  model.speed = mission.speed ? Rational(*mission.speed) : scenario.v_uav;
  const std::string source = mission.source.empty() ? "mission" : mission.source;
  if (model.speed <= 0) throw InputError(source + ": speed", "must be > 0");
  for (const auto& late : mission.late_speeds) {
    if (Rational(late.speed) != model.speed) {
      throw InputError(late.field + ".params[1]", "sets " + to_exact_string(Rational(late.speed)) + " m/s after the first leg, where " +
                                                      to_exact_string(model.speed) + " m/s (from the " +
                                                      (mission.speed ? "mission" : "scenario") +
                                                      ") is in effect: the model flies one speed, set it before the first leg");
    }
  }
  bool started = false;
  Point2 here, at;  // the mission's last waypoint, and the model's position
  Drift drift;
  Rational length = 0;  // the mission's legs, from below
  for (const auto& item : mission.items) {
    if (item.kind == MissionItem::Kind::speed) continue;
    if (!started) {
      model.plan.start = item.local;
      here = at = item.local;
      started = true;
      ++model.waypoints;
    } else if (item.local != here) {
      length += sqrt(Interval(squared_length(item.local - here))).lo_rational();
      if (!exact_sqrt(squared_length(item.local - here))) ++model.irrational_legs;
      at = add_line(model.plan, at, item.local, model, drift);
      here = item.local;
      ++model.waypoints;
    }
    if (item.kind == MissionItem::Kind::loiter && item.seconds > 0) ++model.loiters;
  }
  if (model.plan.legs.empty()) throw InputError(source, "needs at least two distinct waypoints (1 mm apart)");
  if (!(at == here) || model.irrational_legs > 0) {
    // At equal times the model is within 3 * offsets of the mission (its
    // waypoints within one offset, its legs longer or shorter by at most
    // two), and flown kSlower slower it is never ahead: each offset is at
    // most 2e-12 of its leg, so the lead 2 * offsets stays below kSlower
    // times the length flown. Squares tilt by at most largest_tilt.
    const Rational reach = 3 * drift.offsets + drift.largest_tilt * scenario.f;
    if (reach >= kEpsilon || 2 * drift.offsets >= kSlower * length) {
      // The drift is about 3e-12 of the length flown: only missions of a few
      // hundred km (or footprints of hundreds of km) get here.
      throw InputError(source, "its " + std::to_string(model.legs) + " legs total " + Interval(length).text(3) +
                                      " m: too long for the model's footprint margin of 1e-6 m (about 300 km at most)");
    }
    model.epsilon = kEpsilon;
    model.slower = kSlower;
  }

  // Loiters: hovers until a position known no earlier than arrival + loiter time.
  if (model.loiters > 0) {
    const Scenario timing = model_scenario(model, scenario);
    if (!timing.horizon) {
      model.timing_unmodelled = "the mission loiters, but with horizon \"full\" no hover waits in the model (its waits are for path knowledge)";
    } else {
      Plan with_hovers;
      with_hovers.start = model.plan.start;
      std::size_t next_leg = 0;
      Point2 at = model.plan.start;
      bool first = true;
      for (const auto& item : mission.items) {
        if (item.kind == MissionItem::Kind::speed) continue;
        if (!first && item.local != at) {
          with_hovers.legs.push_back(model.plan.legs[next_leg++]);  // one leg per distinct waypoint
          at = item.local;
        }
        first = false;
        if (item.kind != MissionItem::Kind::loiter || item.seconds <= 0) continue;
        const Interval arrival = with_hovers.legs.empty() ? Interval() : uav_timeline(with_hovers, timing).end_time;
        const Rational release = arrival.hi_rational() + Rational(item.seconds);
        // time_known(s) = t0 + (s - H) / v_gv for s > H.
        const Rational s = *timing.horizon + timing.v_gv * (release - timing.f / timing.v_gv);
        const Interval length = timing.path.length();
        if (!(Interval(s).is_certainly_less_than(length))) {
          // Waiting for the path end releases at time_known(d): enough when no earlier.
          if (Rational(release) <= time_known(timing, length).lo_rational()) {
            with_hovers.legs.push_back(HoverLeg{timing.path.end()});
            continue;
          }
          model.timing_unmodelled = "a loiter lasts beyond the time the whole path is known: no hover of the model waits that long";
          break;
        }
        PathPosition p = position_at_most(timing.path, s + Rational(1, 1000000));
        if (timing.path.arc_length_at(p).lo_rational() < s) {
          model.timing_unmodelled = "a loiter's release position could not be bracketed";
          break;
        }
        with_hovers.legs.push_back(HoverLeg{p});
      }
      if (!model.timing_unmodelled) {
        while (next_leg < model.plan.legs.size()) with_hovers.legs.push_back(model.plan.legs[next_leg++]);
        model.plan = std::move(with_hovers);
      }
    }
  }
  check_plan(model.plan, scenario.path);
  model.plan.planner = "mission";
  return model;
}

Scenario model_scenario(const MissionModel& model, const Scenario& scenario, ModelSide side) {
  const bool outer = side == ModelSide::outer;
  Scenario out = scenario;
  out.v_uav = outer ? model.speed : Rational(model.speed * (1 - model.slower));
  out.f = outer ? Rational(scenario.f + 2 * model.epsilon) : Rational(scenario.f - 2 * model.epsilon);
  return out;
}

TeamMissionModel team_mission_model(std::vector<MissionModel> uavs, const std::vector<std::string>& sources) {
  if (uavs.empty()) throw std::logic_error("team_mission_model: no mission");
  TeamMissionModel team;
  team.speed = uavs.front().speed;
  std::vector<Plan> plans;
  for (std::size_t j = 0; j < uavs.size(); ++j) {
    const MissionModel& m = uavs[j];
    if (m.speed != team.speed) {
      throw InputError(j < sources.size() ? sources[j] : "mission " + std::to_string(j),
                       "flies at " + to_exact_string(m.speed) + " m/s, UAV 0's mission at " + to_exact_string(team.speed) +
                           " m/s: a team is verified at one common speed");
    }
    team.epsilon = std::max(team.epsilon, m.epsilon);
    team.slower = std::max(team.slower, m.slower);
    if (m.timing_unmodelled && !team.timing_unmodelled) {
      team.timing_unmodelled = uavs.size() > 1 ? "UAV " + std::to_string(j) + ": " + *m.timing_unmodelled : *m.timing_unmodelled;
    }
    plans.push_back(m.plan);
  }
  team.plan = TeamPlan(std::move(plans), "mission");
  team.uavs = std::move(uavs);
  return team;
}

Scenario model_scenario(const TeamMissionModel& team, const Scenario& scenario, ModelSide side) {
  MissionModel summary;
  summary.speed = team.speed;
  summary.epsilon = team.epsilon;
  summary.slower = team.slower;
  Scenario out = model_scenario(summary, scenario, side);
  out.uavs = team.plan.size();
  return out;
}

MissionVerification verify_mission(const MissionModel& model, const Scenario& scenario, MissionParts parts,
                                   const TemporalOptions& options) {
  return verify_mission(team_mission_model({model}, {"mission"}), scenario, parts, options);
}

MissionVerification verify_mission(const TeamMissionModel& team, const Scenario& scenario, MissionParts parts,
                                   const TemporalOptions& options) {
  MissionVerification out;
  const Corridor corridor(scenario.path, scenario.w);
  const Scenario inner = model_scenario(team, scenario);
  const SpatialResult inner_spatial = verify_spatial(corridor, team.plan, inner.f);
  out.spatial = inner_spatial;
  if (team.epsilon > 0 && inner_spatial.gap_free != Certainty::yes) {
    const SpatialResult outer = verify_spatial(corridor, team.plan, model_scenario(team, scenario, ModelSide::outer).f);
    if (outer.gap_free == Certainty::no) {
      out.spatial = outer;  // its gaps are certainly unmapped by the missions
      out.spatial.gap_area = hull(outer.gap_area, inner_spatial.gap_area);
    } else {
      out.spatial.gap_free = Certainty::undecided;
      out.spatial.gap_area = hull(Interval(), inner_spatial.gap_area);
      out.spatial.gaps.clear();
      out.spatial.reason = "the model with a footprint 2e-6 m smaller leaves " + inner_spatial.gap_area.text(6) +
                           " m^2, the one 2e-6 m larger none: the mission's legs of irrational length leave it open";
    }
  }
  if (parts == MissionParts::spatial_only) return out;
  if (team.timing_unmodelled) return out;
  TemporalResult t = verify_temporal(corridor, team.plan, inner, inner_spatial, options);
  if (team.epsilon > 0 && t.status != TemporalStatus::complete) {
    // Only a lower bound of the mission's coverage is known.
    t.status = TemporalStatus::undecided;
    t.timely = Certainty::undecided;
    t.coverage_percent = hull(t.coverage_percent, Interval(Rational(100)));
    t.late_area = hull(Interval(), t.late_area);
    t.never_area = out.spatial.gap_area;
    t.first_failure.reset();
    t.reason = "the model that maps no more than the mission (footprint 2e-6 m smaller) is not complete; coverage at least " +
               t.coverage_percent.lo_decimal(8) + " %";
  }
  out.temporal = std::move(t);
  return out;
}

}  // namespace clm::geo
