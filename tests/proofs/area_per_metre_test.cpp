// How much a plan can map per metre flown under clm's model, where the
// footprint turns with the direction of travel at once: more than f. A
// zigzag lane along a strip, its legs at +-22.6 deg (the rational
// direction (12, 5) / 13), maps a band wider than f, because the tilted
// squares reach sideways by (f/2)(cos a + sin a) at their corners. This is
// why the any-plan bound (proofs/speed_lower_bound.md) keeps the tube of
// radius f / sqrt(2) and cannot be the paper's area rate (w/f) v_gv, and
// why clm's planners, which never weave, are measured against a bound
// that a weaving plan could come closer to (docs/planners.md).

#include "geometry/corridor.h"
#include "planner/plan.h"
#include "proofs/spatial_verifier.h"
#include "support/first_cover_oracle.h"

#include <gtest/gtest.h>

#include <cmath>

namespace clm {
namespace {

/// A zigzag lane from x = x0 to x = x1 (multiples of 12 apart), vertices 12 m
/// apart along x at y = -5/2 and 5/2 in turn: every leg is 13 m long.
Plan zigzag_lane(int x0, int x1) {
  Plan plan;
  plan.start = {x0, Rational(-5, 2)};
  Point2 at = plan.start;
  for (int x = x0 + 12, k = 1; x <= x1; x += 12, ++k) {
    const Point2 next{x, k % 2 == 0 ? Rational(-5, 2) : Rational(5, 2)};
    plan.legs.push_back(LineLeg{at, next});
    at = next;
  }
  return plan;
}

TEST(AreaPerMetre, AZigzagLaneMapsAStripWiderThanTheFootprintGapFree) {
  // w = 120 > f = 100: no straight lane covers it. The band a zigzag of 13 m
  // legs maps is 123.3 m wide (computed apart, on a 0.05 m raster of the
  // rectangles' union); two legs beyond each end cover the start and end
  // lines.
  const int d = 2400;
  Scenario sc{"strip", Path({0, 0}, {1, 0}, {LinePiece{d}}), 120, 100, 5, 20};
  const Plan plan = zigzag_lane(-24, d + 24);
  ASSERT_EQ(plan.legs.size(), 204u);
  const double length = 13.0 * static_cast<double>(plan.legs.size());
  const Corridor corridor(sc.path, sc.w);
  const SpatialResult spatial = verify_spatial(corridor, plan, sc.f);
  ASSERT_EQ(spatial.gap_free, Certainty::yes) << spatial.reason;
  // The corridor lies in the mapped set, so the plan maps at least w d:
  // more than a footprint sweeping f per metre would, f (L + f) (a straight
  // leg's rectangle) ...
  const double w = 120, f = 100, area = w * d;
  EXPECT_GT(area, f * (length + f));
  // ... and within what the lower bound's argument allows any curve of
  // length L: the tube of radius f / sqrt(2), pi f^2 / 2 + sqrt(2) f L.
  EXPECT_LT(area, std::acos(-1.0) * f * f / 2 + std::sqrt(2.0) * f * length);
  // Independently of the verifier: every point of a grid over the corridor
  // (0.5 m across, 2 m along) is inside some footprint of the plan.
  const oracle::FirstCoverOracle oracle(sc, plan);
  int missed = 0;
  for (int i = 0; i <= d / 2; ++i) {
    for (int j = 0; j <= 240; ++j) {
      if (!oracle.first_cover(2.0 * i, -60 + 0.5 * j)) ++missed;
    }
  }
  EXPECT_EQ(missed, 0);
}

TEST(AreaPerMetre, TheSameZigzagLeavesGapsOnAStripWiderThanItsBand) {
  // w = 126 > 123.3: the band's edges fall inside the corridor.
  Scenario sc{"strip", Path({0, 0}, {1, 0}, {LinePiece{240}}), 126, 100, 5, 20};
  const Plan plan = zigzag_lane(-24, 264);
  const SpatialResult spatial = verify_spatial(Corridor(sc.path, sc.w), plan, sc.f);
  EXPECT_EQ(spatial.gap_free, Certainty::no);
  const oracle::FirstCoverOracle oracle(sc, plan);
  int missed = 0;
  for (int i = 0; i <= 240; ++i) {
    if (!oracle.first_cover(i, -62.75)) ++missed;
  }
  EXPECT_GT(missed, 0);
}

}  // namespace
}  // namespace clm
