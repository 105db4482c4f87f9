#include "planner/internal/route.h"

#include "geometry/rotation.h"
#include "planner/clm_planner.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace clm::approx {

namespace {

/// Resolution of snapped positions: metres on a line (1 cm), tan(phi/2) on an arc.
constexpr double kLineResolution = 1e-2;
constexpr double kArcResolution = 1e-9;

Rational rational_of(double x, double resolution) {
  const Rational lo(x - resolution), hi(x + resolution);
  return simplest_rational_between(lo, hi);
}

Point2 point_at(const Path& path, const PathPosition& at, const Rational& offset) {
  const Frame frame = path.frame_at(at);
  return frame.point + offset * frame.normal();
}

Leg reversed(const Leg& leg) {
  if (const auto* line = std::get_if<LineLeg>(&leg)) return LineLeg{line->to, line->from};
  const auto& arc = std::get<ArcLeg>(leg);
  return ArcLeg{arc.center, arc.to, arc.from, !arc.ccw};
}

/// Largest a (1 - cos dphi) over the arcs of [p, q] turning toward `left`.
Rational inner_bulge(const Path& path, const Rational& w, PathPosition p, PathPosition q, bool left) {
  if (q < p) std::swap(p, q);
  Rational out = 0;
  for (std::size_t i = p.piece; i <= q.piece && i < path.piece_count(); ++i) {
    if (!path.is_arc(i)) continue;
    const ArcPiece& arc = path.arc(i);
    if ((arc.turn == Turn::left) != left) continue;
    const Rational a = arc.radius - w / 2;
    if (a <= 0) continue;
    const Rational from = i == p.piece ? p.at : Rational(0);
    const Rational to = i == q.piece ? q.at : path.at_limit(i);
    if (to <= from) continue;
    const Rotation r0 = Rotation::from_tan_half(from), r1 = Rotation::from_tan_half(to);
    const Rational cos_between = r0.cos * r1.cos + r0.sin * r1.sin;
    out = std::max(out, Rational(a * (1 - cos_between)));
  }
  return out;
}

/// An upper bound on a (1 - cos(dphi / 2)) for p and q on one arc turning
/// toward `left` (dphi the angle between them): 1 - cos(x/2) = (1 - cos x)
/// / (2 (1 + cos(x/2))) and cos(x/2) >= cos x on [0, pi]. None when they
/// are on different pieces, or more than a right angle apart.
std::optional<Rational> inner_half_bulge(const Path& path, const Rational& w, const PathPosition& p, const PathPosition& q,
                                         bool left) {
  if (p.piece != q.piece || !path.is_arc(p.piece)) return std::nullopt;
  const ArcPiece& arc = path.arc(p.piece);
  const Rational a = arc.radius - w / 2;
  if ((arc.turn == Turn::left) != left || a <= 0) return std::nullopt;
  const Rotation r0 = Rotation::from_tan_half(p.at), r1 = Rotation::from_tan_half(q.at);
  const Rational c = r0.cos * r1.cos + r0.sin * r1.sin;
  if (c <= 0) return std::nullopt;
  return Rational(a * (1 - c) / (2 * (1 + c)));
}

/// Where the inner edge on one side (the extreme offset) meets the plan's
/// footprints edge on: the positions of across moves ending at that offset
/// (each gets an extension of its own), and the moves along it (whose
/// swaths hold the inner edge between their ends).
struct InnerAnchors {
  std::vector<PathPosition> across;
  std::vector<std::pair<PathPosition, PathPosition>> along;  ///< ordered ends
};

InnerAnchors inner_anchors(const Route& route, const Rational& offset) {
  InnerAnchors out;
  for (std::size_t i = 0; i + 1 < route.stops.size(); ++i) {
    const RouteStop &a = route.stops[i], &b = route.stops[i + 1];
    if (a.at == b.at && a.offset != b.offset && (a.offset == offset || b.offset == offset)) out.across.push_back(a.at);
    if (a.at != b.at && a.offset == offset && b.offset == offset) out.along.push_back(std::minmax(a.at, b.at));
  }
  return out;
}

/// Where `here` is on an arc and the anchor p on the line just before or
/// after it, the line's inner edge between p's reach (f/2 from it: the
/// footprint's) and the junction is also left to the end at `here`: a point
/// u before the junction on that edge (the inner circle's tangent there)
/// lies a (1 - cos phi) + u sin phi short of a rectangle along the radius
/// at angle phi from the junction. This returns the u sin phi part (0 when p
/// reaches the junction). Snapped positions stop a line traversal up to a
/// centimetre short of f/2 before it.
Rational junction_shortfall(const Path& path, const Rational& f, const PathPosition& p, const PathPosition& here) {
  if (!path.is_arc(here.piece) || path.is_arc(p.piece)) return 0;
  const Rotation at_here = Rotation::from_tan_half(here.at);
  Rational u, sin_phi;
  if (p.piece + 1 == here.piece) {  // the line, then the arc
    u = std::get<LinePiece>(path.piece(p.piece)).length - p.at - f / 2;
    sin_phi = at_here.sin;
  } else if (here.piece + 1 == p.piece) {  // the arc, then the line
    u = p.at - f / 2;
    const Rotation at_end = Rotation::from_tan_half(path.at_limit(here.piece));
    sin_phi = at_end.sin * at_here.cos - at_end.cos * at_here.sin;
  } else {
    return 0;
  }
  return u > 0 ? Rational(u * sin_phi) : Rational(0);
}

/// The bulge an across move's end at the extreme offset, at `here`, must
/// cover toward its nearest anchors: its neighbours along the path, not in
/// route order (a lane block flies back, so the traversal flown next may
/// lie far ahead, and one flown long before may be beside it; on a
/// monotone route these are its neighbours in route order). In general the
/// largest bulge toward either. Where both lie on the same arc as `here`,
/// each side needs less:
/// - nothing where a move along the edge spans the gap (its swath holds
///   the inner edge there, as a transfer between two traversals does);
/// - half the gap's where the anchor is another across move's end: that
///   one is extended too (by at least as much: its side toward `here` is
///   the same gap), and each inner-edge point of the gap is within half of
///   it from one of the two, inside that one's band (the inner chord is
///   below the outer one, at most f);
/// - else the whole gap's (a lane's end).
/// On r600 this is 0.78 m out and back instead of 3.12 m at every
/// traversal. Next to a junction the general rule stays, with the line's
/// edge short of the junction added (junction_shortfall): there half the
/// bulge left a 4.6e-5 m^2 sliver on r600 whose repair cost 52 m.
Rational anchored_bulge(const Path& path, const Rational& w, const Rational& f, const InnerAnchors& anchors, const PathPosition& here,
                        bool left) {
  const PathPosition* before = nullptr;
  const PathPosition* after = nullptr;
  const auto consider = [&](const PathPosition& p) {
    if (p < here && (!before || *before < p)) before = &p;
    if (here < p && (!after || p < *after)) after = &p;
  };
  for (const auto& p : anchors.across) consider(p);
  for (const auto& [lo, hi] : anchors.along) consider(lo), consider(hi);
  const bool on_one_arc = before && after && before->piece == here.piece && after->piece == here.piece;
  const auto toward = [&](const PathPosition& p) -> Rational {
    if (on_one_arc) {
      const auto [lo, hi] = std::minmax(p, here);
      for (const auto& [a, b] : anchors.along) {
        if (!(lo < a) && !(b < hi)) return 0;
      }
      if (std::find(anchors.across.begin(), anchors.across.end(), p) != anchors.across.end()) {
        if (const auto half = inner_half_bulge(path, w, here, p, left)) return *half;
      }
    }
    const Rational bulge = inner_bulge(path, w, p, here, left);
    return bulge > 0 ? Rational(bulge + junction_shortfall(path, f, p, here)) : bulge;
  };
  Rational e = 0;
  if (before) e = std::max(e, toward(*before));
  if (after) e = std::max(e, toward(*after));
  return e;
}

}  // namespace

