#pragma once
/// \file Candidate team plans for the certified planners "least-speed" and
/// "max-coverage" with K > 1 UAVs (proofs/certified_planners.h). Search
/// guidance only, as planner/plan_search.h: the figures come from the
/// approximate cover model, and a candidate is a proposal that the exact
/// verifier accepts or rejects.
///
/// With horizon "full" every UAV flies without hovering at the common speed
/// v, so a point x is first covered at min_j D_j(x) / v, D_j the distance
/// UAV j flies until its footprint first holds x: the team's least complete
/// speed is sup_x min_j D_j(x) / e(x), the single-UAV formula with D the
/// team's least first-cover distance.
///
/// What is searched: lane teams (one UAV per band of offsets, each flying
/// clm-certified's plan of its band, or Algorithm 1's whose thin gaps the
/// certifier repairs, or one pass along it when the band is no wider than f) whose K - 1 inner lane edges are set by coordinate
/// descent on the model, from equal lanes and from balanced ones; for the
/// least speed, the equal and balanced lanes each flying the single UAV's
/// staircase route search within its own lane (planner/lane_route_search.h);
/// and clm-certified's traversals dealt to the K UAVs in turn (interleaved).

#include "planner/scenario.h"
#include "planner/team_plan.h"

#include <string>
#include <vector>

namespace clm {

/// A proposed team plan and what the model expects of it.
struct TeamCandidate {
  TeamPlan team;
  double estimated_speed = 0;     ///< sup min_j D_j(x) / e(x) over the covered samples, m/s
  double estimated_gap_area = 0;  ///< area of the samples no UAV covers, m^2
  double estimated_coverage = 0;  ///< percent mapped in time at the scenario's v_uav
  std::string origin;             ///< how it was made, with its lane edges
};

struct TeamSearchResult {
  std::vector<TeamCandidate> candidates;  ///< best first, no two alike
  std::string family;                     ///< what was searched, in words
};

/// Candidates for the least complete speed of scenario.uavs UAVs (K > 1,
/// horizon "full"; empty otherwise), best estimate first.
TeamSearchResult team_least_speed_candidates(const Scenario& scenario);

/// Candidates for the most area mapped in time at scenario.v_uav, best
/// estimate first.
TeamSearchResult team_max_coverage_candidates(const Scenario& scenario);

}  // namespace clm
