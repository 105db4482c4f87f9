// The planners "least-speed" and "max-coverage": every plan they return is
// certified here again by the exact verifier (never by trusting the claims
// the planner wrote into it), the any-plan speed lower bound stays below
// every certified speed, and a search that finds nothing better returns
// clm-certified's plan and says so.

#include "planner/clm_certified_planner.h"
#include "planner/plan_search.h"
#include "proofs/certified_planners.h"
#include "proofs/min_speed.h"
#include "proofs/speed_lower_bound.h"
#include "proofs/spatial_verifier.h"
#include "proofs/temporal_verifier.h"
#include "test_data.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <variant>

namespace clm {
namespace {

/// A short path with a tight curve (radius w/2: the inner edge is a point,
/// where CLM's traversals fan out the most) between two lines, so that the
/// searches run in seconds. tan(theta/2) = 1/2: a turn of 53.13 deg.
Scenario curve_scenario(const Rational& v_uav) {
  Path path({0, 0}, {1, 0}, {LinePiece{300}, ArcPiece{200, Turn::left, Rational(1, 2), std::nullopt}, LinePiece{300}});
  Scenario sc{"curve", std::move(path), 400, 100, 5, v_uav};
  return sc;
}

::testing::AssertionResult certified_complete_at(const Scenario& scenario, const TeamPlan& plan, const Rational& v) {
  const Corridor corridor(scenario.path, scenario.w);
  const SpatialResult spatial = verify_spatial(corridor, plan, scenario.f);
  if (spatial.gap_free != Certainty::yes) {
    return ::testing::AssertionFailure() << "not certified gap-free (" << spatial.gaps.size() << " gaps)";
  }
  Scenario at = scenario;
  at.v_uav = v;
  TemporalOptions options;
  options.status_only = true;
  const TemporalResult r = verify_temporal(corridor, plan, at, spatial, options);
  if (r.status != TemporalStatus::complete) {
    return ::testing::AssertionFailure() << "not certified complete at " << to_exact_string(v) << " m/s (" << r.reason << ")";
  }
  return ::testing::AssertionSuccess();
}

/// The certified coverage enclosure at scenario.v_uav, recomputed.
Interval certified_coverage(const Scenario& scenario, const TeamPlan& plan) {
  const Corridor corridor(scenario.path, scenario.w);
  const SpatialResult spatial = verify_spatial(corridor, plan, scenario.f);
  TemporalOptions options;
  options.tolerance_percent = Rational(1, 10);
  return verify_temporal(corridor, plan, scenario, spatial, options).coverage_percent;
}

/// The least certified complete speed of a plan, to 1/20 m/s.
Rational certified_least_speed(const Scenario& scenario, const TeamPlan& plan) {
  const Corridor corridor(scenario.path, scenario.w);
  const SpatialResult spatial = verify_spatial(corridor, plan, scenario.f);
  const MinSpeedResult r = min_speed(corridor, plan, scenario, spatial, SpeedCriterion::complete, Rational(1, 20));
  EXPECT_TRUE(r.bracket.has_value()) << r.reason;
  return r.bracket ? r.bracket->hi : Rational(0);
}

/// The angles turned, on the path's second piece (an arc), at the plan's
/// traversal positions there, in order, repeats dropped.
std::vector<double> arc_traversal_angles(const Plan& plan) {
  std::vector<double> angles;
  for (const auto& at : plan.traversals) {
    if (at.piece != 1) continue;
    const double phi = 2 * std::atan(at.at.convert_to<double>());
    if (angles.empty() || std::abs(angles.back() - phi) > 1e-9) angles.push_back(phi);
  }
  return angles;
}

class CertifiedPlanners : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const Scenario sc = curve_scenario(20);
    least_speed_ = new Plan(LeastSpeedPlanner().plan(sc));
    clm_certified_ = new Plan(ClmCertifiedPlanner().plan(sc));
  }
  static void TearDownTestSuite() {
    delete least_speed_;
    delete clm_certified_;
  }
  static Plan* least_speed_;
  static Plan* clm_certified_;
};
Plan* CertifiedPlanners::least_speed_ = nullptr;
Plan* CertifiedPlanners::clm_certified_ = nullptr;

