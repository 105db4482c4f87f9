#pragma once
/// \file Search guidance only: the path and plan legs in doubles, for the
/// approximate cover-time model that steers the least-speed and
/// max-coverage searches. Nothing here decides a result; every plan a
/// search proposes is certified (or rejected) by the exact verifier.

#include "planner/plan.h"
#include "planner/scenario.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <vector>

namespace clm::approx {

/// A point or vector in doubles.
struct XY {
  double x = 0;
  double y = 0;
};

/// One path piece in doubles.
struct FloatPiece {
  bool arc = false;
  double s0 = 0, length = 0;        ///< arc length at its start, its length
  XY start, tangent;                ///< frame at its start
  XY center;                        ///< arcs: centre
  double radius = 0, sign = 1;      ///< arcs: radius, +1 left turn, -1 right
};

/// The ground vehicle's path in doubles: frames at arc length s and the
/// least s whose traversal line holds a point (s*).
class FloatPath {
 public:
  FloatPath(const Path& path, double w);
  double length() const { return length_; }
  const std::vector<FloatPiece>& pieces() const { return pieces_; }
  /// Index of the piece holding arc length s (clamped to [0, d]).
  std::size_t piece_at(double s) const;
  /// P(s) + a N(s), N the left normal.
  XY point(double s, double a) const;
  /// Unit tangent at s.
  XY tangent(double s) const;
  /// Signed curvature at s (+1/R on left arcs, -1/R on right arcs, 0 on lines).
  double curvature(double s) const;
  /// s*(x): the least s with x on D(s), if x is in the corridor.
  std::optional<double> first_arc_length(const XY& p) const;

 private:
  std::vector<FloatPiece> pieces_;
  double w_ = 0, length_ = 0;
};

/// A moving leg in doubles (hovers are not modelled: the searches plan for
/// the full horizon).
struct FloatLeg {
  bool arc = false;
  XY from, to;                 ///< lines: ends
  XY center;                   ///< arcs: centre
  double rho = 0, psi0 = 0;    ///< arcs: radius, polar angle of `from`
  double angle = 0, sign = 1;  ///< arcs: angle swept (> 0), +1 counter-clockwise
  double length = 0;
};

FloatLeg line_leg(const XY& from, const XY& to);
FloatLeg arc_leg(const XY& center, const XY& from, const XY& to, bool ccw);
/// The same leg from an exact plan leg (nullopt for a hover).
std::optional<FloatLeg> float_leg(const Leg& leg);
/// Its end point.
XY leg_end(const FloatLeg& leg);

/// Axis-aligned bounds of the leg's swath (footprint side f), inflated by
/// `margin`: lo x, lo y, hi x, hi y.
std::array<double, 4> swath_bounds(const FloatLeg& leg, double f, double margin);

/// Distance flown along the leg until the footprint (side f, sides along
/// and across the direction of travel) first contains p, if it ever does.
std::optional<double> first_cover_distance(const FloatLeg& leg, double f, const XY& p);

/// first_cover_distance of one leg for many points: what depends on the leg
/// alone is computed once, and the test of a line leg (most legs) is inline.
/// Half of the least-speed search's time went to that test, called for each
/// sample near each leg (random: 34 % in it, 16 % more in its trigonometry).
class LegCoverTest {
 public:
  LegCoverTest(const FloatLeg& leg, double f);
  std::optional<double> operator()(const XY& p) const {
    if (leg_.arc) return arc_distance(p);
    if (leg_.length <= 0) return std::nullopt;
    const double dx = p.x - leg_.from.x, dy = p.y - leg_.from.y;
    const double along = dx * ux_ + dy * uy_, across = -dx * uy_ + dy * ux_;
    if (std::abs(across) > h_ || along < -h_ || along - h_ > leg_.length) return std::nullopt;
    return std::max(0.0, along - h_);
  }

 private:
  std::optional<double> arc_distance(const XY& p) const;

  FloatLeg leg_;
  double h_;
  double ux_ = 0, uy_ = 0;  // lines: unit direction
};

/// Does the footprint at the leg's start contain p?
bool start_square_contains(const FloatLeg& leg, double f, const XY& p);

}  // namespace clm::approx
