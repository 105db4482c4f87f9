// The least-speed search: brackets with decimal ends, and a search that
// steps past undecided verdicts.

#include "planner/planner.h"
#include "proofs/min_speed.h"
#include "proofs/speed_bracket.h"

#include <gtest/gtest.h>

namespace clm {
namespace {

TEST(MinSpeed, BracketEndsAreShortDecimalsWhenTheStartIsAThird) {
  // A team of three starts the search from (w/f) v_gv / 6 and 2 (w/f) v_gv / 3,
  // thirds of 20 m/s; the bracket must still end on decimals.
  Scenario sc{"line", Path({0, 0}, {1, 0}, {LinePiece{600}}), 400, 100, 5, 25, 0, std::nullopt, "clm", Side::right};
  sc.uavs = 3;
  const TeamPlan plan = make_planner("clm")->plan_team(sc);
  const Corridor corridor(sc.path, sc.w);
  const SpatialResult spatial = verify_spatial(corridor, plan, sc.f);
  ASSERT_EQ(spatial.gap_free, Certainty::yes);
  const MinSpeedResult r = min_speed(corridor, plan, sc, spatial, SpeedCriterion::complete, Rational(1, 2));
  ASSERT_TRUE(r.bracket) << r.reason;
  EXPECT_EQ(to_exact_string(r.bracket->lo).find('/'), std::string::npos) << to_exact_string(r.bracket->lo);
  EXPECT_EQ(to_exact_string(r.bracket->hi).find('/'), std::string::npos) << to_exact_string(r.bracket->hi);
  EXPECT_LE(r.bracket->hi - r.bracket->lo, Rational(1, 2));
  // The ends are what they claim: fails at lo, holds at hi.
  for (const auto& [v, complete] : {std::pair{r.bracket->lo, false}, std::pair{r.bracket->hi, true}}) {
    Scenario at = sc;
    at.v_uav = v;
    const TemporalResult t = verify_temporal(corridor, plan, at, spatial, {});
    EXPECT_EQ(t.status == TemporalStatus::complete, complete) << to_exact_string(v);
  }
}

TEST(MinSpeed, APlanWithAGapHasNoCompleteSpeedButATimelyOne) {
  // One traversal at x = 50 on a 300 m strip: x > 100 is never mapped.
  Scenario sc{"line", Path({0, 0}, {1, 0}, {LinePiece{300}}), 200, 100, 5, 25, 0, std::nullopt, "clm", Side::right};
  Plan plan;
  plan.legs.push_back(LineLeg{{50, -50}, {50, 50}});
  plan.start = {50, -50};
  const TeamPlan team(plan);
  const Corridor corridor(sc.path, sc.w);
  const SpatialResult spatial = verify_spatial(corridor, team, sc.f);
  ASSERT_EQ(spatial.gap_free, Certainty::no);
  const std::string why = "the plan has spatial gaps: no speed makes it complete";
  const MinSpeedResult complete = min_speed(corridor, team, sc, spatial, SpeedCriterion::complete, Rational(1, 2));
  EXPECT_FALSE(complete.bracket);
  EXPECT_EQ(complete.reason, why);
  EXPECT_EQ(complete.verifications, 0u);
  const MinSpeedResult near =
      min_speed_near(corridor, team, sc, spatial, SpeedCriterion::complete, Rational(1, 2), Rational(20), Rational(1));
  EXPECT_FALSE(near.bracket);
  EXPECT_EQ(near.reason, why);
  // What it maps, it maps in time from some speed on: the gap does not stop
  // the timely bracket.
  const MinSpeedResult timely = min_speed(corridor, team, sc, spatial, SpeedCriterion::timely, Rational(1, 2));
  EXPECT_TRUE(timely.bracket) << timely.reason;
}

/// A synthetic monotone criterion: fails below 11.9, holds from 12.1, and
/// undecided between (as a tangency the enclosures cannot separate). Counts
/// its calls.
struct UndecidedStretch {
  int calls = 0;
  Certainty operator()(const Rational& v) {
    ++calls;
    if (v < Rational(119, 10)) return Certainty::no;
    return v >= Rational(121, 10) ? Certainty::yes : Certainty::undecided;
  }
};

TEST(SpeedBracket, StepsPastAnUndecidedMidpoint) {
  // The first midpoint, 12, is undecided: the bracket used to stay [10, 14].
  UndecidedStretch stretch;
  SpeedProbe probe([&](const Rational& v) { return stretch(v); });
  SpeedBracket bracket{10, 14};
  const std::string why = narrow_speed_bracket(bracket, Rational(1, 20), probe);
  EXPECT_EQ(stretch(bracket.lo), Certainty::no);
  EXPECT_EQ(stretch(bracket.hi), Certainty::yes);
  EXPECT_LT(bracket.lo, Rational(119, 10));
  EXPECT_GE(bracket.hi, Rational(121, 10));
  EXPECT_LE(bracket.hi, Rational(122, 10)) << to_exact_string(bracket.hi);
  // It stops: the stretch is 0.2 wide, wider than asked, and says why.
  EXPECT_LE(stretch.calls, 16);
  EXPECT_EQ(why.rfind("undecided at 12 m/s", 0), 0u) << why;
}

TEST(SpeedBracket, DecidedEverywhereBisectsToTheTolerance) {
  SpeedProbe probe([](const Rational& v) { return v >= Rational(1213, 100) ? Certainty::yes : Certainty::no; });
  SpeedBracket bracket{10, 14};
  EXPECT_EQ(narrow_speed_bracket(bracket, Rational(1, 20), probe), "");
  EXPECT_LE(bracket.hi - bracket.lo, Rational(1, 20));
  EXPECT_LT(bracket.lo, Rational(1213, 100));
  EXPECT_GE(bracket.hi, Rational(1213, 100));
}

TEST(SpeedBracket, UndecidedEverywhereKeepsTheBracketAndStops) {
  int calls = 0;
  SpeedProbe probe([&](const Rational&) {
    ++calls;
    return Certainty::undecided;
  });
  SpeedBracket bracket{10, 14};
  EXPECT_FALSE(narrow_speed_bracket(bracket, Rational(1, 20), probe).empty());
  EXPECT_EQ(bracket.lo, 10);
  EXPECT_EQ(bracket.hi, 14);
  EXPECT_LE(calls, SpeedProbe::kMaxUndecided + 1);
}

}  // namespace
}  // namespace clm
