#include "geometry/half_plane.h"
#include "geometry/region.h"

#include <gtest/gtest.h>

namespace clm {
namespace {

Region square(const Rational& x0, const Rational& y0, const Rational& side) {
  return box_region(Box{{x0, y0}, {x0 + side, y0 + side}});
}

/// The disk of radius r about c, as four quarter arcs through the rational
/// points (c.x +- r, c.y) and (c.x, c.y +- r).
Region circle_region(const Point2& c, const Rational& r) {
  Loop loop{{c.x + r, c.y}, {}};
  loop.arc_to({c.x, c.y + r}, c, true);
  loop.arc_to({c.x - r, c.y}, c, true);
  loop.arc_to({c.x, c.y - r}, c, true);
  loop.arc_to({c.x + r, c.y}, c, true);
  return Region::from_loop(loop);
}

TEST(RegionWitness, NothingInAnEmptyRegion) {
  EXPECT_FALSE(Region().witness().has_value());
  EXPECT_FALSE(square(0, 0, 1).minus(square(-1, -1, 3)).witness().has_value());
}

TEST(RegionWitness, InsideTheRegionAndOutsideItsHoles) {
  // A ring: a square with a round hole nearly as wide, so that most vertical
  // lines through the square cross the hole.
  const Region ring = square(0, 0, 10).minus(circle_region({5, 5}, Rational(49, 10)));
  const auto w = ring.witness();
  ASSERT_TRUE(w.has_value());
  EXPECT_TRUE(ring.contains_in_interior(*w));
  EXPECT_FALSE(circle_region({5, 5}, Rational(49, 10)).contains_in_interior(*w));
  EXPECT_EQ(*w, ring.faces().front().witness);
}

TEST(RegionWitness, InOneOfSeveralComponents) {
  const Region two = square(0, 0, 1).joined(square(5, 5, Rational(1, 1000)));
  const auto w = two.witness();
  ASSERT_TRUE(w.has_value());
  EXPECT_TRUE(two.contains_in_interior(*w));
  // Each face has its own witness, and the first is the one returned.
  const auto faces = two.faces();
  ASSERT_EQ(faces.size(), 2u);
  EXPECT_EQ(*w, faces.front().witness);
  EXPECT_FALSE(faces[0].witness == faces[1].witness);
}

}  // namespace
}  // namespace clm
