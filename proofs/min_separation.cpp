#include "proofs/min_separation.h"

#include "planner/timeline.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <stdexcept>

namespace clm {

namespace {

/// Most time boxes evaluated per pair of UAVs before the enclosure is left
/// wider than kSeparationTolerance.
constexpr std::size_t kMostBoxes = 200000;

/// Where a UAV may be over a time interval: certified enclosures of its
/// coordinates (not an exact Box: its ends are transcendental).
struct PositionEnclosure {
  Interval x, y;
};

/// One piece of a UAV's motion over the time window [start, end].
struct Motion {
  enum class Kind { still, line, arc } kind = Kind::still;
  Interval start, end;
  Point2 from;        ///< where it starts (the whole time when still)
  Vec2 delta;         ///< line: to - from
  Interval length;    ///< line or arc length
  Point2 center;      ///< arc
  Interval radius;    ///< arc
  Interval psi0;      ///< arc: angle of from - center
  Rational sign = 1;  ///< arc: +1 counter-clockwise
};

/// The UAV's motions from t = 0 to `until` (it stays at its last point).
std::vector<Motion> motions_of(const Plan& plan, const UavTimeline& timeline, const Interval& until) {
  std::vector<Motion> out;
  Point2 here = plan.start;
  for (std::size_t i = 0; i < plan.legs.size(); ++i) {
    Motion m;
    m.start = timeline.legs[i].start;
    m.end = timeline.legs[i].end;
    m.from = here;
    if (const auto* line = std::get_if<LineLeg>(&plan.legs[i])) {
      m.kind = Motion::Kind::line;
      m.delta = line->to - line->from;
      m.length = sqrt(Interval(squared_length(m.delta)));
      here = line->to;
    } else if (const auto* arc = std::get_if<ArcLeg>(&plan.legs[i])) {
      m.kind = Motion::Kind::arc;
      m.center = arc->center;
      m.radius = sqrt(Interval(squared_length(arc->from - arc->center)));
      m.psi0 = atan2(Interval(arc->from.y - arc->center.y), Interval(arc->from.x - arc->center.x));
      m.sign = arc->ccw ? 1 : -1;
      m.length = leg_length(*arc);
      here = arc->to;
    }
    out.push_back(m);
  }
  Motion rest;
  rest.start = timeline.end_time;
  rest.end = hull(timeline.end_time, until);
  rest.from = here;
  out.push_back(rest);
  return out;
}

Interval clamp(const Interval& q, const Interval& hi) {
  const Rational lo = std::max(Rational(0), q.lo_rational()), top = std::min(q.hi_rational(), hi.hi_rational());
  return Interval(std::min(lo, top), top);
}

/// Where the motion is for times in `t` (clamped to its window).
PositionEnclosure position(const Motion& m, const Interval& t, const Rational& v) {
  if (m.kind == Motion::Kind::still) return {Interval(m.from.x), Interval(m.from.y)};
  const Interval q = clamp(Interval(v) * (t - m.start), m.length);
  if (m.kind == Motion::Kind::line) {
    const Interval k = q / m.length;
    return {Interval(m.from.x) + k * Interval(m.delta.x), Interval(m.from.y) + k * Interval(m.delta.y)};
  }
  const Interval angle = m.psi0 + Interval(m.sign) * q / m.radius;
  return {Interval(m.center.x) + m.radius * cos(angle), Interval(m.center.y) + m.radius * sin(angle)};
}

/// Its velocity at a time certainly inside its window.
std::pair<Interval, Interval> velocity(const Motion& m, const Rational& t, const Rational& v) {
  if (m.kind == Motion::Kind::still) return {Interval(), Interval()};
  if (m.kind == Motion::Kind::line) return {Interval(v) * Interval(m.delta.x) / m.length, Interval(v) * Interval(m.delta.y) / m.length};
  const Interval angle = m.psi0 + Interval(m.sign) * Interval(v) * (Interval(t) - m.start) / m.radius;
  return {Interval(-m.sign * v) * sin(angle), Interval(m.sign * v) * cos(angle)};
}

/// The motions of a UAV that may be under way at some time of `t`, and
/// the one it is certainly on all of `t`, if any.
struct Active {
  std::vector<const Motion*> may;
  const Motion* only = nullptr;
};

Active active(const std::vector<Motion>& motions, const Rational& a, const Rational& b) {
  Active out;
  for (const auto& m : motions) {
    if (m.start.lo_rational() <= b && m.end.hi_rational() >= a) out.may.push_back(&m);
    if (m.start.hi_rational() <= a && m.end.lo_rational() >= b) out.only = &m;
  }
  return out;
}

PositionEnclosure position_over(const Active& act, const Interval& t, const Rational& v) {
  if (act.may.empty()) throw std::logic_error("min_separation: no motion at t = " + t.text());
  PositionEnclosure box = position(*act.may.front(), t, v);
  for (std::size_t i = 1; i < act.may.size(); ++i) {
    const PositionEnclosure p = position(*act.may[i], t, v);
    box = {hull(box.x, p.x), hull(box.y, p.y)};
  }
  return box;
}

/// Bounds of the squared distance between points of two boxes.
std::pair<Rational, Rational> squared_distance_bounds(const PositionEnclosure& a, const PositionEnclosure& b) {
  const auto axis = [](const Interval& p, const Interval& q) {
    const Rational gap = std::max({Rational(0), Rational(q.lo_rational() - p.hi_rational()), Rational(p.lo_rational() - q.hi_rational())});
    const Rational reach = std::max(abs(q.hi_rational() - p.lo_rational()), abs(p.hi_rational() - q.lo_rational()));
    return std::pair<Rational, Rational>(gap * gap, reach * reach);
  };
  const auto [gx, rx] = axis(a.x, b.x);
  const auto [gy, ry] = axis(a.y, b.y);
  return {gx + gy, rx + ry};
}

bool is_straight(const Motion& m) { return m.kind != Motion::Kind::arc; }

/// Velocities of two straight motions are certainly equal (both still, or
/// parallel lines in the same direction).
bool same_velocity(const Motion& a, const Motion& b) {
  if (a.kind == Motion::Kind::still || b.kind == Motion::Kind::still) return a.kind == b.kind;
  return cross(a.delta, b.delta) == 0 && dot(a.delta, b.delta) > 0;
}

/// What a time box shows about a pair: bounds of the squared distance,
/// and whether they are final (no need to split).
struct BoxBounds {
  Rational lo, hi;
  bool final = false;
};

BoxBounds bound_box(const std::vector<Motion>& mj, const std::vector<Motion>& mk, const Rational& a, const Rational& b,
                    const Rational& v) {
  const Active aj = active(mj, a, b), ak = active(mk, a, b);
  const auto [box_lo, box_hi] = squared_distance_bounds(position_over(aj, Interval(a, b), v), position_over(ak, Interval(a, b), v));
  // Upper bound: the distance at the midpoint.
  const Rational m = (a + b) / 2;
  const Active pj = active(mj, m, m), pk = active(mk, m, m);
  BoxBounds out{box_lo, std::min(box_hi, squared_distance_bounds(position_over(pj, Interval(m), v), position_over(pk, Interval(m), v)).second)};
  if (aj.only == nullptr || ak.only == nullptr) return out;
  // Both on one motion all box long: r(m) = p_j - p_k, r'(m), g = |r|^2.
  const Motion &j = *aj.only, &k = *ak.only;
  const PositionEnclosure p = position(j, Interval(m), v), q = position(k, Interval(m), v);
  const Interval rx = p.x - q.x, ry = p.y - q.y;
  const auto [vjx, vjy] = velocity(j, m, v);
  const auto [vkx, vky] = velocity(k, m, v);
  const Interval wx = vjx - vkx, wy = vjy - vky;
  const Interval h(Rational((b - a) / 2)), two(Rational(2));
  const Interval g = rx * rx + ry * ry, dg = two * (rx * wx + ry * wy);
  if (is_straight(j) && is_straight(k)) {
    // g(m + s) = g + dg s + A s^2 exactly for s in [-h, h].
    if (same_velocity(j, k)) return {g.lo_rational(), std::min(out.hi, g.hi_rational()), true};
    const Interval A = wx * wx + wy * wy;
    if (A.lo_rational() > 0) {
      const auto g_at = [&](const Interval& s) { return g + dg * s + A * s * s; };
      Rational lo = std::min(g_at(-h).lo_rational(), g_at(h).lo_rational());
      const Interval vertex = -dg / (two * A);
      if (vertex.hi_rational() >= -h.hi_rational() && vertex.lo_rational() <= h.hi_rational()) {
        lo = std::min(lo, (g - dg * dg / (Interval(Rational(4)) * A)).lo_rational());
        const Rational s = std::clamp(Rational((vertex.lo_rational() + vertex.hi_rational()) / 2), Rational(-h.hi_rational()),
                                      h.hi_rational());
        out.hi = std::min(out.hi, g_at(Interval(s)).hi_rational());
      }
      return {std::max(Rational(0), lo), out.hi, true};
    }
  }
  // Second order: g(m + s) >= g(m) - |g'(m)| h - G2 h^2 / 2, where
  // g'' = 2 |r'|^2 + 2 r.r'' <= 8 v^2 + 2 |r| (v^2/rho_j + v^2/rho_k).
  Interval curvature;
  for (const Motion* motion : {&j, &k}) {
    if (motion->kind == Motion::Kind::arc) curvature += Interval(v * v) / motion->radius;
  }
  const Interval g2 = Interval(8 * v * v) + two * sqrt(Interval(box_hi)) * curvature;
  const Rational dg_max = std::max(abs(dg.lo_rational()), abs(dg.hi_rational()));
  out.lo = std::max(out.lo, (g - Interval(dg_max) * h - g2 * h * h / two).lo_rational());
  return out;
}

/// Bounds of the least squared distance between UAVs j and k over [0, until].
std::pair<Rational, Rational> pair_minimum(const std::vector<Motion>& mj, const std::vector<Motion>& mk, const Rational& until,
                                           const Rational& v) {
  // Time boxes split at both ends of every window boundary's enclosure, so
  // each box lies in one motion of each UAV or around one boundary.
  std::vector<Rational> cuts = {0, until};
  for (const auto* ms : {&mj, &mk}) {
    for (const auto& m : *ms) {
      for (const Interval* t : {&m.start, &m.end}) {
        for (const Rational& c : {t->lo_rational(), t->hi_rational()}) {
          if (c > 0 && c < until) cuts.push_back(c);
        }
      }
    }
  }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  struct Item {
    Rational lo, a, b;
    bool final;
    bool operator<(const Item& o) const { return lo > o.lo; }  // least lower bound first
  };
  std::priority_queue<Item> boxes;
  Rational upper = -1;
  const auto push = [&](const Rational& a, const Rational& b) {
    const BoxBounds bb = bound_box(mj, mk, a, b, v);
    if (upper < 0 || bb.hi < upper) upper = bb.hi;
    boxes.push({bb.lo, a, b, bb.final});
  };
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) push(cuts[i], cuts[i + 1]);
  std::size_t evaluated = boxes.size();
  while (true) {
    const Item top = boxes.top();
    // When to stop only (the bounds stay sound whatever is decided here).
    const double gap = std::sqrt(upper.convert_to<double>()) - std::sqrt(std::max(0.0, top.lo.convert_to<double>()));
    if (top.final || gap <= kSeparationTolerance.convert_to<double>() / 2 || evaluated >= kMostBoxes) return {top.lo, upper};
    boxes.pop();
    const Rational mid = (top.a + top.b) / 2;
    push(top.a, mid);
    push(mid, top.b);
    evaluated += 2;
  }
}

}  // namespace

