#include "proofs/internal/local_jet.h"

#include "geometry/rotation.h"

#include <algorithm>

namespace clm {

namespace {

Rational magnitude(const Interval& x) { return std::max(abs(x.lo_rational()), abs(x.hi_rational())); }

/// A short rational within about 1e-12 (relative) of x: coefficients of the
/// bounding half-planes stay small, and the rounding goes into the bound.
Rational short_rational_near(const Interval& x) {
  const Rational slack = (magnitude(x) + 1) / Rational(1000000000000LL);
  return simplest_rational_between(x.lo_rational() - slack, x.hi_rational() + slack);
}

Vec2 half_extent(const Box& box) { return {(box.hi.x - box.lo.x) / 2, (box.hi.y - box.lo.y) / 2}; }

}  // namespace

LocalJet& LocalJet::operator+=(const LocalJet& o) {
  value += o.value;
  dx += o.dx;
  dy += o.dy;
  hessian += o.hessian;
  return *this;
}

LocalJet operator-(LocalJet a, const LocalJet& b) { return a += Interval(Rational(-1)) * b; }

LocalJet operator*(const Interval& k, const LocalJet& g) { return {k * g.value, k * g.dx, k * g.dy, magnitude(k) * g.hessian}; }

std::pair<Rational, Rational> squared_distance_range(const Box& box, const Point2& p) {
  const auto gap = [](const Rational& lo, const Rational& hi, const Rational& x) {
    return std::max({Rational(lo - x), Rational(x - hi), Rational(0)});
  };
  const auto reach = [](const Rational& lo, const Rational& hi, const Rational& x) {
    return std::max(Rational(abs(x - lo)), Rational(abs(hi - x)));
  };
  const Rational nx = gap(box.lo.x, box.hi.x, p.x), ny = gap(box.lo.y, box.hi.y, p.y);
  const Rational fx = reach(box.lo.x, box.hi.x, p.x), fy = reach(box.lo.y, box.hi.y, p.y);
  return {nx * nx + ny * ny, fx * fx + fy * fy};
}

Point2 box_center(const Box& box) { return {(box.lo.x + box.hi.x) / 2, (box.lo.y + box.hi.y) / 2}; }

LocalJet constant_jet(const Interval& value) { return {value, Interval(), Interval(), 0}; }

LocalJet linear_jet(const Box& box, const Vec2& gradient, const Point2& origin) {
  return {Interval(dot(gradient, box_center(box) - origin)), Interval(gradient.x), Interval(gradient.y), 0};
}

std::optional<LocalJet> angle_jet(const Box& box, const Point2& center, const Vec2& zero, bool ccw) {
  const Rational nearest = squared_distance_range(box, center).first;
  if (nearest <= 0) return std::nullopt;
  const Vec2 q = box_center(box) - center;
  const Interval sign(Rational(ccw ? 1 : -1));
  const Interval r2(squared_length(q));
  // d(angle)/dx = (-q_y, q_x) / |q|^2; the Hessian has eigenvalues +-1/|q|^2.
  return LocalJet{sign * atan2(Interval(cross(zero, q)), Interval(dot(zero, q))), sign * Interval(-q.y) / r2,
                  sign * Interval(q.x) / r2, 1 / nearest};
}

std::optional<LocalJet> radial_jet(const Box& box, const Point2& center, const RadialFunction& h) {
  const auto [nearest, farthest] = squared_distance_range(box, center);
  if (nearest <= 0) return std::nullopt;
  const Interval r_range(sqrt(Interval(nearest)).lo_rational(), sqrt(Interval(farthest)).hi_rational());
  const Vec2 q = box_center(box) - center;
  const Interval r = sqrt(Interval(squared_length(q)));
  const auto value = h.value(r), slope = h.first(r);
  const auto slope_range = h.first(r_range), bend_range = h.second(r_range);
  if (!value || !slope || !slope_range || !bend_range) return std::nullopt;
  // Hessian of h(|x|): h'' along the radius, h'/r across it.
  const Rational hessian = std::max(magnitude(*bend_range), magnitude(*slope_range / r_range));
  return LocalJet{*value, *slope * Interval(q.x) / r, *slope * Interval(q.y) / r, hessian};
}

namespace {

/// Shared by asin(a/r) and acos(k/r): both have |h'| = c / (r sqrt(r^2 - c^2))
/// and |h''| = c (2 r^2 - c^2) / (r^2 (r^2 - c^2)^(3/2)), of opposite signs.
RadialFunction inverse_trig_of_ratio(const Rational& c, bool is_asin) {
  const Interval ci(c);
  const auto defined = [ci](const Interval& r) { return (r - ci).is_certainly_positive(); };
  const Interval sign(Rational(is_asin ? -1 : 1));
  RadialFunction h;
  h.value = [=](const Interval& r) -> std::optional<Interval> {
    if (!defined(r)) return std::nullopt;
    const Interval root = sqrt(r * r - ci * ci);
    return is_asin ? atan(ci / root) : atan(root / ci);
  };
  h.first = [=](const Interval& r) -> std::optional<Interval> {
    if (!defined(r)) return std::nullopt;
    return sign * ci / (r * sqrt(r * r - ci * ci));
  };
  h.second = [=](const Interval& r) -> std::optional<Interval> {
    if (!defined(r)) return std::nullopt;
    const Interval d = r * r - ci * ci;
    return Interval(Rational(-1)) * sign * ci * (Interval(Rational(2)) * r * r - ci * ci) / (r * r * d * sqrt(d));
  };
  return h;
}

}  // namespace

RadialFunction asin_of_ratio(const Rational& a) { return inverse_trig_of_ratio(a, true); }
RadialFunction acos_of_ratio(const Rational& k) { return inverse_trig_of_ratio(k, false); }

HalfPlaneBracket bracket_nonnegative(const LocalJet& g, const Box& box) {
  const Point2 c = box_center(box);
  const Vec2 e = half_extent(box);
  const Rational a = short_rational_near(g.dx), b = short_rational_near(g.dy), v = short_rational_near(g.value);
  const Rational c0 = v - a * c.x - b * c.y;
  // L(x) = a x + b y + c0, and |g(x) - L(x)| <= R(x) = fixed + H |x - c|^2 / 2
  // on the box.
  const Rational fixed = magnitude(g.value - Interval(v)) + magnitude(g.dx - Interval(a)) * e.x + magnitude(g.dy - Interval(b)) * e.y;
  const auto remainder_bound = [&](const Rational& squared_distance) -> Rational { return fixed + g.hessian * squared_distance / 2; };
  // Slack s: {L >= s} implies g >= 0 and g >= 0 implies {L >= -s} on the box
  // when R <= s wherever |L| <= s_max, s_max = max R over the box: points
  // with |L| > s_max are decided by L alone (|g - L| <= s_max there), and in
  // the strip |L| <= s_max, R <= s is what the two implications need. So s is
  // the largest R over the strip's part of the box, at one of that convex
  // polygon's vertices; repeated once with the narrower strip it gives.
  Rational slack = remainder_bound(squared_length(e));
  for (int round = 0; round < 2; ++round) {
    const auto strip = clip_box_vertices(box, {{a, b, c0 + slack}, {-a, -b, slack - c0}});
    Rational farthest = 0;
    for (const auto& p : strip) farthest = std::max(farthest, Rational(squared_length(p - c)));
    slack = std::min(slack, remainder_bound(farthest));
  }
  const Rational rounded = simplest_rational_between(slack, slack * Rational(1000001, 1000000) + Rational(1, 1000000000000LL));
  return {{a, b, c0 - rounded}, {a, b, c0 + rounded}};
}

}  // namespace clm
