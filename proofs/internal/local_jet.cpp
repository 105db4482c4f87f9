#include "proofs/internal/local_jet.h"

#include "geometry/rotation.h"
#include "geometry/tolerances.h"

#include <algorithm>

namespace clm {

namespace {

Rational magnitude(const Interval& x) { return std::max(abs(x.lo_rational()), abs(x.hi_rational())); }

/// A short rational within kCoefficientRelativeSlack (relative) of x: coefficients of the
/// bounding half-planes stay small, and the rounding goes into the bound.
Rational short_rational_near(const Interval& x) {
  const Rational slack = (magnitude(x) + 1) * tolerance::kCoefficientRelativeSlack;
  return simplest_rational_between(x.lo_rational() - slack, x.hi_rational() + slack);
}

/// Of two enclosures of nonnegative numbers, the one with the smaller upper
/// end: a valid upper bound of their minimum, which is all the callers use.
Interval min_of(const Interval& x, const Interval& y) { return x.hi_rational() <= y.hi_rational() ? x : y; }

/// An enclosure of |x|.
Interval abs_of(const Interval& x) {
  const Rational lo = x.lo_rational(), hi = x.hi_rational();
  if (lo >= 0) return x;
  if (hi <= 0) return Interval(-hi, -lo);
  return Interval(Rational(0), std::max(Rational(-lo), hi));
}

Vec2 half_extent(const Box& box) { return {(box.hi.x - box.lo.x) / 2, (box.hi.y - box.lo.y) / 2}; }

}  // namespace

LocalJet& LocalJet::operator+=(const LocalJet& o) {
  value += o.value;
  dx += o.dx;
  dy += o.dy;
  hessian += o.hessian;
  hxx += o.hxx;
  hxy += o.hxy;
  hyy += o.hyy;
  return *this;
}

LocalJet operator-(LocalJet a, const LocalJet& b) { return a += Interval(Rational(-1)) * b; }

LocalJet operator*(const Interval& k, const LocalJet& g) {
  return {k * g.value, k * g.dx, k * g.dy, magnitude(k) * g.hessian, k * g.hxx, k * g.hxy, k * g.hyy};
}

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

namespace {

/// x - center over the box, by coordinate, and |x - center|^4 there.
struct Offsets {
  Interval qx, qy;
  Interval r4;
};

Offsets offsets_over(const Box& box, const Point2& center) {
  const auto [nearest, farthest] = squared_distance_range(box, center);
  return {Interval(box.lo.x - center.x, box.hi.x - center.x), Interval(box.lo.y - center.y, box.hi.y - center.y),
          Interval(nearest * nearest, farthest * farthest)};
}

}  // namespace

Point2 box_center(const Box& box) { return {(box.lo.x + box.hi.x) / 2, (box.lo.y + box.hi.y) / 2}; }

LocalJet constant_jet(const Interval& value) { return {value, Interval(), Interval(), 0, {}, {}, {}}; }

LocalJet linear_jet(const Box& box, const Vec2& gradient, const Point2& origin) {
  return {Interval(dot(gradient, box_center(box) - origin)), Interval(gradient.x), Interval(gradient.y), 0, {}, {}, {}};
}

std::optional<LocalJet> angle_jet(const Box& box, const Point2& center, const Vec2& zero, bool ccw) {
  const Rational nearest = squared_distance_range(box, center).first;
  if (nearest <= 0) return std::nullopt;
  const Vec2 q = box_center(box) - center;
  const Interval sign(Rational(ccw ? 1 : -1));
  const Interval r2(squared_length(q));
  // d(angle)/dx = (-q_y, q_x) / |q|^2; the Hessian has eigenvalues +-1/|q|^2
  // and entries (2 q_x q_y, q_y^2 - q_x^2, -2 q_x q_y) / |q|^4.
  const auto [qx, qy, r4] = offsets_over(box, center);
  const Interval two(Rational(2));
  return LocalJet{sign * atan2(Interval(cross(zero, q)), Interval(dot(zero, q))),
                  sign * Interval(-q.y) / r2,
                  sign * Interval(q.x) / r2,
                  1 / nearest,
                  sign * two * qx * qy / r4,
                  sign * (qy * qy - qx * qx) / r4,
                  Interval(Rational(-1)) * sign * two * qx * qy / r4};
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
  // Hessian of h(|x|): h'' along the radius, h'/r across it, so its entries
  // are h'' q q^T / r^2 + (h'/r) (I - q q^T / r^2).
  const Interval across = *slope_range / r_range;
  const Rational hessian = std::max(magnitude(*bend_range), magnitude(across));
  const auto [qx, qy, r4] = offsets_over(box, center);
  const Interval r2_range(nearest, farthest);
  const Interval xx = qx * qx / r2_range, xy = qx * qy / r2_range, yy = qy * qy / r2_range;
  const Interval one(Rational(1));
  return LocalJet{*value,
                  *slope * Interval(q.x) / r,
                  *slope * Interval(q.y) / r,
                  hessian,
                  *bend_range * xx + across * (one - xx),
                  (*bend_range - across) * xy,
                  *bend_range * yy + across * (one - yy)};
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
  // L(x) = a x + b y + c0 = v + (a, b).d and |g(x) - L(x)| <= fixed +
  // |d^T Hess d| / 2 on the box, d = x - c.
  const Rational fixed = magnitude(g.value - Interval(v)) + magnitude(g.dx - Interval(a)) * e.x + magnitude(g.dy - Interval(b)) * e.y;
  if (a == 0 && b == 0) {
    const Rational slack = fixed + g.hessian * squared_length(e) / 2;
    return {{0, 0, v - slack}, {0, 0, v + slack}};
  }
  // The line's unit normal n and direction t.
  const Interval norm = sqrt(Interval(a * a + b * b));
  const Interval nx = Interval(a) / norm, ny = Interval(b) / norm, tx = -ny, ty = nx;
  const Interval two(Rational(2)), ex(e.x), ey(e.y);
  const Interval htt(magnitude(tx * tx * g.hxx + two * tx * ty * g.hxy + ty * ty * g.hyy));
  const Interval htn(magnitude(tx * nx * g.hxx + (tx * ny + ty * nx) * g.hxy + ty * ny * g.hyy));
  const Interval hnn(magnitude(nx * nx * g.hxx + two * nx * ny * g.hxy + ny * ny * g.hyy));
  const Interval ax = abs_of(tx), ay = abs_of(ty), bx = abs_of(nx), by = abs_of(ny);
  // The remainder's bound where |d.n| <= off on the box: there |d.t| <= along,
  // from |d_x| <= e_x and |d_y| <= e_y (|(d.t) t_x| <= |d_x| + |(d.n) n_x|).
  // Only upper ends count below: every quantity is nonnegative, and a
  // quotient's upper end divides by the divisor's lower one.
  const auto remainder_within = [&](const Interval& off) -> Rational {
    Interval along = ex * ax + ey * ay;
    if (!ax.contains(0)) along = min_of(along, (ex + off * bx) / ax);
    if (!ay.contains(0)) along = min_of(along, (ey + off * by) / ay);
    const Interval isotropic = Interval(g.hessian) * min_of(Interval(squared_length(e)), along * along + off * off);
    const Interval oriented = htt * along * along + two * htn * along * off + hnn * off * off;
    return fixed + (min_of(isotropic, oriented) / two).hi_rational();
  };
  // Slack s: {L >= s} implies g >= 0 and g >= 0 implies {L >= -s} on the box
  // when the remainder is at most s wherever |L| <= s_max, s_max its bound
  // over the whole box: points with |L| > s_max are decided by L alone, and
  // in the strip |L| <= s_max a remainder below s is what the two
  // implications need. In the strip |d.n| = |L - v| / |(a, b)| <= (s_max +
  // |v|) / |(a, b)|, so s is the bound there; repeated with the narrower
  // strip it gives.
  const Interval box_off = ex * bx + ey * by;
  Rational slack = remainder_within(box_off);
  for (int round = 0; round < 2; ++round) {
    const Interval off = min_of(box_off, (Interval(slack) + Interval(abs(v))) / norm);
    slack = std::min(slack, remainder_within(off));
  }
  const Rational rounded = simplest_rational_between(
      slack, slack * (1 + tolerance::kSlackRoundingRelative) + tolerance::kCoefficientRelativeSlack);
  return {{a, b, c0 - rounded}, {a, b, c0 + rounded}};
}

}  // namespace clm
