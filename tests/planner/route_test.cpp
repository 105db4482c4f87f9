// Routes in path coordinates (planner/internal/route.h): the inner-edge
// extensions every traversal ending on the inner side of an arc gets, also
// after two across moves in a row (a step between lanes, then a traversal:
// the lane blocks of least-speed).

#include "planner/internal/route.h"

#include <gtest/gtest.h>

namespace clm {
namespace {

/// Whether the route reaches beyond offset `extreme` (toward larger
/// offsets) at position `at`: an inner-edge extension there.
bool extended_at(const approx::Route& route, const PathPosition& at, const Rational& extreme) {
  for (const auto& stop : route.stops) {
    if (stop.at == at && stop.offset > extreme) return true;
  }
  return false;
}

// A left arc of radius w (the inner edge a circle of radius w/2): a
// traversal to the inner side, a lane along it, a step to the middle and on
// across to the outer side in a row, a transit, then traversals to the
// inner side and back. Each of the two later inner ends needs the bulge
// toward its neighbour along the arc; the step pair used to leave the
// traversals after it unextended.
TEST(RouteExtensions, TraversalsAfterTwoAcrossMovesInARowAreExtended) {
  const Rational w = 400, f = 100, a = (w - f) / 2;
  const Path path({0, 0}, {1, 0}, {ArcPiece{400, Turn::left, Rational(1, 2), std::nullopt}});
  const PathPosition p0{0, Rational(1, 10)}, p1{0, Rational(1, 5)}, p2{0, Rational(3, 10)}, p3{0, Rational(2, 5)};
  approx::Route route;
  for (const auto& [at, offset] : std::vector<std::pair<PathPosition, Rational>>{
           {p0, -a}, {p0, a}, {p1, a}, {p1, a - f}, {p1, -a}, {p2, -a}, {p2, a}, {p3, a}, {p3, -a}}) {
    route.stops.push_back(approx::route_stop(path, at, offset));
  }
  const approx::Route extended = approx::with_inner_edge_extensions(path, w, f, route);
  EXPECT_TRUE(extended_at(extended, p0, a));
  EXPECT_TRUE(extended_at(extended, p2, a));
  EXPECT_TRUE(extended_at(extended, p3, a));
  // The exact plan still alternates moves across and along.
  EXPECT_NO_THROW(approx::exact_plan(path, extended, "test"));
}

}  // namespace
}  // namespace clm