TEST_F(CertifiedPlanners, LeastSpeedPlanIsCertifiedCompleteAtItsClaim) {
  const Scenario sc = curve_scenario(20);
  ASSERT_TRUE(least_speed_->claims.complete_at.has_value()) << least_speed_->claims.fallback;
  EXPECT_EQ(least_speed_->planner, "least-speed");
  EXPECT_TRUE(certified_complete_at(sc, *least_speed_, *least_speed_->claims.complete_at));
}

TEST_F(CertifiedPlanners, LeastSpeedBeatsClmCertifiedOnATightCurve) {
  const Scenario sc = curve_scenario(20);
  const Rational ours = certified_least_speed(sc, *least_speed_);
  const Rational theirs = certified_least_speed(sc, *clm_certified_);
  EXPECT_LE(ours, theirs) << "least-speed " << to_exact_string(ours) << " vs clm-certified " << to_exact_string(theirs);
  EXPECT_TRUE(least_speed_->claims.fallback.empty()) << least_speed_->claims.fallback;
  EXPECT_FALSE(least_speed_->claims.searched.empty());
  // The model's grids as fractions of f and in metres (f = 17 m once read "0 m").
  EXPECT_NE(least_speed_->claims.searched.find("sample grid of f/25 (4 m), ranked on one of f/50 (2 m)"), std::string::npos)
      << least_speed_->claims.searched;
}

// The lane blocks (lanes along the curve flown forward and back) are what
// least-speed's plan uses on this curve: it flies an arc clockwise on a left
// turn (a lane back), and its certified least speed is below the 23.38 m/s
// of the family without lane blocks (measured 2026-12-16; 21.16 with them).
TEST_F(CertifiedPlanners, LeastSpeedFliesLaneBlocksOnATightCurve) {
  const Scenario sc = curve_scenario(20);
  std::size_t lanes_back = 0;
  for (const auto& leg : least_speed_->legs) {
    if (const auto* arc = std::get_if<ArcLeg>(&leg); arc != nullptr && !arc->ccw) ++lanes_back;
  }
  EXPECT_GE(lanes_back, 1u);
  const Rational ours = certified_least_speed(sc, *least_speed_);
  EXPECT_LE(ours, Rational(22)) << "least-speed " << to_exact_string(ours);
}

// Alternating arcs of radius w/2 (the first 8 of worst_alternating_chord):
// the lines at every other junction are parallel and under f apart, and
// least-speed's plan flies traversals at about every other junction only
// (junction skips, with outer-edge extensions), certified complete again
// here and much faster than clm-certified's traversal at every junction.
TEST(CertifiedPlannersTest, LeastSpeedSkipsJunctionsWhereHalfWidthArcsAlternate) {
  std::vector<Piece> pieces;
  for (int i = 0; i < 8; ++i) {
    pieces.push_back(ArcPiece{Rational(145, 4), i % 2 == 0 ? Turn::right : Turn::left, Rational(17, 144), std::nullopt});
  }
  const Scenario sc{"alternating", Path({0, 0}, {1, 0}, pieces), Rational(145, 2), 17, 5, 25};
  const Plan ours = LeastSpeedPlanner().plan(sc);
  ASSERT_TRUE(ours.claims.complete_at.has_value()) << ours.claims.fallback;
  EXPECT_TRUE(certified_complete_at(sc, ours, *ours.claims.complete_at));
  const Plan theirs = ClmCertifiedPlanner().plan(sc);
  const Rational v_ours = certified_least_speed(sc, ours), v_theirs = certified_least_speed(sc, theirs);
  EXPECT_LT(v_ours, v_theirs - 5) << "least-speed " << to_exact_string(v_ours) << " vs clm-certified " << to_exact_string(v_theirs);
  const auto positions = [](const Plan& plan) {
    std::vector<PathPosition> out;
    for (const auto& at : plan.traversals) {
      if (std::find(out.begin(), out.end(), at) == out.end()) out.push_back(at);
    }
    return out.size();
  };
  // clm-certified crosses at all 9 junctions; least-speed at 6 positions
  // (measured 2026-12-16).
  EXPECT_LE(positions(ours) + 3, positions(theirs)) << positions(ours) << " vs " << positions(theirs);
}

