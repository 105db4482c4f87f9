#include "planner/team_search.h"

#include "geometry/input_error.h"
#include "geometry/tolerances.h"
#include "planner/internal/cover_model.h"
#include "planner/lane_route_search.h"
#include "planner/team_planner.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace clm {

namespace {

/// Sample spacing of the model, as a fraction of f (4 m at f = 100 m): the
/// lane search evaluates a few hundred teams.
constexpr double kSpacing = 1.0 / 25;
/// The most uncovered area, as a share of the corridor's, that a candidate
/// may leave for the certifier's gap repair (plain lanes' slivers are
/// about 0.5 %).
constexpr double kRepairableGapShare = 0.02;
/// Lane edge moves tried by the descent, as fractions of f, largest first.
const std::vector<Rational> kEdgeSteps = {Rational(1, 2), Rational(1, 4), Rational(1, 10), Rational(1, 25)};

/// The team's first-cover distances: for each sample the least over the
/// UAVs of the distance each flies until it covers the sample.
approx::CoverState team_state(const approx::CoverModel& model, const TeamPlan& team) {
  approx::CoverState out = model.empty_state();
  for (const Plan& uav : team.uavs) {
    const approx::CoverState one = model.evaluate(uav);
    for (std::size_t k = 0; k < out.distance.size(); ++k) out.distance[k] = std::min(out.distance[k], one.distance[k]);
  }
  return out;
}

struct Objective {
  bool coverage = false;
  double v_uav = 0;
};

/// The model's figures for a team (lower score is better).
TeamCandidate evaluate(const approx::CoverModel& model, TeamPlan team, const Objective& objective, std::string origin) {
  const approx::CoverState state = team_state(model, team);
  TeamCandidate out;
  // Plain lanes leave thin slivers the certifier repairs: rank by the
  // covered samples, unless more than a sliver's worth is left uncovered.
  out.estimated_gap_area = model.uncovered_area(state);
  out.estimated_speed = out.estimated_gap_area <= kRepairableGapShare * model.corridor_area()
                            ? model.least_speed_of_covered(state)
                            : std::numeric_limits<double>::infinity();
  out.estimated_coverage = 100 * model.timely_area(state, objective.v_uav) / model.corridor_area();
  out.team = std::move(team);
  out.origin = std::move(origin);
  return out;
}

double score(const TeamCandidate& c, const Objective& objective) {
  return objective.coverage ? -c.estimated_coverage : c.estimated_speed;
}

std::string edges_text(const std::vector<Rational>& edges) {
  std::string out;
  for (const auto& e : edges) out += (out.empty() ? "" : ", ") + to_exact_string(e);
  return "lane edges [" + out + "] m";
}

/// Lanes between `edges`, each clm-certified's plan of its lane
/// (`certified`) or Algorithm 1's (thin gaps left for the certifier's repair).
TeamCandidate lanes(const approx::CoverModel& model, const Scenario& scenario, const std::vector<Rational>& edges,
                    bool certified, const Objective& objective, const std::string& name, const std::string& how) {
  return evaluate(model, lane_team(scenario, edges, certified, name), objective,
                  how + (certified ? ", clm-certified in each lane, " : ", Algorithm 1 in each lane, ") + edges_text(edges));
}

/// Coordinate descent over the inner lane edges: each edge moved by each
/// step both ways while that improves the model's score, lanes kept at
/// least f/10 wide. Returns the best team found.
TeamCandidate descend(const approx::CoverModel& model, const Scenario& scenario, std::vector<Rational> edges, bool certified,
                      const Objective& objective, const std::string& name, const std::string& how) {
  const Rational least = scenario.f / 10;
  TeamCandidate best = lanes(model, scenario, edges, certified, objective, name, how);
  for (const Rational& step_factor : kEdgeSteps) {
    const Rational step = step_factor * scenario.f;
    for (bool improved = true; improved;) {
      improved = false;
      for (std::size_t j = 1; j + 1 < edges.size(); ++j) {
        for (const int sign : {-1, 1}) {
          std::vector<Rational> trial = edges;
          trial[j] += sign * step;
          if (trial[j] - trial[j - 1] < least || trial[j + 1] - trial[j] < least) continue;
          TeamCandidate c = lanes(model, scenario, trial, certified, objective, name, how);
          if (score(c, objective) < score(best, objective) - tolerance::kSearchScoreSlack) {
            best = std::move(c);
            edges = std::move(trial);
            improved = true;
          }
        }
      }
    }
  }
  return best;
}

/// Routes searched per lane that each lane's team tries: its best few.
constexpr std::size_t kLaneRoutes = 3;
/// How far, as a fraction of f, a lane's route search may reach past the
/// lane's inner edges (4 m at f = 100 m). Routes that meet exactly at an
/// edge can leave slivers between the model's samples there, and the
/// repair of one early sliver (a traversal reaching out about f/2 and back)
/// delays everything after it (r200: 11.1 m/s estimated, 27.8 certified);
/// overlapping lanes leave none, but fly a little more (worst_alternating:
/// 12.28 certified against 10.78 for lanes that meet): both are searched.
const std::vector<Rational> kLaneOverlaps = {Rational(0), Rational(1, 25)};

/// The band lane j's route search covers: the lane, widened by `overlap`
/// at the edges it shares with its neighbours.
OffsetBand searched_band(const std::vector<Rational>& edges, std::size_t j, const Rational& overlap) {
  OffsetBand out{edges[j], edges[j + 1]};
  if (j > 0) out.lo -= overlap;
  if (j + 2 < edges.size()) out.hi += overlap;
  return out;
}

/// Teams whose lanes (between `edges`) fly the route search's plans of
/// their own lane: every lane's best together, and each lane's runners-up
/// with the others' best (a lane no wider than f: its centre pass).
std::vector<TeamCandidate> lane_route_teams(const approx::CoverModel& model, const Scenario& scenario,
                                            const std::vector<Rational>& edges, const Rational& overlap,
                                            const Objective& objective, const std::string& name, const std::string& how) {
  std::vector<std::vector<Plan>> options;
  for (std::size_t j = 0; j + 1 < edges.size(); ++j) {
    const OffsetBand lane{edges[j], edges[j + 1]};
    std::vector<Plan> mine;
    for (auto& p : lane_route_plans(scenario, searched_band(edges, j, overlap), kLaneRoutes, name)) {
      mine.push_back(std::move(p.plan));
    }
    if (mine.empty()) mine.push_back(lane_plan(scenario, lane, true, name));
    options.push_back(std::move(mine));
  }
  const auto team_of = [&](std::size_t lane, std::size_t rank) {
    std::vector<Plan> plans;
    for (std::size_t j = 0; j < options.size(); ++j) plans.push_back(options[j][j == lane ? rank : 0]);
    return TeamPlan(std::move(plans), name);
  };
  const std::string origin = how + ", route search in each lane" +
                             (overlap > 0 ? ", overlapping its neighbours by " + to_exact_string(overlap) + " m" : std::string()) +
                             ", " + edges_text(edges);
  std::vector<TeamCandidate> out = {evaluate(model, team_of(0, 0), objective, origin)};
  for (std::size_t j = 0; j < options.size(); ++j) {
    for (std::size_t rank = 1; rank < options[j].size(); ++rank) {
      out.push_back(evaluate(model, team_of(j, rank), objective, origin + " (lane " + std::to_string(j + 1) + "'s route " +
                                                                      std::to_string(rank + 1) + ")"));
    }
  }
  return out;
}

TeamSearchResult search(const Scenario& scenario, const Objective& objective, const std::string& name) {
  TeamSearchResult out;
  if (scenario.horizon || scenario.uavs < 2) return out;
  const approx::CoverModel model(scenario, scenario.f.convert_to<double>() * kSpacing);
  const auto equal = equal_lanes(scenario.w, scenario.uavs);
  const auto balanced = balanced_lanes(scenario.path, scenario.w, scenario.f, scenario.uavs);
  for (const bool certified : {true, false}) {
    out.candidates.push_back(lanes(model, scenario, equal, certified, objective, name, "equal lanes"));
    out.candidates.push_back(lanes(model, scenario, balanced, certified, objective, name, "balanced lanes"));
    out.candidates.push_back(descend(model, scenario, equal, certified, objective, name, "lanes by descent from equal lanes"));
    out.candidates.push_back(descend(model, scenario, balanced, certified, objective, name, "lanes by descent from balanced lanes"));
  }
  // The lanes' route searches serve max-coverage too: a team whose lanes
  // are each complete below v_uav maps 100 %, which fixed lanes may not
  // reach (worst_alternating at 12 m/s: 72.6 % with fixed lanes, while the
  // route search's team is complete from 10.8 m/s).
  for (const auto& [edges, how] : {std::make_pair(equal, "equal lanes"), std::make_pair(balanced, "balanced lanes")}) {
    if (how != std::string("equal lanes") && edges == equal) continue;  // searched already
    for (const Rational& overlap : kLaneOverlaps) {
      for (auto& c : lane_route_teams(model, scenario, edges, overlap * scenario.f, objective, name, how)) {
        out.candidates.push_back(std::move(c));
      }
    }
  }
  try {
    out.candidates.push_back(evaluate(model, interleaved_team(scenario, name), objective, "clm-certified's traversals interleaved"));
  } catch (const InputError&) {
    // Fewer traversals than UAVs: no interleaved team.
  }
  std::stable_sort(out.candidates.begin(), out.candidates.end(), [&](const TeamCandidate& a, const TeamCandidate& b) {
    return score(a, objective) < score(b, objective);
  });
  std::vector<TeamCandidate> unique;
  for (auto& c : out.candidates) {
    const bool seen = std::any_of(unique.begin(), unique.end(), [&](const TeamCandidate& u) { return u.team == c.team; });
    if (!seen) unique.push_back(std::move(c));
  }
  out.candidates = std::move(unique);
  out.family = "teams of " + std::to_string(scenario.uavs) +
               " UAVs: lanes of the corridor (clm-certified or Algorithm 1 in each lane, its thin gaps repaired; one pass "
               "along a lane no wider than f), "
               "equal, balanced and with their edges set by coordinate descent on the model (" +
               std::to_string(static_cast<int>(std::lround(scenario.f.convert_to<double>() * kSpacing))) +
               " m sample grid), the single UAV's staircase route search within each lane of the equal and balanced "
               "lanes, meeting at their edges or overlapping by f/25 (thin gaps repaired), and clm-certified's traversals interleaved";
  return out;
}

}  // namespace

TeamSearchResult team_least_speed_candidates(const Scenario& scenario) {
  return search(scenario, {false, scenario.v_uav.convert_to<double>()}, "least-speed");
}

TeamSearchResult team_max_coverage_candidates(const Scenario& scenario) {
  return search(scenario, {true, scenario.v_uav.convert_to<double>()}, "max-coverage");
}

}  // namespace clm
