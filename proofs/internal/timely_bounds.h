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

/// Brackets of both conditions, or nothing when the leg's cover time is not
/// smooth on the box (an arc leg whose box straddles the radius where the
/// footprint's leading edge stops being the first to arrive, or comes near
/// the centre) so the caller falls back to time brackets.
std::optional<std::vector<HalfPlaneBracket>> timely_bounds(const Leg& leg, const Interval& start, const Rational& v,
                                                           const Rational& f, const LocalJet& expiry, const Box& box);

}  // namespace clm
