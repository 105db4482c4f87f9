#include "geometry/half_plane.h"
#include "geometry/random_path.h"
#include "planner/clm_certified_planner.h"
#include "proofs/mapped_at_time.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace clm {
namespace {

TEST(MappedAtTime, LegsNearHoldsEveryLegWhoseBoxMeetsTheBox) {
  // Brute force over a seeded 5 km random path: small boxes where cells
  // are, boxes larger than the grid takes, and one far outside.
  const std::uint64_t seed = 21;
  const Scenario sc{"random5km", random_path_in_p_of_length(seed, 5000, 400), 400, 100, 5, 40, 0, std::nullopt,
                    "clm-certified", Side::right};
  const Plan plan = ClmCertifiedPlanner().plan(sc);
  const MappedAtTime mapped(plan, sc);
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> coordinate(-3000, 3000), half(1, 300);
  std::vector<Box> boxes = {{{-1000000, -1000000}, {1000000, 1000000}}, {{Rational(10) * 1000000000, 0}, {Rational(10) * 1000000001, 1}}};
  for (int i = 0; i < 300; ++i) {
    const Rational x(coordinate(rng)), y(coordinate(rng)), h(half(rng));
    boxes.push_back({{x - h, y - h}, {x + h, y + h}});
  }
  std::size_t found_some = 0;
  for (const auto& box : boxes) {
    const auto near = mapped.legs_near(box);
    for (const auto& m : mapped.moving_legs()) {
      if (!m.box.overlaps(box)) continue;
      ++found_some;
      EXPECT_NE(std::find(near.begin(), near.end(), &m), near.end()) << "seed " << seed << ": a leg meeting the box is missing";
    }
    EXPECT_TRUE(std::is_sorted(near.begin(), near.end())) << "plan order";
  }
  EXPECT_GT(found_some, 300u);
}

TEST(MappedAtTime, StartSquareWithinABoxIsItsExactPart) {
  const Scenario sc{"straight", random_path_in_p_of_length(3, 600, 200), 200, 50, 5, 40, 0, std::nullopt, "clm", Side::right};
  const MappedAtTime mapped(ClmCertifiedPlanner().plan(sc), sc);
  const Region& square = mapped.start_square();
  ASSERT_FALSE(square.is_empty());
  const auto same = [](const Region& a, const Region& b) { return a.minus(b).is_empty() && b.minus(a).is_empty(); };
  // Boxes around, through, touching and far from the square (side 50 about
  // the path's start at the origin).
  for (const Box& box : std::vector<Box>{{{-100, -100}, {100, 100}},
                                         {{0, 0}, {10, 10}},
                                         {{-40, -3}, {-20, 3}},
                                         {{24, -60}, {Rational(357, 10), 60}},
                                         {{36, 36}, {40, 40}},
                                         {{1000, 1000}, {1001, 1001}}}) {
    EXPECT_TRUE(same(mapped.start_square_within(box), square.intersected(box_region(box))));
  }
}

TEST(MappedAtTime, EventuallyIsTheWholePlansSwathsWithinTheBox) {
  // (Within the box: its parts are cut to boxes a little larger.)
  // Brute force: the start square and every swath joined, then cut.
  const Scenario sc = {"r", random_path_in_p_of_length(5, 900, 200), 200, 50, 5, 40, 0, std::nullopt, "clm", Side::right};
  const MappedAtTime mapped(ClmCertifiedPlanner().plan(sc), sc);
  std::vector<Region> all = {mapped.start_square()};
  for (const auto& m : mapped.moving_legs()) all.push_back(*m.full);
  const Region everything = Region::join_all(all);
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int> offset(-60, 60), half(1, 120);
  std::uniform_int_distribution<std::size_t> leg(0, mapped.moving_legs().size() - 1);
  const auto same = [](const Region& a, const Region& b) { return a.minus(b).is_empty() && b.minus(a).is_empty(); };
  int nonempty = 0;
  for (int i = 0; i < 25; ++i) {
    // Around a leg's box corner, so that most boxes hold swath edges.
    const Point2& corner = mapped.moving_legs()[leg(rng)].box.lo;
    const Rational x = corner.x + offset(rng), y = corner.y + offset(rng), h(half(rng));
    const Box box{{x - h, y - h}, {x + h, y + Rational(h) / 2}};
    const Region got = mapped.eventually(box).intersected(box_region(box));
    nonempty += got.is_empty() ? 0 : 1;
    EXPECT_TRUE(same(got, everything.intersected(box_region(box)))) << "box " << i;
  }
  EXPECT_GT(nonempty, 10);
}

}  // namespace
}  // namespace clm
