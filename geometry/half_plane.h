#pragma once
/// \file Closed half-planes with rational coefficients and the convex
/// polygons they cut out of a box: the exact form of a linear bound.

#include "geometry/corridor.h"

#include <vector>

namespace clm {

/// The points with a x + b y + c >= 0.
struct HalfPlane {
  Rational a;
  Rational b;
  Rational c;
  Rational value(const Point2& p) const { return a * p.x + b * p.y + c; }
};

/// The box cut by every half-plane (Sutherland-Hodgman, exact): a convex
/// region with rational vertices, possibly empty.
Region clip_box(const Box& box, const std::vector<HalfPlane>& cuts);

/// The vertices of the same convex polygon (counter-clockwise, possibly
/// repeated; empty when nothing is left).
std::vector<Point2> clip_box_vertices(const Box& box, const std::vector<HalfPlane>& cuts);

/// The box itself as a region.
Region box_region(const Box& box);

}  // namespace clm