Route with_inner_edge_extensions(const Path& path, const Rational& w, const Rational& f, const Route& route) {
  const Rational extreme = (w - f) / 2;
  // Positions of the traversals (across moves), in route order.
  std::vector<std::size_t> across;
  for (std::size_t i = 0; i + 1 < route.stops.size(); ++i) {
    if (route.stops[i].at == route.stops[i + 1].at && route.stops[i].offset != route.stops[i + 1].offset) across.push_back(i);
  }
  const InnerAnchors left = inner_anchors(route, extreme), right = inner_anchors(route, -extreme);
  const auto extension = [&](std::size_t k, const Rational& offset) -> Rational {
    if (offset != extreme && offset != -extreme) return 0;
    return anchored_bulge(path, w, f, offset > 0 ? left : right, route.stops[across[k]].at, offset > 0);
  };
  // Each across move's extension at its end is flown on arriving there, so
  // that consecutive across moves (a step between lanes, then a traversal)
  // each get theirs.
  Route out;
  std::size_t k = 0;
  Rational due = 0;  // beyond the stop arrived at, signed
  for (std::size_t i = 0; i < route.stops.size(); ++i) {
    const RouteStop& stop = route.stops[i];
    if (due != 0) {
      RouteStop beyond = stop;
      beyond.offset = stop.offset + due;
      out.stops.push_back(beyond);
      due = 0;
    }
    out.stops.push_back(stop);
    if (k < across.size() && across[k] == i) {
      const RouteStop& end = route.stops[i + 1];
      const Rational sign_from = stop.offset > end.offset ? 1 : -1;
      const Rational e_from = extension(k, stop.offset);
      if (e_from > 0) {
        RouteStop beyond = stop;
        beyond.offset = stop.offset + sign_from * e_from;
        out.stops.push_back(beyond);
      }
      due = -sign_from * extension(k, end.offset);
      ++k;
    }
  }
  // Drop repeated stops (a route may end with an across move).
  Route clean;
  for (const auto& stop : out.stops) {
    if (!clean.stops.empty() && clean.stops.back().at == stop.at && clean.stops.back().offset == stop.offset) continue;
    clean.stops.push_back(stop);
  }
  return clean;
}