std::optional<Interval> min_separation(const TeamPlan& team, const Scenario& scenario) {
  if (team.size() < 2) return std::nullopt;
  std::vector<UavTimeline> timelines;
  Interval until;
  for (const auto& plan : team.uavs) {
    timelines.push_back(uav_timeline(plan, scenario));
    until = Interval(std::max(until.lo_rational(), timelines.back().end_time.lo_rational()),
                     std::max(until.hi_rational(), timelines.back().end_time.hi_rational()));
  }
  std::vector<std::vector<Motion>> motions;
  for (std::size_t j = 0; j < team.size(); ++j) motions.push_back(motions_of(team.uavs[j], timelines[j], until));
  Rational lo2 = -1, hi2 = -1;
  for (std::size_t j = 0; j < team.size(); ++j) {
    for (std::size_t k = j + 1; k < team.size(); ++k) {
      const auto [lo, hi] = pair_minimum(motions[j], motions[k], until.hi_rational(), scenario.v_uav);
      if (lo2 < 0 || lo < lo2) lo2 = lo;
      if (hi2 < 0 || hi < hi2) hi2 = hi;
    }
  }
  return Interval(sqrt(Interval(lo2)).lo_rational(), sqrt(Interval(hi2)).hi_rational());
}

}  // namespace clm
