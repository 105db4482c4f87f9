// The spur repair (planner/gap_spurs.h): slivers between two lanes, on a
// line and on an arc, closed by spurs from the leg beside them; each verdict
// comes from the exact spatial verifier.

#include "planner/gap_spurs.h"

#include "geometry/corridor.h"
#include "geometry/rotation.h"
#include "proofs/spatial_verifier.h"

#include <gtest/gtest.h>

#include <cmath>
#include <tuple>
#include <vector>

namespace clm {
namespace {

/// Up to `rounds` repairs of the verifier's gap witnesses, as the
/// certified planners make them; the final verdict.
Certainty repaired(const Corridor& corridor, Plan& plan, const Rational& f, int rounds) {
  SpatialResult spatial = verify_spatial(corridor, plan, f);
  for (int round = 0; round < rounds && spatial.gap_free == Certainty::no; ++round) {
    std::vector<Point2> witnesses;
    for (const auto& gap : spatial.gaps) witnesses.push_back(gap.witness);
    plan = add_spurs_toward(plan, f, witnesses, f / 50);
    spatial = verify_spatial(corridor, plan, f);
  }
  return spatial.gap_free;
}

Plan plan_of(std::vector<Leg> legs) {
  Plan plan;
  plan.start = std::visit([](const auto& leg) {
    if constexpr (std::is_same_v<std::decay_t<decltype(leg)>, HoverLeg>) return Point2{};
    else return leg.from;
  }, legs.front());
  plan.legs = std::move(legs);
  plan.roles.assign(plan.legs.size(), LegRole::transit);
  return plan;
}

// A straight corridor 200 m wide, f = 100: a lane at offset 50 and one at
// -50.1 leave a strip 0.1 m wide along the first 100 m (the step between
// them covers the rest).
TEST(GapSpurs, CloseASliverBetweenTwoLanesOnALine) {
  const Rational w = 200, f = 100;
  const Path path({0, 0}, {1, 0}, {LinePiece{200}});
  const Corridor corridor(path, w);
  const Rational low = -Rational(501, 10);
  Plan plan = plan_of({LineLeg{{50, 50}, {150, 50}}, LineLeg{{150, 50}, {150, low}}, LineLeg{{150, low}, {50, low}}});
  ASSERT_EQ(verify_spatial(corridor, plan, f).gap_free, Certainty::no);
  const std::size_t legs_before = plan.legs.size();
  EXPECT_EQ(repaired(corridor, plan, f, 3), Certainty::yes);
  EXPECT_GT(plan.legs.size(), legs_before);
  // Every spur is short: the 0.1 m of sliver plus the margin (2 m), rounded
  // up to 1 cm; the step between the lanes stays the only other across move.
  std::size_t spurs = 0;
  for (const auto& leg : plan.legs) {
    const auto& line = std::get<LineLeg>(leg);
    if (line.from.x != line.to.x || line.from.x == 150) continue;
    ++spurs;
    EXPECT_LE(abs(line.to.y - line.from.y), Rational(211, 100));
  }
  EXPECT_GE(spurs, 2u);  // out and back
}

// A left arc of radius 400, w = 200: lanes at radius 450 and 340 (offsets
// -50 and 60). The inner lane's swath reaches radius sqrt(390^2 + 50^2) =
// 393.2 only, so a band about 6.8 m wide is left between them; spurs from
// the inner lane, radial and exact, close it.
TEST(GapSpurs, CloseABandBesideAnArcLane) {
  const Rational w = 200, f = 100;
  const Path path({0, 0}, {1, 0}, {ArcPiece{400, Turn::left, Rational(1, 8), std::nullopt}});
  const Corridor corridor(path, w);
  const Point2 center{0, 400};
  const Rotation turn = Rotation::from_tan_half(Rational(1, 8));
  const auto at = [&](const Rational& rho, bool turned) {
    const Vec2 down{0, -rho};
    return center + (turned ? turn.apply(down) : down);
  };
  // Out along the outer lane, in along the arc's end, back along the inner
  // lane: three legs, each exact (the radial step has length 110).
  Plan plan = plan_of({ArcLeg{center, at(450, false), at(450, true), true}, LineLeg{at(450, true), at(340, true)},
                       ArcLeg{center, at(340, true), at(340, false), false}});
  ASSERT_EQ(verify_spatial(corridor, plan, f).gap_free, Certainty::no);
  EXPECT_EQ(repaired(corridor, plan, f, 3), Certainty::yes);
  // Every spur runs along a radius (the step too: exactly, as the radii of
  // these lanes are rational) and reaches at most f/4 + margin + 1 cm
  // beyond a lane's half footprint.
  for (const auto& leg : plan.legs) {
    const auto* line = std::get_if<LineLeg>(&leg);
    if (line == nullptr) continue;
    EXPECT_EQ(cross(line->from - center, line->to - center), 0);
    if (line->from != at(450, true)) {
      EXPECT_LE(squared_length(line->to - line->from), Rational(2701, 100) * Rational(2701, 100));
    }
  }
}

// A point 60 m past a lane's end and 10 m to its side is not beside it: the
// spur leaves the end straight toward it, and the square at its tip holds
// the point (checked exactly in the spur's own frame).
TEST(GapSpurs, ReachAPointPastALegsEndStraightTowardIt) {
  const Rational f = 100, margin = f / 50;
  const Plan plan = plan_of({LineLeg{{50, 50}, {150, 50}}});
  const Point2 x{210, 60};
  const Plan out = add_spurs_toward(plan, f, {x}, margin);
  ASSERT_EQ(out.legs.size(), 3u);
  const auto& spur = std::get<LineLeg>(out.legs[1]);
  EXPECT_EQ(spur.from, (Point2{150, 50}));
  EXPECT_EQ(std::get<LineLeg>(out.legs[2]), (LineLeg{spur.to, spur.from}));
  const auto reach = spur_reach(plan, f, x, margin);
  ASSERT_TRUE(reach);
  // sqrt(60^2 + 10^2) - 50 + 2 = 12.83 m, rounded up to 1 cm.
  EXPECT_EQ(*reach, Rational(1283, 100));
  EXPECT_EQ(squared_length(spur.to - spur.from), *reach * *reach);
  const Vec2 n{(spur.to.x - spur.from.x) / *reach, (spur.to.y - spur.from.y) / *reach};
  EXPECT_LE(abs(dot(x - spur.to, n)), f / 2);
  EXPECT_LE(abs(cross(n, x - spur.to)), f / 2);
  EXPECT_GE(dot(x - spur.to, n), f / 2 - margin - Rational(1, 100));
}

// A late spur's margin grows to carry its tip further along the normal,
// not to narrow what counts as beside: a point 47 m past a lane's end and
// 51 m to its side gets a spur along the normal with a 12 m margin as with
// 2 m (on r200 a 12 m margin sent it straight toward the point, a spur
// 32.5 m long that mapped the late strip no sooner, and the late spurs
// stopped at 23.194 m/s instead of 23.169). Exact check: the tip's square
// holds the point.
TEST(GapSpurs, AGrownMarginStillSpursAlongTheNormalBesideAnEnd) {
  const Rational f = 100;
  const Plan plan = plan_of({LineLeg{{50, 50}, {150, 50}}});
  const Point2 x{197, 101};
  for (const Rational& margin : std::vector<Rational>{f / 50, 12}) {
    const Plan out = add_spurs_toward(plan, f, {x}, margin);
    ASSERT_EQ(out.legs.size(), 3u) << margin;
    const auto& spur = std::get<LineLeg>(out.legs[1]);
    EXPECT_EQ(spur, (LineLeg{{150, 50}, {150, 50 + 1 + margin}})) << margin;
    EXPECT_LE(abs(x.x - spur.to.x), f / 2);
    EXPECT_LE(abs(x.y - spur.to.y), f / 2);
  }
}

// A late point past an arc lane's end, beyond its end square's reach, gets
// a spur that flies on along the lane's circle and back (on r200 the outer
// lane's end left a strip of the outer edge to a traversal 27 s later): a
// lane of radius 350 about the origin, turned by tan(theta/2) = 1/4 (28.07
// deg), and a point at radius 395, 9 deg past the end. The tip turns by
// 9 deg - asin(48 / 395) = 2.02 deg (12.3 m), stays on the circle exactly,
// and its square, square to the circle there, holds the point with the
// margin ahead to spare (exact check in the tip's own frame). Straight
// spurs only, and the gap repair, leave such a point alone as before.
TEST(GapSpurs, FlyOnAlongAnArcTowardALatePointPastItsEnd) {
  const Rational f = 100, margin = f / 50, rho = 350;
  const Point2 center{0, 0};
  const SpurAllowed any = [](std::size_t, double, double) { return true; };
  // Counterclockwise, and mirrored in the x axis (clockwise).
  for (const int sign : {1, -1}) {
    const Vec2 turned = Rotation::from_tan_half(Rational(1, 4)).apply(Vec2{rho, 0});
    const Point2 end = center + Vec2{turned.x, sign * turned.y};
    const Plan plan = plan_of({ArcLeg{center, {rho, 0}, end, sign > 0}});
    const double past = 2 * std::atan(0.25) + 9 * std::acos(-1.0) / 180;
    const Point2 x{Rational(395 * std::cos(past)), Rational(sign * 395 * std::sin(past))};
    const auto out = add_spur_toward(plan, f, x, margin, any, SpurShapes::also_along_arcs);
    ASSERT_TRUE(out) << sign;
    ASSERT_EQ(out->legs.size(), 3u);
    EXPECT_EQ(out->legs[0], plan.legs[0]);
    const auto& on = std::get<ArcLeg>(out->legs[1]);
    EXPECT_EQ(on.center, center);
    EXPECT_EQ(on.from, end);
    EXPECT_EQ(on.ccw, sign > 0);
    EXPECT_EQ(std::get<ArcLeg>(out->legs[2]), (ArcLeg{center, on.to, end, sign < 0}));
    const Point2 tip = on.to;
    EXPECT_EQ(squared_length(tip - center), rho * rho);
    // The tip turned on past the end, not back.
    EXPECT_GT(sign * cross(end - center, tip - center), 0);
    const Vec2 radial{(tip.x - center.x) / rho, (tip.y - center.y) / rho};
    const Vec2 heading{-sign * radial.y, sign * radial.x};
    const Rational ahead = dot(x - tip, heading), across = dot(x - tip, radial);
    EXPECT_LE(ahead, f / 2 - margin);
    EXPECT_GE(ahead, f / 2 - margin - Rational(1, 100));
    EXPECT_LE(abs(across), f / 2);
    const auto reach = spur_reach(plan, f, x, margin, any, SpurShapes::also_along_arcs);
    ASSERT_TRUE(reach);
    EXPECT_GT(*reach, 12);
    EXPECT_LT(*reach, 13);
    // Straight spurs only (the first round of late spurs, and the gap
    // repair): past the arc's end the point is left to the next leg.
    EXPECT_FALSE(add_spur_toward(plan, f, x, margin, any));
    EXPECT_EQ(add_spurs_toward(plan, f, {x}, margin).legs, plan.legs);
  }
}

// A point no leg passes within f/2 + f/4 of gets no spur: the repair is for
// slivers, not for a missing part of the plan.
TEST(GapSpurs, LeaveAFarPointAlone) {
  const Rational f = 100;
  const Plan plan = plan_of({LineLeg{{50, 50}, {150, 50}}});
  const Plan out = add_spurs_toward(plan, f, {Point2{100, -30}}, f / 50);
  EXPECT_EQ(out.legs, plan.legs);
}

// A late point between two lanes gets its spur from the nearest leg the
// caller admits (one the UAV reaches in time): here a point 55 m above the
// lower lane and 45 m below the upper one, 5 m beyond the upper lane's half
// footprint and 5 m beyond the lower's.
TEST(GapSpurs, TakeTheNearestAdmittedLegForALatePoint) {
  const Rational f = 100, margin = f / 50;
  const Plan plan = plan_of({LineLeg{{0, 0}, {200, 0}}, LineLeg{{200, 0}, {200, 110}}, LineLeg{{200, 110}, {0, 110}}});
  const Point2 x{100, 55};
  const SpurAllowed any = [](std::size_t, double, double) { return true; };
  const auto first = add_spur_toward(plan, f, x, margin, any);
  ASSERT_TRUE(first);
  // Both lanes are 55 m away: the first one found (the lower) takes it, at
  // its foot, 100 m along, along its normal, 5 + 2 m long.
  const auto& up = std::get<LineLeg>(first->legs[1]);
  EXPECT_EQ(up, (LineLeg{{100, 0}, {100, 7}}));
  EXPECT_EQ(std::get<LineLeg>(first->legs[2]), (LineLeg{{100, 7}, {100, 0}}));
  // The caller is asked about each leg within reach (not the step, 100 m
  // away), told where the foot lies along it and how long the spur is;
  // refusing the lower lane leaves the spur to the upper one.
  std::vector<std::tuple<std::size_t, double, double>> asked;
  const SpurAllowed not_first = [&](std::size_t leg, double along, double reach) {
    asked.emplace_back(leg, along, reach);
    return leg != 0;
  };
  const auto second = add_spur_toward(plan, f, x, margin, not_first);
  ASSERT_TRUE(second);
  ASSERT_EQ(asked.size(), 2u);
  EXPECT_EQ(std::get<0>(asked[0]), 0u);
  EXPECT_DOUBLE_EQ(std::get<1>(asked[0]), 100);
  EXPECT_DOUBLE_EQ(std::get<2>(asked[0]), 7);
  EXPECT_EQ(std::get<0>(asked[1]), 2u);
  EXPECT_DOUBLE_EQ(std::get<1>(asked[1]), 100);
  EXPECT_EQ(second->legs.size(), 6u);
  EXPECT_EQ(std::get<LineLeg>(second->legs[3]), (LineLeg{{100, 110}, {100, 103}}));
  // Refusing both: no spur.
  EXPECT_FALSE(add_spur_toward(plan, f, x, margin, [](std::size_t, double, double) { return false; }));
}

// A late point at a corner of a lane's end square, 49.8 m past the end
// and 0.02 m beyond its side (random's corridor edge beside a traversal
// there): a late spur leaves along the normal, 0.02 m + the margin, its
// tip's square holding the point 0.2 m in from its side; the gap repair
// keeps f/50 of side to spare and flies straight toward it, 22.6 m (on
// random that spur cost more than it gained: 24.033 against 24.004 m/s).
TEST(GapSpurs, ALatePointAtAnEndSquaresCornerGetsASpurAlongTheNormal) {
  const Rational f = 100, margin = f / 50;
  const Plan plan = plan_of({LineLeg{{50, 50}, {150, 50}}});
  const Point2 x{Rational(1998, 10), Rational(10002, 100)};
  const SpurAllowed any = [](std::size_t, double, double) { return true; };
  const auto late = add_spur_toward(plan, f, x, margin, any);
  ASSERT_TRUE(late);
  ASSERT_EQ(late->legs.size(), 3u);
  const auto& spur = std::get<LineLeg>(late->legs[1]);
  // Along the normal from the end: 0.02 m + the margin, rounded up to 1 cm
  // (from doubles, so 2.02 or 2.03).
  EXPECT_EQ(spur.from, (Point2{150, 50}));
  EXPECT_EQ(spur.to.x, 150);
  EXPECT_GE(spur.to.y, 50 + Rational(2, 100) + margin);
  EXPECT_LE(spur.to.y, 50 + Rational(3, 100) + margin);
  EXPECT_LE(abs(x.x - spur.to.x), f / 2);
  EXPECT_LE(abs(x.y - spur.to.y), f / 2);
  const auto straight = spur_reach(plan, f, x, margin);
  ASSERT_TRUE(straight);
  EXPECT_GT(*straight, 20);
}

}  // namespace
}  // namespace clm
