#include "geometry/path.h"

#include "geometry/input_error.h"
#include "geometry/tolerances.h"

#include <algorithm>
#include <string>

namespace clm {

namespace {

std::string piece_field(std::size_t i) { return "path.pieces[" + std::to_string(i) + "]"; }

/// Frame after moving `at` along a piece from frame `from`.
Frame advance(const Frame& from, const Piece& piece, const Rational& at) {
  if (const auto* line = std::get_if<LinePiece>(&piece)) {
    (void)line;
    return {from.point + at * from.tangent, from.tangent};
  }
  const auto& arc = std::get<ArcPiece>(piece);
  const Vec2 to_center = arc.turn == Turn::left ? from.normal() : -from.normal();
  const Point2 center = from.point + arc.radius * to_center;
  const Rotation rotation = arc_rotation(arc.turn, at);
  return {center + rotation.apply(from.point - center), rotation.apply(from.tangent)};
}

}  // namespace

Rotation arc_rotation(Turn turn, const Rational& at) {
  const Rotation r = Rotation::from_tan_half(at);
  return turn == Turn::left ? r : r.inverse();
}

Path::Path(Point2 start, Vec2 heading, std::vector<Piece> pieces) : pieces_(std::move(pieces)) {
  if (squared_length(heading) != 1) throw InputError("path.heading", "must be a unit vector [c, s] with c^2 + s^2 = 1 exactly");
  if (pieces_.empty()) throw InputError("path.pieces", "must hold at least one piece");
  junctions_.push_back({std::move(start), std::move(heading)});
  prefix_length_.emplace_back();
  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    if (const auto* line = std::get_if<LinePiece>(&pieces_[i])) {
      if (line->length <= 0) throw InputError(piece_field(i) + ".line", "length must be > 0");
    } else {
      const auto& arc = std::get<ArcPiece>(pieces_[i]);
      if (arc.radius <= 0) throw InputError(piece_field(i) + ".arc.radius", "must be > 0");
      if (arc.tan_half <= 0) throw InputError(piece_field(i) + ".arc.tan_half", "must be > 0 (a turn below 180 deg)");
    }
    junctions_.push_back(advance(junctions_.back(), pieces_[i], at_limit(i)));
    prefix_length_.push_back(prefix_length_.back() + piece_length(i));
  }
}

Point2 Path::arc_center(std::size_t i) const {
  const auto& a = arc(i);
  const Frame& f = junctions_.at(i);
  return f.point + a.radius * (a.turn == Turn::left ? f.normal() : -f.normal());
}

const Rational& Path::at_limit(std::size_t i) const {
  if (const auto* line = std::get_if<LinePiece>(&pieces_.at(i))) return line->length;
  return std::get<ArcPiece>(pieces_.at(i)).tan_half;
}

void Path::check_position(const PathPosition& p, const std::string& field) const {
  if (p.piece >= pieces_.size()) {
    throw InputError(field + ".piece", "must be below the path's piece count " + std::to_string(pieces_.size()));
  }
  if (p.at < 0 || p.at > at_limit(p.piece)) {
    throw InputError(field + ".at", "must lie in [0, " + to_exact_string(at_limit(p.piece)) + "] on piece " +
                                        std::to_string(p.piece));
  }
}

PathPosition Path::normalised(const PathPosition& p) const {
  if (p.piece + 1 < pieces_.size() && p.at == at_limit(p.piece)) return {p.piece + 1, 0};
  return p;
}

Frame Path::frame_at(const PathPosition& p) const {
  check_position(p, "position");
  return advance(junctions_[p.piece], pieces_[p.piece], p.at);
}

Interval Path::partial_length(std::size_t i, const Rational& at) const {
  if (!is_arc(i)) return Interval(at);
  // s = R * phi with phi = 2 atan(at).
  return Interval(arc(i).radius) * Interval(Rational(2)) * atan(Interval(at));
}

Interval Path::piece_length(std::size_t i) const { return partial_length(i, at_limit(i)); }

Interval Path::arc_length_at(const PathPosition& p) const {
  check_position(p, "position");
  return prefix_length_[p.piece] + partial_length(p.piece, p.at);
}