// On an arc of r600's radius and width, a move along the outer edge
// between two traversals (an outer transfer) maps the f-wide band there
// itself, so least-speed spaces those two by the chord at R + w/2 - f (0.1430
// rad here) rather than at the outer edge R + w/2 (0.1251 rad, the spacing
// of every other pair): the plan, certified complete at its claim here
// again, has consecutive traversals on the arc wider apart than the outer
// chord bound, and at least one in three of its gaps there is. None is
// more than 1 % beyond the transfer chord: the polish's suffix shifts (4 m
// steps) may widen a gap a little past that bound where the gap check
// allows it (0.143772 rad against 0.143122 here), and the exact verifier,
// not the bound, decides that the plan is gap-free.
TEST(CertifiedPlannersTest, LeastSpeedSpacesTraversalsBeyondTheOuterChordWhereAnOuterTransferJoinsThem) {
  const Rational radius = 600;
  const Scenario sc{"arc600", Path({0, 0}, {1, 0}, {LinePiece{100}, ArcPiece{radius, Turn::left, Rational(1, 2), std::nullopt}, LinePiece{100}}),
                    400, 100, 5, 25};
  const Plan ours = LeastSpeedPlanner().plan(sc);
  ASSERT_TRUE(ours.claims.complete_at.has_value()) << ours.claims.fallback;
  EXPECT_TRUE(certified_complete_at(sc, ours, *ours.claims.complete_at));
  const std::vector<double> angles = arc_traversal_angles(ours);
  ASSERT_GE(angles.size(), 4u);
  const double outer_chord = 2 * std::asin(50.0 / 800.0), transfer_chord = 2 * std::asin(50.0 / 700.0);
  std::size_t gaps = 0, wide = 0;
  for (std::size_t i = 1; i < angles.size(); ++i) {
    const double gap = angles[i] - angles[i - 1];
    ++gaps;
    if (gap > outer_chord * 1.01) ++wide;
    EXPECT_LE(gap, transfer_chord * 1.01) << i;
  }
  EXPECT_GE(3 * wide, gaps) << wide << " of " << gaps;
}

// max-coverage's search spaces traversals joined by an outer transfer the
// same way (r600 at 20 m/s: 88.12 -> 89.13 %): on the same arc of radius
// 600 at 20 m/s, where it maps part of the corridor in time, its plan,
// certified at its claim again, has arc gaps beyond the outer chord bound
// and none beyond the transfer chord bound.
TEST(CertifiedPlannersTest, MaxCoverageSpacesTraversalsBeyondTheOuterChordWhereAnOuterTransferJoinsThem) {
  const Scenario sc{"arc600", Path({0, 0}, {1, 0}, {LinePiece{100}, ArcPiece{600, Turn::left, Rational(1, 2), std::nullopt}, LinePiece{100}}),
                    400, 100, 5, 20};
  const Plan ours = MaxCoveragePlanner().plan(sc);
  ASSERT_TRUE(ours.claims.coverage_percent.has_value()) << ours.claims.fallback;
  const Interval again = certified_coverage(sc, ours);
  EXPECT_FALSE(again.hi_rational() < ours.claims.coverage_percent->first || ours.claims.coverage_percent->second < again.lo_rational())
      << "recomputed " << again.text();
  EXPECT_LT(again.hi_rational(), 100);  // the coverage search's plan, not least-speed's
  const std::vector<double> angles = arc_traversal_angles(ours);
  ASSERT_GE(angles.size(), 4u);
  const double outer_chord = 2 * std::asin(50.0 / 800.0), transfer_chord = 2 * std::asin(50.0 / 712.5);
  std::size_t wide = 0;
  for (std::size_t i = 1; i < angles.size(); ++i) {
    const double gap = angles[i] - angles[i - 1];
    if (gap > outer_chord * 1.01 && gap <= transfer_chord * 1.001) ++wide;
  }
  EXPECT_GT(wide, 0u);
}

