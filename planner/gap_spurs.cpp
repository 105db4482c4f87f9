#include "planner/gap_spurs.h"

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
/// and the spur's tip.
struct Spur {
  double at = 0;
  Point2 from;
  Point2 tip;
};

/// The point of `leg` beside x (the foot of the perpendicular from x, or the
/// nearer end), its parameter, and the distance from x to it, in doubles.
struct Foot {
  double at = 0;
  double distance = 0;
};

/// On a line the foot may be an end: a spur there along the normal still
/// holds points up to f/2 beyond it in its square (up to `beyond` here).
std::optional<Foot> foot_on(const LineLeg& leg, const Point2& x, double beyond) {
  const double dx = to_double(leg.to.x - leg.from.x), dy = to_double(leg.to.y - leg.from.y);
  const double l2 = dx * dx + dy * dy;
  if (l2 <= 0) return std::nullopt;
  const double px = to_double(x.x - leg.from.x), py = to_double(x.y - leg.from.y);
  const double along = (px * dx + py * dy) / l2, length = std::sqrt(l2);
  if (std::max(-along, along - 1) * length > beyond) return std::nullopt;
  return Foot{std::clamp(along, 0.0, 1.0), std::abs(px * dy - py * dx) / length};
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
  // Beyond the arc's ends (or at them) the neighbouring leg's end is the foot.
  if (rho <= 0 || a <= 1e-7 || a >= sweep - 1e-7) return std::nullopt;
  return Foot{a, std::abs(std::hypot(vx, vy) - rho)};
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

/// sqrt(q) when it is rational.
std::optional<Rational> rational_sqrt(const Rational& q) {
  const Integer p = boost::multiprecision::numerator(q), r = boost::multiprecision::denominator(q);
  const Integer sp = boost::multiprecision::sqrt(p), sr = boost::multiprecision::sqrt(r);
  if (sp * sp != p || sr * sr != r) return std::nullopt;
  return Rational(sp) / Rational(sr);
}

/// The unit normal of the leg at p, toward x, when it is rational (a line
/// of rational length, an arc of rational radius): a spur along it has a
/// rational length, so its swath stays exact.
std::optional<Vec2> normal_toward(const LineLeg& leg, const Point2&, const Point2& x) {
  const Vec2 d = leg.to - leg.from;
  const auto length = rational_sqrt(squared_length(d));
  if (!length || *length == 0) return std::nullopt;
  Vec2 n{-d.y / *length, d.x / *length};
  if (dot(x - leg.from, n) < 0) n = Vec2{-n.x, -n.y};
  return n;
}

std::optional<Vec2> normal_toward(const ArcLeg& leg, const Point2& p, const Point2& x) {
  const Vec2 r = p - leg.center;
  const auto rho = rational_sqrt(squared_length(r));
  if (!rho || *rho == 0) return std::nullopt;
  Vec2 n{r.x / *rho, r.y / *rho};
  if (dot(x - p, n) < 0) n = Vec2{-n.x, -n.y};
  return n;
}

/// q rounded up to a multiple of 1/100.
Rational ceil_centimetres(const Rational& q) {
  const Rational scaled = q * 100;
  Integer whole = boost::multiprecision::numerator(scaled) / boost::multiprecision::denominator(scaled);
  if (Rational(whole) < scaled) whole += 1;
  return Rational(whole) / 100;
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
    legs.push_back(LineLeg{spur.from, spur.tip});
    legs.push_back(LineLeg{spur.tip, spur.from});
    roles.insert(roles.end(), {LegRole::transit, LegRole::transit});
  }
  if (rest.from != rest.to) {
    legs.push_back(rest);
    roles.push_back(role);
  }
}

}  // namespace

Plan add_spurs_toward(const Plan& plan, const Rational& f, const std::vector<Point2>& points, const Rational& margin) {
  const double half = to_double(f) / 2, most = to_double(f) / 4;
  std::vector<std::vector<Spur>> spurs(plan.legs.size());
  bool any = false;
  for (const Point2& x : points) {
    std::optional<std::size_t> best;
    Foot nearest;
    for (std::size_t i = 0; i < plan.legs.size(); ++i) {
      std::optional<Foot> foot;
      if (const auto* line = std::get_if<LineLeg>(&plan.legs[i])) foot = foot_on(*line, x, half - to_double(margin));
      if (const auto* arc = std::get_if<ArcLeg>(&plan.legs[i])) foot = foot_on(*arc, x);
      if (foot && (!best || foot->distance < nearest.distance)) best = i, nearest = *foot;
    }
    if (!best || nearest.distance > half + most || nearest.distance <= 0) continue;
    Point2 p;
    std::optional<Vec2> n;
    if (const auto* line = std::get_if<LineLeg>(&plan.legs[*best])) p = point_at(*line, nearest.at), n = normal_toward(*line, p, x);
    if (const auto* arc = std::get_if<ArcLeg>(&plan.legs[*best])) p = point_at(*arc, nearest.at), n = normal_toward(*arc, p, x);
    if (!n) continue;
    // Far enough that x lies f/2 - margin ahead of the tip's square centre.
    const Rational reach = ceil_centimetres(std::max(Rational(0), Rational(nearest.distance) - f / 2) + margin);
    spurs[*best].push_back(Spur{nearest.at, p, p + reach * *n});
    any = true;
  }
  if (!any) return plan;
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

}  // namespace clm
