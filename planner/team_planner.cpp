#include "planner/team_planner.h"

#include "geometry/input_error.h"
#include "planner/clm_certified_planner.h"
#include "planner/clm_planner.h"
#include "planner/traversal_spacing.h"

#include <algorithm>
#include <cmath>

namespace clm {

namespace {

/// Positions every f of arc length (and the path end), for the hovers of a
/// pass flown with a finite horizon.
std::vector<PathPosition> checkpoints(const Path& path, const Rational& f) {
  std::vector<PathPosition> out;
  const double d = path.length().approx();
  for (long k = 1; f.convert_to<double>() * static_cast<double>(k) < d; ++k) {
    const PathPosition p = position_at_most(path, f * k);
    if (out.empty() ? p > path.start() : p > out.back()) out.push_back(p);
  }
  out.push_back(path.end());
  return out;
}

/// One pass along the lane's centre line, from the path start to its end.
/// With a finite horizon the UAV waits, every f of path, until the path up
/// to the next checkpoint is known.
Plan centre_pass(const Scenario& scenario, const Rational& centre, const std::string& planner) {
  const Path& path = scenario.path;
  Plan out;
  out.planner = planner;
  const Frame start = path.frame_at(path.start());
  out.start = start.point + centre * start.normal();
  PathPosition from = path.start();
  const std::vector<PathPosition> stops = scenario.horizon ? checkpoints(path, scenario.f) : std::vector<PathPosition>{path.end()};
  for (const PathPosition& to : stops) {
    if (scenario.horizon) {
      out.legs.push_back(HoverLeg{to});
      out.roles.push_back(LegRole::hover);
    }
    for (auto& leg : offset_legs(path, centre, from, to)) {
      out.legs.push_back(std::move(leg));
      out.roles.push_back(LegRole::traversal);
    }
    from = to;
  }
  return out;
}

/// The largest length factor of the lane's edge away from the curves'
/// centres: an offset o of a piece of curvature k (positive to the left)
/// runs 1 - k o times as long as the path.
double stretch(const Path& path, double lo, double hi) {
  double out = 1;
  for (std::size_t i = 0; i < path.piece_count(); ++i) {
    if (!path.is_arc(i)) continue;
    const ArcPiece& arc = path.arc(i);
    const double r = arc.radius.convert_to<double>();
    out = std::max(out, arc.turn == Turn::left ? 1 - lo / r : 1 + hi / r);
  }
  return out;
}

/// Where to fly a lane's single pass: its centre, moved (within the room
/// a lane narrower than f leaves, the square still covering all of it) so
/// that every offset arc keeps a radius of at least f/2, which exact swaths
/// need.
Rational pass_offset(const Path& path, const OffsetBand& lane, const Rational& f) {
  Rational lo = lane.hi - f / 2, hi = lane.lo + f / 2;  // the square covers the lane from any offset in [lo, hi]
  for (std::size_t i = 0; i < path.piece_count(); ++i) {
    if (!path.is_arc(i)) continue;
    const ArcPiece& arc = path.arc(i);
    // Offsets are positive to the left: radius R - o on a left arc, R + o on a right one.
    if (arc.turn == Turn::left) {
      hi = std::min(hi, Rational(arc.radius - f / 2));
    } else {
      lo = std::max(lo, Rational(f / 2 - arc.radius));
    }
  }
  const Rational centre = (lane.lo + lane.hi) / 2;
  if (lo > hi) return centre;  // no such offset: the verifier will say the swath is not representable
  return std::clamp(centre, lo, hi);
}

}  // namespace

std::vector<Rational> equal_lanes(const Rational& w, std::size_t k) {
  std::vector<Rational> out;
  for (std::size_t i = 0; i <= k; ++i) out.push_back(-w / 2 + w * Rational(static_cast<long>(i), static_cast<long>(k)));
  return out;
}

std::vector<Rational> balanced_lanes(const Path& path, const Rational& w, const Rational& f, std::size_t k) {
  // Work of a lane [lo, hi]: its width times its stretch (the CLM of a lane
  // spaces traversals f apart at its outer edge, each about as long as the
  // lane is wide). Find the common work C by bisection (doubles: this only
  // chooses the lanes, the verifier judges the plan); every lane but the
  // last does C, the last at most C.
  const double half = w.convert_to<double>() / 2;
  const auto work_of = [&](double lo, double hi) { return (hi - lo) * stretch(path, lo, hi); };
  const auto next_edge = [&](double lo, double work) {
    double a = lo, b = half;
    for (int i = 0; i < 60; ++i) {
      const double mid = (a + b) / 2;
      (work_of(lo, mid) < work ? a : b) = mid;
    }
    return a;
  };
  const auto edges_for = [&](double work) {
    std::vector<double> out = {-half};
    for (std::size_t j = 0; j + 1 < k; ++j) out.push_back(next_edge(out.back(), work));
    return out;
  };
  double work_lo = 0, work_hi = work_of(-half, half);
  for (int i = 0; i < 60; ++i) {
    const double work = (work_lo + work_hi) / 2;
    (work_of(edges_for(work).back(), half) > work ? work_lo : work_hi) = work;
  }
  // Rounded to millimetres, each lane at least f/10 wide.
  std::vector<Rational> out = {-w / 2};
  const std::vector<double> edges = edges_for(work_hi);
  for (std::size_t j = 1; j < edges.size(); ++j) {
    const Rational e(static_cast<long>(std::llround(edges[j] * 1000)), 1000);
    const Rational room = f / 10 * static_cast<long>(k - j);
    out.push_back(std::clamp(e, Rational(out.back() + f / 10), Rational(w / 2 - room)));
  }
  out.push_back(w / 2);
  return out;
}

Plan lane_plan(const Scenario& scenario, const OffsetBand& lane, bool certified, const std::string& planner) {
  if (lane.hi - lane.lo <= scenario.f) return centre_pass(scenario, pass_offset(scenario.path, lane, scenario.f), planner);
  if (certified) return certified_lane_plan(scenario, lane, planner);
  const auto s = traversal_positions(scenario.path, lane, scenario.f);
  return build_lane_plan(scenario, lane, s, std::vector<TraversalExtension>(s.size()), planner);
}

std::optional<Rational> lane_leg_count_bound(const Scenario& scenario, bool certified) {
  const Path& path = scenario.path;
  const std::size_t pieces = path.piece_count();
  // Algorithm 1 over a lane: its traversal ends lie at offsets within
  // +-w/2, so traversal_count_bound's outer length bounds their tracks too;
  // clm-certified adds at most one breakpoint per junction.
  const auto traversals = traversal_count_bound(path, scenario.w, scenario.f, certified ? pieces - 1 : 0);
  if (!traversals) return std::nullopt;
  const Rational lawn_mower = clm_leg_count_bound(*traversals, pieces);
  // A centre pass: a hover at each checkpoint (about one per f of path,
  // the path end, one more for the doubles that place them) and one leg
  // per piece between consecutive stops, at most stops + pieces in all.
  const Rational stops = scenario.horizon ? Rational(path.length().hi_rational() / scenario.f + 3) : Rational(1);
  const Rational centre = 2 * stops + Rational(Integer(pieces));
  return std::max(lawn_mower, centre);
}

TeamPlan lane_team(const Scenario& scenario, const std::vector<Rational>& edges, bool certified, const std::string& planner) {
  std::vector<Plan> plans;
  for (std::size_t j = 0; j + 1 < edges.size(); ++j) plans.push_back(lane_plan(scenario, {edges[j], edges[j + 1]}, certified, planner));
  return TeamPlan(std::move(plans), planner);
}

TeamPlan interleaved_team(const Scenario& scenario, const std::string& planner) {
  const Plan single = ClmCertifiedPlanner().plan(scenario);
  // The traversal legs of the single plan give each traversal's position
  // and extensions; rebuild each UAV's share with its own transits.
  const Path& path = scenario.path;
  const std::vector<PathPosition>& s = single.traversals;
  std::vector<TraversalExtension> extensions(s.size());
  const Rational inner = (scenario.w - scenario.f) / 2;
  std::size_t k = 0;
  for (std::size_t i = 0; i < single.legs.size() && k < s.size(); ++i) {
    if (single.roles[i] != LegRole::traversal) continue;
    const auto& line = std::get<LineLeg>(single.legs[i]);
    const Frame frame = path.frame_at(s[k]);
    // Offsets of the two ends along the normal; beyond +-inner is extension.
    const Rational a = dot(line.from - frame.point, frame.normal()), b = dot(line.to - frame.point, frame.normal());
    extensions[k].right = std::max(Rational(0), Rational(-std::min(a, b) - inner));
    extensions[k].left = std::max(Rational(0), Rational(std::max(a, b) - inner));
    ++k;
  }
  std::vector<Plan> plans;
  for (std::size_t j = 0; j < scenario.uavs && j < s.size(); ++j) {
    std::vector<PathPosition> mine;
    std::vector<TraversalExtension> mine_ext;
    for (std::size_t i = j; i < s.size(); i += scenario.uavs) {
      mine.push_back(s[i]);
      mine_ext.push_back(extensions[i]);
    }
    plans.push_back(build_lane_plan(scenario, {-scenario.w / 2, scenario.w / 2}, mine, mine_ext, planner));
  }
  if (plans.size() < scenario.uavs) {
    throw InputError("uavs", "the path has only " + std::to_string(s.size()) + " traversals for " + std::to_string(scenario.uavs) +
                                 " UAVs to interleave");
  }
  return TeamPlan(std::move(plans), planner);
}

TeamPlan Planner::plan_team(const Scenario& scenario) const {
  if (scenario.uavs != 1) throw InputError("uavs", "planner \"" + name() + "\" plans a single UAV (team planners: clm, clm-certified, clm-balanced, clm-interleaved, least-speed, max-coverage)");
  return plan(scenario);
}

TeamPlan ClmPlanner::plan_team(const Scenario& scenario) const {
  if (scenario.uavs == 1) return plan(scenario);
  return lane_team(scenario, equal_lanes(scenario.w, scenario.uavs), false, name());
}

TeamPlan ClmCertifiedPlanner::plan_team(const Scenario& scenario) const {
  if (scenario.uavs == 1) return plan(scenario);
  return lane_team(scenario, equal_lanes(scenario.w, scenario.uavs), true, name());
}

Plan BalancedLanesPlanner::plan(const Scenario& scenario) const { return certified_lane_plan(scenario, {-scenario.w / 2, scenario.w / 2}, name()); }

TeamPlan BalancedLanesPlanner::plan_team(const Scenario& scenario) const {
  if (scenario.uavs == 1) return plan(scenario);
  return lane_team(scenario, balanced_lanes(scenario.path, scenario.w, scenario.f, scenario.uavs), true, name());
}

Plan InterleavedPlanner::plan(const Scenario& scenario) const { return certified_lane_plan(scenario, {-scenario.w / 2, scenario.w / 2}, name()); }

TeamPlan InterleavedPlanner::plan_team(const Scenario& scenario) const {
  if (scenario.uavs == 1) return plan(scenario);
  return interleaved_team(scenario, name());
}

namespace {

/// The bound of a team of scenario.uavs UAVs, each flying a lane or a
/// share of `single`'s traversals: no UAV's plan has more legs than one
/// lane's bound (an interleaved UAV flies a subset of the single plan's
/// traversals, its transits touching at most one piece per traversal and
/// each piece once more).
std::optional<Rational> team_bound(const Scenario& scenario, bool certified) {
  const auto lane = lane_leg_count_bound(scenario, certified);
  if (!lane) return std::nullopt;
  if (scenario.uavs == 1) {
    // One UAV flies the whole corridor, never a centre pass.
    const auto traversals = traversal_count_bound(scenario.path, scenario.w, scenario.f,
                                                  certified ? scenario.path.piece_count() - 1 : 0);
    return clm_leg_count_bound(*traversals, scenario.path.piece_count());
  }
  return *lane * Rational(Integer(scenario.uavs));
}

}  // namespace

std::optional<Rational> ClmPlanner::leg_count_bound(const Scenario& scenario) const { return team_bound(scenario, false); }
std::optional<Rational> ClmCertifiedPlanner::leg_count_bound(const Scenario& scenario) const { return team_bound(scenario, true); }
std::optional<Rational> BalancedLanesPlanner::leg_count_bound(const Scenario& scenario) const { return team_bound(scenario, true); }
std::optional<Rational> InterleavedPlanner::leg_count_bound(const Scenario& scenario) const { return team_bound(scenario, true); }

}  // namespace clm
