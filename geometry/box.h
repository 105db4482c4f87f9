#pragma once
/// \file Axis-aligned boxes with exact corners: the filter every exact
/// region operation is cut to (a leg's swath, a cell, the corridor).

#include "geometry/rational.h"

#include <algorithm>

namespace clm {

struct Box {
  Point2 lo;
  Point2 hi;
  bool overlaps(const Box& other) const {
    return lo.x <= other.hi.x && other.lo.x <= hi.x && lo.y <= other.hi.y && other.lo.y <= hi.y;
  }
  /// The box with every side moved out by d.
  Box grown_by(const Rational& d) const { return {{lo.x - d, lo.y - d}, {hi.x + d, hi.y + d}}; }
};

/// The least box holding a and b, grown by `margin`.
inline Box box_around(const Point2& a, const Point2& b, const Rational& margin = Rational(0)) {
  return Box{{std::min(a.x, b.x), std::min(a.y, b.y)}, {std::max(a.x, b.x), std::max(a.y, b.y)}}.grown_by(margin);
}

/// The least box holding both.
inline Box hull(const Box& a, const Box& b) {
  return {{std::min(a.lo.x, b.lo.x), std::min(a.lo.y, b.lo.y)}, {std::max(a.hi.x, b.hi.x), std::max(a.hi.y, b.hi.y)}};
}

/// Boxes around `box`, each a little larger than the one before. Parts of a
/// union cut to one box all share its sides, and where three or more curves
/// overlap on one line the aggregated join of CGAL 5.5.1 fails an assertion
/// and corrupts the arrangement in a release build (CGAL pull request 7243,
/// fixed later). Parts cut to distinct boxes share no side; what lies
/// outside `box` must then not be read from the union.
class DistinctBoxes {
 public:
  explicit DistinctBoxes(const Box& box) : box_(box), step_((box.hi.x - box.lo.x + box.hi.y - box.lo.y) / 16384) {}
  Box next() { return box_.grown_by(step_ * Rational(static_cast<long>(++count_))); }

 private:
  Box box_;
  Rational step_;
  std::size_t count_ = 0;
};

}  // namespace clm
