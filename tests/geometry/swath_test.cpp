#include "geometry/rotation.h"
#include "geometry/swath.h"

#include <gtest/gtest.h>

namespace clm {
namespace {

/// Union of n + 1 exact footprint squares at evenly spaced tan(phi/2)
/// parameters along the counter-clockwise arc of radius R about `center`
/// starting below it and turning by tan_half `t`.
Region sampled_arc_squares(const Point2& center, const Rational& R, const Rational& t, const Rational& f, int n) {
  std::vector<Region> squares;
  for (int j = 0; j <= n; ++j) {
    const Vec2 radial = Rotation::from_tan_half(t * Rational(j, n)).apply(Vec2{0, -1});
    squares.push_back(footprint_square(center + R * radial, left_normal(radial), f));
  }
  return Region::join_all(squares);
}

struct ArcCase {
  const char* name;
  Rational radius;
  Rational tan_half;  // turn of the arc
};

class ArcSwathMatchesSampledSquares : public ::testing::TestWithParam<ArcCase> {};

TEST_P(ArcSwathMatchesSampledSquares, FromInsideAndShrinking) {
  const ArcCase& c = GetParam();
  const Rational f = 100;
  const Point2 center{Rational(7, 2), -3};
  const Point2 from = center + Vec2{0, -c.radius};
  const Point2 to = center + Rotation::from_tan_half(c.tan_half).apply(Vec2{0, -c.radius});
  const Region swath = arc_swath(center, from, to, true, f);
  EXPECT_TRUE(swath.joined(arc_swath(center, to, from, false, f)).minus(swath).is_empty()) << "direction matters";
  double previous_shortfall = 1e300;
  for (int n : {4, 16, 64}) {
    const Region sampled = sampled_arc_squares(center, c.radius, c.tan_half, f, n);
    EXPECT_TRUE(sampled.minus(swath).is_empty()) << c.name << ": sampled squares stick out of the swath, n = " << n;
    const double shortfall = swath.minus(sampled).area().value().approx();
    EXPECT_LT(shortfall, previous_shortfall) << c.name << ": shortfall does not shrink, n = " << n;
    previous_shortfall = shortfall;
  }
  EXPECT_LT(previous_shortfall, 0.02 * swath.area().value().approx()) << c.name;
}

INSTANTIATE_TEST_SUITE_P(
    Swaths, ArcSwathMatchesSampledSquares,
    ::testing::Values(ArcCase{"wide_radius", 250, Rational(1, 3)}, ArcCase{"radius_equals_half_footprint", 50, Rational(1, 2)},
                      ArcCase{"notch_short_arc", 300, Rational(1, 20)},  // D < 2 atan(h/(R+h))
                      ArcCase{"more_than_quarter_turn", 150, Rational(3, 2)}),
    [](const ::testing::TestParamInfo<ArcCase>& info) { return std::string(info.param.name); });

TEST(LineSwath, IsTheRectangleFWideAndLPlusFLong) {
  const Region s = line_swath({1, 2}, {1 + 3 * 20, 2 + 4 * 20}, 10);  // length 100 along (3/5, 4/5)
  EXPECT_EQ(s.area().exact, Rational(110 * 10));
  EXPECT_TRUE(s.contains_in_interior({1, 2}));
  EXPECT_THROW(line_swath({0, 0}, {1, 1}, 10), UnrepresentableSwath);  // length sqrt(2)
}

TEST(ArcSwath, RejectsWhatCannotBeExact) {
  EXPECT_THROW(arc_swath({0, 0}, {1, 1}, {-1, 1}, true, 10), UnrepresentableSwath);  // radius sqrt(2)
  EXPECT_THROW(arc_swath({0, 0}, {3, 0}, {0, 3}, true, 10), UnrepresentableSwath);   // radius 3 < f/2
}

TEST(ArcSwath, HalfTurnEqualsItsTwoQuarterTurns) {
  const Point2 c{0, 0};
  const Region half = arc_swath(c, {300, 0}, {-300, 0}, true, 100);
  const Region quarters = arc_swath(c, {300, 0}, {0, 300}, true, 100).joined(arc_swath(c, {0, 300}, {-300, 0}, true, 100));
  EXPECT_TRUE(half.minus(quarters).is_empty());
  EXPECT_TRUE(quarters.minus(half).is_empty());
}

}  // namespace
}  // namespace clm
