#include "planner/gap_spurs.h"

#include "geometry/quadratic_root.h"
#include "geometry/rotation.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace clm {

namespace {

constexpr double kTwoPi = 6.283185307179586;

double to_double(const Rational& q) { return q.convert_to<double>(); }

/// Where on a leg a spur leaves: the leg's parameter there (a line's
/// fraction of its length, an arc's angle from its start), the exact point,
/// the spur's tip and its length.
struct Spur {
  double at = 0;
  Point2 from;
  Point2 tip;
  Rational reach;
  /// Flown along the leg's own circle past its end and back, not straight.
  std::optional<ArcLeg> along_arc;
};

/// The point of `leg` beside x (the foot of the perpendicular from x, or the
/// nearer end), its parameter, and the distance from x to it, in doubles.
struct Foot {
  double at = 0;
  double distance = 0;
  /// x lies beside the leg (across from its foot, or within the end
  /// square's reach beyond an end): the spur leaves along the normal, whose
  /// tip square then runs along the sliver; otherwise straight toward x.
  bool beside = true;
};

/// `beyond`: how far past an end a point still counts as beside the line.
std::optional<Foot> foot_on(const LineLeg& leg, const Point2& x, double beyond) {
  const double dx = to_double(leg.to.x - leg.from.x), dy = to_double(leg.to.y - leg.from.y);
  const double l2 = dx * dx + dy * dy;
  if (l2 <= 0) return std::nullopt;
  const double px = to_double(x.x - leg.from.x), py = to_double(x.y - leg.from.y);
  const double along = (px * dx + py * dy) / l2, length = std::sqrt(l2), t = std::clamp(along, 0.0, 1.0);
  if (std::max(-along, along - 1) * length <= beyond) return Foot{t, std::abs(px * dy - py * dx) / length, true};
  return Foot{t, std::hypot(px - t * dx, py - t * dy), false};
}

/// An arc's angle from its start to the direction of v, in [0, 2 pi),
/// measured in its own sense.
double angle_along(const ArcLeg& leg, double vx, double vy) {
  const double ax = to_double(leg.from.x - leg.center.x), ay = to_double(leg.from.y - leg.center.y);
  double a = std::atan2(ax * vy - ay * vx, ax * vx + ay * vy);
  if (!leg.ccw) a = -a;
  return a < 0 ? a + kTwoPi : a;
}

std::optional<Foot> foot_on(const ArcLeg& leg, const Point2& x) {
  const double rho = std::hypot(to_double(leg.from.x - leg.center.x), to_double(leg.from.y - leg.center.y));
  const double vx = to_double(x.x - leg.center.x), vy = to_double(x.y - leg.center.y);
  const double sweep = angle_along(leg, to_double(leg.to.x - leg.center.x), to_double(leg.to.y - leg.center.y));
  const double a = angle_along(leg, vx, vy);
  if (rho <= 0 || sweep <= 0) return std::nullopt;
  // Beyond the arc's ends the nearer end is the foot (the neighbouring
  // leg's end too, so the arc leaves it to that leg).
  if (a <= 1e-7 || a >= sweep - 1e-7) return std::nullopt;
  return Foot{a, std::abs(std::hypot(vx, vy) - rho)};
}

/// An arc's continuation past its end far enough that its footprint there,
/// square to the circle, holds x with `margin` to spare ahead: x lies
/// beyond the end (at most f/4 of arc plus the margin past where the end
/// square reaches) and across from the circle within f/2 of it at the
/// tip. On r200 the outer lane's end at 34.2 deg left a strip of the outer
/// edge at 41.3-43 deg to a traversal 27 s later; a straight spur along the
/// tangent keeps the end square's heading, the circle turns it toward the
/// strip (on the same plan, 8 m straight: [23.157, 23.162] m/s; 7.9 m
/// along the circle: [23.140, 23.144]).
std::optional<Spur> continuation_of(const ArcLeg& leg, const Point2& x, double f, double margin) {
  const double cx = to_double(leg.center.x), cy = to_double(leg.center.y);
  const double ex = to_double(leg.to.x) - cx, ey = to_double(leg.to.y) - cy;
  const double rho = std::hypot(ex, ey), vx = to_double(x.x) - cx, vy = to_double(x.y) - cy, r = std::hypot(vx, vy);
  if (rho <= 0 || r <= f / 2) return std::nullopt;
  // x's angle past the end, in the arc's sense.
  double beyond = std::atan2(ex * vy - ey * vx, ex * vx + ey * vy);
  if (!leg.ccw) beyond = -beyond;
  if (beyond <= 0) return std::nullopt;
  // The tip's angle past the end: x at most f/2 - margin ahead of its square.
  const double turn = beyond - std::asin(std::min(1.0, (f / 2 - margin) / r));
  if (turn <= 0 || rho * turn > f / 4 + margin) return std::nullopt;
  if (std::abs(r * std::cos(beyond - turn) - rho) > f / 2) return std::nullopt;
  const Rational h(std::tan((leg.ccw ? turn : -turn) / 2)), eps(1, 1000000000);
  // Rounded away from the end: the tip turns at least `turn`.
  const Rational u = leg.ccw ? simplest_rational_between(h, h + eps) : simplest_rational_between(h - eps, h);
  Spur spur;
  spur.at = angle_along(leg, ex, ey);  // the end's parameter: after any other spur on the leg
  spur.from = leg.to;
  spur.tip = leg.center + Rotation::from_tan_half(u).apply(leg.to - leg.center);
  spur.reach = ceil_centimetres(Rational(rho * turn));
  spur.along_arc = ArcLeg{leg.center, leg.to, spur.tip, leg.ccw};
  return spur;
}

/// The exact point of a leg at parameter `at`.
Point2 point_at(const LineLeg& leg, double at) {
  const Rational t = simplest_rational_between(Rational(at) - Rational(1, 1000000000), Rational(at) + Rational(1, 1000000000));
  const Rational clamped = std::clamp(t, Rational(0), Rational(1));
  return leg.from + clamped * (leg.to - leg.from);
}

Point2 point_at(const ArcLeg& leg, double at) {
  const double half = std::tan((leg.ccw ? at : -at) / 2);
  const Rational u = simplest_rational_between(Rational(half) - Rational(1, 1000000000), Rational(half) + Rational(1, 1000000000));
  return leg.center + Rotation::from_tan_half(u).apply(leg.from - leg.center);
}

/// A rational unit vector within 1e-9 rad of the direction of (dx, dy)
/// (a rotation of (1, 0) by a rational tan(theta/2)), so that a spur along
/// it has a rational length and an exact swath.
Vec2 rational_direction(double dx, double dy) {
  const double theta = std::atan2(dy, dx);
  // tan(theta/2) stays within [-1, 1] for |theta| <= pi/2; beyond, the
  // opposite direction is rotated and negated.
  const bool flip = std::abs(theta) > kTwoPi / 4;
  const double half = std::tan((flip ? (theta > 0 ? theta - kTwoPi / 2 : theta + kTwoPi / 2) : theta) / 2);
  const Rational u = simplest_rational_between(Rational(half) - Rational(1, 1000000000), Rational(half) + Rational(1, 1000000000));
  const Vec2 v = Rotation::from_tan_half(u).apply(Vec2{1, 0});
  return flip ? Vec2{-v.x, -v.y} : v;
}

/// The leg pieces of `leg` split at the spurs' points, with the spurs flown
/// out and back between them (spurs sorted by parameter).
template <class L>
void split_with_spurs(const L& leg, std::vector<Spur> spurs, LegRole role, std::vector<Leg>& legs, std::vector<LegRole>& roles) {
  std::sort(spurs.begin(), spurs.end(), [](const Spur& a, const Spur& b) { return a.at < b.at; });
  L rest = leg;
  for (const Spur& spur : spurs) {
    if (spur.from != rest.from) {
      L piece = rest;
      piece.to = spur.from;
      legs.push_back(piece);
      roles.push_back(role);
      rest.from = spur.from;
    }
    if (spur.along_arc) {
      legs.push_back(*spur.along_arc);
      legs.push_back(ArcLeg{spur.along_arc->center, spur.tip, spur.from, !spur.along_arc->ccw});
    } else {
      legs.push_back(LineLeg{spur.from, spur.tip});
      legs.push_back(LineLeg{spur.tip, spur.from});
    }
    roles.insert(roles.end(), {LegRole::transit, LegRole::transit});
  }
  if (rest.from != rest.to) {
    legs.push_back(rest);
    roles.push_back(role);
  }
}

/// An arc leg's length, metres.
double arc_length(const ArcLeg& leg) {
  const double sweep = angle_along(leg, to_double(leg.to.x - leg.center.x), to_double(leg.to.y - leg.center.y));
  return sweep * std::sqrt(to_double(squared_length(leg.from - leg.center)));
}

/// How far along `leg` its parameter `at` lies, metres.
double along_of(const LineLeg& leg, double at) { return at * std::sqrt(to_double(squared_length(leg.to - leg.from))); }
double along_of(const ArcLeg& leg, double at) { return at * std::sqrt(to_double(squared_length(leg.from - leg.center))); }

/// The spur toward x and the leg it leaves, when one qualifies: from the
/// nearest leg, or the nearest whose foot `allowed` admits.
std::optional<std::pair<std::size_t, Spur>> spur_of(const Plan& plan, const Rational& f, const Point2& x, const Rational& margin,
                                                    const SpurAllowed* allowed = nullptr, SpurShapes shapes = SpurShapes::straight) {
  const double half = to_double(f) / 2, most = to_double(f) / 4;
  std::optional<std::size_t> best;
  double best_distance = 0;  // how far past best's centre line the tip's square must reach
  Foot nearest;              // best's foot, unless it flies on along an arc
  std::optional<Spur> on;    // best's spur when it flies on along an arc past its end
  for (std::size_t i = 0; i < plan.legs.size(); ++i) {
    std::optional<Foot> foot;
    std::optional<Spur> continuation;
    double along = 0;
    if (const auto* line = std::get_if<LineLeg>(&plan.legs[i])) {
      // Beside the line: within the tip square's reach past an end, with
      // the repair's own margin f/50 to spare. A late spur's margin grows
      // (certified_planners.cpp) to carry its tip further along the
      // normal, not to narrow that reach: on r200 a point 46.8 m past a
      // traversal's end got a spur straight toward it (32.5 m, tilted) once
      // its margin reached 12 m, where one along the normal was due. A late
      // spur (one the caller admits by `allowed`) keeps only f/1000 to
      // spare: on random a late point at the corridor's edge, 49.8 m past
      // a traversal's end, otherwise got a spur straight toward it, about
      // 22.6 m, that delayed everything after it more than it gained
      // (24.033 against 24.004 m/s); the verifier checks the tip's square.
      const double slack = allowed ? to_double(f) / 1000 : std::min(to_double(margin), to_double(f) / 50);
      foot = foot_on(*line, x, half - slack);
      if (foot) along = along_of(*line, foot->at);
    }
    if (const auto* arc = std::get_if<ArcLeg>(&plan.legs[i])) {
      foot = foot_on(*arc, x);
      if (foot) along = along_of(*arc, foot->at);
      // Past an arc's end a late spur may fly on along its circle.
      if (!foot && shapes == SpurShapes::also_along_arcs) continuation = continuation_of(*arc, x, to_double(f), to_double(margin));
      if (continuation) along = arc_length(*arc);
    }
    if (!foot && !continuation) continue;
    const double distance = foot ? foot->distance : half + to_double(continuation->reach - margin);
    const double reach = foot ? std::max(0.0, distance - half) + to_double(margin) : to_double(continuation->reach);
    if (distance > half + most || (best && distance >= best_distance)) continue;
    if (allowed && !(*allowed)(i, along, reach)) continue;
    best = i, best_distance = distance, on = continuation;
    if (foot) nearest = *foot;
  }
  if (!best || best_distance > half + most || best_distance <= 0) return std::nullopt;
  if (on) return std::make_pair(*best, *on);
  Point2 p;
  std::optional<Vec2> normal;  // the leg's normal at p, exact when it can be
  if (const auto* line = std::get_if<LineLeg>(&plan.legs[*best])) {
    p = point_at(*line, nearest.at);
    const Vec2 d = line->to - line->from;
    normal = exact_unit(Vec2{-d.y, d.x});
    if (!normal) normal = rational_direction(-to_double(d.y), to_double(d.x));
  }
  if (const auto* arc = std::get_if<ArcLeg>(&plan.legs[*best])) {
    p = point_at(*arc, nearest.at);
    normal = exact_unit(p - arc->center);
    if (!normal) normal = rational_direction(to_double(p.x - arc->center.x), to_double(p.y - arc->center.y));
  }
  Vec2 n = nearest.beside ? *normal : rational_direction(to_double(x.x - p.x), to_double(x.y - p.y));
  if (dot(x - p, n) < 0) n = Vec2{-n.x, -n.y};
  // Far enough that x lies f/2 - margin ahead of the tip's square centre.
  const Rational reach = ceil_centimetres(std::max(Rational(0), Rational(nearest.distance) - f / 2) + margin);
  const Spur spur{nearest.at, p, p + reach * n, reach, std::nullopt};
  return std::make_pair(*best, spur);
}

}  // namespace

