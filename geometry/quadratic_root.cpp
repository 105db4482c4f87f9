#include "geometry/quadratic_root.h"

namespace clm {

namespace {

int sign(const Rational& x) { return x > 0 ? 1 : (x < 0 ? -1 : 0); }

std::optional<Integer> exact_isqrt(const Integer& n) {
  if (n < 0) return std::nullopt;
  const Integer r = boost::multiprecision::sqrt(n);
  if (r * r != n) return std::nullopt;
  return r;
}

}  // namespace

std::optional<Rational> exact_sqrt(const Rational& x) {
  const auto num = exact_isqrt(boost::multiprecision::numerator(x));
  const auto den = exact_isqrt(boost::multiprecision::denominator(x));
  if (!num || !den) return std::nullopt;
  return Rational(*num, *den);
}

std::optional<Vec2> exact_unit(const Vec2& v) {
  const auto length = exact_sqrt(squared_length(v));
  if (!length || *length == 0) return std::nullopt;
  return Vec2{v.x / *length, v.y / *length};
}

bool QuadraticRoot::is_rational() const { return q == 0 || D == 0 || exact_sqrt(D).has_value(); }

Rational QuadraticRoot::rational_value() const {
  if (q == 0 || D == 0) return p;
  return p + q * *exact_sqrt(D);
}

int QuadraticRoot::compare(const Rational& r) const {
  const Rational u = p - r;
  const int sq = D == 0 ? 0 : sign(q);
  if (sq == 0) return sign(u);
  if (u == 0 || sign(u) == sq) return sq;
  // Opposite signs: the larger magnitude wins.
  const Rational lhs = u * u, rhs = q * q * D;
  if (lhs > rhs) return sign(u);
  if (lhs < rhs) return sq;
  return 0;
}

Interval QuadraticRoot::enclosure() const {
  if (q == 0 || D == 0) return Interval(p);
  return Interval(p) + Interval(q) * sqrt(Interval(D));
}

std::vector<QuadraticRoot> real_roots(const Rational& a, const Rational& b, const Rational& c) {
  if (a == 0) {
    if (b == 0) return {};
    return {QuadraticRoot{-c / b}};
  }
  const Rational disc = b * b - 4 * a * c;
  if (disc < 0) return {};
  const Rational p = -b / (2 * a);
  if (disc == 0) return {QuadraticRoot{p}};
  const Rational q = 1 / (2 * (a > 0 ? a : Rational(-a)));
  return {QuadraticRoot{p, -q, disc}, QuadraticRoot{p, q, disc}};
}

}  // namespace clm
