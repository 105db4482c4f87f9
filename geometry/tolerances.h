#pragma once
/// \file Every tolerance clm writes down, named once, with what it guards.
///
/// None of them decides a verdict. The exact ones only choose a short
/// rational on the sound side of a value that is itself computed exactly or
/// certified (a position behind the true one, a slack rounded up), so their
/// size changes how tight an enclosure is, never whether a claim holds; the
/// one that changes the input (kAngleSnapRadians) is part of the model, and
/// the verifier checks the snapped path. The double ones steer approximate
/// searches and pictures, whose plans the exact verifier checks again.

#include "geometry/rational.h"

namespace clm::tolerance {

// --- exact ----------------------------------------------------------------

/// Input angles (an arc's angle_deg, a heading) become rational rotations
/// within this many radians of what was written: the scenario format's
/// promise (docs/model.md), printed in reports as each arc's used_deg.
inline const Rational kAngleSnapRadians(1, 1000000000000LL);

/// A rational path position placed at a transcendental arc length (an arc's
/// tan(phi/2)) is taken this far (metres, at most) on the asked side of the
/// certified bound, so it has a short denominator.
inline const Rational kPositionBracketMeters(1, 1000000000000LL);

/// A rational rotation standing for a transcendental angle on an arc leg
/// (where the UAV is at a time) is within this many radians of it, on the
/// asked side: how tightly M(t) is bracketed, not whether it is.
inline const Rational kArcBracketRadians(1, 1000000000000LL);

/// Coefficients of the half-planes that bound a local jet are shortened to
/// a rational within this relative distance (of max(|x|, 1)); the rounding
/// goes into the bound, which only grows.
inline const Rational kCoefficientRelativeSlack(1, 1000000000000LL);
/// A jet's remainder slack is rounded up to a short rational by at most
/// this relative part plus kCoefficientRelativeSlack (absolute).
inline const Rational kSlackRoundingRelative(1, 1000000);

// --- approximate (double): search and pictures ----------------------------

/// A candidate plan's estimated score must beat the best by this much to
/// replace it, so rounding noise does not make the planner search flip
/// between equal plans (plan_search, team_search); also the slack of the floating-point
/// check that an offset keeps every arc's radius at least f/2 (route_search).
inline constexpr double kSearchScoreSlack = 1e-9;

/// Arc-length positions (metres) closer than this are the same position in
/// the traversal search (route_search): one cut per place.
inline constexpr double kSearchPositionMeters = 1e-6;

/// The floating-point route fit keeps every arc radius this relative part
/// above w/2, so rounding does not push a fitted arc below it; the exact
/// radius is then taken at least w/2, exactly (route_fit's exactify).
inline constexpr double kFitRadiusMargin = 1e-12;

/// Axis ticks of the timeline picture run to the axis end times (1 + this),
/// so the last tick is drawn despite rounding in the step sum.
inline constexpr double kPlotTickSlack = 1e-9;

}  // namespace clm::tolerance
