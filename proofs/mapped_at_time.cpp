#include "proofs/mapped_at_time.h"

#include "geometry/half_plane.h"
#include "geometry/quadratic_root.h"
#include "geometry/rotation.h"
#include "geometry/swath.h"
#include "geometry/tolerances.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace clm {

namespace {

Rational exact_length(const Vec2& v) { return *exact_sqrt(squared_length(v)); }

/// A box around an arc leg's swath: the arc's ends and the axis-extreme
/// points it passes, grown by f (the footprint reaches f / sqrt 2 from the
/// UAV). Arcs over a half turn get the whole circle's box.
Box arc_swath_box(const ArcLeg& arc, const Rational& radius, const Rational& f) {
  const Vec2 u0 = arc.ccw ? arc.from - arc.center : arc.to - arc.center;
  const Vec2 u1 = arc.ccw ? arc.to - arc.center : arc.from - arc.center;
  if (cross(u0, u1) <= 0) return box_around(arc.center, arc.center, radius + f);
  Box box = box_around(arc.from, arc.to, f);
  for (const Vec2& e : {Vec2{1, 0}, Vec2{0, 1}, Vec2{-1, 0}, Vec2{0, -1}}) {
    if (cross(u0, e) >= 0 && cross(e, u1) >= 0) {
      const Point2 extreme = arc.center + radius * e;
      box = hull(box, box_around(extreme, extreme, f));
    }
  }
  return box;
}

/// Unit direction of travel at the start of a moving leg.
Vec2 start_direction(const Leg& leg) {
  if (const auto* line = std::get_if<LineLeg>(&leg)) return (1 / exact_length(line->to - line->from)) * (line->to - line->from);
  const auto& arc = std::get<ArcLeg>(leg);
  const Vec2 radial = arc.from - arc.center;
  const Vec2 tangent = (1 / exact_length(radial)) * left_normal(radial);
  return arc.ccw ? tangent : -tangent;
}

}  // namespace

MappedAtTime::MappedAtTime(const TeamPlan& team, const Scenario& scenario)
    : MappedAtTime(team, scenario, PlanSwaths(team, scenario.f)) {}

MappedAtTime::MappedAtTime(const TeamPlan& team, const Scenario& scenario, const PlanSwaths& swaths)
    : f_(scenario.f), v_(scenario.v_uav) {
  if (!swaths.built_for(team, f_)) throw std::invalid_argument("MappedAtTime: swaths built for another plan or footprint");
  std::vector<Region> starts;
  for (std::size_t j = 0; j < team.size(); ++j) {
    const Plan& plan = team.uavs[j];
    timelines_.push_back(uav_timeline(plan, scenario));
    const UavTimeline& timeline = timelines_.back();
    std::optional<Vec2> first_direction;
    for (std::size_t i = 0; i < plan.legs.size(); ++i) {
      const Leg& leg = plan.legs[i];
      if (std::holds_alternative<HoverLeg>(leg)) continue;
      Box box;
      if (const auto* line = std::get_if<LineLeg>(&leg)) {
        box = box_around(line->from, line->to, f_);
      } else {
        const auto& arc = std::get<ArcLeg>(leg);
        box = arc_swath_box(arc, *exact_sqrt(squared_length(arc.from - arc.center)), f_);  // rational: its swath was built
      }
      legs_.push_back({leg, timeline.legs[i].start, timeline.legs[i].end, box, swaths.of(j, i), j});
      if (!first_direction) first_direction = start_direction(leg);
    }
    if (first_direction) {
      starts.push_back(footprint_square(plan.start, *first_direction, f_));
      start_boxes_.push_back(box_around(plan.start, plan.start, f_));  // the square reaches f / sqrt 2 from its centre
    }
  }
  start_squares_ = Region::join_all(starts);
  // Time order (plan order for one UAV), ties broken by where the legs
  // start: the same team in another UAV order gives the same sequence, so
  // the unions built from it (DistinctBoxes) are the same to the last bit.
  std::vector<std::pair<std::array<Rational, 3>, std::size_t>> order;
  for (std::size_t i = 0; i < legs_.size(); ++i) {
    const Point2 from = leg_start(legs_[i].leg, Point2{});
    order.push_back({{legs_[i].start.lo_rational(), from.x, from.y}, i});
  }
  std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<MovingLeg> sorted;
  sorted.reserve(legs_.size());
  for (const auto& [key, i] : order) sorted.push_back(std::move(legs_[i]));
  legs_ = std::move(sorted);
  grid_side_ = 2 * f_.convert_to<double>();
  for (std::size_t i = 0; i < legs_.size(); ++i) {
    if (!for_each_square(legs_[i].box, [&](long x, long y) { grid_[{x, y}].push_back(i); })) wide_.push_back(i);
  }
}

