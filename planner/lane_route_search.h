#pragma once
/// \file Search guidance only: the single UAV's staircase route search
/// (planner/internal/route_search.h) run within one lane of a team, on a
/// cover model of that lane's points alone. With horizon "full" the lanes
/// of a team are independent: the team's least complete speed is the
/// largest of its lanes' (each lane's points covered by its own UAV), so
/// each lane's route is searched on its own. What it returns are
/// candidates; the certifier verifies the team exactly.

#include "geometry/corridor.h"
#include "planner/plan.h"
#include "planner/scenario.h"

#include <string>
#include <vector>

namespace clm {

/// A lane's plan from the route search and the model's least complete
/// speed of the lane (sup D(x) / e(x) over the lane's samples).
struct LaneRoutePlan {
  Plan plan;
  double estimated_speed = 0;
};

/// The best routes the search finds within `lane` (wider than f), as exact
/// plans, best estimate first (at most `keep`); empty when the lane is no
/// wider than f or the search finds no route covering the lane.
std::vector<LaneRoutePlan> lane_route_plans(const Scenario& scenario, const OffsetBand& lane, std::size_t keep,
                                            const std::string& planner);

}  // namespace clm
