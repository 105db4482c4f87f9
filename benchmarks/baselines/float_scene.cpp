#include "baselines/float_scene.h"

#include "planner/timeline.h"

#include <algorithm>
#include <cmath>

namespace clm::baseline {

namespace {

double dbl(const Rational& q) { return q.convert_to<double>(); }
XY dbl(const Point2& p) { return {dbl(p.x), dbl(p.y)}; }
double norm(const XY& v) { return std::hypot(v.x, v.y); }

}  // namespace

FloatScene::FloatScene(const Scenario& scenario, const Plan& plan)
    : w(dbl(scenario.w)), f(dbl(scenario.f)), v_gv(dbl(scenario.v_gv)), v_uav(dbl(scenario.v_uav)), t0(f / v_gv),
      d(scenario.path.length().approx()) {
  const Path& path = scenario.path;
  for (std::size_t i = 0; i < path.piece_count(); ++i) {
    FloatPiece piece;
    const Frame& start = path.junction(i);
    piece.p = dbl(start.point);
    piece.t = dbl(start.tangent);
    piece.length = path.piece_length(i).approx();
    piece.s0 = path.arc_length_at({i, 0}).approx();
    if (path.is_arc(i)) {
      const ArcPiece& arc = path.arc(i);
      piece.is_arc = true;
      piece.c = dbl(path.arc_center(i));
      piece.radius = dbl(arc.radius);
      piece.angle = 2 * std::atan(dbl(arc.tan_half));
      piece.sign = arc.turn == Turn::left ? 1 : -1;
    }
    pieces.push_back(piece);
  }
  const UavTimeline timeline = uav_timeline(plan, scenario);
  for (std::size_t i = 0; i < plan.legs.size(); ++i) {
    FloatLeg leg;
    leg.start = timeline.legs[i].start.approx();
    leg.length = leg_length(plan.legs[i]).approx();
    if (const auto* line = std::get_if<LineLeg>(&plan.legs[i])) {
      leg.a = dbl(line->from);
      leg.b = dbl(line->to);
    } else if (const auto* arc = std::get_if<ArcLeg>(&plan.legs[i])) {
      leg.is_arc = true;
      leg.c = dbl(arc->center);
      leg.a = dbl(arc->from);
      leg.rho = std::hypot(leg.a.x - leg.c.x, leg.a.y - leg.c.y);
      leg.psi0 = std::atan2(leg.a.y - leg.c.y, leg.a.x - leg.c.x);
      leg.angle = arc_angle(*arc).approx();
      leg.sign = arc->ccw ? 1 : -1;
    } else {
      continue;  // hovers map nothing new
    }
    legs.push_back(leg);
  }
}

std::optional<double> FloatScene::first_arc_length(const XY& x) const {
  for (const auto& piece : pieces) {
    if (!piece.is_arc) {
      const double along = (x.x - piece.p.x) * piece.t.x + (x.y - piece.p.y) * piece.t.y;
      const double across = -(x.x - piece.p.x) * piece.t.y + (x.y - piece.p.y) * piece.t.x;
      if (along >= 0 && along <= piece.length && std::abs(across) <= w / 2) return piece.s0 + along;
      continue;
    }
    const XY q{x.x - piece.c.x, x.y - piece.c.y}, u{piece.p.x - piece.c.x, piece.p.y - piece.c.y};
    const double r = norm(q);
    if (std::abs(r - piece.radius) > w / 2) continue;
    const double phi = piece.sign * std::atan2(u.x * q.y - u.y * q.x, u.x * q.x + u.y * q.y);
    if (phi >= 0 && phi <= piece.angle) return piece.s0 + piece.radius * phi;
  }
  return std::nullopt;
}

Pose FloatScene::pose(const FloatLeg& leg, double q) const {
  if (!leg.is_arc) {
    const XY t{(leg.b.x - leg.a.x) / leg.length, (leg.b.y - leg.a.y) / leg.length};
    return {{leg.a.x + q * t.x, leg.a.y + q * t.y}, t};
  }
  const double psi = leg.psi0 + leg.sign * q / leg.rho;
  return {{leg.c.x + leg.rho * std::cos(psi), leg.c.y + leg.rho * std::sin(psi)},
          {-leg.sign * std::sin(psi), leg.sign * std::cos(psi)}};
}

XY FloatScene::at(std::size_t i, double s, double offset) const {
  const FloatPiece& piece = pieces[i];
  const double local = s - piece.s0;
  if (!piece.is_arc) {
    return {piece.p.x + local * piece.t.x - offset * piece.t.y, piece.p.y + local * piece.t.y + offset * piece.t.x};
  }
  const XY u{(piece.p.x - piece.c.x) / piece.radius, (piece.p.y - piece.c.y) / piece.radius};
  const double phi = piece.sign * local / piece.radius;
  const XY dir{u.x * std::cos(phi) - u.y * std::sin(phi), u.x * std::sin(phi) + u.y * std::cos(phi)};
  const double r = piece.radius - piece.sign * offset;  // left offsets come closer to a left turn's centre
  return {piece.c.x + r * dir.x, piece.c.y + r * dir.y};
}

std::pair<XY, XY> FloatScene::bounds() const {
  XY lo{1e300, 1e300}, hi{-1e300, -1e300};
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    for (int k = 0; k <= 256; ++k) {
      const double s = pieces[i].s0 + pieces[i].length * k / 256;
      for (const double o : {-w / 2, w / 2}) {
        const XY p = at(i, s, o);
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
      }
    }
  }
  return {{lo.x - 1, lo.y - 1}, {hi.x + 1, hi.y + 1}};
}

}  // namespace clm::baseline