// On a tight curve (radius at most w, where lane blocks are proposed) the
// lane-block beam runs again with transfer chords, its routes a family of
// their own that the certifier verifies apart (r400: 24.33 m/s against the
// lane-block family's 24.50; in that family itself the chords cost r200
// 0.15 m/s). On a 53 deg arc of radius 400 that family is there, holds
// no plan another family has, and spaces some pair of traversals beyond
// the outer chord bound 2 asin(f / 2 (R + w/2)) but within the transfer
// chord bound 2 asin(f / 2 (R + w/2 - 7f/8)). (The fixture's tests above
// certify what least-speed returns on a tight curve, this family included.)
TEST(CertifiedPlannersTest, LeastSpeedVerifiesTheLaneBlockBeamWithTransferChordsApart) {
  const Scenario sc{"arc400", Path({0, 0}, {1, 0}, {LinePiece{100}, ArcPiece{400, Turn::left, Rational(1, 2), std::nullopt}, LinePiece{100}}),
                    400, 100, 5, 25};
  const PlanSearchResult search = least_speed_candidates(sc);
  const double outer_chord = 2 * std::asin(50.0 / 600.0), transfer_chord = 2 * std::asin(50.0 / 512.5);
  std::size_t chords = 0, spaced = 0;
  for (const auto& c : search.candidates) {
    if (c.family != CandidateFamily::lane_blocks_chords) continue;
    ++chords;
    for (const auto& other : search.candidates) {
      if (&other != &c) {
        EXPECT_FALSE(other.plan == c.plan) << c.origin << " and " << other.origin;
      }
    }
    const std::vector<double> angles = arc_traversal_angles(c.plan);
    for (std::size_t i = 1; i < angles.size(); ++i) {
      const double gap = angles[i] - angles[i - 1];
      spaced += gap > outer_chord * 1.01 && gap <= transfer_chord * 1.001;
    }
  }
  EXPECT_GT(chords, 0u);
  EXPECT_GT(spaced, 0u);
}

TEST_F(CertifiedPlanners, LowerBoundHoldsBelowEveryCertifiedSpeed) {
  const Scenario sc = curve_scenario(20);
  const Corridor corridor(sc.path, sc.w);
  const SpeedLowerBound lower = speed_lower_bound(corridor, sc);
  ASSERT_TRUE(lower.bound.is_certainly_positive());
  for (const Plan* plan : {least_speed_, clm_certified_}) {
    const Rational v = certified_least_speed(sc, *plan);
    EXPECT_TRUE(lower.bound.is_certainly_less_than(Interval(v)))
        << plan->planner << " complete at " << to_exact_string(v) << " m/s, bound " << lower.bound.text();
  }
}

// The bound recomputed by hand for a straight path of length L, where A(L)
// is the rectangle w L: (w L - pi f^2 / 2) / (sqrt(2) f (f + L) / v_gv).
TEST(SpeedLowerBound, MatchesTheClosedFormOnALine) {
  for (const int length : {100, 400, 2000}) {
    Scenario sc{"line", Path({0, 0}, {1, 0}, {LinePiece{length}}), 400, 100, 5, 20};
    const SpeedLowerBound lower = speed_lower_bound(Corridor(sc.path, sc.w), sc);
    const double w = 400, f = 100, v_gv = 5, pi = std::acos(-1.0);
    const double expected = (w * length - pi * f * f / 2) / (std::sqrt(2.0) * f * (f + length) / v_gv);
    EXPECT_NEAR(lower.bound.approx(), expected, 1e-9 * expected) << "L = " << length;
    EXPECT_LT(lower.bound.width(), 1e-9 * expected);
  }
}

// K UAVs share the area: the bound is over K of the corridor, so a team of
// two needs at least the bound of half the area.
TEST(SpeedLowerBound, TeamsShareTheArea) {
  Scenario one{"line", Path({0, 0}, {1, 0}, {LinePiece{2000}}), 400, 100, 5, 20};
  Scenario two = one;
  two.uavs = 2;
  const Corridor corridor(one.path, one.w);
  const double b1 = speed_lower_bound(corridor, one).bound.approx(), b2 = speed_lower_bound(corridor, two).bound.approx();
  EXPECT_LT(b2, b1 / 2 + 1e-9);
  EXPECT_GT(b2, 0);
}

TEST(CertifiedPlannersTest, MaxCoveragePlanIsCertifiedAtItsClaimAndBeatsClmCertified) {
  const Scenario sc = curve_scenario(15);
  const Plan plan = MaxCoveragePlanner().plan(sc);
  ASSERT_TRUE(plan.claims.coverage_percent.has_value()) << plan.claims.fallback;
  ASSERT_TRUE(plan.claims.coverage_at.has_value());
  EXPECT_EQ(*plan.claims.coverage_at, sc.v_uav);
  const Interval ours = certified_coverage(sc, plan);
  // The claim is an enclosure of the same quantity: the two must overlap.
  EXPECT_FALSE(ours.hi_rational() < plan.claims.coverage_percent->first || plan.claims.coverage_percent->second < ours.lo_rational())
      << "recomputed " << ours.text() << ", claimed [" << to_exact_string(plan.claims.coverage_percent->first) << ", "
      << to_exact_string(plan.claims.coverage_percent->second) << "]";
  const Interval theirs = certified_coverage(sc, ClmCertifiedPlanner().plan(sc));
  EXPECT_FALSE(ours.is_certainly_less_than(theirs)) << "max-coverage " << ours.text() << " vs clm-certified " << theirs.text();
}

