// Leg and deadline times against a timeline worked out by hand:
// a 1000 m straight path (pieces of 600 and 400 m), f = 100, v_gv = 5
// (so t0 = 20 s), horizon 150 m, v_uav = 10.

#include "planner/timeline.h"

#include <gtest/gtest.h>

namespace clm {
namespace {

Scenario straight_path(std::optional<Rational> horizon) {
  return Scenario{"timeline", Path({0, 0}, {1, 0}, {LinePiece{600}, LinePiece{400}}), 400, 100, 5, 10, 0, horizon, "clm", Side::right};
}

/// x meets `value` (both enclose the true time; for a rational value, x
/// holds it) and each end of x is within 1e-50 of value's: the time computed
/// through Interval is the hand-computed one.
::testing::AssertionResult is_tight_around(const Interval& x, const Interval& value) {
  const Rational slack(1, Integer("100000000000000000000000000000000000000000000000000"));
  const bool meets = x.lo_rational() <= value.hi_rational() && value.lo_rational() <= x.hi_rational();
  const bool tight = abs(value.lo_rational() - x.lo_rational()) < slack && abs(x.hi_rational() - value.hi_rational()) < slack;
  if (meets && tight) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << x.text() << " is not " << value.text();
}
::testing::AssertionResult is_tight_around(const Interval& x, const Rational& value) { return is_tight_around(x, Interval(value)); }

/// 300 m east (30 s), hover until s = 500 is known (released at
/// 20 + (500 - 150) / 5 = 90 s), 400 m north (40 s, to 130 s), hover until
/// s = 600 (released at 110 s, already past: no wait), a quarter circle of
/// radius 400 about (300, 0) (200 pi m, 20 pi s).
Plan hand_plan() {
  Plan p;
  p.start = {0, 0};
  p.legs = {LineLeg{{0, 0}, {300, 0}}, HoverLeg{{0, 500}}, LineLeg{{300, 0}, {300, 400}}, HoverLeg{{1, 0}},
            ArcLeg{{300, 0}, {300, 400}, {-100, 0}, true}};
  return p;
}

TEST(Timeline, LegTimesByHand) {
  const UavTimeline t = uav_timeline(hand_plan(), straight_path(Rational(150)));
  ASSERT_EQ(t.legs.size(), 5u);
  const Rational starts[] = {0, 30, 90, 130, 130};
  const Rational ends[] = {30, 90, 130, 130};
  for (std::size_t i = 0; i < 5; ++i) EXPECT_TRUE(is_tight_around(t.legs[i].start, starts[i])) << "leg " << i;
  for (std::size_t i = 0; i < 4; ++i) EXPECT_TRUE(is_tight_around(t.legs[i].end, ends[i])) << "leg " << i;
  const Interval arc_end = Interval(Rational(130)) + Interval(Rational(20)) * Interval::pi();
  EXPECT_TRUE(is_tight_around(t.legs[4].end, arc_end));
  EXPECT_TRUE(is_tight_around(t.end_time, arc_end));
  EXPECT_TRUE(is_tight_around(t.hover_time, Rational(60)));
}

TEST(Timeline, FullHorizonNeverWaits) {
  const UavTimeline t = uav_timeline(hand_plan(), straight_path(std::nullopt));
  EXPECT_TRUE(is_tight_around(t.hover_time, Rational(0)));
  EXPECT_TRUE(is_tight_around(t.legs[2].start, Rational(30)));
  EXPECT_TRUE(is_tight_around(t.end_time, Interval(Rational(70)) + Interval(Rational(20)) * Interval::pi()));
}

TEST(Timeline, KnownPathByHand) {
  const Scenario sc = straight_path(Rational(150));
  EXPECT_TRUE(is_tight_around(time_known(sc, Interval(Rational(150))), Rational(0)));  // inside the horizon
  EXPECT_TRUE(is_tight_around(time_known(sc, Interval(Rational(400))), Rational(70)));  // 20 + 250 / 5
  // Straddling H: known at once, or at most 2 s after t0.
  const Interval straddle = time_known(sc, Interval(Rational(140), Rational(160)));
  EXPECT_TRUE(is_tight_around(straddle, Interval(Rational(0), Rational(22))));
  EXPECT_TRUE(is_tight_around(time_known(straight_path(std::nullopt), Interval(Rational(900))), Rational(0)));
}

TEST(Timeline, DeadlineTimesByHand) {
  const DeadlineTimeline d = deadline_timeline(straight_path(Rational(150)), {{0, 100}, {1, 200}});
  EXPECT_TRUE(is_tight_around(d.t0, Rational(20)));
  EXPECT_TRUE(is_tight_around(d.t_end, Rational(220)));
  ASSERT_EQ(d.junction_times.size(), 3u);
  EXPECT_TRUE(is_tight_around(d.junction_times[0], Rational(20)));
  EXPECT_TRUE(is_tight_around(d.junction_times[1], Rational(140)));
  EXPECT_TRUE(is_tight_around(d.junction_times[2], Rational(220)));
  ASSERT_EQ(d.traversal_times.size(), 2u);
  EXPECT_TRUE(is_tight_around(d.traversal_times[0], Rational(40)));
  EXPECT_TRUE(is_tight_around(d.traversal_times[1], Rational(180)));
}

TEST(Timeline, MaxOfTakesBothEnds) {
  const Interval m = max_of(Interval(Rational(1), Rational(3)), Interval(Rational(2), Rational(2)));
  EXPECT_EQ(m.lo_rational(), 2);
  EXPECT_EQ(m.hi_rational(), 3);
  const Interval n = max_of(Interval(Rational(-5), Rational(-1)), Interval());
  EXPECT_EQ(n.lo_rational(), 0);
  EXPECT_EQ(n.hi_rational(), 0);
}

}  // namespace
}  // namespace clm
