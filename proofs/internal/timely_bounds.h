#pragma once
/// \file Where one leg maps points before they expire, bounded by half-planes
/// near a box. A leg started at t_s first covers a point x of its swath at
/// tau(x) = max(t_s, t_s + (distance flown until its footprint's leading
/// edge reaches x) / v); x is mapped in time by this leg when tau(x) <= e(x),
/// its expiry time: the intersection of {e - t_s >= 0} and {e - tau_2 >= 0}.

#include "planner/plan.h"
#include "proofs/internal/local_jet.h"

#include <optional>
#include <vector>

namespace clm {

/// True when an arc leg's swath certainly misses the box: the box lies
/// inside the swath's inner radius rho - f/2 or beyond its outer corners'
/// radius, sqrt((rho + f/2)^2 + f^2/4) (bounding boxes of arcs hold much of
/// their inside). False for line legs and whenever in doubt.
bool arc_swath_misses(const Leg& leg, const Rational& f, const Box& box);

/// Brackets of every condition (on an arc leg tau_2 is the later of two
/// smooth times, see timely_bounds.cpp, so there may be three), or nothing
/// when a cover time that binds on the box is not smooth there (a box that
/// reaches the inner edge of an arc leg's swath or its centre, an arc leg
/// over 1.5 rad) so the caller falls back to time brackets.
std::optional<std::vector<HalfPlaneBracket>> timely_bounds(const Leg& leg, const Interval& start, const Rational& v,
                                                           const Rational& f, const LocalJet& expiry, const Box& box);

}  // namespace clm
