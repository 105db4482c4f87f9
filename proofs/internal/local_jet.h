#pragma once
/// \file Smooth functions of the plane near a box, known well enough to bound
/// them by half-planes: certified value and gradient at the box centre, a
/// bound on the Hessian's spectral norm over the whole box and enclosures of
/// its entries there. By Taylor's theorem g(x) - g(c) - grad g(c).(x - c) =
/// d^T Hess(xi) d / 2 for d = x - c and some xi between c and x (the box is
/// convex), so it is at most H |d|^2 / 2, and at most
/// (|t^T Hess t| a^2 + 2 |t^T Hess n| a b + |n^T Hess n| b^2) / 2 for
/// |d.t| <= a, |d.n| <= b along any orthonormal t, n.

#include "geometry/corridor.h"
#include "geometry/half_plane.h"

#include <functional>
#include <optional>

namespace clm {

struct LocalJet {
  Interval value;  ///< g at the box centre
  Interval dx;     ///< dg/dx at the centre
  Interval dy;     ///< dg/dy at the centre
  Rational hessian = 0;  ///< upper bound of |Hessian of g| (spectral norm) on the box
  Interval hxx, hxy, hyy;  ///< the Hessian's entries, enclosed over the box

  LocalJet& operator+=(const LocalJet& o);
  friend LocalJet operator+(LocalJet a, const LocalJet& b) { return a += b; }
  friend LocalJet operator-(LocalJet a, const LocalJet& b);
  /// k times the jet (k may be an enclosure).
  friend LocalJet operator*(const Interval& k, const LocalJet& g);
};

Point2 box_center(const Box& box);
/// Squared distances from p to the nearest and the farthest point of the box.
std::pair<Rational, Rational> squared_distance_range(const Box& box, const Point2& p);

/// A constant.
LocalJet constant_jet(const Interval& value);
/// x -> gradient . (x - origin): exact and affine.
LocalJet linear_jet(const Box& box, const Vec2& gradient, const Point2& origin);

/// The angle of x - center measured from the direction `zero`,
/// counter-clockwise when ccw (clockwise otherwise), on the branch through
/// (-pi, pi] at the box centre. Nothing when the box contains the centre.
std::optional<LocalJet> angle_jet(const Box& box, const Point2& center, const Vec2& zero, bool ccw);

/// A function h of the distance r = |x - center|: given enclosures of h(r),
/// h'(r) and h''(r) for r in an interval, the jet of x -> h(|x - center|).
/// Nothing when the box contains the centre or h is not defined on it.
struct RadialFunction {
  std::function<std::optional<Interval>(const Interval& r)> value, first, second;
};
std::optional<LocalJet> radial_jet(const Box& box, const Point2& center, const RadialFunction& h);

/// asin(a / r) (r > a > 0) and acos(k / r) (r > k > 0).
RadialFunction asin_of_ratio(const Rational& a);
RadialFunction acos_of_ratio(const Rational& k);

/// Half-planes bracketing {g >= 0} on the box: `inner` implies g >= 0,
/// g >= 0 implies `outer`.
struct HalfPlaneBracket {
  HalfPlane inner;
  HalfPlane outer;
};
HalfPlaneBracket bracket_nonnegative(const LocalJet& g, const Box& box);

}  // namespace clm