double outer_overhang(const FloatPath& path, double s, int side, double w, double f) {
  const double d = path.length();
  const XY p = path.point(s, 0), n = path.point(s, 1), t = path.tangent(s);
  const XY normal{n.x - p.x, n.y - p.y};
  const double from = std::max(0.0, s - f), to = std::min(d, s + f), step = f / 200;
  // Only where the turn changes sign within f: the outer edge of an arc
  // lies within the band of any traversal on it or on a line or a turn the
  // same way beside it.
  bool toward = false, away = false;
  for (const auto& piece : path.pieces()) {
    if (!piece.arc || piece.s0 > to || piece.s0 + piece.length < from) continue;
    if (piece.sign == side && piece.radius - w / 2 > 0) return 0;
    (piece.sign == side ? toward : away) = true;
  }
  if (!toward || !away) return 0;
  double worst = 0;
  for (double u = from; u <= to + step / 2; u += step) {
    const double at = std::min(u, to);
    const FloatPiece& piece = path.pieces()[path.piece_at(at)];
    // Only outer edges: an inner one (a point when R = w/2) and a line's edge
    // next to it can stick out too (past the inner point of a turn of
    // radius w/2), but there the traversals beside cover them.
    if (!piece.arc || piece.sign == side) continue;
    const XY q = path.point(at, side * w / 2);
    const double along = (q.x - p.x) * t.x + (q.y - p.y) * t.y;
    if (std::abs(along) > f / 2) continue;
    const double across = side * ((q.x - p.x) * normal.x + (q.y - p.y) * normal.y);
    worst = std::max(worst, across - w / 2);
  }
  if (worst < f / 100) return 0;
  return std::ceil((worst + f / 200) * 100) / 100;
}

Route with_outer_edge_extensions(const FloatPath& float_path, const Rational& w, const Rational& f, const Route& route) {
  const Rational extreme = (w - f) / 2;
  const double wd = w.convert_to<double>(), fd = f.convert_to<double>();
  const auto beyond = [&](const RouteStop& stop) {
    if (stop.offset != extreme && stop.offset != -extreme) return stop;
    const int side = stop.offset > 0 ? 1 : -1;
    const double e = outer_overhang(float_path, stop.s, side, wd, fd);
    RouteStop out = stop;
    // e is a whole number of centimetres.
    out.offset = stop.offset + side * Rational(static_cast<long>(std::lround(e * 100)), 100);
    return out;
  };
  Route out;
  for (std::size_t i = 0; i < route.stops.size(); ++i) {
    const RouteStop& stop = route.stops[i];
    const bool across_from_here = i + 1 < route.stops.size() && route.stops[i + 1].at == stop.at &&
                                  route.stops[i + 1].offset != stop.offset;
    const bool across_to_here = i > 0 && route.stops[i - 1].at == stop.at && route.stops[i - 1].offset != stop.offset;
    if (across_to_here && across_from_here) {
      // An extreme offset is a turning point: one flight out suffices.
      out.stops.push_back(beyond(stop));
      continue;
    }
    if (across_to_here) out.stops.push_back(beyond(stop));
    out.stops.push_back(stop);
    if (across_from_here) out.stops.push_back(beyond(stop));
  }
  Route clean;
  for (const auto& stop : out.stops) {
    if (!clean.stops.empty() && clean.stops.back().at == stop.at && clean.stops.back().offset == stop.offset) continue;
    clean.stops.push_back(stop);
  }
  return clean;
}

