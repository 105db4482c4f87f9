#include "geometry/corridor.h"
#include "geometry/input_error.h"
#include "geometry/random_path.h"
#include "proofs/area_lemma.h"
#include "test_data.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>

namespace clm {
namespace {

ArcPiece quarter(const Rational& radius, Turn turn) { return {radius, turn, 1, std::nullopt}; }

::testing::AssertionResult lemma_holds(const Corridor& corridor) {
  const AreaLemmaResult r = check_area_lemma(corridor);
  if (r.holds) return ::testing::AssertionSuccess();
  auto failure = ::testing::AssertionFailure() << "area(C) - d*w in " << r.area_minus_dw.text() << ", "
                                               << r.overlapping_pieces.size() << " overlapping piece pairs";
  return failure;
}

/// Seed for the random tests: CLM_TEST_SEED when set, else a fixed one.
std::uint64_t test_seed() {
  const char* env = std::getenv("CLM_TEST_SEED");
  return env ? std::strtoull(env, nullptr, 10) : 20191211ULL;
}

class CorridorCorpus : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenarios_ = new std::vector<Scenario>();
    for (const auto& file : test::scenario_files()) scenarios_->push_back(test::load_scenario(file));
  }
  static void TearDownTestSuite() {
    delete scenarios_;
    scenarios_ = nullptr;
  }
  static std::vector<Scenario>* scenarios_;
};
std::vector<Scenario>* CorridorCorpus::scenarios_ = nullptr;

TEST_F(CorridorCorpus, CorpusIsTheSectionVSetAndMore) { EXPECT_GE(scenarios_->size(), 8u); }

TEST_F(CorridorCorpus, AreaLemmaHoldsOnEveryDataScenario) {
  for (const auto& s : *scenarios_) EXPECT_TRUE(lemma_holds(Corridor(s.path, s.w))) << s.name;
}

TEST_F(CorridorCorpus, ExactRotationAndTranslationLeaveEnclosuresUnchangedDigitForDigit) {
  const Rotation r{Rational(3, 5), Rational(4, 5)};
  const Vec2 shift{Rational(7, 3), Rational(-11, 2)};
  for (const auto& s : *scenarios_) {
    const AreaLemmaResult a = check_area_lemma(Corridor(s.path, s.w));
    const AreaLemmaResult b = check_area_lemma(Corridor(transformed(s.path, r, shift), s.w));
    EXPECT_EQ(a.length.lo_decimal(), b.length.lo_decimal()) << s.name;
    EXPECT_EQ(a.length.hi_decimal(), b.length.hi_decimal()) << s.name;
    EXPECT_EQ(a.area.lo_decimal(), b.area.lo_decimal()) << s.name;
    EXPECT_EQ(a.area.hi_decimal(), b.area.hi_decimal()) << s.name;
  }
}

TEST(Corridor, AreaLemmaHoldsOnSeededRandomPaths) {
  const std::uint64_t seed = test_seed();
  std::cout << "random paths from seed " << seed << " (set CLM_TEST_SEED to change)\n";
  int checked = 0, overlapping = 0;
  for (std::uint64_t k = 0; checked < 200; ++k) {
    const Corridor corridor(random_path_in_p(seed + k, 3 + k % 10, 400), 400);
    const AreaLemmaResult r = check_area_lemma(corridor);
    if (!r.overlapping_pieces.empty()) {
      // Overlap must show as area below d*w (paper's Lemma 2 needs disjoint pieces).
      EXPECT_TRUE(r.overlap_certified_below) << "seed " << seed + k;
      ++overlapping;
      continue;
    }
    EXPECT_TRUE(r.holds) << "seed " << seed + k << ": " << r.area_minus_dw.text();
    ++checked;
  }
  EXPECT_LT(overlapping, 50) << "the generator should rarely make overlapping paths";
}

