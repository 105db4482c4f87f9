#include "planner/clm_planner.h"
#include "proofs/plan_bounds.h"
#include "proofs/worst_case.h"

#include <gtest/gtest.h>

namespace clm {
namespace {

/// w = 145/2, f = 17: tan(delta_chord / 2) = 17/144 is rational (17-144-145).
const Rational kW(145, 2), kF(17), kTanHalf(17, 144);

Scenario scenario_of(std::vector<Piece> pieces) {
  return Scenario{"worst", Path({0, 0}, {1, 0}, std::move(pieces)), kW, kF, 5, 25, 0, std::nullopt, "clm", Side::right};
}

TEST(WorstCase, ChordAngleOfThePythagoreanCase) {
  const Interval delta = Interval(Rational(2)) * atan(Interval(kTanHalf));
  EXPECT_TRUE((chord_spacing_angle(kW, kF) - delta).contains(0));
}

TEST(WorstCase, PaperSpacingGivesThePapersRatios) {
  // delta = f/w: 2w/f - f/w for alternating arcs, 2w/f - 1 for one curve.
  for (const auto& [w, f] : {std::pair<Rational, Rational>{400, 100}, {1000, 7}}) {
    const Interval delta(f / w);
    EXPECT_TRUE((alternating_arcs_period_ratio(w, f, delta) - Interval(2 * w / f - f / w)).contains(0));
    EXPECT_TRUE((single_arc_period_ratio(w, f, delta) - Interval(2 * w / f - 1)).contains(0));
  }
}

TEST(WorstCase, StraightPathMatchesTheClosedForm) {
  for (int periods : {1, 5, 40}) {
    const Scenario sc{"straight", Path({0, 0}, {1, 0}, {LinePiece{100 * periods}}), 400, 100, 5, 25, 0, std::nullopt,
                      "clm", Side::right};
    const Plan plan = ClmPlanner().plan(sc);
    EXPECT_TRUE(plan_length(plan).contains(straight_plan_length(400, 100, periods)));
    // Per period: w of flight per f of path, ratio w/f.
    const Rational per_period = straight_plan_length(400, 100, periods + 1) - straight_plan_length(400, 100, periods);
    EXPECT_EQ(per_period / 100, Rational(400, 100));
  }
}

TEST(WorstCase, AlternatingArcsAtMaximumCurvatureMatchTheClosedFormAndBreakTheorem2WhenShort) {
  const int n = 12;
  std::vector<Piece> pieces;
  for (int i = 0; i < n; ++i) pieces.push_back(ArcPiece{kW / 2, i % 2 == 0 ? Turn::right : Turn::left, kTanHalf, std::nullopt});
  const Scenario sc = scenario_of(pieces);
  const Plan plan = ClmPlanner().plan(sc);
  ASSERT_EQ(plan.traversals.size(), static_cast<std::size_t>(n + 1));
  for (int i = 0; i < n; ++i) EXPECT_EQ(plan.traversals[i], (PathPosition{static_cast<std::size_t>(i), 0}));
  const Interval delta = chord_spacing_angle(kW, kF);
  EXPECT_TRUE((plan_length(plan) - alternating_arcs_plan_length(kW, kF, n, delta)).contains(0))
      << plan_length(plan).text();
  // Plan length per path length equals the per-period closed form minus the
  // one extra traversal's share.
  const Interval ratio = (plan_length(plan) - Interval(kW - kF)) / sc.path.length();
  EXPECT_TRUE((ratio - alternating_arcs_period_ratio(kW, kF, delta)).contains(0)) << ratio.text();
  // Per period the Theorem 2 ratio is below 2 ...
  const Interval per_period = alternating_arcs_period_ratio(kW, kF, delta) / Interval(kW / kF);
  EXPECT_TRUE(per_period.is_certainly_less_than(Interval(Rational(2)))) << per_period.text();
  // ... but the final traversal adds (w - f) / ((w/f) d): on 12 arcs the
  // whole plan exceeds twice the lower bound. Theorem 2 holds only for long
  // enough paths; 40 arcs are enough here.
  const PlanBounds short_bounds = plan_bounds(plan, sc);
  EXPECT_EQ(short_bounds.ratio_at_most_two, Certainty::no) << short_bounds.ratio.text();
  EXPECT_TRUE((short_bounds.ratio - per_period - Interval(kW - kF) / short_bounds.lower_bound).contains(0));
  std::vector<Piece> longer;
  for (int i = 0; i < 40; ++i) longer.push_back(ArcPiece{kW / 2, i % 2 == 0 ? Turn::right : Turn::left, kTanHalf, std::nullopt});
  const Scenario long_sc = scenario_of(longer);
  EXPECT_EQ(plan_bounds(ClmPlanner().plan(long_sc), long_sc).ratio_at_most_two, Certainty::yes);
}

TEST(WorstCase, SingleCurveOfMaximumCurvatureMatchesTheClosedForm) {
  const int n = 10;
  const Scenario sc = scenario_of(std::vector<Piece>(n, ArcPiece{kW / 2, Turn::left, kTanHalf, std::nullopt}));
  const Plan plan = ClmPlanner().plan(sc);
  ASSERT_EQ(plan.traversals.size(), static_cast<std::size_t>(n + 1));
  const Interval delta = chord_spacing_angle(kW, kF);
  EXPECT_TRUE((plan_length(plan) - single_arc_plan_length(kW, kF, n, delta)).contains(0)) << plan_length(plan).text();
  const Interval ratio = (plan_length(plan) - Interval(kW - kF)) / sc.path.length();
  EXPECT_TRUE((ratio - single_arc_period_ratio(kW, kF, delta)).contains(0)) << ratio.text();
}

}  // namespace
}  // namespace clm