// Too slow for the whole corridor (15 m/s, where f v = 1500 m^2/s against
// w v_gv = 2000), on a quarter circle of radius 1000: a footprint sweeps at
// most f per metre, so by the deadline's end t_end the UAV maps at most
// f v t_end (the start square aside) of the corridor's w d, 79.2 % here.
// max-coverage's plan, re-certified here, reaches at least 93 % of that
// ceiling (75.07 % measured 2026-12-16; 75.46 % with beam width 64 and no junction skips). Before, the search's score counted
// a strip it skipped as lost only once the strip expired, and its plans
// extended traversal ends over the whole inner-edge bulge between far
// neighbours: 71.3 % (either fix alone: 72.1 %), and on r1000 48.0 %.
TEST(CertifiedPlannersTest, MaxCoverageComesNearTheSweepCeilingOnAWideArc) {
  Path path({0, 0}, {1, 0}, {LinePiece{100}, ArcPiece{1000, Turn::left, 1, std::nullopt}, LinePiece{100}});
  const Scenario sc{"wide arc", std::move(path), 400, 100, 5, 15};
  const Plan plan = MaxCoveragePlanner().plan(sc);
  const Interval ours = certified_coverage(sc, plan);
  const double pi = std::acos(-1.0), d = 200 + 1000 * pi / 2, t_end = 100.0 / 5 + d / 5;
  const double ceiling = 100 * 100 * 15 * t_end / (400 * d);
  EXPECT_GT(ours.lo_rational().convert_to<double>(), 0.93 * ceiling) << ours.text() << " against a ceiling of " << ceiling;
  // The start square is mapped at t = 0 without flying; the turns' corners
  // add a little (the 1 point of slack).
  const double start_square = 100.0 * 100 * 100 / (400 * d);
  EXPECT_LT(ours.hi_rational().convert_to<double>(), ceiling + start_square + 1) << ours.text();
}

// Just above least-speed's certified speed on the tight curve (21.16 m/s,
// measured 2026-12-16), max-coverage's plan is complete: near 100 % it also
// verifies least-speed's plan, whose search the coverage search lacks.
TEST(CertifiedPlannersTest, MaxCoverageNearCompleteIsCompleteWhereLeastSpeedIs) {
  const Scenario sc = curve_scenario(22);
  const Plan plan = MaxCoveragePlanner().plan(sc);
  EXPECT_TRUE(certified_complete_at(sc, plan, sc.v_uav)) << plan.claims.best;
}

// From 23/20 (w/f) v_gv on (23 m/s here), least-speed's plan comes first:
// complete at v_uav, it is returned and the coverage search is not run
// (the plan is certified complete here again, not taken from the claims).
TEST(CertifiedPlannersTest, MaxCoverageFastEnoughTakesLeastSpeedsCompletePlanFirst) {
  const Scenario sc = curve_scenario(25);
  const Plan plan = MaxCoveragePlanner().plan(sc);
  EXPECT_TRUE(certified_complete_at(sc, plan, sc.v_uav)) << plan.claims.best;
  EXPECT_NE(plan.claims.searched.find("least-speed's plan first"), std::string::npos) << plan.claims.searched;
  EXPECT_NE(plan.claims.searched.find("no coverage search"), std::string::npos) << plan.claims.searched;
  EXPECT_EQ(plan.claims.best.rfind("least-speed's plan; coverage [100", 0), 0u) << plan.claims.best;
}

