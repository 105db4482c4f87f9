#include "geometry/input_error.h"
#include "geometry/path.h"

#include <gtest/gtest.h>

namespace clm {
namespace {

ArcPiece quarter(const Rational& radius, Turn turn) { return {radius, turn, 1, std::nullopt}; }

TEST(Path, FourLeftQuarterArcsReturnExactlyToTheStart) {
  const Path path({Rational(7, 3), -5}, {Rational(3, 5), Rational(4, 5)},
                  {quarter(250, Turn::left), quarter(250, Turn::left), quarter(250, Turn::left), quarter(250, Turn::left)});
  EXPECT_EQ(path.end_frame(), path.start_frame());
  // Independent truth: a full circle of radius 250 has length 500 pi.
  const Interval expected = Interval(Rational(500)) * Interval::pi();
  EXPECT_TRUE((path.length() - expected).contains(0)) << path.length().text();
  EXPECT_LT(path.length().width(), 1e-12 * path.length().approx());
}

TEST(Path, RoundedRectangleLoopClosesExactly) {
  // Sides 300 and 120, corners of radius 40. One corner is made of two arcs
  // whose rotations compose to a quarter turn exactly:
  // tan_half 1/2 -> (3/5, 4/5), tan_half 1/3 -> (4/5, 3/5), product (0, 1).
  std::vector<Piece> pieces;
  for (int side = 0; side < 4; ++side) {
    pieces.push_back(LinePiece{side % 2 == 0 ? Rational(300) : Rational(120)});
    if (side == 1) {
      pieces.push_back(ArcPiece{40, Turn::left, Rational(1, 2), std::nullopt});
      pieces.push_back(ArcPiece{40, Turn::left, Rational(1, 3), std::nullopt});
    } else {
      pieces.push_back(quarter(40, Turn::left));
    }
  }
  const Path path({10, 20}, {0, 1}, pieces);
  EXPECT_EQ(path.end_frame(), path.start_frame());
}

TEST(Path, PrecisionWitnessDoubleSumsMissTheClosure) {
  // Out along 0.1 + 0.2, back along 0.3 after two left quarter turns of
  // radius 1/2 each way: exactly closed. In binary doubles 0.1 + 0.2 != 0.3,
  // so a double implementation would report a gap of 5.5e-17 at the closure.
  const Rational a(1, 10), b(2, 10), c(3, 10), r(1, 2);
  const Path path({0, 0}, {1, 0},
                  {LinePiece{a}, LinePiece{b}, quarter(r, Turn::left), quarter(r, Turn::left), LinePiece{c},
                   quarter(r, Turn::left), quarter(r, Turn::left)});
  EXPECT_EQ(path.end_frame(), path.start_frame());
  volatile double da = 0.1, db = 0.2, dc = 0.3;
  EXPECT_NE(da + db - dc, 0.0);  // the double computation decides wrongly
}

TEST(Path, FramesAtPositionsAreExactAndOnThePath) {
  const Path path({0, 0}, {1, 0}, {LinePiece{100}, ArcPiece{200, Turn::right, Rational(1, 2), std::nullopt}});
  const Frame mid = path.frame_at({0, 40});
  EXPECT_EQ(mid.point, (Point2{40, 0}));
  EXPECT_EQ(mid.normal(), (Vec2{0, 1}));
  // Right turn: centre below the junction, every arc point at distance R.
  const Point2 center = path.arc_center(1);
  EXPECT_EQ(center, (Point2{100, -200}));
  for (const Rational& at : {Rational(0), Rational(1, 7), Rational(1, 3), Rational(1, 2)}) {
    const Frame f = path.frame_at({1, at});
    EXPECT_EQ(squared_length(f.point - center), 200 * 200);
    EXPECT_EQ(dot(f.tangent, f.point - center), 0);  // tangent perpendicular to the radius
    EXPECT_EQ(squared_length(f.tangent), 1);
  }
  EXPECT_THROW(path.frame_at({1, Rational(2, 3)}), InputError);
  EXPECT_THROW(path.frame_at({2, 0}), InputError);
}

TEST(Path, ArcLengthMatchesTheClosedForm) {
  // tan_half 1/2: theta = 2 atan(1/2); the arc of radius 300 has length 300 theta.
  const Path path({0, 0}, {1, 0}, {ArcPiece{300, Turn::left, Rational(1, 2), std::nullopt}, LinePiece{Rational(5, 2)}});
  const Interval theta = Interval(Rational(2)) * atan(Interval(Rational(1, 2)));
  const Interval expected = Interval(Rational(300)) * theta + Interval(Rational(5, 2));
  EXPECT_TRUE((path.length() - expected).contains(0)) << path.length().text();
  EXPECT_LT(path.length().width(), 1e-12);
}

TEST(Path, TurnsOfHalfATurnOrMoreAreSplitEqually) {
  EXPECT_EQ(arcs_from_degrees(200, Turn::left, 179).size(), 1u);
  const auto half = arcs_from_degrees(200, Turn::left, 180);
  ASSERT_EQ(half.size(), 2u);
  EXPECT_EQ(half[0].tan_half, 1);  // 90 degrees exactly
  const auto full = arcs_from_degrees(200, Turn::right, 360);
  ASSERT_EQ(full.size(), 3u);
  std::vector<Piece> pieces(full.begin(), full.end());
  const Path circle({0, 0}, {1, 0}, pieces);
  // Three snapped 120-degree arcs come back within the snapping tolerance.
  const Vec2 gap = circle.end_frame().point - circle.start_frame().point;
  EXPECT_LT(Interval(squared_length(gap)).approx(), 1e-18);
}

TEST(Path, CurvatureBoundNamesThePiece) {
  const Path path({0, 0}, {1, 0}, {LinePiece{10}, ArcPiece{199, Turn::left, 1, std::nullopt}});
  try {
    check_curvature_bound(path, 400);
    FAIL() << "radius 199 < w/2 = 200 was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "path.pieces[1].arc.radius");
    EXPECT_NE(e.rule().find("199"), std::string::npos);
    EXPECT_NE(e.rule().find("200"), std::string::npos);
  }
  EXPECT_NO_THROW(check_curvature_bound(path, 398));
}

TEST(Path, RigidMotionIsExact) {
  const Path path({0, 0}, {1, 0}, {LinePiece{10}, ArcPiece{200, Turn::left, Rational(1, 3), std::nullopt}});
  const Rotation r{Rational(3, 5), Rational(4, 5)};
  const Vec2 shift{Rational(7, 3), Rational(-11, 2)};
  const Path moved = transformed(path, r, shift);
  for (std::size_t i = 0; i <= path.piece_count(); ++i) {
    EXPECT_EQ(moved.junction(i).point, r.apply(path.junction(i).point) + shift);
    EXPECT_EQ(moved.junction(i).tangent, r.apply(path.junction(i).tangent));
  }
  const Path mirrored = transformed(path, Rotation{}, {0, 0}, true);
  EXPECT_EQ(mirrored.end_frame().point, (Point2{path.end_frame().point.x, -path.end_frame().point.y}));
}

}  // namespace
}  // namespace clm
