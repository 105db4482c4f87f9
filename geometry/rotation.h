#pragma once
/// \file Rational rotations: (cos, sin) pairs with cos^2 + sin^2 = 1 exactly,
/// parametrised by t = tan(theta/2), and the snapping of decimal
/// angles to them.

#include "geometry/interval.h"
#include "geometry/rational.h"

namespace clm {

/// A rotation by an angle whose cosine and sine are rational.
struct Rotation {
  Rational cos = 1;
  Rational sin = 0;

  /// Rotation by theta with tan(theta/2) = t: cos = (1-t^2)/(1+t^2),
  /// sin = 2t/(1+t^2). Every rational rotation but the half turn is one.
  static Rotation from_tan_half(const Rational& t);
  /// Rotation by k quarter turns (exact).
  static Rotation quarter_turns(int k);

  Vec2 apply(const Vec2& v) const { return {cos * v.x - sin * v.y, sin * v.x + cos * v.y}; }
  Rotation inverse() const { return {cos, -sin}; }
  friend Rotation operator*(const Rotation& a, const Rotation& b) {
    return {a.cos * b.cos - a.sin * b.sin, a.sin * b.cos + a.cos * b.sin};
  }
  friend bool operator==(const Rotation&, const Rotation&) = default;

  /// The angle in (-pi, pi], certified.
  Interval angle() const;
};


/// The simplest rational (least denominator, then least magnitude) in the
/// closed interval [lo, hi], lo <= hi (continued fractions).
Rational simplest_rational_between(const Rational& lo, const Rational& hi);

/// tan(theta/2) of least denominator with |theta' - theta| <= 1e-12 rad,
/// theta = degrees * pi / 180 in (0, 180) degrees.
Rational snap_tan_half(const Rational& degrees);

/// Rotation for a heading given in degrees (any value): reduced to a quarter
/// turn plus a remainder in [-45, 45] degrees, the remainder snapped by
/// snap_tan_half, so the result is within 1e-12 rad of the request.
Rotation snap_heading(const Rational& degrees);

/// Which side of an uncertain angle a bracketing rotation lies on.
enum class AngleSide { at_most, at_least };

/// A rational rotation by an angle within `tolerance` (radians, > 0) of every
/// value in `angle` (>= 0), no more than all of them (`at_most`) or no less
/// than all of them: for bracketing transcendental positions on arcs.
Rotation rotation_bracket(const Interval& angle, AngleSide side, const Rational& tolerance);

/// Degrees to radians, certified.
Interval degrees_to_radians(const Rational& degrees);

}  // namespace clm