// Fast enough for least-speed's plan first (23 m/s = 23/20 (w/f) v_gv) but
// below its least speed (25.43 m/s on this half turn of radius w/2): the
// coverage search still runs, and its plan wins (measured 2026-12-25,
// session 18: 94.038-94.118 % against 92.006 % for least-speed's plan).
// Both are certified here again. Until session 18 the path was
// data/worst_single_arc.json's 143 deg turn, where least-speed's plan now
// covers more at 23 m/s (96.40 % against 96.22-96.25: the polish shifts
// rows too), so that the coverage search's plan rightly lost there.
TEST(CertifiedPlannersTest, MaxCoverageFastButIncompleteStillSearchesAndKeepsTheBetterPlan) {
  Path path({0, 0}, {1, 0}, {ArcPiece{200, Turn::left, 1, std::nullopt}, ArcPiece{200, Turn::left, 1, std::nullopt}});
  const Scenario sc{"half turn", std::move(path), 400, 100, 5, 23};
  const Plan least = LeastSpeedPlanner().plan(sc);
  ASSERT_TRUE(least.claims.complete_at.has_value()) << least.claims.fallback;
  ASSERT_GT(*least.claims.complete_at, sc.v_uav) << "least-speed's plan is complete at v_uav: not the case under test";
  const Plan plan = MaxCoveragePlanner().plan(sc);
  EXPECT_NE(plan.claims.searched.find("least-speed's plan first"), std::string::npos) << plan.claims.searched;
  EXPECT_EQ(plan.claims.searched.find("no coverage search"), std::string::npos) << plan.claims.searched;
  EXPECT_NE(plan.claims.searched.find("candidates verified exactly"), std::string::npos) << plan.claims.searched;
  // Not least-speed's plan (its claim would begin "least-speed's plan; ").
  EXPECT_EQ(plan.claims.best.rfind("coverage [", 0), 0u) << plan.claims.best;
  const Interval ours = certified_coverage(sc, plan), theirs = certified_coverage(sc, least);
  EXPECT_GT(ours.lo_rational(), theirs.hi_rational()) << "max-coverage " << ours.text() << ", least-speed's plan " << theirs.text();
}

// Where clm-certified's plan is complete at v_uav nothing covers more: it
// is returned, certified here again, and no search runs.
TEST(CertifiedPlannersTest, MaxCoverageReturnsClmCertifiedWhereThatIsComplete) {
  const Scenario sc = curve_scenario(45);
  const Plan plan = MaxCoveragePlanner().plan(sc);
  EXPECT_TRUE(plan == ClmCertifiedPlanner().plan(sc));
  EXPECT_TRUE(certified_complete_at(sc, plan, sc.v_uav)) << plan.claims.best;
  EXPECT_EQ(plan.claims.searched.rfind("nothing: clm-certified's plan is complete", 0), 0u) << plan.claims.searched;
}

// With a finite horizon the search does not apply: the planner returns
// clm-certified's plan, certified, and says so.
TEST(CertifiedPlannersTest, NothingSearchedMeansClmCertifiedSaidSo) {
  Scenario sc = curve_scenario(30);
  sc.horizon = Rational(400);
  const Plan plan = LeastSpeedPlanner().plan(sc);
  EXPECT_TRUE(plan == ClmCertifiedPlanner().plan(sc));
  EXPECT_NE(plan.claims.fallback.find("clm-certified"), std::string::npos) << plan.claims.fallback;
  ASSERT_TRUE(plan.claims.complete_at.has_value());
  EXPECT_TRUE(certified_complete_at(sc, plan, *plan.claims.complete_at));
}

// The claims are never trusted: a plan file's complete_at plays no part in
// what the verifier finds (the same plan with a false claim fails there).
TEST_F(CertifiedPlanners, AFalseClaimIsFoundOut) {
  const Scenario sc = curve_scenario(20);
  const Corridor corridor(sc.path, sc.w);
  const SpeedLowerBound lower = speed_lower_bound(corridor, sc);
  Plan lying = *least_speed_;
  lying.claims.complete_at = lower.bound.lo_rational() / 2;
  EXPECT_FALSE(certified_complete_at(sc, lying, *lying.claims.complete_at));
}

