#pragma once
/// \file The scenario and plan in doubles, as a user without exact
/// arithmetic would hold them: for the baselines only (benchmarks/), never
/// for a decision of clm.

#include "planner/plan.h"
#include "planner/scenario.h"

#include <optional>
#include <vector>

namespace clm::baseline {

struct XY {
  double x = 0, y = 0;
};

/// One path piece: a line from p along unit t, or an arc about c of radius R
/// turning by `angle` (sign +1 left, -1 right), starting at arc length s0.
struct FloatPiece {
  bool is_arc = false;
  XY p, t, c;
  double length = 0, radius = 0, angle = 0, sign = 1, s0 = 0;
};

/// A moving leg: a line from a to b, or an arc about c of radius rho from
/// angle psi0 turning by `angle` (sign +1 ccw), flown from time `start`.
struct FloatLeg {
  bool is_arc = false;
  XY a, b, c;
  double rho = 0, psi0 = 0, angle = 0, sign = 1, length = 0, start = 0;
};

/// Where the UAV is and which way it faces.
struct Pose {
  XY at;
  XY heading;
};

struct FloatScene {
  double w = 0, f = 0, v_gv = 0, v_uav = 0, t0 = 0, d = 0;
  std::vector<FloatPiece> pieces;
  std::vector<FloatLeg> legs;

  FloatScene(const Scenario& scenario, const Plan& plan);
  /// s*(x): the least arc length whose traversal line contains x, if x is in C.
  std::optional<double> first_arc_length(const XY& x) const;
  /// The UAV on leg `leg` after flying `q` metres of it.
  Pose pose(const FloatLeg& leg, double q) const;
  /// Point at arc length s (on piece i) and offset o (left positive).
  XY at(std::size_t piece, double s, double offset) const;
  /// Axis-aligned box around C.
  std::pair<XY, XY> bounds() const;
};

}  // namespace clm::baseline
