#pragma once
/// \file Spatial coverage (paper, Theorem 1): is C \ M empty, where
/// M is the exact union of the footprint swaths of a plan? Any plan, not only
/// CLM's.

#include "geometry/corridor.h"
#include "planner/team_plan.h"
#include "proofs/plan_bounds.h"
#include "proofs/plan_swaths.h"

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace clm {

/// One connected uncovered piece of the corridor.
struct Gap {
  Point2 witness;  ///< exact rational point strictly inside the gap
  Interval area;
  /// Least and greatest s*(x) over the gap's boundary vertices (s* the least
  /// s with x in D(s)), each an enclosure.
  std::array<Interval, 2> s_range;
};

struct SpatialResult {
  Certainty gap_free = Certainty::undecided;
  Interval gap_area;
  std::vector<Gap> gaps;
  /// Why the result is undecided (empty otherwise).
  std::string reason;
  /// The swaths M was joined from (null when one is not exactly
  /// representable), for the temporal verifier to reuse.
  std::shared_ptr<const PlanSwaths> swaths;
};

/// M: the exact union of the swaths of every moving leg of every UAV
/// (hovers add nothing: a hover's square is the end square of the leg
/// before it, or the start square of the first leg). Throws
/// UnrepresentableSwath naming the leg.
Region mapped_region(const TeamPlan& team, const Rational& f);

/// Decides whether the team's plans map the whole corridor.
SpatialResult verify_spatial(const Corridor& corridor, const TeamPlan& team, const Rational& f);

/// Enclosure of s*(x) for a face vertex: the arc length of the first piece
/// that may contain it (an arc's centre, on the corridor's edge when
/// R = w/2, is at the arc's start). nullopt if no piece may.
std::optional<Interval> first_arc_length(const Corridor& corridor, const RegionFace::Vertex& v);

}  // namespace clm
