// The library's one call, and the checks it makes of what it is given: a
// plan built in code has not been through a reader.

#include "geometry/input_error.h"
#include "planner/planner.h"
#include "proofs/verify_report.h"

#include <gtest/gtest.h>

namespace clm {
namespace {

/// A 100 m line, w 400, f 100 (the plan below covers it).
Scenario short_line(const Rational& v_uav) {
  return Scenario{"short", Path({0, 0}, {1, 0}, {LinePiece{100}}), 400, 100, 5, v_uav, 0, std::nullopt, "clm", Side::right};
}

/// Two traversals at x = 0 and x = 100 joined along y = 150.
Plan two_traversals() {
  Plan p;
  p.start = {0, -150};
  p.legs = {LineLeg{{0, -150}, {0, 150}}, LineLeg{{0, 150}, {100, 150}}, LineLeg{{100, 150}, {100, -150}}};
  return p;
}

std::string field_of(const std::function<void()>& call) {
  try {
    call();
  } catch (const InputError& e) {
    return e.field();
  }
  return "(no error)";
}

TEST(VerifyReport, OneCallHoldsWhatTheStepsFind) {
  const Scenario sc = short_line(Rational(51, 2));
  const VerifyReport r = verify(sc, TeamPlan(two_traversals()));
  // The footprints reach y = +-200 and x = -50..150: no gap, area 0.
  EXPECT_EQ(r.spatial.gap_free, Certainty::yes);
  EXPECT_TRUE(r.spatial.gap_area.contains(0));
  ASSERT_TRUE(r.temporal.has_value());
  EXPECT_NE(r.temporal->status, TemporalStatus::undecided) << r.temporal->reason;
  // Flown length 300 + 100 + 300 (exact lines).
  EXPECT_TRUE(r.plan.total.length.contains(700));
  EXPECT_FALSE(verify(sc, TeamPlan(two_traversals()), {.spatial_only = true}).temporal.has_value());
}

TEST(VerifyReport, RefusesLegsThatDoNotJoin) {
  Plan broken = two_traversals();
  std::get<LineLeg>(broken.legs[1]).from = {0, 149};
  const Scenario sc = short_line(25);
  EXPECT_EQ(field_of([&] { verify(sc, TeamPlan(broken)); }), "legs[1]");
  // The spatial verifier alone too: it would have certified the jump.
  EXPECT_EQ(field_of([&] { verify_spatial(Corridor(sc.path, sc.w), TeamPlan(broken), sc.f); }), "legs[1]");
}

TEST(VerifyReport, RefusesAScenarioOutOfRange) {
  Scenario sc = short_line(25);
  sc.f = 400;
  EXPECT_EQ(field_of([&] { verify(sc, TeamPlan(two_traversals())); }), "f");
  sc = short_line(0);
  EXPECT_EQ(field_of([&] { verify(sc, TeamPlan(two_traversals())); }), "v_uav");
  sc = short_line(25);
  sc.path = Path({0, 0}, {1, 0}, {ArcPiece{199, Turn::left, Rational(1, 2), {}}});
  EXPECT_EQ(field_of([&] { verify(sc, TeamPlan(two_traversals())); }), "path.pieces[0].arc.radius");
  sc = short_line(25);
  sc.uavs = 2;
  EXPECT_EQ(field_of([&] { verify(sc, TeamPlan(two_traversals())); }), "uavs");
}

/// "field: rule" of the refusal of verify (spatial part only: when a guard
/// is missing, the verification that runs instead should be quick).
std::string refusal(const Scenario& sc, const TeamPlan& team) {
  try {
    verify(sc, team, {.spatial_only = true});
  } catch (const InputError& e) {
    return e.field() + ": " + e.rule();
  }
  return "(no error)";
}

TEST(VerifyReport, RefusesEachScenarioQuantityOutOfRange) {
  const TeamPlan team(two_traversals());
  Scenario sc = short_line(25);
  sc.w = 0;
  EXPECT_EQ(refusal(sc, team), "w: must be > 0");
  sc = short_line(25);
  sc.f = 0;
  EXPECT_EQ(refusal(sc, team), "f: must be > 0");
  sc = short_line(25);
  sc.f = 400;  // f = w
  EXPECT_EQ(refusal(sc, team), "f: footprint f = 400 must be below the corridor width w = 400 (f >= w is the paper's trivial case)");
  sc = short_line(25);
  sc.v_gv = -5;
  EXPECT_EQ(refusal(sc, team), "v_gv: must be > 0");
  sc = short_line(0);
  EXPECT_EQ(refusal(sc, team), "v_uav: must be > 0");
  sc = short_line(25);
  sc.d_map = Rational(-1, 2);
  EXPECT_EQ(refusal(sc, team), "d_map: must be >= 0");
  sc = short_line(25);
  sc.horizon = 0;
  EXPECT_EQ(refusal(sc, team), "horizon: must be > 0");
  sc = short_line(25);
  sc.uavs = 0;  // a range error, not the count mismatch below
  EXPECT_EQ(refusal(sc, team), "uavs: must be a whole number of UAVs from 1 to 64");
  sc = short_line(25);
  sc.uavs = kMostUavs + 1;
  EXPECT_EQ(refusal(sc, TeamPlan(std::vector<Plan>(kMostUavs + 1, two_traversals()))),
            "uavs: must be a whole number of UAVs from 1 to 64");
  sc = short_line(25);
  sc.uavs = 2;
  EXPECT_EQ(refusal(sc, team), "uavs: the plan has 1 UAV(s), the scenario 2");
  // Sound values pass every guard.
  EXPECT_EQ(refusal(short_line(25), team), "(no error)");
}

TEST(VerifyReport, ChecksTheScenarioBeforeThePlan) {
  // The corridor checks the arc radius too, but only after the plan: a
  // scenario too tight for its path is named even when the plan is broken.
  Scenario sc = short_line(25);
  sc.path = Path({0, 0}, {1, 0}, {ArcPiece{199, Turn::left, Rational(1, 2), {}}});
  Plan broken = two_traversals();
  std::get<LineLeg>(broken.legs[1]).from = {0, 149};
  EXPECT_EQ(refusal(sc, TeamPlan(broken)).rfind("path.pieces[0].arc.radius: ", 0), 0u) << refusal(sc, TeamPlan(broken));
}

TEST(VerifyReport, RefusesEachKindOfBrokenPlan) {
  const Scenario sc = short_line(25);
  Plan p = two_traversals();
  p.start = {0, -149};
  EXPECT_EQ(refusal(sc, TeamPlan(p)), "legs[0]: does not start where the previous leg ended (0, -149)");
  p = two_traversals();
  p.legs[1] = LineLeg{{0, 150}, {0, 150}};
  EXPECT_EQ(refusal(sc, TeamPlan(p)), "legs[1]: has zero length");
  p = two_traversals();
  p.legs[1] = ArcLeg{{50, 150}, {0, 150}, {100, 151}, false};
  EXPECT_EQ(refusal(sc, TeamPlan(p)), "legs[1].arc: from and to are not at the same distance from the center");
  p = two_traversals();
  p.legs.push_back(HoverLeg{{1, 0}});
  EXPECT_EQ(refusal(sc, TeamPlan(p)), "legs[3].hover.until_known.piece: must be below the path's piece count 1");
  p = two_traversals();
  p.legs.push_back(HoverLeg{{0, 101}});
  EXPECT_EQ(refusal(sc, TeamPlan(p)), "legs[3].hover.until_known.at: must lie in [0, 100] on piece 0");
  Plan hover_only;
  hover_only.start = {0, 0};
  hover_only.legs = {HoverLeg{{0, 0}}};
  EXPECT_EQ(refusal(sc, TeamPlan(hover_only)), "legs: must hold at least one line or arc leg");
  EXPECT_EQ(refusal(sc, TeamPlan(std::vector<Plan>{})), "uavs: must hold at least one UAV");
}

TEST(VerifyReport, TeamRefusalsNameTheUav) {
  Scenario sc = short_line(25);
  sc.uavs = 2;
  Plan broken = two_traversals();
  std::get<LineLeg>(broken.legs[2]).from = {100, 149};
  EXPECT_EQ(refusal(sc, TeamPlan(std::vector<Plan>{two_traversals(), broken})), "uavs[1].legs[2]: does not start where the previous leg ended (100, 150)");
  Plan hover_only;
  hover_only.legs = {HoverLeg{{0, 0}}};
  EXPECT_EQ(refusal(sc, TeamPlan(std::vector<Plan>{hover_only, two_traversals()})), "uavs[0].legs: must hold at least one line or arc leg");
}

}  // namespace
}  // namespace clm
