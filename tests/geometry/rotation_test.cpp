#include "geometry/input_error.h"
#include "geometry/rotation.h"

#include <gtest/gtest.h>

namespace clm {
namespace {

/// |2 atan(t) - degrees * pi / 180| <= 1e-12, certified.
::testing::AssertionResult is_within_snap_tolerance(const Rational& t, const Rational& degrees) {
  const Interval error = Interval(Rational(2)) * atan(Interval(t)) - degrees_to_radians(degrees);
  const Interval tol(Rational(1, 1000000000000LL));
  if (error.is_certainly_less_than(tol) && (-tol).is_certainly_less_than(error)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "angle error " << error.text() << " rad for " << to_exact_string(degrees)
                                       << " deg snapped to tan_half " << to_exact_string(t);
}

TEST(Rotation, TanHalfGivesExactUnitRotations) {
  for (const Rational& t : {Rational(1), Rational(1, 2), Rational(1, 3), Rational(7, 11), Rational(40)}) {
    const Rotation r = Rotation::from_tan_half(t);
    EXPECT_EQ(r.cos * r.cos + r.sin * r.sin, 1);
  }
  EXPECT_EQ(Rotation::from_tan_half(1), (Rotation{0, 1}));  // 90 degrees
  EXPECT_EQ(Rotation::from_tan_half(Rational(1, 2)), (Rotation{Rational(3, 5), Rational(4, 5)}));
}

TEST(Rotation, SnappedArcAnglesAreWithinTolerance) {
  const std::vector<Rational> cases = {Rational(1),         Rational(143239448782706LL, 10000000000000LL),
                                       Rational(30),        Rational(91, 2),
                                       Rational(60),        Rational(89999999, 1000000),
                                       Rational(123456789, 1000000), Rational(1799, 10),
                                       Rational(17999999999LL, 100000000LL), Rational(1, 1000000)};
  for (const auto& d : cases) EXPECT_TRUE(is_within_snap_tolerance(snap_tan_half(d), d));
}

/// For a rotation (c, s) near 60 degrees, c > 0 and s > 0: the angle error
/// e = atan2(s, c) - pi/3 has sin e = (s - c sqrt 3) / 2 and cos e > 0, so
/// |s - c sqrt 3| <= bound decides |sin e| <= bound / 2 exactly, squared
/// out (no sqrt 3, no atan): s - bound <= c sqrt 3 <= s + bound.
bool sine_error_within(const Rotation& r, const Rational& bound) {
  const Rational three_c2 = 3 * r.cos * r.cos;
  const Rational below = r.sin - bound, above = r.sin + bound;
  return (below <= 0 || below * below <= three_c2) && three_c2 <= above * above;
}

/// |e| <= 1e-12 when |sin e| <= 1e-12 - 1e-36 < sin(1e-12), and
/// |e| > 1e-12 when |sin e| > 1e-12.
const Rational kSnapTolerance(1, 1000000000000LL);
bool within_snap_tolerance_of_60(const Rational& t) {
  return sine_error_within(Rotation::from_tan_half(t), 2 * (kSnapTolerance - kSnapTolerance * kSnapTolerance * kSnapTolerance));
}
bool beyond_snap_tolerance_of_60(const Rational& t) { return !sine_error_within(Rotation::from_tan_half(t), 2 * kSnapTolerance); }

TEST(Rotation, SnapOf60DegreesIsTheSimplestTanHalfWithinTolerance) {
  const Rational t = snap_tan_half(60);
  const Rotation r = Rotation::from_tan_half(t);
  EXPECT_EQ(r.cos * r.cos + r.sin * r.sin, 1);  // exactly on the unit circle
  EXPECT_TRUE(within_snap_tolerance_of_60(t)) << to_exact_string(t);
  // The simplest rational in any interval around 1/sqrt(3) = tan(30 deg) is
  // the first node inside it on the Stern-Brocot path to 1/sqrt(3): walk
  // that path from 0/1 and 1/1 (p/q < 1/sqrt 3 exactly when 3 p^2 < q^2);
  // every node before t must be outside the tolerance, t the first inside.
  Integer lo_p = 0, lo_q = 1, hi_p = 1, hi_q = 1;
  for (int step = 0; step < 1000; ++step) {
    const Integer p = lo_p + hi_p, q = lo_q + hi_q;
    const Rational node(p, q);
    if (node == t) break;
    ASSERT_TRUE(beyond_snap_tolerance_of_60(node)) << to_exact_string(node) << " is simpler than " << to_exact_string(t);
    if (3 * p * p < q * q) {
      lo_p = p;
      lo_q = q;
    } else {
      hi_p = p;
      hi_q = q;
    }
    ASSERT_LT(step, 999) << "the path never reached " << to_exact_string(t);
  }
}

TEST(Rotation, SnapPrefersSmallDenominators) {
  EXPECT_EQ(snap_tan_half(90), 1);
  // tan(30 deg) = 1/sqrt(3) is irrational: the snap is a rational nearby with
  // a far smaller denominator than the binary value would have.
  EXPECT_LT(boost::multiprecision::denominator(snap_tan_half(60)), Integer("1000000000000"));
}

TEST(Rotation, SnappedHeadingsAreWithinToleranceForAnyAngle) {
  for (int tenths = -7200; tenths <= 7200; tenths += 377) {
    const Rational degrees(tenths, 10);
    const Rotation r = snap_heading(degrees);
    EXPECT_EQ(r.cos * r.cos + r.sin * r.sin, 1);
    // Angle between the requested direction (cos theta, sin theta) and (c, s).
    const Interval theta = degrees_to_radians(degrees);
    const Interval c = Interval(r.cos), s = Interval(r.sin), ct = cos(theta), st = sin(theta);
    const Interval err = atan2(ct * s - st * c, ct * c + st * s);
    const Interval tol(Rational(1, 1000000000000LL));
    EXPECT_TRUE(err.is_certainly_less_than(tol) && (-tol).is_certainly_less_than(err)) << to_exact_string(degrees);
  }
  EXPECT_EQ(snap_heading(90), (Rotation{0, 1}));
  EXPECT_EQ(snap_heading(-180), (Rotation{-1, 0}));
  EXPECT_EQ(snap_heading(270), (Rotation{0, -1}));
}

TEST(Rotation, ArcAngleOutsideRangeIsRejected) {
  EXPECT_THROW(snap_tan_half(0), InputError);
  EXPECT_THROW(snap_tan_half(180), InputError);
  EXPECT_THROW(snap_tan_half(Rational(1, Integer("1000000000000000000"))), InputError);
}

}  // namespace
}  // namespace clm
