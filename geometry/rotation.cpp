#include "geometry/rotation.h"

#include "geometry/input_error.h"
#include "geometry/tolerances.h"

namespace clm {

Rotation Rotation::from_tan_half(const Rational& t) {
  const Rational t2 = t * t;
  return {(1 - t2) / (1 + t2), 2 * t / (1 + t2)};
}

Rotation Rotation::quarter_turns(int k) {
  switch (((k % 4) + 4) % 4) {
    case 0: return {1, 0};
    case 1: return {0, 1};
    case 2: return {-1, 0};
    default: return {0, -1};
  }
}

Interval Rotation::angle() const { return atan2(Interval(sin), Interval(cos)); }

Rational simplest_rational_between(const Rational& lo, const Rational& hi) {
  if (hi < 0) return -simplest_rational_between(-hi, -lo);
  if (lo <= 0) return 0;
  // Classic recursion on the continued fraction: if an integer fits, take
  // the least one; otherwise both share the integer part a and the answer is
  // a + 1 / simplest(1 / (hi - a), 1 / (lo - a)).
  Integer a = boost::multiprecision::numerator(lo) / boost::multiprecision::denominator(lo);
  if (Rational(a) == lo) return lo;
  if (Rational(a + 1) <= hi) return Rational(a + 1);
  const Rational a_q(a);
  return a_q + 1 / simplest_rational_between(1 / (hi - a_q), 1 / (lo - a_q));
}

Interval degrees_to_radians(const Rational& degrees) { return Interval(degrees) * Interval::pi() / Interval(Rational(180)); }

namespace {

/// Simplest t >= 0 with |2 atan(t) - theta| <= kAngleSnapRadians, theta in [0, pi) given
/// in degrees; 0 when the angle is within the tolerance of zero.
Rational simplest_tan_half(const Rational& degrees) {
  const Interval theta = degrees_to_radians(degrees);
  const Interval eps(tolerance::kAngleSnapRadians);
  const Interval two(Rational(2));
  Rational lo = tan((theta - eps) / two).hi_rational();  // at least the true lower end
  const Interval upper = (theta + eps) / two;
  const Interval half_pi = Interval::pi() / two;
  Rational hi = lo;  // lo itself is always admissible
  if (upper.is_certainly_less_than(half_pi)) {
    hi = tan(upper).lo_rational();  // at most the true upper end
  } else if (half_pi.is_certainly_less_than(upper)) {
    hi = 2 * lo + 1;  // theta + eps passes pi: every t >= lo is admissible
  }
  if (lo < 0) lo = 0;
  return simplest_rational_between(lo, hi);
}

}  // namespace

Rational snap_tan_half(const Rational& degrees) {
  if (degrees <= 0 || degrees >= 180) throw InputError("angle_deg", "must lie in (0, 180) after splitting");
  const Rational t = simplest_tan_half(degrees);
  if (t == 0) throw InputError("angle_deg", "turn is within the 1e-12 rad snapping tolerance of zero");
  return t;
}

Rotation rotation_bracket(const Interval& angle, AngleSide side, const Rational& tolerance) {
  // Quarter turns k (exact) plus a remainder r whose tan(r/2) lies in about
  // [-0.42, 1], where tan is tame; then a rational tan(r'/2) on the asked side.
  const Interval quarter = Interval::pi() / Interval(Rational(2));
  const Rational k_q = (angle.lo_rational() / quarter.hi_rational());
  Integer k = boost::multiprecision::numerator(k_q) / boost::multiprecision::denominator(k_q);
  if (k < 0) k = 0;
  const Interval r = angle - Interval(Rational(k)) * quarter;
  // tan(x/2) has slope >= 1/2, so a step of tolerance/4 in t moves the angle
  // by at most tolerance/2.
  const Interval t = tan(r / Interval(Rational(2)));
  const Rational step = tolerance / 4;
  const Rational t_near = side == AngleSide::at_most ? simplest_rational_between(t.lo_rational() - step, t.lo_rational())
                                : simplest_rational_between(t.hi_rational(), t.hi_rational() + step);
  return Rotation::quarter_turns(static_cast<int>(k % 4)) * Rotation::from_tan_half(t_near);
}

Rotation snap_heading(const Rational& degrees) {
  // Reduce to k * 90 + r, r in [-45, 45): k exact, r snapped.
  const Rational shifted = (degrees + 45) / 90;
  Integer k = boost::multiprecision::numerator(shifted) / boost::multiprecision::denominator(shifted);
  if (Rational(k) > shifted) k -= 1;  // floor for negative values
  const Rational r = degrees - 90 * Rational(k);
  const int quarter = static_cast<int>(k % 4);
  Rotation rest;
  if (r > 0) rest = Rotation::from_tan_half(simplest_tan_half(r));
  if (r < 0) rest = Rotation::from_tan_half(simplest_tan_half(-r)).inverse();
  return Rotation::quarter_turns(quarter) * rest;
}

}  // namespace clm
