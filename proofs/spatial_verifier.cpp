#include "proofs/spatial_verifier.h"

#include "geometry/input_error.h"
#include "geometry/swath.h"
#include "proofs/plan_swaths.h"
#include "planner/timeline.h"

#include <algorithm>

namespace clm {

namespace {

/// May the interval a meet [lo, hi]?
bool may_lie_in(const Interval& a, const Rational& lo, const Rational& hi) {
  return a.hi_rational() >= lo && a.lo_rational() <= hi;
}

std::optional<Interval> arc_length_in_piece(const Corridor& corridor, std::size_t i, const RegionFace::Vertex& v) {
  const Path& path = corridor.path();
  const Rational half_w = corridor.w() / 2;
  const Frame& start = path.junction(i);
  if (!path.is_arc(i)) {
    const Interval dx = v.x_minus(start.point.x), dy = v.y_minus(start.point.y);
    const Interval along = Interval(start.tangent.x) * dx + Interval(start.tangent.y) * dy;
    const Interval across = Interval(start.normal().x) * dx + Interval(start.normal().y) * dy;
    if (!may_lie_in(along, 0, path.at_limit(i)) || !may_lie_in(across, -half_w, half_w)) return std::nullopt;
    return path.arc_length_at({i, 0}) + max_of(Interval(), along);
  }
  const ArcPiece& arc = path.arc(i);
  const Point2 c = path.arc_center(i);
  if (v.exact && *v.exact == c) return path.arc_length_at({i, 0});
  const Vec2 u0 = start.point - c;  // radial direction at the piece start, length R
  const Interval dx = v.x_minus(c.x), dy = v.y_minus(c.y);
  const Rational inner = arc.radius - half_w, outer = arc.radius + half_w;
  if (!may_lie_in(dx * dx + dy * dy, inner * inner, outer * outer)) return std::nullopt;
  // Inside the sector (less than half a turn) from u0 to u1 in the direction
  // of travel: on the travel side of u0 and on the near side of u1.
  const Vec2 u1 = path.junction(i + 1).point - c;
  const Interval sigma(Rational(arc.turn == Turn::left ? 1 : -1));
  const Interval cr = sigma * (Interval(u0.x) * dy - Interval(u0.y) * dx);
  const Interval cr_end = sigma * (dx * Interval(u1.y) - dy * Interval(u1.x));
  if (cr.is_certainly_negative() || cr_end.is_certainly_negative()) return std::nullopt;
  const Interval phi = atan2(cr, Interval(u0.x) * dx + Interval(u0.y) * dy);
  return path.arc_length_at({i, 0}) + Interval(arc.radius) * max_of(Interval(), phi);
}

}  // namespace

std::optional<Interval> first_arc_length(const Corridor& corridor, const RegionFace::Vertex& v) {
  for (std::size_t i = 0; i < corridor.path().piece_count(); ++i) {
    if (auto s = arc_length_in_piece(corridor, i, v)) return s;
  }
  return std::nullopt;
}

Region mapped_region(const TeamPlan& team, const Rational& f) { return PlanSwaths(team, f).joined(); }

SpatialResult verify_spatial(const Corridor& corridor, const TeamPlan& team, const Rational& f) {
  // A plan built in code has not been through a reader: a gap between two
  // legs would be certified as if flown.
  if (f <= 0) throw InputError("f", "must be > 0");
  check_team_plan(team, corridor.path());
  SpatialResult out;
  try {
    out.swaths = std::make_shared<const PlanSwaths>(team, f);
  } catch (const UnrepresentableSwath& e) {
    out.reason = std::string("swath not exactly representable: ") + e.what();
    return out;
  }
  const Region uncovered = corridor.region().minus(out.swaths->joined());
  out.gap_free = uncovered.is_empty() ? Certainty::yes : Certainty::no;
  out.gap_area = uncovered.area().value();
  for (const RegionFace& face : uncovered.faces()) {
    Gap gap{face.witness, face.area.value(), {}};
    std::optional<Interval> least, greatest;
    for (const auto& vertex : face.vertices) {
      const auto s = first_arc_length(corridor, vertex);
      if (!s) continue;
      if (!least || s->lo_rational() < least->lo_rational()) least = s;
      if (!greatest || s->hi_rational() > greatest->hi_rational()) greatest = s;
    }
    if (least && greatest) gap.s_range = {*least, *greatest};
    out.gaps.push_back(std::move(gap));
  }
  std::sort(out.gaps.begin(), out.gaps.end(), [](const Gap& a, const Gap& b) {
    return a.s_range[0].lo_rational() < b.s_range[0].lo_rational();
  });
  return out;
}

}  // namespace clm