TEST(Corridor, SelfCrossingPathIsDetectedAndItsAreaIsBelowDw) {
  // East 1000, three left quarter turns (now heading south), south 1000:
  // the last line crosses the first.
  const Path path({0, 0}, {1, 0},
                  {LinePiece{1000}, quarter(200, Turn::left), quarter(200, Turn::left), quarter(200, Turn::left),
                   LinePiece{1000}});
  const AreaLemmaResult r = check_area_lemma(Corridor(path, 400));
  EXPECT_FALSE(r.holds);
  EXPECT_TRUE(r.overlap_certified_below);
  ASSERT_FALSE(r.overlapping_pieces.empty());
  EXPECT_EQ(r.overlapping_pieces.front(), (std::pair<std::size_t, std::size_t>{0, 4}));
}

TEST(Corridor, ReturnLegThatOnlyTouchesIsNotAnOverlap) {
  // A U-turn of two quarter arcs of radius w/2 puts the return leg exactly
  // w from the outgoing one: the corridors share an edge, no interior.
  const Path path({0, 0}, {1, 0}, {LinePiece{1000}, quarter(200, Turn::left), quarter(200, Turn::left), LinePiece{1000}});
  const AreaLemmaResult r = check_area_lemma(Corridor(path, 400));
  EXPECT_TRUE(r.overlapping_pieces.empty());
  EXPECT_TRUE(r.holds);
}

TEST(Corridor, FullCircleGivesTheAnnulusOfTheClosedForm) {
  // Radius 400, w = 400: the annulus between 200 and 600, area pi (600^2 - 200^2).
  const Path ring({0, 0}, {1, 0}, {quarter(400, Turn::left), quarter(400, Turn::left), quarter(400, Turn::left),
                                  quarter(400, Turn::left)});
  const Interval area = Corridor(ring, 400).region().area().value();
  EXPECT_TRUE((area - Interval(Rational(320000)) * Interval::pi()).contains(0)) << area.text();
  EXPECT_EQ(Corridor(ring, 400).region().polygon_count(), 1u);
  // Radius w/2: the inner edge shrinks to the centre and C is the whole disc.
  const Path tight({0, 0}, {1, 0}, {quarter(200, Turn::right), quarter(200, Turn::right), quarter(200, Turn::right),
                                   quarter(200, Turn::right)});
  const Interval disc = Corridor(tight, 400).region().area().value();
  EXPECT_TRUE((disc - Interval(Rational(160000)) * Interval::pi()).contains(0)) << disc.text();
}

TEST(Corridor, StraightCorridorAreaIsExactlyRational) {
  const Corridor c(Path({3, 4}, {Rational(3, 5), Rational(-4, 5)}, {LinePiece{Rational(2501, 10)}}), 400);
  const CertifiedArea area = c.region().area();
  EXPECT_EQ(area.exact, Rational(2501, 10) * 400);
  EXPECT_TRUE(area.rest.contains(0));
  EXPECT_EQ(area.rest.width(), 0.0);
}

TEST(Corridor, PrefixesGrowAndHaveAreaSW) {
  const Corridor c(Path({0, 0}, {1, 0}, {LinePiece{300}, ArcPiece{250, Turn::left, Rational(1, 2), std::nullopt}}), 400);
  const Region a1 = c.prefix({0, 120});
  EXPECT_EQ(a1.area().exact, 120 * 400);
  const Region a2 = c.prefix({1, Rational(1, 4)});
  EXPECT_TRUE(a1.minus(a2).is_empty());   // A(s1) inside A(s2)
  EXPECT_FALSE(a2.minus(a1).is_empty());  // and strictly smaller
  // Area of A(s) is s * w when pieces do not overlap (Lemma 2 on the prefix).
  const Interval s = c.path().arc_length_at({1, Rational(1, 4)});
  EXPECT_TRUE((a2.area().value() - s * Interval(Rational(400))).contains(0));
  EXPECT_TRUE(c.region().minus(c.prefix(c.path().end())).is_empty());
}

TEST(Corridor, CurvatureBoundIsEnforced) {
  const Path path({0, 0}, {1, 0}, {ArcPiece{150, Turn::left, 1, std::nullopt}});
  EXPECT_THROW(Corridor(path, 400), InputError);
  EXPECT_NO_THROW(Corridor(path, 300));
}

}  // namespace
}  // namespace clm
