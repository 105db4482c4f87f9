#include "geometry/swath.h"

#include "geometry/quadratic_root.h"

namespace clm {

namespace {

/// Intersection of the lines {x : (x - c).e0 = d} and {x : (x - c).e1 = d}
/// (e0, e1 unit, not parallel).
Point2 meet(const Point2& c, const Vec2& e0, const Vec2& e1, const Rational& d) {
  // Solve [e0; e1] y = [d; d] for y = x - c by Cramer's rule.
  const Rational det = cross(e0, e1);
  const Vec2 y{d * (e1.y - e0.y) / det, d * (e0.x - e1.x) / det};
  return c + y;
}

/// Swath of a counter-clockwise arc of radius R >= h = f/2 from unit
/// direction e0 to e1, turning at most a quarter turn.
///
/// Derivation. In polar coordinates (r, psi) about the centre, a point is in
/// the square at angle u iff R - h <= r cos(psi - u) <= R + h and
/// |r sin(psi - u)| <= h. Nothing at r < R - h is covered, and every point at
/// R - h <= r <= R + h with psi in [u0, u1] is (take u = psi); beyond the ends
/// the first and last squares bound the union. At R + h < r <= rho, with
/// rho^2 = (R + h)^2 + h^2 (the outer corners), the angles covered are
/// [u0 - b, u1 - a] and [u0 + a, u1 + b], a = acos((R + h)/r),
/// b = asin(h/r): one interval when the turn D = u1 - u0 >= 2a. So the
/// boundary is: trailing side of the first square (P1 -> P2), circle rho
/// (P2 -> P3), leading side of the last square (P3 -> P4), inner side of the
/// last square to its midpoint M1, circle R - h back to M0, inner side of the
/// first square (M0 -> P1). When D < 2 alpha, alpha = atan(h / (R + h)), the
/// two angle intervals part near r = rho: a notch between the outer sides of
/// the two end squares, which meet at X (rational: two rational lines). When
/// R = h the inner circle is the centre itself.
Region quarter_arc_swath(const Point2& c, const Rational& R, const Vec2& e0, const Vec2& e1, const Rational& h) {
  const Vec2 t0 = left_normal(e0), t1 = left_normal(e1);
  const Rational in = R - h, out = R + h;
  const Point2 p1 = c + in * e0 - h * t0, p2 = c + out * e0 - h * t0;
  const Point2 p3 = c + out * e1 + h * t1, p4 = c + in * e1 + h * t1;
  const Point2 q0 = c + out * e0 + h * t0, q1 = c + out * e1 - h * t1;
  const Point2 m0 = c + in * e0, m1 = c + in * e1;
  Loop loop{p1, {}};
  loop.line_to(p2);
  if (cross(q0 - c, q1 - c) < 0) {  // D < 2 alpha: notch between the outer sides
    loop.arc_to(q1, c, true);
    const Point2 x = meet(c, e0, e1, out);
    loop.line_to(x);
    loop.line_to(q0);
    loop.arc_to(p3, c, true);
  } else {
    loop.arc_to(p3, c, true);
  }
  loop.line_to(p4);
  loop.line_to(m1);
  if (in > 0) loop.arc_to(m0, c, false);
  loop.line_to(p1);
  return Region::from_loop(loop);
}

Rational rational_length(const Vec2& v, const char* what) {
  const auto length = exact_sqrt(squared_length(v));
  if (!length) throw UnrepresentableSwath(std::string(what) + " has an irrational length");
  return *length;
}

}  // namespace

namespace {

/// The rectangle from a - h t to b + h t along unit t, 2h wide.
Region oriented_rectangle(const Point2& a, const Point2& b, const Vec2& t, const Rational& h) {
  const Vec2 n = left_normal(t);
  Loop loop{a - h * t - h * n, {}};
  loop.line_to(b + h * t - h * n);
  loop.line_to(b + h * t + h * n);
  loop.line_to(a - h * t + h * n);
  loop.line_to(loop.start);
  return Region::from_loop(loop);
}

}  // namespace

Region footprint_square(const Point2& center, const Vec2& direction, const Rational& f) {
  return oriented_rectangle(center, center, direction, f / 2);
}

Region line_swath(const Point2& a, const Point2& b, const Rational& f) {
  const Rational length = rational_length(b - a, "line leg");
  return oriented_rectangle(a, b, (1 / length) * (b - a), f / 2);
}

Region arc_swath(const Point2& center, const Point2& from, const Point2& to, bool ccw, const Rational& f) {
  // The set of squares does not depend on the direction of flight.
  const Point2& start = ccw ? from : to;
  const Point2& end = ccw ? to : from;
  if (start == end) throw std::invalid_argument("arc_swath: from and to coincide");
  const Rational R = rational_length(start - center, "arc leg radius");
  const Rational h = f / 2;
  if (R < h) throw UnrepresentableSwath("arc leg radius below f/2 (the footprint sweeps over the centre)");
  Vec2 e = (1 / R) * (start - center);
  const Vec2 e_end = (1 / R) * (end - center);
  std::vector<Region> parts;
  // Split at exact quarter turns while more than a quarter turn remains.
  while (!(cross(e, e_end) > 0 && dot(e, e_end) >= 0)) {
    const Vec2 next = left_normal(e);
    parts.push_back(quarter_arc_swath(center, R, e, next, h));
    e = next;
  }
  parts.push_back(quarter_arc_swath(center, R, e, e_end, h));
  return parts.size() == 1 ? parts.front() : Region::join_all(parts);
}

}  // namespace clm
