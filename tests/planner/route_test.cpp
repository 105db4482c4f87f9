// Routes in path coordinates (planner/internal/route.h): the inner-edge
// extensions every traversal ending on the inner side of an arc gets, also
// after two across moves in a row (a step between lanes, then a traversal:
// the lane blocks of least-speed), and how far they reach inside a fan.

#include "planner/internal/route.h"

#include "geometry/corridor.h"
#include "proofs/spatial_verifier.h"

#include <gtest/gtest.h>

#include <cmath>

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

/// The extension beyond offset `extreme` at position `at` (0 if none).
Rational extension_at(const approx::Route& route, const PathPosition& at, const Rational& extreme) {
  Rational out = 0;
  for (const auto& stop : route.stops) {
    if (stop.at == at && stop.offset > extreme) out = std::max(out, Rational(stop.offset - extreme));
  }
  return out;
}

// A fan of radial traversals on one left arc (r600's radius and width,
// tan(phi/2) = k/16 at traversal k, so about 0.12 rad apart, below the
// outer chord bound 2 asin(f / 2 (R + w/2)) = 0.1251): up, inner transfer,
// down, outer transfer, ... Each inner end needs no extension toward the
// inner transfer (its swath holds the edge) and half the other gap's bulge,
// a (1 - cos(dphi/2)) in closed form, since the traversal across it is
// extended as well. The exact verifier certifies the fan gap-free so, and
// finds gaps with those extensions cut by a tenth.
TEST(RouteExtensions, InsideAFanEachInnerEndCoversHalfTheGapWithoutATransfer) {
  const Rational w = 400, f = 100, a = (w - f) / 2, radius = 600;
  const Path path({0, 0}, {1, 0}, {ArcPiece{radius, Turn::left, Rational(1, 4), std::nullopt}});
  std::vector<PathPosition> at;
  for (int k = 0; k <= 4; ++k) at.push_back(PathPosition{0, Rational(k, 16)});
  approx::Route route;
  for (int k = 0; k <= 4; ++k) {
    const Rational from = k % 2 == 0 ? -a : a;
    route.stops.push_back(approx::route_stop(path, at[k], from));
    route.stops.push_back(approx::route_stop(path, at[k], -from));
  }
  const approx::Route extended = approx::with_inner_edge_extensions(path, w, f, route);
  const double inner = (radius - w / 2).convert_to<double>();
  const auto phi = [](int k) { return 2 * std::atan(k / 16.0); };
  // Inner transfers span the gaps 0-1 and 2-3, so traversal k's gap without
  // one is to k + 1 for odd k, to k - 1 for even k (the two ends, with a
  // neighbour on one side only, keep the whole gap's bulge).
  for (int k = 1; k <= 3; ++k) {
    const int other = k % 2 == 1 ? k + 1 : k - 1;
    const double closed_form = inner * (1 - std::cos(std::abs(phi(k) - phi(other)) / 2));
    const double e = extension_at(extended, at[k], a).convert_to<double>();
    EXPECT_GE(e, closed_form) << k;
    EXPECT_LE(e, closed_form * 1.01) << k;
    EXPECT_LT(e, 0.26 * inner * (1 - std::cos(phi(1))));  // about a quarter of the whole gap's
  }
  const Corridor corridor(path, w);
  const auto gap_free = [&](const approx::Route& r) {
    return verify_spatial(corridor, approx::exact_plan(path, r, "test"), f).gap_free;
  };
  EXPECT_EQ(gap_free(extended), Certainty::yes);
  approx::Route short_of_it = extended;
  for (auto& stop : short_of_it.stops) {
    if (stop.offset > a) stop.offset = a + (stop.offset - a) * Rational(9, 10);
  }
  EXPECT_EQ(gap_free(short_of_it), Certainty::no);
}

// Next to a junction the whole gap's bulge stays: r600's start (a line of
// 200 m, then the arc), with the last line traversal a centimetre short of
// f/2 before the junction as snapped positions are, leaves the line's inner
// edge there to the first arc traversal's end, tilted by its angle phi from
// the junction: a (1 - cos phi) alone leaves a sliver there (3.1e-6 m^2)
// that the exact verifier finds, and half of it did on r600 (4.6e-5 m^2).
TEST(RouteExtensions, NextToAJunctionTheWholeBulgeStays) {
  const Rational w = 400, f = 100, a = (w - f) / 2;
  const Path path({0, 0}, {1, 0}, {LinePiece{200}, ArcPiece{600, Turn::left, Rational(1, 8), std::nullopt}});
  const PathPosition line0{0, 50}, line1{0, Rational(14999, 100)};
  const PathPosition arc1{1, Rational(1, 32)}, arc2{1, Rational(1, 16)}, arc3{1, Rational(1, 8)};
  approx::Route route;
  for (const auto& [at, offset] : std::vector<std::pair<PathPosition, Rational>>{
           {line0, -a}, {line0, a}, {line1, a}, {line1, -a}, {arc1, -a}, {arc1, a}, {arc2, a}, {arc2, -a}, {arc3, -a}, {arc3, a}}) {
    route.stops.push_back(approx::route_stop(path, at, offset));
  }
  const approx::Route extended = approx::with_inner_edge_extensions(path, w, f, route);
  const Corridor corridor(path, w);
  EXPECT_EQ(verify_spatial(corridor, approx::exact_plan(path, extended, "test"), f).gap_free, Certainty::yes);
}