Route with_edge_extensions(const Path& path, const FloatPath& float_path, const Rational& w, const Rational& f, const Route& route) {
  return with_outer_edge_extensions(float_path, w, f, with_inner_edge_extensions(path, w, f, route));
}

PathPosition snap_position(const Path& path, const FloatPath& float_path, double s) {
  s = std::clamp(s, 0.0, float_path.length());
  const std::size_t i = float_path.piece_at(s);
  const FloatPiece& piece = float_path.pieces()[i];
  const double u = std::clamp(s - piece.s0, 0.0, piece.length);
  Rational at;
  if (!piece.arc) {
    at = rational_of(u, kLineResolution);
  } else {
    at = rational_of(std::tan(u / piece.radius / 2), kArcResolution);
  }
  at = std::clamp(at, Rational(0), path.at_limit(i));
  if (u >= piece.length) at = path.at_limit(i);
  return path.normalised({i, at});
}

RouteStop route_stop(const Path& path, const FloatPath& float_path, double s, const Rational& offset) {
  return route_stop(path, snap_position(path, float_path, s), offset);
}

RouteStop route_stop(const Path& path, const PathPosition& at, const Rational& offset) {
  return {at, path.arc_length_at(at).approx(), offset};
}

std::vector<FloatLeg> float_along(const FloatPath& path, double from, double to, double offset) {
  const bool forward = from < to;
  const double lo = std::min(from, to), hi = std::max(from, to);
  std::vector<FloatLeg> parts;
  for (const auto& piece : path.pieces()) {
    const double a = std::max(lo, piece.s0), b = std::min(hi, piece.s0 + piece.length);
    if (b <= a) continue;
    // At a junction point() may take the next piece's frame: the same point.
    const XY p = path.point(a, offset), q = path.point(b, offset);
    parts.push_back(piece.arc ? arc_leg(piece.center, p, q, piece.sign > 0) : line_leg(p, q));
  }
  if (!forward) {
    std::reverse(parts.begin(), parts.end());
    for (auto& leg : parts) leg = leg.arc ? arc_leg(leg.center, leg.to, leg.from, leg.sign < 0) : line_leg(leg.to, leg.from);
  }
  return parts;
}

std::vector<FloatLeg> float_move(const FloatPath& path, const RouteStop& from, const RouteStop& to) {
  const double a0 = from.offset.convert_to<double>(), a1 = to.offset.convert_to<double>();
  if (from.at == to.at) {
    if (a0 == a1) return {};
    return {line_leg(path.point(from.s, a0), path.point(from.s, a1))};
  }
  return float_along(path, from.s, to.s, a0);
}

std::vector<FloatLeg> float_legs(const FloatPath& path, const Route& route) {
  std::vector<FloatLeg> out;
  for (std::size_t i = 0; i + 1 < route.stops.size(); ++i) {
    for (auto& leg : float_move(path, route.stops[i], route.stops[i + 1])) out.push_back(leg);
  }
  return out;
}

Plan exact_plan(const Path& path, const Route& route, const std::string& planner) {
  Plan out;
  out.planner = planner;
  if (route.stops.empty()) throw std::logic_error("exact_plan: empty route");
  out.start = point_at(path, route.stops.front().at, route.stops.front().offset);
  for (std::size_t i = 0; i + 1 < route.stops.size(); ++i) {
    const RouteStop& from = route.stops[i];
    const RouteStop& to = route.stops[i + 1];
    if (from.at == to.at) {
      if (from.offset == to.offset) continue;
      out.legs.push_back(LineLeg{point_at(path, from.at, from.offset), point_at(path, to.at, to.offset)});
      out.roles.push_back(LegRole::traversal);
      out.traversals.push_back(from.at);
      continue;
    }
    if (from.offset != to.offset) throw std::logic_error("exact_plan: a move neither across nor along the path");
    const bool forward = from.at < to.at;
    auto legs = offset_legs(path, from.offset, forward ? from.at : to.at, forward ? to.at : from.at);
    if (!forward) {
      std::reverse(legs.begin(), legs.end());
      for (auto& leg : legs) leg = reversed(leg);
    }
    for (auto& leg : legs) {
      out.legs.push_back(std::move(leg));
      out.roles.push_back(LegRole::transit);
    }
  }
  return out;
}

}  // namespace clm::approx
