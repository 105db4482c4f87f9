// Boxes clipped by half-planes, against areas and vertices worked out by
// hand; every vertex must satisfy every cut exactly.

#include "geometry/half_plane.h"

#include <gtest/gtest.h>

namespace clm {
namespace {

const Box kSquare{{0, 0}, {2, 2}};

/// x >= k.
HalfPlane right_of(const Rational& k) { return {1, 0, -k}; }

::testing::AssertionResult satisfies_all(const std::vector<Point2>& vertices, const std::vector<HalfPlane>& cuts) {
  for (const auto& p : vertices) {
    for (const auto& cut : cuts) {
      if (cut.value(p) < 0) {
        return ::testing::AssertionFailure() << "(" << to_exact_string(p.x) << ", " << to_exact_string(p.y) << ") violates a cut";
      }
    }
  }
  return ::testing::AssertionSuccess();
}

TEST(HalfPlane, ValueIsTheLinearForm) {
  const HalfPlane h{2, -3, Rational(1, 2)};
  EXPECT_EQ(h.value({1, 1}), Rational(-1, 2));
  EXPECT_EQ(h.value({Rational(3, 2), 1}), Rational(1, 2));
}

TEST(HalfPlane, BoxAloneIsTheBox) {
  const CertifiedArea area = box_region(kSquare).area();
  EXPECT_EQ(area.exact, 4);
  EXPECT_TRUE(area.rest.contains(0));
  EXPECT_EQ(clip_box_vertices(kSquare, {}).size(), 4u);
}

TEST(HalfPlane, DiagonalCutLeavesTheLowerTriangle) {
  // x + y <= 2: the triangle (0,0), (2,0), (0,2), area 2.
  const std::vector<HalfPlane> cuts = {{-1, -1, 2}};
  const auto vertices = clip_box_vertices(kSquare, cuts);
  EXPECT_TRUE(satisfies_all(vertices, cuts));
  const Region triangle = clip_box(kSquare, cuts);
  EXPECT_EQ(triangle.area().exact, 2);
  EXPECT_TRUE(triangle.contains_in_interior({Rational(1, 2), Rational(1, 2)}));
  EXPECT_FALSE(triangle.contains_in_interior({Rational(3, 2), Rational(3, 2)}));
}

TEST(HalfPlane, CutsThroughEdgesMakeNewRationalVertices) {
  // y >= x / 3 and x <= 3/2: the quadrilateral (0,0), (3/2,1/2), (3/2,2),
  // (0,2). Shoelace: twice the area = 0 + 9/4 + 3 + 0 = 21/4, area 21/8.
  const std::vector<HalfPlane> cuts = {{-1, 3, 0}, {-1, 0, Rational(3, 2)}};
  const auto vertices = clip_box_vertices(kSquare, cuts);
  EXPECT_TRUE(satisfies_all(vertices, cuts));
  const Point2 cut_corner{Rational(3, 2), Rational(1, 2)};
  EXPECT_NE(std::find(vertices.begin(), vertices.end(), cut_corner), vertices.end());
  EXPECT_EQ(clip_box(kSquare, cuts).area().exact, Rational(21, 8));
}

TEST(HalfPlane, VerticesAreCounterClockwise) {
  const std::vector<HalfPlane> cuts = {{-1, -1, 3}, right_of(Rational(1, 2))};
  const auto v = clip_box_vertices(kSquare, cuts);
  ASSERT_GE(v.size(), 3u);
  Rational twice_area = 0;
  for (std::size_t i = 0; i < v.size(); ++i) twice_area += cross(v[i], v[(i + 1) % v.size()]);
  // [1/2, 2] x [0, 2] less the corner triangle above x + y = 3 (area 1/2).
  EXPECT_EQ(twice_area, 2 * (3 - Rational(1, 2)));
  EXPECT_EQ(clip_box(kSquare, cuts).area().exact, Rational(5, 2));
}

TEST(HalfPlane, NothingOrALineLeftIsEmpty) {
  EXPECT_TRUE(clip_box(kSquare, {right_of(3)}).is_empty());
  EXPECT_TRUE(clip_box_vertices(kSquare, {right_of(3)}).empty());
  // x >= 2 keeps only the right edge, x >= 1 and x <= 1 a middle segment.
  EXPECT_TRUE(clip_box(kSquare, {right_of(2)}).is_empty());
  EXPECT_TRUE(clip_box(kSquare, {right_of(1), {-1, 0, 1}}).is_empty());
  // x + y <= 0 touches the box at its corner only.
  EXPECT_TRUE(clip_box(kSquare, {{-1, -1, 0}}).is_empty());
}

TEST(HalfPlane, CutsThatHoldEverywhereChangeNothing) {
  const Region same = clip_box(kSquare, {right_of(-1), {0, 1, 5}});
  EXPECT_EQ(same.area().exact, 4);
  EXPECT_EQ(same.polygon_count(), 1u);
}

}  // namespace
}  // namespace clm
