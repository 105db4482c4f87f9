#pragma once
/// \file A mission read back becomes a plan of line legs in the scenario's
/// frame, and is verified. A leg between two millimetre waypoints usually has
/// an irrational length, which no exact swath can carry (its sides lie on
/// irrational lines). Such a leg is flown, in the model, along the rational
/// direction within 1e-12 rad of the direction to the waypoint, to the foot
/// of the waypoint on that line (the next leg starts there); the footprint
/// is then taken 2 epsilon smaller (epsilon = 1e-6 m, checked to cover the
/// offsets and tilts) and the speed 1e-9 lower for a model that maps no more
/// than the mission (never ahead of it, its squares inside the mission's),
/// and 2 epsilon larger for one that maps no less. Gap-free and complete are
/// certified on the first, gaps (with their witnesses) on the second.
/// (A connector back onto each waypoint would keep the waypoints exact, but
/// its square nearly repeats the leg's last one, and CGAL's sweep failed an
/// internal assertion on such near-duplicates.)

#include "app/geo/mission.h"
#include "proofs/spatial_verifier.h"
#include "planner/team_plan.h"
#include "proofs/temporal_verifier.h"

#include <optional>
#include <string>
#include <vector>

namespace clm::geo {

struct MissionModel {
  Plan plan;
  /// The speed flown: the mission's speed item, else the scenario's v_uav.
  Rational speed;
  /// 0 when every leg has a rational length (the plan is the mission).
  Rational epsilon = 0;
  /// The model that maps no more flies this fraction slower (0 when exact).
  Rational slower = 0;
  std::size_t waypoints = 0;
  std::size_t legs = 0;
  std::size_t irrational_legs = 0;
  std::size_t loiters = 0;
  /// Why the timing cannot be modelled (a loiter with the path fully known
  /// from the start): the temporal part is then not verified.
  std::optional<std::string> timing_unmodelled;
};

/// Loiters become hovers until a path position whose knowledge time is no
/// earlier than the arrival (upper bound) plus the loiter time: never
/// earlier than the mission leaves.
MissionModel mission_model(const ReadMission& mission, const Scenario& scenario);

/// The two models of a mission whose legs were rounded: `inner` maps no
/// more than the mission and is never ahead of it, `outer` maps no less.
enum class ModelSide { inner, outer };

/// The scenario the model is verified in: the model's speed (1e-9 slower
/// when bracketed), and the footprint f - 2 epsilon (f + 2 epsilon and the
/// mission's speed for the outer model).
Scenario model_scenario(const MissionModel& model, const Scenario& scenario, ModelSide side = ModelSide::inner);

/// A team's missions, UAV j flying uavs[j]. A team flies one speed (the
/// verifier's v_uav), so every mission must fly the same; the team model
/// takes the largest footprint margin and slow-down of its UAVs (a UAV
/// modelled with more margin than its own legs need still maps no more than
/// its mission, and is still never ahead of it).
struct TeamMissionModel {
  std::vector<MissionModel> uavs;
  TeamPlan plan;
  Rational speed;
  Rational epsilon = 0;
  Rational slower = 0;
  /// The first UAV's reason, if any UAV's timing cannot be modelled.
  std::optional<std::string> timing_unmodelled;
};

/// The team of these models. InputError naming `sources[j]` when UAV j's
/// speed differs from UAV 0's.
TeamMissionModel team_mission_model(std::vector<MissionModel> uavs, const std::vector<std::string>& sources);

/// model_scenario for the team (its common speed, margin and slow-down).
Scenario model_scenario(const TeamMissionModel& team, const Scenario& scenario, ModelSide side = ModelSide::inner);

struct MissionVerification {
  SpatialResult spatial;
  std::optional<TemporalResult> temporal;
};

/// What verify_mission checks.
enum class MissionParts { spatial_only, spatial_and_temporal };

/// Spatial (and temporal, when asked) verification of the missions, each
/// result certified as described above.
MissionVerification verify_mission(const TeamMissionModel& team, const Scenario& scenario, MissionParts parts,
                                   const TemporalOptions& options = {});
/// A team of one.
MissionVerification verify_mission(const MissionModel& model, const Scenario& scenario, MissionParts parts,
                                   const TemporalOptions& options = {});

}  // namespace clm::geo
