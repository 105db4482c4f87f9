#pragma once
/// \file M(t), the union of footprints over [0, t], bracketed by
/// exact regions: at_most(t) lies inside M(t) near a box, and flown_by
/// brackets one leg's part from inside or outside. The UAV's position at a
/// time is transcendental (arc legs, hovers released at deadline times), so
/// each bracket stops the current leg at a rational point just behind or
/// just ahead of the UAV.

#include "geometry/corridor.h"
#include "planner/scenario.h"
#include "planner/team_plan.h"
#include "planner/timeline.h"
#include "proofs/plan_swaths.h"

#include <map>
#include <memory>
#include <optional>
#include <vector>

namespace clm {

class MappedAtTime {
 public:
  /// Every UAV's legs, each with its own timeline. Throws
  /// UnrepresentableSwath (naming the leg) when a leg's swath is not exactly
  /// representable.
  MappedAtTime(const TeamPlan& team, const Scenario& scenario);
  /// The same from swaths already built for this team at scenario.f
  /// (std::invalid_argument when they were built for another plan).
  MappedAtTime(const TeamPlan& team, const Scenario& scenario, const PlanSwaths& swaths);

  /// A region inside M(t), exact on the legs near `box` (others omitted).
  Region at_most(const Rational& t, const Box& box) const;
  /// A region containing M(t) within `box`: each leg flown a little past
  /// where the UAV is at t.
  Region containing(const Rational& t, const Box& box) const;
  /// M at the end of the plan, exact within `box` (it may reach a little
  /// beyond: read it only inside `box`).
  Region eventually(const Box& box) const;

  /// The timeline of UAV j.
  const UavTimeline& timeline(std::size_t j = 0) const { return timelines_.at(j); }
  std::size_t uav_count() const { return timelines_.size(); }

  /// A leg that moves, with its certified start and end times, a box around
  /// its swath and the whole swath; `uav` flies it.
  struct MovingLeg {
    Leg leg;
    Interval start;
    Interval end;
    Box box;
    std::shared_ptr<const Region> full;
    std::size_t uav = 0;
  };
  const std::vector<MovingLeg>& moving_legs() const { return legs_; }
  /// The legs in time order (plan order for one UAV; ties by start point).
  /// The legs whose boxes may meet `box`, in that order: every one whose
  /// box does (callers still test exactly) and few others. A grid of the
  /// legs' boxes keeps this from scanning the whole plan for each cell.
  std::vector<const MovingLeg*> legs_near(const Box& box) const;
  /// The footprints at t = 0, one per UAV, joined.
  const Region& start_square() const { return start_squares_; }
  /// Their part in the box (no CGAL work when the box is far from them).
  Region start_square_within(const Box& box) const;
  /// Which side of the true, transcendental region a bracket lies on.
  enum class Bracket { inside, containing };
  /// The part of a leg's swath flown by time t: inside the true one or
  /// containing it; nothing when the leg has not started.
  std::optional<Region> flown_by(const MovingLeg& leg, const Rational& t, Bracket side) const;

 private:
  /// The swath of leg i flown for a distance q (clipped), stopping at a
  /// rational point behind (inside) or ahead of the true one.
  std::optional<Region> partial(const MovingLeg& leg, const Rational& q, Bracket side) const;
  /// Calls visit(x, y) for the grid squares around the box; false (and no
  /// call) for a box too far out or too large to grid.
  template <class Visit>
  bool for_each_square(const Box& box, const Visit& visit) const;

  Rational f_;
  Rational v_;
  std::vector<UavTimeline> timelines_;
  std::vector<MovingLeg> legs_;
  /// Grid over the legs' boxes: leg indices by square of side grid_side_
  /// (a filter only: squares are taken one wider on every side, so rounding
  /// the boxes to doubles can drop no leg).
  double grid_side_ = 1;
  std::map<std::pair<long, long>, std::vector<std::size_t>> grid_;
  std::vector<std::size_t> wide_;  ///< legs whose boxes are not gridded
  Region start_squares_;
  std::vector<Box> start_boxes_;  ///< around each start square
};

}  // namespace clm
