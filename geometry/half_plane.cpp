#include "geometry/half_plane.h"

namespace clm {

namespace {

std::vector<Point2> box_corners(const Box& box) {
  return {box.lo, {box.hi.x, box.lo.y}, box.hi, {box.lo.x, box.hi.y}};
}

/// The part of a convex counter-clockwise polygon where the cut holds.
std::vector<Point2> clipped(const std::vector<Point2>& polygon, const HalfPlane& cut) {
  std::vector<Point2> out;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Point2& p = polygon[i];
    const Point2& q = polygon[(i + 1) % polygon.size()];
    const Rational gp = cut.value(p), gq = cut.value(q);
    if (gp >= 0) out.push_back(p);
    if ((gp > 0 && gq < 0) || (gp < 0 && gq > 0)) out.push_back(p + (gp / (gp - gq)) * (q - p));
  }
  return out;
}

Region from_convex(const std::vector<Point2>& polygon) {
  std::vector<Point2> distinct;
  for (const auto& p : polygon) {
    if (distinct.empty() || !(distinct.back() == p)) distinct.push_back(p);
  }
  while (distinct.size() > 1 && distinct.front() == distinct.back()) distinct.pop_back();
  if (distinct.size() < 3) return Region();
  Rational twice_area = 0;
  for (std::size_t i = 0; i < distinct.size(); ++i) twice_area += cross(distinct[i], distinct[(i + 1) % distinct.size()]);
  if (twice_area <= 0) return Region();  // degenerate: a segment or a point
  // Drop vertices in the middle of a straight edge so the loop is simple.
  std::vector<Point2> corners;
  for (std::size_t i = 0; i < distinct.size(); ++i) {
    const Point2& prev = distinct[(i + distinct.size() - 1) % distinct.size()];
    const Point2& next = distinct[(i + 1) % distinct.size()];
    if (cross(distinct[i] - prev, next - distinct[i]) != 0) corners.push_back(distinct[i]);
  }
  // Convex and counter-clockwise (checked exactly above): no CGAL validation.
  Loop loop{corners.front(), {}};
  for (std::size_t i = 1; i < corners.size(); ++i) loop.line_to(corners[i]);
  loop.line_to(corners.front());
  return Region::from_trusted_loop(loop);
}

}  // namespace

std::vector<Point2> clip_box_vertices(const Box& box, const std::vector<HalfPlane>& cuts) {
  std::vector<Point2> polygon = box_corners(box);
  for (const auto& cut : cuts) {
    polygon = clipped(polygon, cut);
    if (polygon.empty()) break;
  }
  return polygon;
}

Region clip_box(const Box& box, const std::vector<HalfPlane>& cuts) { return from_convex(clip_box_vertices(box, cuts)); }

Region box_region(const Box& box) { return from_convex(box_corners(box)); }

}  // namespace clm
