#pragma once
/// \file The planners "least-speed" and "max-coverage": the planner layer
/// searches (planner/plan_search.h, an approximate model in doubles that
/// only ranks proposals), and here every proposal is verified exactly
/// before it may leave. A plan from these planners is always either
///   - a searched plan the exact verifier certified (gap-free and complete
///     at the speed in `claims.complete_at`; or its coverage enclosure at
///     the scenario's v_uav in `claims.coverage_percent`), strictly better
///     than clm-certified's certified figure, or
///   - clm-certified's plan, certified the same way, with `claims.fallback`
///     saying why the search's plans did not beat it.
/// The search lives in planner/ and the verification here because the
/// layers point one way (geometry -> planner -> proofs -> app): the planner
/// layer may not call the verifier. make_any_planner is the one factory the
/// program uses, so `clm plan/verify/min-speed/render/sweep --planner
/// least-speed` all get certified plans.

#include "planner/clm_certified_planner.h"
#include "planner/planner.h"
#include "proofs/speed_bracket.h"
#include "proofs/temporal_verifier.h"

#include <memory>
#include <string>
#include <vector>

namespace clm {

struct CertifiedPlanningOptions {
  /// Worker processes for the temporal verifications (coverage enclosures).
  std::size_t workers = 1;
  /// Width of the least-speed bracket whose upper end becomes complete_at, m/s.
  Rational speed_tolerance{1, 20};
  /// Width of the coverage enclosures, percentage points.
  Rational coverage_tolerance{1, 10};
  /// Most searched candidates verified (best estimates first).
  std::size_t max_candidates = 3;
};

/// What least-speed and max-coverage share: the options of their exact
/// certification, and clm-certified's leg bound (the search first plans and
/// certifies that plan; its own plans are checked against the leg limit
/// when made).
class CertifiedSearchPlanner : public Planner {
 public:
  explicit CertifiedSearchPlanner(CertifiedPlanningOptions options) : options_(options) {}
  std::optional<Rational> leg_count_bound(const Scenario& scenario) const override {
    return ClmCertifiedPlanner().leg_count_bound(scenario);
  }

 protected:
  CertifiedPlanningOptions options_;
};

/// "least-speed": the least certified complete speed among the search's
/// candidates and clm-certified's plan.
class LeastSpeedPlanner : public CertifiedSearchPlanner {
 public:
  explicit LeastSpeedPlanner(CertifiedPlanningOptions options = {}) : CertifiedSearchPlanner(options) {}
  std::string name() const override { return "least-speed"; }
  Plan plan(const Scenario& scenario) const override;
  /// K > 1: the least certified complete speed among the team search's
  /// candidates (planner/team_search.h), the best few by the model verified;
  /// the claims go on the team (TeamPlan::claims).
  TeamPlan plan_team(const Scenario& scenario) const override;
};

/// "max-coverage": the largest certified coverage percent (lower end of the
/// enclosure) at the scenario's v_uav among the search's candidates,
/// least-speed's plan (near complete, or from 23/20 (w/f) v_gv on, first)
/// and clm-certified's plan (when that is complete, nothing is searched).
class MaxCoveragePlanner : public CertifiedSearchPlanner {
 public:
  explicit MaxCoveragePlanner(CertifiedPlanningOptions options = {}) : CertifiedSearchPlanner(options) {}
  std::string name() const override { return "max-coverage"; }
  Plan plan(const Scenario& scenario) const override;
  /// K > 1: the largest certified coverage among the team search's
  /// candidates, as plan_team of least-speed.
  TeamPlan plan_team(const Scenario& scenario) const override;
};

/// A plan (or team) with spurs toward the points it maps late, and its
/// bracket.
struct LateSpurResult {
  TeamPlan team;
  SpeedBracket bracket;
};

/// Spurs toward the points a plan (one UAV, or a team) maps late just
/// below its certified bracket (complete at bracket.hi, failing at
/// bracket.lo); what least-speed does with its best plan or team. At a
/// target speed, first bracket.lo, the exact verifier's earliest late point
/// gets a spur (planner/gap_spurs.h) from the nearest leg whose spur tip the
/// UAV reaches before the point expires (in a team, the shortest such spur
/// of any UAV), and the plan is verified there again. A witness within f/4
/// of an earlier one (since the plan last held) doubles that spur's margin
/// instead, from f/50 up to f/2: a late strip along an edge moves its
/// earliest point only by the margin. Once the plan holds, the target drops
/// by 0.1, 0.2, 0.4, ... m/s; at most 12 verifications, 8 failed ones in a
/// row (5 once it has held). On worst_alternating_chord a 0.001 m^2 sliver
/// of the outer edge at the first junction, which only the second
/// traversal's end square maps, 0.1 s late, bound the plan at 25.66 m/s;
/// spurs from the first traversal take it to 24.76. The last plan that
/// held is bracketed again (to options.speed_tolerance), and from that
/// bracket's lower end another round starts (at most 3 rounds, 5 failed
/// verifications in a row after the first) while they lower the speed:
/// the second takes worst_alternating_chord to 24.75. In every round but a
/// team's first, a point past an arc's end may get a spur along the arc
/// (planner/gap_spurs.h): r200 23.169 -> 23.150. nullopt unless the
/// certified speed is below bracket.hi. Choices are made in doubles,
/// every verdict is exact. The plan must be gap-free.
std::optional<LateSpurResult> lower_by_late_spurs(const Scenario& scenario, const TeamPlan& team, const SpeedBracket& bracket,
                                                  const CertifiedPlanningOptions& options = {});

/// A fixed team strategy's plan (clm, clm-certified, clm-balanced,
/// clm-interleaved with K > 1) certified at the scenario's v_uav: its
/// coverage enclosure (to options.coverage_tolerance) and complete_at =
/// v_uav when it is complete, or `fallback` saying why nothing is certified.
/// `clm plan` records these claims in every team plan file it writes.
PlanClaims certify_team_at_speed(const Scenario& scenario, const TeamPlan& team, const CertifiedPlanningOptions& options = {});
/// A planned team (K > 1) without claims gets certify_team_at_speed's: what
/// `clm plan` and Python's `clm.plan` do before a team plan leaves.
void certify_uncertified_team(const Scenario& scenario, TeamPlan& team, const CertifiedPlanningOptions& options = {});

/// Every planner by name: the planner layer's ("clm", "clm-certified") and
/// the certified ones above. InputError(field, ...) for an unknown name.
std::unique_ptr<Planner> make_any_planner(const std::string& name, const CertifiedPlanningOptions& options = {},
                                          const std::string& field = "planner");
/// Names make_any_planner accepts.
std::vector<std::string> any_planner_names();

}  // namespace clm