template <class Visit>
bool MappedAtTime::for_each_square(const Box& box, const Visit& visit) const {
  // Boxes far out or over many squares are not gridded (see wide_).
  constexpr double kReach = 1e12;
  constexpr long kMostSquares = 4096;
  const double lo_x = box.lo.x.convert_to<double>(), hi_x = box.hi.x.convert_to<double>();
  const double lo_y = box.lo.y.convert_to<double>(), hi_y = box.hi.y.convert_to<double>();
  if (!(std::abs(lo_x) < kReach && std::abs(hi_x) < kReach && std::abs(lo_y) < kReach && std::abs(hi_y) < kReach)) return false;
  const auto square = [&](double q) { return static_cast<long>(std::floor(q / grid_side_)); };
  const long x0 = square(lo_x) - 1, x1 = square(hi_x) + 1, y0 = square(lo_y) - 1, y1 = square(hi_y) + 1;
  if ((x1 - x0 + 1) * (y1 - y0 + 1) > kMostSquares) return false;
  for (long x = x0; x <= x1; ++x) {
    for (long y = y0; y <= y1; ++y) visit(x, y);
  }
  return true;
}

std::vector<const MappedAtTime::MovingLeg*> MappedAtTime::legs_near(const Box& box) const {
  std::vector<std::size_t> found = wide_;
  const bool gridded = for_each_square(box, [&](long x, long y) {
    const auto it = grid_.find({x, y});
    if (it != grid_.end()) found.insert(found.end(), it->second.begin(), it->second.end());
  });
  std::vector<const MovingLeg*> out;
  if (!gridded) {  // a huge box: every leg
    for (const auto& m : legs_) out.push_back(&m);
    return out;
  }
  std::sort(found.begin(), found.end());
  found.erase(std::unique(found.begin(), found.end()), found.end());
  for (const std::size_t i : found) out.push_back(&legs_[i]);
  return out;
}

Region MappedAtTime::start_square_within(const Box& box) const {
  if (std::none_of(start_boxes_.begin(), start_boxes_.end(), [&](const Box& b) { return b.overlaps(box); })) return Region();
  return start_squares_.intersected(box_region(box));
}

std::optional<Region> MappedAtTime::partial(const MovingLeg& m, const Rational& q, Bracket side) const {
  if (q <= 0) return std::nullopt;
  const bool below = side == Bracket::inside;  // stop behind the true point
  if (const auto* line = std::get_if<LineLeg>(&m.leg)) {
    const Rational length = exact_length(line->to - line->from);
    if (q >= length) return *m.full;
    return line_swath(line->from, line->from + (q / length) * (line->to - line->from), f_);
  }
  const auto& arc = std::get<ArcLeg>(m.leg);
  const Rational radius = exact_length(arc.from - arc.center);
  const Interval total = arc_angle(arc);
  Rational angle = q / radius;
  if (below) {
    if (angle >= total.hi_rational()) return *m.full;
    angle = std::min(angle, total.lo_rational());  // never past the true end
  } else if (angle + tolerance::kArcBracketRadians >= total.lo_rational()) {
    return *m.full;
  }
  const Rotation r = rotation_bracket(Interval(angle), below ? AngleSide::at_most : AngleSide::at_least, tolerance::kArcBracketRadians);
  const Vec2 radial = (arc.ccw ? r : r.inverse()).apply(arc.from - arc.center);
  const Point2 stop = arc.center + radial;
  if (stop == arc.from) return std::nullopt;
  return arc_swath(arc.center, arc.from, stop, arc.ccw, f_);
}

std::optional<Region> MappedAtTime::flown_by(const MovingLeg& m, const Rational& t, Bracket side) const {
  // Distance flown on this leg by t: at least v (t - start.hi), at most v (t - start.lo).
  const Rational start = side == Bracket::inside ? m.start.hi_rational() : m.start.lo_rational();
  return partial(m, v_ * (t - start), side);
}

Region MappedAtTime::at_most(const Rational& t, const Box& box) const {
  std::vector<Region> parts = {start_squares_};
  for (const auto& m : legs_) {
    if (!m.box.overlaps(box)) continue;
    if (auto swath = flown_by(m, t, Bracket::inside)) parts.push_back(std::move(*swath));
  }
  return Region::join_all(parts);
}

Region MappedAtTime::containing(const Rational& t, const Box& box) const {
  std::vector<Region> parts = {start_squares_};
  for (const auto& m : legs_) {
    if (!m.box.overlaps(box)) continue;
    if (auto swath = flown_by(m, t, Bracket::containing)) parts.push_back(std::move(*swath));
  }
  return Region::join_all(parts);
}

Region MappedAtTime::eventually(const Box& box) const {
  // Cut to (nearly) the box first: small pieces join much faster than
  // whole swaths. Each part to its own box (DistinctBoxes).
  DistinctBoxes near(box);
  std::vector<Region> parts = {start_square_within(box)};
  for (const MovingLeg* m : legs_near(box)) {
    if (m->box.overlaps(box)) parts.push_back(m->full->intersected(box_region(near.next())));
  }
  return Region::join_all(parts);
}

}  // namespace clm