// Alternating arcs of radius w/2 at the chord bound (worst_alternating_chord:
// w = 145/2, f = 17, tan(phi/2) = 17/144 per arc), right turn first.
Path alternating_half_width_arcs(int count) {
  std::vector<Piece> pieces;
  for (int i = 0; i < count; ++i) {
    pieces.push_back(ArcPiece{Rational(145, 4), i % 2 == 0 ? Turn::right : Turn::left, Rational(17, 144), std::nullopt});
  }
  return Path({0, 0}, {1, 0}, pieces);
}

// The traversal at the start ends at the inner point of the first arc (the
// right side); the second arc, turning left, has its outer edge on the
// right, around a centre C2 = (w sin phi, w cos phi - w/2), and it dips
// below -w/2 within the traversal's f-wide band by
// sqrt(w^2 - (f/2 - w sin phi)^2) - w cos phi at x = f/2 (closed form).
TEST(OuterOverhang, MatchesTheClosedFormWhereArcsOfHalfTheWidthAlternate) {
  const double w = 72.5, f = 17, t = 17.0 / 144;
  const double sin_phi = 2 * t / (1 + t * t), cos_phi = (1 - t * t) / (1 + t * t);
  const double dip = std::sqrt(w * w - std::pow(f / 2 - w * sin_phi, 2)) - w * cos_phi;
  ASSERT_NEAR(dip, 1.507, 1e-3);
  const approx::FloatPath path(alternating_half_width_arcs(4), w);
  const double e = approx::outer_overhang(path, 0, -1, w, f);
  // At least the dip plus the margin f/200 less the sampling error (steps of
  // f/200 along the path, twice that along the outer edge of radius w),
  // rounded up to a centimetre.
  EXPECT_GE(e, dip + f / 200 - 0.02);
  EXPECT_LE(e, dip + f / 200 + 0.01);
  EXPECT_DOUBLE_EQ(e * 100, std::round(e * 100));
  // The left side: the first arc's outer edge is along the traversal's
  // radius, the second's inner edge is a point.
  EXPECT_EQ(approx::outer_overhang(path, 0, 1, w, f), 0);
}

// A single turn has no overhang: the outer edge of an arc lies inside the
// band of a radial traversal, and inner edges are left to the inner-edge
// extensions (r200: a left arc of radius w/2 between two lines).
TEST(OuterOverhang, NoneAroundASingleTurn) {
  const double w = 400, f = 100;
  const Path exact({0, 0}, {1, 0}, {LinePiece{200}, ArcPiece{200, Turn::left, 1, std::nullopt}, LinePiece{200}});
  const approx::FloatPath path(exact, w);
  for (const double s : {150.0, 199.0, 200.0, 230.0, 300.0, 514.0, 600.0}) {
    EXPECT_EQ(approx::outer_overhang(path, s, 1, w, f), 0) << s;
    EXPECT_EQ(approx::outer_overhang(path, s, -1, w, f), 0) << s;
  }
}

// Traversals at every other junction of alternating half-width arcs (their
// lines are parallel, 17 * 144/145 < f apart): gap-free by the exact
// verifier with the outer-edge extensions, and not without them.
TEST(OuterOverhang, EveryOtherJunctionIsGapFreeOnlyWithTheExtensions) {
  const Rational w(145, 2), f = 17, a = (w - f) / 2;
  const Path path = alternating_half_width_arcs(4);
  const approx::FloatPath float_path(path, w.convert_to<double>());
  approx::Route route;
  for (const auto& [piece, offsets] : std::vector<std::pair<std::size_t, std::pair<Rational, Rational>>>{
           {0, {-a, a}}, {2, {a, -a}}, {4, {-a, a}}}) {
    const PathPosition at = piece == 4 ? path.end() : PathPosition{piece, 0};
    route.stops.push_back(approx::route_stop(path, at, offsets.first));
    route.stops.push_back(approx::route_stop(path, at, offsets.second));
  }
  const Corridor corridor(path, w);
  const auto gap_free = [&](const approx::Route& r) {
    return verify_spatial(corridor, approx::exact_plan(path, r, "test"), f).gap_free;
  };
  EXPECT_EQ(gap_free(route), Certainty::no);
  EXPECT_EQ(gap_free(approx::with_outer_edge_extensions(float_path, w, f, route)), Certainty::yes);
}

}  // namespace
}  // namespace clm
