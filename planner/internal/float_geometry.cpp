#include "planner/internal/float_geometry.h"

#include <algorithm>
#include <cmath>

namespace clm::approx {

namespace {

constexpr double kPi = 3.14159265358979323846;

double to_double(const Rational& q) { return q.convert_to<double>(); }
XY to_xy(const Point2& p) { return {to_double(p.x), to_double(p.y)}; }

/// Angle in (-pi, pi].
double wrapped(double a) {
  while (a > kPi) a -= 2 * kPi;
  while (a <= -kPi) a += 2 * kPi;
  return a;
}

}  // namespace

FloatPath::FloatPath(const Path& path, double w) : w_(w) {
  for (std::size_t i = 0; i < path.piece_count(); ++i) {
    FloatPiece p;
    p.s0 = length_;
    p.start = to_xy(path.junction(i).point);
    p.tangent = to_xy(path.junction(i).tangent);
    p.length = path.piece_length(i).approx();
    if (path.is_arc(i)) {
      p.arc = true;
      p.radius = to_double(path.arc(i).radius);
      p.sign = path.arc(i).turn == Turn::left ? 1 : -1;
      p.center = to_xy(path.arc_center(i));
    }
    length_ += p.length;
    pieces_.push_back(p);
  }
}

std::size_t FloatPath::piece_at(double s) const {
  for (std::size_t i = 0; i + 1 < pieces_.size(); ++i) {
    if (s < pieces_[i].s0 + pieces_[i].length) return i;
  }
  return pieces_.size() - 1;
}

XY FloatPath::point(double s, double a) const {
  const FloatPiece& p = pieces_[piece_at(s)];
  const double u = std::clamp(s - p.s0, 0.0, p.length);
  if (!p.arc) {
    return {p.start.x + u * p.tangent.x - a * p.tangent.y, p.start.y + u * p.tangent.y + a * p.tangent.x};
  }
  // Rotate the start about the centre by sign * u / R; the left normal
  // points to the centre on a left arc.
  const double phi = p.sign * u / p.radius, c = std::cos(phi), sn = std::sin(phi);
  const double ux = p.start.x - p.center.x, uy = p.start.y - p.center.y;
  const XY on{p.center.x + c * ux - sn * uy, p.center.y + sn * ux + c * uy};
  const XY t{c * p.tangent.x - sn * p.tangent.y, sn * p.tangent.x + c * p.tangent.y};
  return {on.x - a * t.y, on.y + a * t.x};
}

XY FloatPath::tangent(double s) const {
  const FloatPiece& p = pieces_[piece_at(s)];
  if (!p.arc) return p.tangent;
  const double phi = p.sign * std::clamp(s - p.s0, 0.0, p.length) / p.radius, c = std::cos(phi), sn = std::sin(phi);
  return {c * p.tangent.x - sn * p.tangent.y, sn * p.tangent.x + c * p.tangent.y};
}

double FloatPath::curvature(double s) const {
  const FloatPiece& p = pieces_[piece_at(s)];
  return p.arc ? p.sign / p.radius : 0.0;
}

std::optional<double> FloatPath::first_arc_length(const XY& x) const {
  for (const auto& p : pieces_) {
    if (!p.arc) {
      const double dx = x.x - p.start.x, dy = x.y - p.start.y;
      const double along = dx * p.tangent.x + dy * p.tangent.y, across = -dx * p.tangent.y + dy * p.tangent.x;
      if (along >= 0 && along <= p.length && std::abs(across) <= w_ / 2) return p.s0 + along;
      continue;
    }
    const double ux = p.start.x - p.center.x, uy = p.start.y - p.center.y, vx = x.x - p.center.x, vy = x.y - p.center.y;
    const double r2 = vx * vx + vy * vy, outer = p.radius + w_ / 2, inner = p.radius - w_ / 2;
    if (r2 > outer * outer || (inner > 0 && r2 < inner * inner)) continue;
    // The centre of a radius-w/2 arc lies on every traversal line of it.
    const double turned = r2 == 0 ? 0 : p.sign * std::atan2(ux * vy - uy * vx, ux * vx + uy * vy);
    if (turned >= 0 && turned * p.radius <= p.length) return p.s0 + p.radius * turned;
  }
  return std::nullopt;
}

FloatLeg line_leg(const XY& from, const XY& to) {
  FloatLeg out;
  out.from = from, out.to = to;
  out.length = std::hypot(to.x - from.x, to.y - from.y);
  return out;
}

FloatLeg arc_leg(const XY& center, const XY& from, const XY& to, bool ccw) {
  FloatLeg out;
  out.arc = true;
  out.center = center, out.from = from, out.to = to;
  const double fx = from.x - center.x, fy = from.y - center.y, ex = to.x - center.x, ey = to.y - center.y;
  out.rho = std::hypot(fx, fy);
  out.psi0 = std::atan2(fy, fx);
  out.sign = ccw ? 1 : -1;
  double turned = out.sign * (std::atan2(ey, ex) - out.psi0);
  while (turned <= 0) turned += 2 * kPi;
  while (turned > 2 * kPi) turned -= 2 * kPi;
  out.angle = turned;
  out.length = out.rho * out.angle;
  return out;
}

std::optional<FloatLeg> float_leg(const Leg& leg) {
  if (const auto* line = std::get_if<LineLeg>(&leg)) return line_leg(to_xy(line->from), to_xy(line->to));
  if (const auto* arc = std::get_if<ArcLeg>(&leg)) return arc_leg(to_xy(arc->center), to_xy(arc->from), to_xy(arc->to), arc->ccw);
  return std::nullopt;
}

XY leg_end(const FloatLeg& leg) { return leg.to; }

std::array<double, 4> swath_bounds(const FloatLeg& leg, double f, double margin) {
  const double reach = f / std::sqrt(2.0) + margin;
  double lx = std::min(leg.from.x, leg.to.x), ly = std::min(leg.from.y, leg.to.y);
  double hx = std::max(leg.from.x, leg.to.x), hy = std::max(leg.from.y, leg.to.y);
  if (leg.arc) {
    // Axis extremes of the circle that the swept angle passes.
    for (int k = -8; k <= 8; ++k) {
      const double a = k * kPi / 2;
      const double along = leg.sign * (a - leg.psi0);
      const double turned = along - 2 * kPi * std::floor(along / (2 * kPi));
      if (turned <= leg.angle) {
        const double x = leg.center.x + leg.rho * std::cos(a), y = leg.center.y + leg.rho * std::sin(a);
        lx = std::min(lx, x), ly = std::min(ly, y), hx = std::max(hx, x), hy = std::max(hy, y);
      }
    }
  }
  return {lx - reach, ly - reach, hx + reach, hy + reach};
}

std::optional<double> first_cover_distance(const FloatLeg& leg, double f, const XY& p) { return LegCoverTest(leg, f)(p); }

LegCoverTest::LegCoverTest(const FloatLeg& leg, double f) : leg_(leg), h_(f / 2) {
  if (!leg.arc && leg.length > 0) ux_ = (leg.to.x - leg.from.x) / leg.length, uy_ = (leg.to.y - leg.from.y) / leg.length;
}

std::optional<double> LegCoverTest::arc_distance(const XY& p) const {
  const FloatLeg& leg = leg_;
  const double h = h_;
  // The square centred at polar angle psi covers p = c + r (cos phi, sin phi)
  // when |r sin(phi - psi)| <= h and rho - h <= r cos(phi - psi) <= rho + h:
  // for rho >= h that is a3 <= |phi - psi| <= m with m = min(asin(h/r),
  // acos((rho - h)/r)) and a3 = acos(min(1, (rho + h)/r)).
  const double vx = p.x - leg.center.x, vy = p.y - leg.center.y, r2 = vx * vx + vy * vy;
  // Outside the ring the squares sweep: never covered (cheap test first).
  const double inner = leg.rho - h, outer2 = (leg.rho + h) * (leg.rho + h) + h * h;
  if (r2 > outer2 || (inner > 0 && r2 < inner * inner)) return std::nullopt;
  const double r = std::sqrt(r2);
  if (r == 0 || leg.rho < h) return std::nullopt;
  const double k_in = (leg.rho - h) / r;
  if (k_in > 1) return std::nullopt;
  const double m = std::min(std::asin(std::min(1.0, h / r)), std::acos(k_in));
  const double a3 = std::acos(std::min(1.0, (leg.rho + h) / r));
  if (a3 > m) return std::nullopt;
  // D - alpha is phi - psi in the direction of travel after turning alpha.
  const double d = wrapped(leg.sign * (std::atan2(vy, vx) - leg.psi0));
  std::optional<double> best;
  for (int k = 0; k <= 1; ++k) {
    const double c = d + 2 * kPi * k;
    for (const auto& [lo, hi] : {std::pair<double, double>{c - m, c - a3}, {c + a3, c + m}}) {
      const double first = std::max(0.0, lo);
      if (first <= hi && first <= leg.angle && (!best || first < *best)) best = first;
    }
  }
  if (!best) return std::nullopt;
  return *best * leg.rho;
}

bool start_square_contains(const FloatLeg& leg, double f, const XY& p) {
  XY heading;
  if (leg.arc) {
    const double rx = (leg.from.x - leg.center.x) / leg.rho, ry = (leg.from.y - leg.center.y) / leg.rho;
    heading = {-leg.sign * ry, leg.sign * rx};
  } else {
    heading = {(leg.to.x - leg.from.x) / leg.length, (leg.to.y - leg.from.y) / leg.length};
  }
  const double dx = p.x - leg.from.x, dy = p.y - leg.from.y;
  return std::abs(dx * heading.x + dy * heading.y) <= f / 2 && std::abs(-dx * heading.y + dy * heading.x) <= f / 2;
}

}  // namespace clm::approx