PathPosition position_at_most(const Path& path, const Rational& s) {
  if (s <= 0) return path.start();
  for (std::size_t i = 0; i < path.piece_count(); ++i) {
    const Interval start = path.arc_length_at({i, 0});
    const Interval end = start + path.piece_length(i);
    if (Interval(s).is_certainly_less_than(end) || i + 1 == path.piece_count()) {
      Rational at;
      if (!path.is_arc(i)) {
        at = (Interval(s) - start).lo_rational();
      } else {
        // phi = (s - s_i) / R, at = tan(phi / 2), taken from below.
        const Interval phi = (Interval(s) - start) / Interval(path.arc(i).radius);
        at = tan(phi / Interval(Rational(2))).lo_rational();
      }
      at = std::max(Rational(0), std::min(at, path.at_limit(i)));
      // A short rational just below: huge binary denominators slow everything after.
      return {i, simplest_rational_between(std::max(Rational(0), Rational(at - tolerance::kPositionBracketMeters)), at)};
    }
  }
  return path.end();
}

PathPosition position_at_least(const Path& path, const Rational& s) {
  if (s <= 0) return path.start();
  for (std::size_t i = 0; i < path.piece_count(); ++i) {
    const Interval start = path.arc_length_at({i, 0});
    const Interval end = start + path.piece_length(i);
    if (!Interval(s).is_certainly_less_than(end)) continue;  // s may be at or beyond this piece's end
    Rational at;
    if (!path.is_arc(i)) {
      at = (Interval(s) - start).hi_rational();
    } else {
      // phi = (s - s_i) / R, at = tan(phi / 2), taken from above (phi < pi).
      const Interval phi = (Interval(s) - start) / Interval(path.arc(i).radius);
      at = tan(phi / Interval(Rational(2))).hi_rational();
    }
    if (at >= path.at_limit(i)) return path.normalised({i, path.at_limit(i)});
    at = std::max(Rational(0), at);
    // A short rational just above: huge binary denominators slow everything after.
    return {i, simplest_rational_between(at, std::min(path.at_limit(i), Rational(at + tolerance::kPositionBracketMeters)))};
  }
  return path.end();
}

std::optional<Rational> Path::min_radius() const {
  std::optional<Rational> out;
  for (const auto& piece : pieces_) {
    if (const auto* arc = std::get_if<ArcPiece>(&piece)) {
      if (!out || arc->radius < *out) out = arc->radius;
    }
  }
  return out;
}

std::vector<ArcPiece> arcs_from_degrees(const Rational& radius, Turn turn, const Rational& degrees) {
  if (degrees <= 0) throw InputError("angle_deg", "must be > 0");
  // Least n with degrees / n < 180.
  const Rational parts = degrees / 180;
  Integer n = boost::multiprecision::numerator(parts) / boost::multiprecision::denominator(parts) + 1;
  const Rational each = degrees / Rational(n);
  const Rational t = snap_tan_half(each);
  return std::vector<ArcPiece>(static_cast<std::size_t>(n), ArcPiece{radius, turn, t, each});
}

void check_curvature_bound(const Path& path, const Rational& w) {
  for (std::size_t i = 0; i < path.piece_count(); ++i) {
    if (path.is_arc(i) && 2 * path.arc(i).radius < w) {
      throw InputError(piece_field(i) + ".arc.radius",
                       "radius " + to_exact_string(path.arc(i).radius) + " is below w/2 = " + to_exact_string(w / 2) +
                           " (curvature bound of the paper's set P)");
    }
  }
}

Path transformed(const Path& path, const Rotation& rotation, const Vec2& shift, bool mirror) {
  const auto flip = [mirror](const Vec2& v) { return mirror ? Vec2{v.x, -v.y} : v; };
  std::vector<Piece> pieces = path.pieces();
  if (mirror) {
    for (auto& piece : pieces) {
      if (auto* arc = std::get_if<ArcPiece>(&piece)) arc->turn = arc->turn == Turn::left ? Turn::right : Turn::left;
    }
  }
  const Frame& s = path.start_frame();
  return Path(rotation.apply(flip(s.point)) + shift, rotation.apply(flip(s.tangent)), std::move(pieces));
}

Path scaled(const Path& path, const Rational& k) {
  if (k <= 0) throw InputError("scale", "must be > 0");
  std::vector<Piece> pieces = path.pieces();
  for (auto& piece : pieces) {
    if (auto* line = std::get_if<LinePiece>(&piece)) {
      line->length *= k;
    } else {
      std::get<ArcPiece>(piece).radius *= k;
    }
  }
  const Frame& s = path.start_frame();
  return Path(k * s.point, s.tangent, std::move(pieces));
}

}  // namespace clm
