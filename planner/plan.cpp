#include "planner/plan.h"

#include "geometry/input_error.h"

namespace clm {

Point2 leg_start(const Leg& leg, const Point2& here) {
  if (const auto* line = std::get_if<LineLeg>(&leg)) return line->from;
  if (const auto* arc = std::get_if<ArcLeg>(&leg)) return arc->from;
  return here;
}

Point2 leg_end(const Leg& leg, const Point2& here) {
  if (const auto* line = std::get_if<LineLeg>(&leg)) return line->to;
  if (const auto* arc = std::get_if<ArcLeg>(&leg)) return arc->to;
  return here;
}

Interval arc_angle(const ArcLeg& arc) {
  // Angle swept from `from` to `to` in the leg's direction, in (0, 2 pi):
  // atan2 gives (-pi, pi]; a clockwise arc is the mirror image.
  const Vec2 u = arc.from - arc.center, v = arc.to - arc.center;
  const Rational c = cross(u, v), d = dot(u, v);
  const Rational turn = arc.ccw ? c : Rational(-c);
  const Interval principal = atan2(Interval(turn), Interval(d));  // exact sign of turn decides the branch
  if (turn > 0 || (turn == 0 && d < 0)) return turn == 0 ? Interval::pi() : principal;
  return Interval(Rational(2)) * Interval::pi() + principal;
}

Interval leg_length(const Leg& leg) {
  if (const auto* line = std::get_if<LineLeg>(&leg)) return sqrt(Interval(squared_length(line->to - line->from)));
  if (const auto* arc = std::get_if<ArcLeg>(&leg)) {
    return sqrt(Interval(squared_length(arc->from - arc->center))) * arc_angle(*arc);
  }
  return Interval();
}

void check_plan(const Plan& plan, const Path& path) {
  Point2 here = plan.start;
  for (std::size_t i = 0; i < plan.legs.size(); ++i) {
    const std::string field = "legs[" + std::to_string(i) + "]";
    const Leg& leg = plan.legs[i];
    if (const auto* hover = std::get_if<HoverLeg>(&leg)) {
      path.check_position(hover->until_known, field + ".hover.until_known");
      continue;
    }
    if (leg_start(leg, here) != here) {
      throw InputError(field, "does not start where the previous leg ended (" + to_exact_string(here.x) + ", " +
                                  to_exact_string(here.y) + ")");
    }
    if (leg_end(leg, here) == here) throw InputError(field, "has zero length");
    if (const auto* arc = std::get_if<ArcLeg>(&leg)) {
      if (squared_length(arc->from - arc->center) != squared_length(arc->to - arc->center)) {
        throw InputError(field + ".arc", "from and to are not at the same distance from the center");
      }
    }
    here = leg_end(leg, here);
  }
}

Interval plan_length(const Plan& plan) {
  Interval total;
  for (const auto& leg : plan.legs) total += leg_length(leg);
  return total;
}

}  // namespace clm
