#include "app/io/number_text.h"
#include "geometry/input_error.h"
#include "geometry/rotation.h"

#include <gtest/gtest.h>

namespace clm {
namespace {

TEST(NumberText, DecimalLiteralIsExactNotBinary) {
  EXPECT_EQ(parse_rational_text("0.1", "x"), Rational(1, 10));
  EXPECT_EQ(parse_rational_text("-12.5e-3", "x"), Rational(-1, 80));
  EXPECT_EQ(parse_rational_text("2E2", "x"), Rational(200));
  EXPECT_EQ(parse_rational_text("9007199254740993", "x"), Rational(Integer("9007199254740993")));
  EXPECT_NE(Rational(0.1), Rational(1, 10));  // what a binary double would have given
}

TEST(NumberText, FractionString) {
  EXPECT_EQ(parse_rational_text("3/5", "x"), Rational(3, 5));
  EXPECT_EQ(parse_rational_text("-6/4", "x"), Rational(-3, 2));
  EXPECT_THROW(parse_rational_text("1/0", "x"), InputError);
  EXPECT_THROW(parse_rational_text("1/-2", "x"), InputError);
  EXPECT_THROW(parse_rational_text("a/2", "x"), InputError);
}

TEST(NumberText, MalformedAndOverlongAreRejected) {
  for (const char* bad : {"", "-", "1..2", "1e", "e5", "0x10", "1.5.2", "1e999999999", "1e-999999"}) {
    EXPECT_THROW(parse_rational_text(bad, "x"), InputError) << bad;
  }
  EXPECT_THROW(parse_rational_text(std::string(401, '1'), "x"), InputError);
  try {
    parse_rational_text("1e999999999", "path.pieces[0].line");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "path.pieces[0].line");
  }
}

TEST(ExactString, RoundTripsThroughTheParser) {
  for (const Rational& q : {Rational(0), Rational(7), Rational(-3, 8), Rational(1, 3), Rational(22, 7), Rational(-1, 1250)}) {
    EXPECT_EQ(parse_rational_text(to_exact_string(q), "x"), q) << to_exact_string(q);
  }
  EXPECT_EQ(to_exact_string(Rational(-3, 8)), "-0.375");
  EXPECT_EQ(to_exact_string(Rational(1, 3)), "1/3");
}

TEST(SimplestRational, MatchesBruteForceOnSmallIntervals) {
  // Independent truth: scan denominators upward, numerators upward.
  const auto brute = [](const Rational& lo, const Rational& hi) {
    for (int q = 1;; ++q) {
      for (int p = 0; p <= 40 * q; ++p) {
        const Rational x(p, q);
        if (x >= lo && x <= hi) return x;
      }
    }
  };
  for (int a = 0; a < 30; ++a) {
    for (int b = 1; b < 12; ++b) {
      const Rational lo(a, 7), hi = Rational(a, 7) + Rational(b, 53);
      EXPECT_EQ(simplest_rational_between(lo, hi), brute(lo, hi)) << a << " " << b;
    }
  }
}

TEST(IntervalPrecision, AScopeLowersItAndRestoresIt) {
  const Interval fine = Interval::pi();
  {
    const Interval::PrecisionScope scope(64);
    EXPECT_EQ(Interval::working_precision(), 64);
    const Interval coarse = Interval::pi();
    // Still an enclosure of pi, only wider: it holds the 256-bit one.
    EXPECT_LE(coarse.lo_rational(), fine.lo_rational());
    EXPECT_GE(coarse.hi_rational(), fine.hi_rational());
    EXPECT_GT(coarse.width(), fine.width());
    EXPECT_LT(coarse.width(), 1e-18);
    {
      const Interval::PrecisionScope inner(128);
      EXPECT_EQ(Interval::working_precision(), 128);
    }
    EXPECT_EQ(Interval::working_precision(), 64);
    // Mixed precisions: the result has the precision it was made with, and
    // encloses 1/3 + pi.
    const Interval sum = Interval(Rational(1, 3)) + fine;
    EXPECT_TRUE((sum - fine).contains(Rational(1, 3)));
  }
  EXPECT_EQ(Interval::working_precision(), Interval::kPrecisionBits);
  EXPECT_LT(Interval::pi().width(), 1e-70);
}

}  // namespace
}  // namespace clm