std::optional<Rational> spur_reach(const Plan& plan, const Rational& f, const Point2& point, const Rational& margin) {
  if (const auto spur = spur_of(plan, f, point, margin)) return spur->second.reach;
  return std::nullopt;
}

namespace {

/// The plan with spurs[i] flown from leg i.
Plan with_spurs(const Plan& plan, const std::vector<std::vector<Spur>>& spurs) {
  Plan out = plan;
  out.legs.clear();
  out.roles.clear();
  for (std::size_t i = 0; i < plan.legs.size(); ++i) {
    const LegRole role = i < plan.roles.size() ? plan.roles[i] : LegRole::transit;
    if (spurs[i].empty()) {
      out.legs.push_back(plan.legs[i]);
      out.roles.push_back(role);
    } else if (const auto* line = std::get_if<LineLeg>(&plan.legs[i])) {
      split_with_spurs(*line, spurs[i], role, out.legs, out.roles);
    } else {
      split_with_spurs(std::get<ArcLeg>(plan.legs[i]), spurs[i], role, out.legs, out.roles);
    }
  }
  if (plan.roles.empty()) out.roles.clear();
  return out;
}

}  // namespace

Plan add_spurs_toward(const Plan& plan, const Rational& f, const std::vector<Point2>& points, const Rational& margin) {
  std::vector<std::vector<Spur>> spurs(plan.legs.size());
  bool any = false;
  for (const Point2& x : points) {
    if (const auto spur = spur_of(plan, f, x, margin)) {
      spurs[spur->first].push_back(spur->second);
      any = true;
    }
  }
  return any ? with_spurs(plan, spurs) : plan;
}

std::optional<Rational> spur_reach(const Plan& plan, const Rational& f, const Point2& point, const Rational& margin,
                                   const SpurAllowed& allowed, SpurShapes shapes) {
  if (const auto spur = spur_of(plan, f, point, margin, &allowed, shapes)) return spur->second.reach;
  return std::nullopt;
}

std::optional<Plan> add_spur_toward(const Plan& plan, const Rational& f, const Point2& point, const Rational& margin,
                                    const SpurAllowed& allowed, SpurShapes shapes) {
  const auto spur = spur_of(plan, f, point, margin, &allowed, shapes);
  if (!spur) return std::nullopt;
  std::vector<std::vector<Spur>> spurs(plan.legs.size());
  spurs[spur->first].push_back(spur->second);
  return with_spurs(plan, spurs);
}

}  // namespace clm
