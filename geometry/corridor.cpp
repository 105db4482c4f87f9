#include "geometry/corridor.h"

#include "geometry/input_error.h"

#include <algorithm>
#include <stdexcept>

namespace clm {

namespace {

/// Inner and outer radius of an offset band on an arc: the centre is on the
/// left of a left turn, so positive (left) offsets come closer to it.
std::pair<Rational, Rational> band_radii(const ArcPiece& arc, const OffsetBand& band) {
  if (arc.turn == Turn::left) return {arc.radius - band.hi, arc.radius - band.lo};
  return {arc.radius + band.lo, arc.radius + band.hi};
}

/// The arc sector's corners, ordered so that `first` to `second` runs
/// counter-clockwise about the centre.
struct SectorEnds {
  Frame first;
  Frame second;
};

SectorEnds sector_ends(const Path& path, std::size_t piece, const Rational& from_at, const Rational& to_at) {
  const Frame a = path.frame_at({piece, from_at});
  const Frame b = path.frame_at({piece, to_at});
  if (path.arc(piece).turn == Turn::left) return {a, b};
  return {b, a};
}

/// Point at `radius` from `center` in the direction of unit vector `u`.
Point2 at_radius(const Point2& center, const Vec2& u, const Rational& radius) { return center + radius * u; }

}  // namespace

Region sweep_of_piece(const Path& path, const Rational& w, std::size_t piece, const Rational& from_at,
                      const Rational& to_at) {
  return sweep_of_band(path, piece, from_at, to_at, {-w / 2, w / 2});
}

Box sweep_box(const Path& path, const Rational& w, std::size_t piece, const Rational& from_at, const Rational& to_at) {
  return band_box(path, piece, from_at, to_at, {-w / 2, w / 2});
}

Region sweep_of_band(const Path& path, std::size_t piece, const Rational& from_at, const Rational& to_at,
                     const OffsetBand& band) {
  // Rectangles and annular sectors under a half turn with lo < hi and
  // from_at < to_at are simple and counter-clockwise by construction.
  if (!(band.lo < band.hi) || !(from_at < to_at)) throw std::invalid_argument("sweep_of_band: empty band");
  if (!path.is_arc(piece)) {
    const Frame a = path.frame_at({piece, from_at});
    const Frame b = path.frame_at({piece, to_at});
    Loop loop{a.point + band.lo * a.normal(), {}};
    loop.line_to(b.point + band.lo * b.normal());
    loop.line_to(b.point + band.hi * b.normal());
    loop.line_to(a.point + band.hi * a.normal());
    loop.line_to(loop.start);
    return Region::from_trusted_loop(loop);
  }
  const ArcPiece& arc = path.arc(piece);
  const Point2 c = path.arc_center(piece);
  const SectorEnds ends = sector_ends(path, piece, from_at, to_at);
  const Vec2 u0 = (1 / arc.radius) * (ends.first.point - c);
  const Vec2 u1 = (1 / arc.radius) * (ends.second.point - c);
  const auto [inner, outer] = band_radii(arc, band);
  Loop loop{at_radius(c, u0, outer), {}};
  loop.arc_to(at_radius(c, u1, outer), c, true);
  if (inner == 0) {
    loop.line_to(c);  // pie slice: the inner edge is the centre itself (pitfall 11)
  } else {
    loop.line_to(at_radius(c, u1, inner));
    loop.arc_to(at_radius(c, u0, inner), c, false);
  }
  loop.line_to(loop.start);
  return Region::from_trusted_loop(loop);
}

Box band_box(const Path& path, std::size_t piece, const Rational& from_at, const Rational& to_at, const OffsetBand& band) {
  std::vector<Point2> points;
  for (const Frame& f : {path.frame_at({piece, from_at}), path.frame_at({piece, to_at})}) {
    points.push_back(f.point + band.lo * f.normal());
    points.push_back(f.point + band.hi * f.normal());
  }
  if (path.is_arc(piece)) {
    // The outer circle's extreme points in each axis direction inside the sector.
    const Point2 c = path.arc_center(piece);
    const SectorEnds ends = sector_ends(path, piece, from_at, to_at);
    const Vec2 u0 = ends.first.point - c, u1 = ends.second.point - c;
    const Rational outer = band_radii(path.arc(piece), band).second;
    for (const Vec2& e : {Vec2{1, 0}, Vec2{0, 1}, Vec2{-1, 0}, Vec2{0, -1}}) {
      if (cross(u0, e) >= 0 && cross(e, u1) >= 0) points.push_back(c + outer * e);
    }
  }
  Box box = box_around(points.front(), points.front());
  for (const auto& p : points) box = hull(box, box_around(p, p));
  return box;
}

Corridor::Corridor(Path path, Rational w) : path_(std::move(path)), w_(std::move(w)) {
  if (w_ <= 0) throw InputError("w", "must be > 0");
  check_curvature_bound(path_, w_);
  for (std::size_t i = 0; i < path_.piece_count(); ++i) {
    pieces_.push_back(sweep_of_piece(path_, w_, i, 0, path_.at_limit(i)));
    boxes_.push_back(sweep_box(path_, w_, i, 0, path_.at_limit(i)));
  }
  region_ = Region::join_all(pieces_);
}

Box Corridor::bounding_box() const {
  Box box = boxes_.front();
  for (const Box& b : boxes_) box = hull(box, b);
  return box;
}

Region Corridor::span(const PathPosition& a, const PathPosition& b) const {
  path_.check_position(a, "span.from");
  path_.check_position(b, "span.to");
  std::vector<Region> parts;
  for (std::size_t i = a.piece; i <= b.piece; ++i) {
    const Rational from = i == a.piece ? a.at : Rational(0);
    const Rational to = i == b.piece ? b.at : path_.at_limit(i);
    if (from == 0 && to == path_.at_limit(i)) {
      parts.push_back(pieces_[i]);
    } else if (from < to) {
      parts.push_back(sweep_of_piece(path_, w_, i, from, to));
    }
  }
  return Region::join_all(parts);
}

Region Corridor::prefix(const PathPosition& s) const { return span(path_.start(), s); }

std::vector<std::pair<std::size_t, std::size_t>> Corridor::overlapping_pieces() const {
  // Consecutive pieces only meet along their common traversal line (each
  // sector lies behind its end line and ahead of its start line), so only
  // pairs at least two apart are tested, and only where boxes meet.
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    for (std::size_t j = i + 2; j < pieces_.size(); ++j) {
      if (!boxes_[i].overlaps(boxes_[j])) continue;
      if (!pieces_[i].intersected(pieces_[j]).is_empty()) out.emplace_back(i, j);
    }
  }
  return out;
}

}  // namespace clm
