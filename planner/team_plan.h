#pragma once
/// \file A team of K UAVs (the paper's future work): one leg chain per UAV,
/// all flown at the common speed v_uav with the same footprint f, each
/// starting at its first moving leg at t = 0 and obeying the
/// limited-knowledge rule on its own. M(t) is the union of every UAV's
/// footprints. A single-UAV Plan is a team of one.

#include "planner/plan.h"

#include <string>
#include <vector>

namespace clm {

struct TeamPlan {
  /// The UAVs' plans, UAV j = uavs[j].
  std::vector<Plan> uavs;
  /// Name of the planner that made it ("" for a plan read from a file).
  std::string planner;
  /// What a searching team planner certified about the whole team (K > 1;
  /// a team of one carries its claims on its plan). Never trusted when read.
  PlanClaims claims;

  TeamPlan() = default;
  /// A team of one.
  TeamPlan(Plan single);  // NOLINT(google-explicit-constructor): every single plan is a team
  explicit TeamPlan(std::vector<Plan> plans, std::string name = "");

  std::size_t size() const { return uavs.size(); }
  friend bool operator==(const TeamPlan& a, const TeamPlan& b) { return a.uavs == b.uavs; }
};

/// check_plan for every UAV (fields named `uavs[j].legs[i]` when the team
/// has more than one UAV); InputError for an empty team or a UAV without a
/// moving leg.
void check_team_plan(const TeamPlan& team, const Path& path);

/// The field name of UAV j's `rest` ("legs[3]" in a team of one,
/// "uavs[1].legs[3]" otherwise).
std::string uav_field(const TeamPlan& team, std::size_t j, const std::string& rest);

/// Total certified flight length of the team.
Interval team_length(const TeamPlan& team);

}  // namespace clm
