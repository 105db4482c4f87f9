#include "proofs/worst_case.h"

namespace clm {

Rational straight_plan_length(const Rational& w, const Rational& f, const Rational& periods) {
  return (periods + 1) * (w - f) + periods * f;
}

Interval chord_spacing_angle(const Rational& w, const Rational& f) {
  // 2 asin(x) = 2 atan(x / sqrt(1 - x^2)) with x = f/(2w) < 1/2.
  const Interval x(f / (2 * w));
  return Interval(Rational(2)) * atan(x / sqrt(Interval(Rational(1)) - x * x));
}

Interval alternating_arcs_period_ratio(const Rational& w, const Rational& f, const Interval& delta) {
  return (Interval(w - f) + Interval(w - f / 2) * delta) / (Interval(w / 2) * delta);
}

Interval alternating_arcs_plan_length(const Rational& w, const Rational& f, const Rational& n, const Interval& delta) {
  return Interval((n + 1) * (w - f)) + Interval(n * (w - f / 2)) * delta;
}

Interval single_arc_period_ratio(const Rational& w, const Rational& f, const Interval& delta) {
  return Interval(Rational(1)) + Interval(2 * (w - f)) / (Interval(w) * delta);
}

Interval single_arc_plan_length(const Rational& w, const Rational& f, const Rational& n, const Interval& delta) {
  return Interval((n + 1) * (w - f)) + Interval(n / 2 * w) * delta;
}

}  // namespace clm
