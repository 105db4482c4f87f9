#pragma once
/// \file The least UAV speed at which a fixed plan is complete, or timely
/// (`clm min-speed`), bracketed by certified verdicts.
///
/// Why bisection is sound: for a fixed plan, raising v_uav never delays the
/// UAV. Each moving leg takes less time, and a hover ends at the later of the
/// arrival and the release time t0 + (s - H)/v_gv, which does not depend on
/// v_uav; so by induction every leg starts and ends no later, M(t) only grows,
/// and a point mapped in time at v is mapped in time at every v' > v.

#include "proofs/speed_bracket.h"
#include "proofs/temporal_verifier.h"

namespace clm {

enum class SpeedCriterion { complete, timely };

struct MinSpeedResult {
  std::optional<SpeedBracket> bracket;
  std::string reason;  ///< why there is no bracket
  std::size_t verifications = 0;
};

/// Bisection on v_uav between a speed that fails and one that holds, until
/// hi - lo <= tolerance. Undecided verdicts are stepped past (a few of
/// them: SpeedProbe); the reason then says where the first was. No bracket
/// when the plan has spatial gaps (complete is then impossible), when no
/// speed up to 64 (w/f) v_gv holds, or when the verdicts stay undecided.
/// `stop`, when set, is passed on to every verification (Cancelled).
MinSpeedResult min_speed(const Corridor& corridor, const TeamPlan& team, const Scenario& scenario,
                         const SpatialResult& spatial, SpeedCriterion criterion, const Rational& tolerance,
                         const std::function<bool()>& stop = {});

/// The same bracket found from a guess of the least speed (a search's
/// estimate): the criterion is checked at `guess` and widened by `step`
/// (doubling) until it fails below and holds above, then bisected. Fewer
/// verifications than min_speed when the guess is close; the same
/// soundness (every verdict certified). No bracket when no speed up to 64
/// (w/f) v_gv holds or the verdicts stay undecided.
MinSpeedResult min_speed_near(const Corridor& corridor, const TeamPlan& team, const Scenario& scenario,
                              const SpatialResult& spatial, SpeedCriterion criterion, const Rational& tolerance,
                              const Rational& guess, const Rational& step);

}  // namespace clm