// Late spurs (lower_by_late_spurs). A straight corridor 200 m wide, f =
// 100, v_gv = 5 (t0 = 20 s): traversals at x = 50, 155 and 250, so the
// strip 100 < x < 105 below the path is left to a last leg back along y =
// -50, which maps its point x when its square's front reaches it, after
// 800 - x m of flight, while x expires at 20 + x / 5 s: the plan is complete
// from sup (800 - x) / (20 + x / 5) = 700 / 40 = 17.5 m/s exactly (every
// other point is mapped by 500 m, before 61 s: 8.2 m/s). Spurs from the
// first traversal, flown in its first seconds, map the strip in time; the
// returned plan is then verified again here.
TEST(CertifiedPlannersTest, LateSpursMapAStripInTimeThatOnlyTheLastLegMapsLate) {
  const Path path({0, 0}, {1, 0}, {LinePiece{300}});
  const Scenario sc{"strip", path, 200, 100, 5, 20};
  Plan plan;
  const std::vector<Point2> corners = {{50, -50}, {50, 50}, {155, 50}, {155, -50}, {250, -50}, {250, 50}, {250, -50}, {50, -50}};
  for (std::size_t i = 0; i + 1 < corners.size(); ++i) plan.legs.push_back(LineLeg{corners[i], corners[i + 1]});
  plan.start = corners.front();
  const Corridor corridor(sc.path, sc.w);
  const SpatialResult spatial = verify_spatial(corridor, plan, sc.f);
  ASSERT_EQ(spatial.gap_free, Certainty::yes);
  const MinSpeedResult before = min_speed(corridor, plan, sc, spatial, SpeedCriterion::complete, Rational(1, 20));
  ASSERT_TRUE(before.bracket) << before.reason;
  EXPECT_LT(before.bracket->lo, Rational(35, 2));
  EXPECT_GE(before.bracket->hi, Rational(35, 2));
  const auto after = lower_by_late_spurs(sc, plan, *before.bracket);
  ASSERT_TRUE(after.has_value());
  EXPECT_LT(after->bracket.hi, 10);
  ASSERT_EQ(after->team.size(), 1u);
  const Plan& spurred = after->team.uavs.front();
  EXPECT_GT(spurred.legs.size(), plan.legs.size());
  EXPECT_TRUE(certified_complete_at(sc, spurred, after->bracket.hi));
  EXPECT_FALSE(certified_complete_at(sc, spurred, after->bracket.lo));
  // Every leg of the plan is still flown, in order, with spurs between.
  std::size_t next = 0;
  for (const auto& leg : spurred.legs) {
    if (next < plan.legs.size() && std::get<LineLeg>(leg).to == std::get<LineLeg>(plan.legs[next]).to) ++next;
  }
  EXPECT_EQ(next, plan.legs.size());
  // The rounds went on from each new bracket until one lowered nothing, so
  // one more call finds nothing more.
  EXPECT_FALSE(lower_by_late_spurs(sc, spurred, after->bracket).has_value());
}

// The same strip in a team of two, whose second UAV flies a short leg far
// from it (y = 50, 280 < x < 300): the spurs go to the first UAV, the
// second's leg stays as it was.
TEST(CertifiedPlannersTest, LateSpursInATeamGoToTheUavThatPassesInTime) {
  const Path path({0, 0}, {1, 0}, {LinePiece{300}});
  Scenario sc{"strip", path, 200, 100, 5, 20};
  sc.uavs = 2;
  Plan first, second;
  const std::vector<Point2> corners = {{50, -50}, {50, 50}, {155, 50}, {155, -50}, {250, -50}, {250, 50}, {250, -50}, {50, -50}};
  for (std::size_t i = 0; i + 1 < corners.size(); ++i) first.legs.push_back(LineLeg{corners[i], corners[i + 1]});
  first.start = corners.front();
  second.legs.push_back(LineLeg{{300, 50}, {280, 50}});
  second.start = {300, 50};
  const TeamPlan team({first, second});
  const Corridor corridor(sc.path, sc.w);
  const SpatialResult spatial = verify_spatial(corridor, team, sc.f);
  ASSERT_EQ(spatial.gap_free, Certainty::yes);
  // The bracket [17.45, 18] of the closed form, certified here (a
  // bisection would probe the tangent speed 17.5 itself, where the team's
  // verdict is undecided only after its whole cell budget).
  const SpeedBracket before{Rational(349, 20), 18};
  ASSERT_TRUE(certified_complete_at(sc, team, before.hi));
  ASSERT_FALSE(certified_complete_at(sc, team, before.lo));
  const auto after = lower_by_late_spurs(sc, team, before);
  ASSERT_TRUE(after.has_value());
  EXPECT_LT(after->bracket.hi, 10);
  ASSERT_EQ(after->team.size(), 2u);
  EXPECT_GT(after->team.uavs[0].legs.size(), first.legs.size());
  EXPECT_EQ(after->team.uavs[1].legs, second.legs);
  EXPECT_TRUE(certified_complete_at(sc, after->team, after->bracket.hi));
  EXPECT_FALSE(certified_complete_at(sc, after->team, after->bracket.lo));
}

}  // namespace
}  // namespace clm
