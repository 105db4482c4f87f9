#include "proofs/internal/timely_bounds.h"

#include "geometry/quadratic_root.h"

namespace clm {

namespace {

/// Cover time by the leading edge on a line leg from `from` in unit
/// direction u: t_s + ((x - from).u - f/2) / v.
LocalJet line_cover_time(const LineLeg& line, const Interval& start, const Rational& v, const Rational& f, const Box& box) {
  const Rational length = *exact_sqrt(squared_length(line.to - line.from));
  const Vec2 u = (1 / (length * v)) * (line.to - line.from);
  return constant_jet(start - Interval(f / (2 * v))) + linear_jet(box, u, line.from);
}

/// Cover time on an arc leg of radius rho about c: the UAV at angle psi
/// (from its start, in its direction) covers x = c + r (cos phi, sin phi)
/// first when phi - psi = chi(r), the least angle at which x is inside the
/// square: chi = asin(f / 2r) where the leading edge arrives first (r >= r_in)
/// and acos((rho - f/2) / r) where the inner side does (r <= r_in), with
/// r_in^2 = (rho - f/2)^2 + f^2/4. So tau_2 = t_s + rho (phi - chi(r)) / v.
std::optional<LocalJet> arc_cover_time(const ArcLeg& arc, const Interval& start, const Rational& v, const Rational& f,
                                       const Box& box) {
  const auto rho = exact_sqrt(squared_length(arc.from - arc.center));
  if (!rho) return std::nullopt;
  const Rational inner_side = *rho - f / 2;
  // Beyond a quarter turn the angle's branch could wrap over the swath.
  if (inner_side <= 0 || !(arc_angle(arc).hi_rational() < Rational(3, 2))) return std::nullopt;
  const Rational r_in2 = inner_side * inner_side + f * f / 4;
  const auto phi = angle_jet(box, arc.center, arc.from - arc.center, arc.ccw);
  if (!phi) return std::nullopt;
  const auto [nearest, farthest] = squared_distance_range(box, arc.center);
  std::optional<LocalJet> chi;
  if (nearest >= r_in2) chi = radial_jet(box, arc.center, asin_of_ratio(f / 2));
  else if (farthest <= r_in2) chi = radial_jet(box, arc.center, acos_of_ratio(inner_side));
  if (!chi) return std::nullopt;
  return constant_jet(start) + Interval(*rho / v) * (*phi - *chi);
}

}  // namespace

std::optional<std::vector<HalfPlaneBracket>> timely_bounds(const Leg& leg, const Interval& start, const Rational& v,
                                                           const Rational& f, const LocalJet& expiry, const Box& box) {
  std::optional<LocalJet> cover;
  if (const auto* line = std::get_if<LineLeg>(&leg)) {
    cover = line_cover_time(*line, start, v, f, box);
  } else if (const auto* arc = std::get_if<ArcLeg>(&leg)) {
    cover = arc_cover_time(*arc, start, v, f, box);
  }
  if (!cover) return std::nullopt;
  return std::vector<HalfPlaneBracket>{bracket_nonnegative(expiry - constant_jet(start), box),
                                       bracket_nonnegative(expiry - *cover, box)};
}

}  // namespace clm
