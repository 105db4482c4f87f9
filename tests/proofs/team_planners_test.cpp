// least-speed and max-coverage for teams: every team they return is
// certified here again by the exact verifier (the claims the planner wrote
// are never trusted), no slower (or covering no less) than the fixed lane
// strategies, and its claims survive the team plan file.

#include "app/io/json_document.h"
#include "app/io/plan_io.h"
#include "planner/team_planner.h"
#include "proofs/certified_planners.h"
#include "proofs/min_separation.h"
#include "proofs/min_speed.h"
#include "proofs/spatial_verifier.h"
#include "proofs/temporal_verifier.h"

#include <gtest/gtest.h>

namespace clm {
namespace {

/// A short path with a tight left curve (radius w/2) between two lines, for
/// two UAVs: the outer lane is the longer one.
Scenario team_curve(const Rational& v_uav) {
  Path path({0, 0}, {1, 0}, {LinePiece{300}, ArcPiece{200, Turn::left, Rational(1, 2), std::nullopt}, LinePiece{300}});
  Scenario sc{"curve", std::move(path), 400, 100, 5, v_uav};
  sc.uavs = 2;
  return sc;
}

/// Three arcs of radius w/2 turning alternately (a short worst_alternating):
/// each lane of two is the outer one every other arc, where fixed lanes'
/// lawn mowers lose most.
Scenario alternating_arcs() {
  std::vector<Piece> pieces;
  for (int k = 0; k < 3; ++k) pieces.push_back(ArcPiece{200, k % 2 == 0 ? Turn::right : Turn::left, Rational(1, 8), std::nullopt});
  Scenario sc{"alternating", Path({0, 0}, {1, 0}, std::move(pieces)), 400, 100, 5, 20};
  sc.uavs = 2;
  return sc;
}

SpatialResult spatial_of(const Scenario& sc, const TeamPlan& team) {
  return verify_spatial(Corridor(sc.path, sc.w), team, sc.f);
}

TemporalResult temporal_at(const Scenario& sc, const TeamPlan& team, const Rational& v, bool status_only) {
  Scenario at = sc;
  at.v_uav = v;
  TemporalOptions options;
  options.status_only = status_only;
  options.tolerance_percent = Rational(1, 10);
  return verify_temporal(Corridor(sc.path, sc.w), team, at, spatial_of(sc, team), options);
}

/// The least certified complete speed of a team, to 1/20 m/s.
SpeedBracket bracket_of(const Scenario& sc, const TeamPlan& team) {
  const Corridor corridor(sc.path, sc.w);
  const MinSpeedResult r = min_speed(corridor, team, sc, spatial_of(sc, team), SpeedCriterion::complete, Rational(1, 20));
  EXPECT_TRUE(r.bracket.has_value()) << r.reason;
  return r.bracket ? *r.bracket : SpeedBracket{0, 0};
}

Rational least_speed_of(const Scenario& sc, const TeamPlan& team) { return bracket_of(sc, team).hi; }

class TeamSearchPlanners : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { least_speed_ = new TeamPlan(LeastSpeedPlanner().plan_team(team_curve(10))); }
  static void TearDownTestSuite() { delete least_speed_; }
  static TeamPlan* least_speed_;
};
TeamPlan* TeamSearchPlanners::least_speed_ = nullptr;

TEST_F(TeamSearchPlanners, LeastSpeedTeamIsCertifiedCompleteAtItsClaim) {
  const Scenario sc = team_curve(10);
  ASSERT_EQ(least_speed_->size(), 2U);
  ASSERT_TRUE(least_speed_->claims.complete_at.has_value()) << least_speed_->claims.fallback;
  EXPECT_EQ(least_speed_->planner, "least-speed");
  EXPECT_EQ(spatial_of(sc, *least_speed_).gap_free, Certainty::yes);
  const TemporalResult r = temporal_at(sc, *least_speed_, *least_speed_->claims.complete_at, true);
  EXPECT_EQ(r.status, TemporalStatus::complete) << r.reason;
}

TEST_F(TeamSearchPlanners, LeastSpeedTeamIsNoSlowerThanTheFixedLaneStrategies) {
  const Scenario sc = team_curve(10);
  // The claim holds, so the least speed is at most the claim, and the
  // failing end of an independent bracket lies below it.
  EXPECT_LT(bracket_of(sc, *least_speed_).lo, *least_speed_->claims.complete_at);
  for (const std::string name : {"clm-certified", "clm-balanced"}) {
    const Rational theirs = least_speed_of(sc, make_any_planner(name)->plan_team(sc));
    EXPECT_LE(*least_speed_->claims.complete_at, theirs + Rational(1, 20))
        << "least-speed " << to_exact_string(*least_speed_->claims.complete_at) << " vs " << name << " "
        << to_exact_string(theirs);
  }
}

TEST_F(TeamSearchPlanners, TeamClaimsSurviveThePlanFile) {
  const Scenario sc = team_curve(10);
  const TeamPlan back = read_team_plan(parse_json(team_plan_json(*least_speed_).dump(), "team"), sc.path);
  EXPECT_TRUE(back == *least_speed_);
  ASSERT_TRUE(back.claims.complete_at.has_value());
  EXPECT_EQ(*back.claims.complete_at, *least_speed_->claims.complete_at);
  EXPECT_EQ(back.claims.best, least_speed_->claims.best);
  EXPECT_EQ(back.claims.searched, least_speed_->claims.searched);
}

// The route search within each lane (its thin gaps repaired by the
// certifier): the team least-speed returns is certified again here, beats
// the fixed lanes' lawn mowers clearly, and keeps its UAVs apart.
TEST(TeamSearchPlannersTest, RouteSearchInEachLaneIsCertifiedAgainAndBeatsFixedLanes) {
  const Scenario sc = alternating_arcs();
  const TeamPlan team = LeastSpeedPlanner().plan_team(sc);
  ASSERT_TRUE(team.claims.complete_at.has_value()) << team.claims.fallback;
  EXPECT_NE(team.claims.best.find("route search in each lane"), std::string::npos) << team.claims.best;
  EXPECT_EQ(spatial_of(sc, team).gap_free, Certainty::yes);
  EXPECT_EQ(temporal_at(sc, team, *team.claims.complete_at, true).status, TemporalStatus::complete);
  const SpeedBracket bracket = bracket_of(sc, team);
  EXPECT_LT(bracket.lo, *team.claims.complete_at);
  const Rational ours = bracket.hi;
  for (const std::string name : {"clm-certified", "clm-balanced"}) {
    const Rational theirs = least_speed_of(sc, make_any_planner(name)->plan_team(sc));
    EXPECT_LT(ours, theirs - 1) << "least-speed " << to_exact_string(ours) << " vs " << name << " " << to_exact_string(theirs);
  }
  const auto separation = min_separation(team, sc);
  ASSERT_TRUE(separation.has_value());
  EXPECT_GT(separation->lo_rational(), sc.f / 2);
}

TEST(TeamSearchPlannersTest, MaxCoverageTeamIsCertifiedAtItsClaimAndCoversNoLessThanBalancedLanes) {
  const Scenario sc = team_curve(7);
  const TeamPlan team = MaxCoveragePlanner().plan_team(sc);
  ASSERT_TRUE(team.claims.coverage_percent.has_value()) << team.claims.fallback;
  ASSERT_EQ(*team.claims.coverage_at, sc.v_uav);
  const Interval again = temporal_at(sc, team, sc.v_uav, false).coverage_percent;
  // The claim encloses the coverage, and so does the recomputed enclosure: they meet.
  EXPECT_LE(team.claims.coverage_percent->first, again.hi_rational());
  EXPECT_LE(again.lo_rational(), team.claims.coverage_percent->second);
  const Interval balanced = temporal_at(sc, make_any_planner("clm-balanced")->plan_team(sc), sc.v_uav, false).coverage_percent;
  EXPECT_GE(team.claims.coverage_percent->first + Rational(1, 10), balanced.lo_rational());
}

TEST(TeamSearchPlannersTest, AFiniteHorizonTeamFallsBackToBalancedLanesAndSaysSo) {
  Scenario sc = team_curve(20);
  sc.horizon = Rational(200);
  const TeamPlan team = LeastSpeedPlanner().plan_team(sc);
  EXPECT_NE(team.claims.searched.find("clm-balanced"), std::string::npos) << team.claims.searched;
  if (team.claims.complete_at) EXPECT_EQ(temporal_at(sc, team, *team.claims.complete_at, true).status, TemporalStatus::complete);
}

}  // namespace
}  // namespace clm
