#pragma once
/// \file A repair for thin gaps beside a leg's swath, where no traversal
/// end lies before them (extend_traversals_toward, plan_search.h, handles
/// those): a sliver between two lanes, or between a lane and the band a
/// zigzag maps, a few centimetres wide where the swath edges of two moves
/// along the path almost meet. The repair flies out of the nearest leg at
/// the point beside the gap point and back, just far enough that the
/// footprint at the spur's tip holds the point with `margin` to spare; the
/// square there, f wide along the leg, closes up to f of the sliver.

#include "planner/plan.h"

#include <functional>
#include <optional>
#include <vector>

namespace clm {

/// For each point, the moving leg (line or arc) that passes nearest to it
/// gets an out-and-back spur toward it when the point lies at most f / 4
/// beyond that leg's half footprint; the spur's length is that distance plus
/// `margin`, rounded up to 1 cm. A point beside the leg (across from it, or
/// less than f/2 - margin past a line's end) gets a spur along the leg's
/// normal, so that the tip's square runs along the sliver; any other a spur
/// straight toward it (a rational unit direction within 1e-9 rad, so the
/// spur's length is rational and its swath exact). The leg is split there
/// (an arc at a rational rotation, so every point stays exact). Points no
/// leg passes within f / 2 + f / 4 of are left; returns the plan unchanged
/// when no point gets a spur. The decision which leg and where is made in
/// doubles: the repaired plan is verified again.
Plan add_spurs_toward(const Plan& plan, const Rational& f, const std::vector<Point2>& points, const Rational& margin);

/// The length of the spur add_spurs_toward would fly toward `point` (one
/// way), if any.
std::optional<Rational> spur_reach(const Plan& plan, const Rational& f, const Point2& point, const Rational& margin);

/// Which legs a spur toward a late point may leave from: called with a
/// leg's index, the distance along it to the spur's foot and the spur's
/// length one way (metres, doubles), it says whether the spur's tip would
/// be there in time.
using SpurAllowed = std::function<bool(std::size_t leg, double along, double reach)>;

/// What a spur toward a late point may be: straight (as add_spurs_toward
/// flies them), or also along an arc past its end.
enum class SpurShapes { straight, also_along_arcs };

/// The plan with one spur toward `point` (the spur add_spurs_toward would
/// fly, but that a point up to f/2 - f/1000 past a line's end, not f/2 -
/// f/50, counts as beside it and gets a spur along the normal), from the
/// nearest leg among those whose foot `allowed` admits;
/// nullopt when none passes within f / 2 + f / 4 of it. With
/// `also_along_arcs` a point past an arc's end may also get a spur that
/// flies on along the arc's circle and back, the tip (an exact rational
/// rotation of the end) just far enough that its square holds the point
/// with `margin` ahead to spare, at most f/4 + margin of arc on: a late
/// strip ahead of a lane's end is mapped by the lane's own footprint
/// turning with the circle, where a straight spur along the tangent keeps
/// the end's heading.
std::optional<Plan> add_spur_toward(const Plan& plan, const Rational& f, const Point2& point, const Rational& margin,
                                    const SpurAllowed& allowed, SpurShapes shapes = SpurShapes::straight);
/// The length of that spur (one way), if any.
std::optional<Rational> spur_reach(const Plan& plan, const Rational& f, const Point2& point, const Rational& margin,
                                   const SpurAllowed& allowed, SpurShapes shapes = SpurShapes::straight);

}  // namespace clm
