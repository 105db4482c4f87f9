// Exact quadratic roots p + q sqrt(D), checked against roots worked out by
// hand and against the polynomial itself: substituting p + q sqrt(D) into
// a x^2 + b x + c gives (a p^2 + a q^2 D + b p + c) + (2 a p q + b q) sqrt(D),
// which is zero exactly when both rational parts are.

#include "geometry/quadratic_root.h"

#include <gtest/gtest.h>

namespace clm {
namespace {

/// Both rational parts of a (p + q sqrt D)^2 + b (p + q sqrt D) + c vanish.
::testing::AssertionResult is_exact_root(const QuadraticRoot& x, const Rational& a, const Rational& b, const Rational& c) {
  const Rational rational_part = a * x.p * x.p + a * x.q * x.q * x.D + b * x.p + c;
  const Rational sqrt_part = 2 * a * x.p * x.q + b * x.q;
  if (rational_part == 0 && sqrt_part == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "residual " << to_exact_string(rational_part) << " + " << to_exact_string(sqrt_part)
                                       << " sqrt(" << to_exact_string(x.D) << ")";
}

TEST(QuadraticRoot, RationalRootsByHand) {
  // (x - 2)(x - 3) = x^2 - 5x + 6.
  const auto roots = real_roots(1, -5, 6);
  ASSERT_EQ(roots.size(), 2u);
  ASSERT_TRUE(roots[0].is_rational());
  ASSERT_TRUE(roots[1].is_rational());
  EXPECT_EQ(roots[0].rational_value(), 2);
  EXPECT_EQ(roots[1].rational_value(), 3);
  // (2x + 1)(3x - 2) = 6x^2 - x - 2: roots -1/2 and 2/3.
  const auto fractions = real_roots(6, -1, -2);
  ASSERT_EQ(fractions.size(), 2u);
  EXPECT_EQ(fractions[0].rational_value(), Rational(-1, 2));
  EXPECT_EQ(fractions[1].rational_value(), Rational(2, 3));
}

TEST(QuadraticRoot, IrrationalRootsAreExactAndAscending) {
  // x^2 - 2: -sqrt(2) and sqrt(2); leading coefficient negative too.
  for (const Rational& a : {Rational(1), Rational(-3)}) {
    const auto roots = real_roots(a, 0, -2 * a);
    ASSERT_EQ(roots.size(), 2u);
    for (const auto& x : roots) {
      EXPECT_FALSE(x.is_rational());
      EXPECT_TRUE(is_exact_root(x, a, 0, -2 * a));
    }
    // sqrt(2) lies in (1.414, 1.415): compare with the rationals either side.
    EXPECT_EQ(roots[1].compare(Rational(1414, 1000)), 1);
    EXPECT_EQ(roots[1].compare(Rational(1415, 1000)), -1);
    EXPECT_EQ(roots[0].compare(Rational(-1414, 1000)), -1);
    EXPECT_EQ(roots[0].compare(Rational(-1415, 1000)), 1);
    EXPECT_TRUE(roots[0].enclosure().is_certainly_less_than(roots[1].enclosure()));
  }
  // x^2 + x - 1: the golden ratio's (-1 +- sqrt 5) / 2.
  const auto golden = real_roots(1, 1, -1);
  ASSERT_EQ(golden.size(), 2u);
  for (const auto& x : golden) EXPECT_TRUE(is_exact_root(x, 1, 1, -1));
  EXPECT_EQ(golden[1].compare(Rational(618, 1000)), 1);
  EXPECT_EQ(golden[1].compare(Rational(619, 1000)), -1);
}

TEST(QuadraticRoot, RootOfARationalSquareDiscriminantIsRational) {
  // 4x^2 - 12x + 5 = (2x - 1)(2x - 5): D = 144 - 80 = 64 = 8^2.
  const auto roots = real_roots(4, -12, 5);
  ASSERT_EQ(roots.size(), 2u);
  EXPECT_EQ(roots[0].D, 64);
  EXPECT_TRUE(roots[0].is_rational());
  EXPECT_EQ(roots[0].rational_value(), Rational(1, 2));
  EXPECT_EQ(roots[1].rational_value(), Rational(5, 2));
  EXPECT_EQ(roots[1].compare(Rational(5, 2)), 0);
  EXPECT_TRUE(roots[1].enclosure().contains(Rational(5, 2)));
}

TEST(QuadraticRoot, DoubleNoneAndLinearCases) {
  // (x - 1/3)^2: one root, counted once.
  const auto twice = real_roots(9, -6, 1);
  ASSERT_EQ(twice.size(), 1u);
  EXPECT_EQ(twice[0].rational_value(), Rational(1, 3));
  EXPECT_TRUE(real_roots(1, 0, 1).empty());   // x^2 + 1 > 0
  EXPECT_TRUE(real_roots(0, 0, 7).empty());   // a constant
  EXPECT_TRUE(real_roots(0, 0, 0).empty());   // the zero polynomial too
  const auto linear = real_roots(0, 4, -3);   // 4x - 3
  ASSERT_EQ(linear.size(), 1u);
  EXPECT_EQ(linear[0].rational_value(), Rational(3, 4));
}

TEST(QuadraticRoot, CompareIsExactAtTheRoot) {
  // 1 + sqrt(2) against rationals on both sides and at 1 (where p - r = 0).
  const QuadraticRoot x{1, 1, 2};
  EXPECT_EQ(x.compare(1), 1);
  EXPECT_EQ(x.compare(Rational(24142, 10000)), 1);
  EXPECT_EQ(x.compare(Rational(24143, 10000)), -1);
  // 3 - 2 sqrt(2) = (sqrt 2 - 1)^2 > 0, though p and q sqrt D are close.
  const QuadraticRoot small{3, -2, 2};
  EXPECT_EQ(small.compare(0), 1);
  EXPECT_EQ(small.compare(Rational(1, 5)), -1);  // 0.1716 < 0.2
  // q sqrt(D) exactly cancelling p - r: 2 - sqrt(4) = 0.
  EXPECT_EQ((QuadraticRoot{2, -1, 4}).compare(0), 0);
  // Its certified enclosure holds the same decimals.
  EXPECT_TRUE(x.enclosure().is_certainly_less_than(Interval(Rational(24143, 10000))));
  EXPECT_TRUE(Interval(Rational(24142, 10000)).is_certainly_less_than(x.enclosure()));
}

TEST(QuadraticRoot, ExactSqrtOnlyOfRationalSquares) {
  EXPECT_EQ(exact_sqrt(Rational(9, 49)), Rational(3, 7));
  EXPECT_EQ(exact_sqrt(0), Rational(0));
  EXPECT_EQ(exact_sqrt(Rational(Integer("100000000000000000000000000000000000000"))), Rational(Integer("10000000000000000000")));
  EXPECT_FALSE(exact_sqrt(2).has_value());
  EXPECT_FALSE(exact_sqrt(Rational(4, 3)).has_value());  // numerator square, denominator not
  EXPECT_FALSE(exact_sqrt(-4).has_value());
}

TEST(QuadraticRoot, ExactUnitOnlyOfRationalLengths) {
  const auto u = exact_unit(Vec2{-6, 8});
  ASSERT_TRUE(u.has_value());
  EXPECT_EQ(u->x, Rational(-3, 5));
  EXPECT_EQ(u->y, Rational(4, 5));
  EXPECT_EQ(squared_length(*exact_unit(Vec2{Rational(12, 7), Rational(5, 7)})), 1);
  EXPECT_FALSE(exact_unit(Vec2{1, 1}).has_value());
  EXPECT_FALSE(exact_unit(Vec2{0, 0}).has_value());
}

}  // namespace
}  // namespace clm
