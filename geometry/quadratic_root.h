#pragma once
/// \file Exact real roots of quadratics with rational coefficients, as
/// numbers p + q sqrt(D): compared exactly with rationals, enclosed by
/// certified intervals.

#include "geometry/interval.h"
#include "geometry/rational.h"

#include <optional>
#include <vector>

namespace clm {

/// x = p + q sqrt(D), D >= 0.
struct QuadraticRoot {
  Rational p;
  Rational q = 0;
  Rational D = 0;

  /// True when x is rational (q = 0, or D a rational square).
  bool is_rational() const;
  /// x exactly; precondition: is_rational().
  Rational rational_value() const;
  /// Sign of x - r, exact.
  int compare(const Rational& r) const;
  /// Certified enclosure of x.
  Interval enclosure() const;
};

/// Real roots of a x^2 + b x + c, ascending and distinct; none when the
/// polynomial is constant.
std::vector<QuadraticRoot> real_roots(const Rational& a, const Rational& b, const Rational& c);

/// sqrt(x) when x is the square of a rational.
std::optional<Rational> exact_sqrt(const Rational& x);

/// v / |v| when |v| is a nonzero rational (a direction legs can be flown
/// along with rational lengths).
std::optional<Vec2> exact_unit(const Vec2& v);

}  // namespace clm
