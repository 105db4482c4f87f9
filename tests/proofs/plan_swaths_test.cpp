#include "geometry/swath.h"
#include "planner/clm_certified_planner.h"
#include "planner/clm_planner.h"
#include "proofs/mapped_at_time.h"
#include "proofs/plan_swaths.h"
#include "proofs/spatial_verifier.h"
#include "proofs/temporal_verifier.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace clm {
namespace {

Scenario arc_scenario(const Rational& v_uav) {
  // 100 m line, a quarter turn left of radius 400 (tan_half 1), 100 m line.
  const Path path({0, 0}, {1, 0}, {LinePiece{100}, ArcPiece{400, Turn::left, Rational(1), {}}, LinePiece{100}});
  return Scenario{"arc", path, 400, 100, 5, v_uav, 0, std::nullopt, "clm", Side::right};
}

bool same(const Region& a, const Region& b) { return a.minus(b).is_empty() && b.minus(a).is_empty(); }

TEST(PlanSwaths, OneSwathPerMovingLegJoinedIntoM) {
  const Scenario sc = arc_scenario(25);
  Plan plan = ClmPlanner().plan(sc);
  plan.legs.emplace_back(std::in_place_type<HoverLeg>);
  const PlanSwaths swaths(plan, sc.f);
  std::vector<Region> by_hand;
  Point2 here = plan.start;
  for (std::size_t i = 0; i < plan.legs.size(); ++i) {
    const Leg& leg = plan.legs[i];
    if (const auto* line = std::get_if<LineLeg>(&leg)) {
      by_hand.push_back(line_swath(line->from, line->to, sc.f));
      ASSERT_TRUE(swaths.of(0, i)) << i;
      EXPECT_TRUE(same(*swaths.of(0, i), by_hand.back())) << i;
    } else if (const auto* arc = std::get_if<ArcLeg>(&leg)) {
      by_hand.push_back(arc_swath(arc->center, arc->from, arc->to, arc->ccw, sc.f));
      ASSERT_TRUE(swaths.of(0, i)) << i;
      EXPECT_TRUE(same(*swaths.of(0, i), by_hand.back())) << i;
    } else {
      EXPECT_FALSE(swaths.of(0, i)) << "a hover adds no swath";
    }
    here = leg_end(leg, here);
  }
  EXPECT_TRUE(same(swaths.joined(), Region::join_all(by_hand)));
}

TEST(PlanSwaths, KnowWhichPlanAndFootprintTheyAreFor) {
  const Scenario sc = arc_scenario(25);
  const Plan plan = ClmPlanner().plan(sc);
  const PlanSwaths swaths(plan, sc.f);
  EXPECT_TRUE(swaths.built_for(plan, sc.f));
  EXPECT_FALSE(swaths.built_for(plan, sc.f + 1));
  Plan moved = plan;
  moved.legs.emplace_back(std::in_place_type<HoverLeg>);
  EXPECT_FALSE(swaths.built_for(moved, sc.f));
  EXPECT_FALSE(swaths.built_for(TeamPlan(std::vector<Plan>{plan, plan}), sc.f));
  // M(t) refuses another plan's swaths instead of verifying the wrong plan.
  EXPECT_THROW(MappedAtTime(moved, sc, swaths), std::invalid_argument);
}

TEST(PlanSwaths, AnUnrepresentableSwathNamesItsLeg) {
  Plan plan;
  plan.start = {0, 0};
  plan.legs = {LineLeg{{0, 0}, {100, 0}}, LineLeg{{100, 0}, {101, 1}}};
  try {
    PlanSwaths(plan, 100);
    FAIL() << "a swath along (1, 1) has irrational corners";
  } catch (const UnrepresentableSwath& e) {
    EXPECT_NE(std::string(e.what()).find("legs[1]"), std::string::npos) << e.what();
  }
}

TEST(PlanSwaths, TemporalVerifierGivesTheSameResultWithTheSpatialSwathsOrItsOwn) {
  // At 22 m/s CLM falls behind on the arc: a failed result with a first
  // failure and a late area, so every part of the result is compared.
  const Scenario sc = arc_scenario(22);
  const Plan plan = ClmCertifiedPlanner().plan(sc);
  const Corridor corridor(sc.path, sc.w);
  TemporalOptions options;
  options.tolerance_percent = 1;  // the enclosures need not be narrow to be compared
  const SpatialResult spatial = verify_spatial(corridor, plan, sc.f);
  ASSERT_TRUE(spatial.swaths);
  ASSERT_TRUE(spatial.swaths->built_for(plan, sc.f));
  SpatialResult without = spatial;
  without.swaths.reset();
  // Swaths of another plan are not read: the verifier builds its own.
  SpatialResult foreign = spatial;
  foreign.swaths = std::make_shared<const PlanSwaths>(ClmPlanner().plan(arc_scenario(30)), sc.f);
  const TemporalResult a = verify_temporal(corridor, plan, sc, spatial, options);
  for (const SpatialResult* other : {&without, &foreign}) {
    const TemporalResult b = verify_temporal(corridor, plan, sc, *other, options);
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(a.coverage_percent.text(20), b.coverage_percent.text(20));
    EXPECT_EQ(a.late_area.text(20), b.late_area.text(20));
    EXPECT_EQ(a.never_area.text(20), b.never_area.text(20));
    EXPECT_EQ(a.cell_evaluations, b.cell_evaluations);
    ASSERT_EQ(a.first_failure.has_value(), b.first_failure.has_value());
    if (a.first_failure) {
      EXPECT_EQ(a.first_failure->time.text(20), b.first_failure->time.text(20));
    }
  }
  EXPECT_EQ(a.status, TemporalStatus::failed);
}

}  // namespace
}  // namespace clm
