// Polishing a searched route (planner/internal/route_polish.h): the
// polished route needs less speed by the model, and its exact plan is
// gap-free by the exact spatial verifier (not by the polish's own gap
// check); without that check the same polish opens a gap. The flattening
// descent ends no worse by the model than the plain one, and strictly
// better in least speed or in how much area is nearly as late as the
// binding sample (that excess recomputed here from the samples). Moving
// blocks of two columns ends lower than moving single columns, a plain
// descent after flattening lower than none, shifting rows (lanes, partial
// traversals' reaches) across the path lower than columns alone, and
// shifting suffixes of columns forward lower than without.

#include "planner/internal/route_polish.h"

#include "geometry/corridor.h"
#include "planner/internal/route_search.h"
#include "proofs/spatial_verifier.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace clm::approx {
namespace {

struct Polished {
  double before = 0, after = 0;
  Certainty gap_free = Certainty::undecided;
  Route route;        ///< with its edge extensions
  Route start, raw;   ///< the beam's route, and the polished one, without
};

/// The beam's best route over `sc`, polished (with the gap check on a grid
/// of f/200, or none); nothing when the polish finds no better route.
std::optional<Polished> polish_best(const Scenario& sc, bool gap_check, const PolishOptions& options = {},
                                    bool lane_blocks = false) {
  const CoverModel model(sc, sc.f.convert_to<double>() / 25), checker(sc, sc.f.convert_to<double>() / 200);
  RouteSearchOptions o;
  o.beam_width = 16;
  if (lane_blocks) {
    o.lane_block_lengths = {1.0, 1.5, 2.0, 3.0, 4.0};
    o.lane_block_max_radius = sc.w.convert_to<double>();
  }
  o.offsets = default_offsets(sc, false);
  const auto found = search_routes(model, sc, o);
  if (found.empty()) return std::nullopt;
  const auto finish = [&](const Route& r) { return with_edge_extensions(sc.path, model.path(), sc.w, sc.f, r); };
  const auto polished = polish_route(model, gap_check ? &checker : nullptr, sc, found.front().route, finish, options);
  if (!polished) return std::nullopt;
  Polished out;
  out.route = finish(*polished);
  out.start = found.front().route;
  out.raw = *polished;
  out.before = evaluate_route(model, finish(found.front().route), sc.v_uav.convert_to<double>()).least_speed;
  out.after = evaluate_route(model, finish(*polished), sc.v_uav.convert_to<double>()).least_speed;
  const Corridor corridor(sc.path, sc.w);
  out.gap_free = verify_spatial(corridor, exact_plan(sc.path, finish(*polished), "test"), sc.f).gap_free;
  return out;
}

Scenario half_turn() {
  return Scenario{"half turn", Path({0, 0}, {1, 0}, {LinePiece{200}, ArcPiece{200, Turn::left, Rational(1), std::nullopt},
                                                   ArcPiece{200, Turn::left, Rational(1), std::nullopt}, LinePiece{200}}),
                  400, 100, 5, 25};
}

TEST(RoutePolish, NeedsLessSpeedByTheModelAndLeavesNoGap) {
  const auto polished = polish_best(half_turn(), true);
  ASSERT_TRUE(polished.has_value());
  EXPECT_LT(polished->after, polished->before);
  EXPECT_EQ(polished->gap_free, Certainty::yes);
}

/// The area-weighted excess of D / e over (1 - band) times `least` on the
/// f/25 grid, from the samples' first-cover distances.
double excess_of(const Scenario& sc, const Route& route, double least, double band) {
  const CoverModel model(sc, sc.f.convert_to<double>() / 25);
  CoverState state = model.empty_state();
  model.append(state, float_legs(model.path(), route));
  double out = 0;
  for (std::size_t k = 0; k < model.samples().size(); ++k) {
    const double ratio = state.distance[k] / model.samples()[k].expiry;
    out += std::max(0.0, ratio - least * (1 - band)) * model.samples()[k].weight;
  }
  return out;
}

TEST(RoutePolish, FlatteningEndsLexicographicallyBelowThePlainDescent) {
  PolishOptions plain;
  plain.flatten_band = 0;
  PolishOptions flat;
  const auto a = polish_best(half_turn(), true, plain), b = polish_best(half_turn(), true, flat);
  ASSERT_TRUE(a.has_value());
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(b->gap_free, Certainty::yes);
  EXPECT_LE(b->after, a->after + 1e-9);
  const double band = flat.flatten_band;
  const bool lower = b->after < a->after - 1e-9;
  const bool flatter = excess_of(half_turn(), b->route, b->after, band) < excess_of(half_turn(), a->route, b->after, band);
  EXPECT_TRUE(lower || flatter) << "plain " << a->after << ", flattened " << b->after;
}

// Shifting two adjacent columns together reaches routes that single-column
// moves cannot: the polish with blocks of two ends lower by the model.
TEST(RoutePolish, BlocksOfTwoColumnsEndBelowSingleColumnMoves) {
  // Without row moves: with them both descents end at the same route here.
  PolishOptions single, blocks;
  single.move_rows = blocks.move_rows = false;
  single.block_columns = 1;
  const auto a = polish_best(half_turn(), true, single), b = polish_best(half_turn(), true, blocks);
  ASSERT_TRUE(a.has_value());
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(b->gap_free, Certainty::yes);
  EXPECT_LT(b->after, a->after - 1e-9) << "single columns " << a->after << ", blocks " << b->after;
}

/// data/worst_single_arc.json: 143 deg of radius w/2.
Scenario single_arc() {
  return Scenario{"single arc",
                  Path({0, 0}, {1, 0}, {ArcPiece{200, Turn::left, Rational(1), std::nullopt},
                                        ArcPiece{200, Turn::left, Rational(1, 2), std::nullopt}}),
                  400, 100, 5, 25};
}

// Flattening opens moves for the binding sample that the plain descent
// after it takes: with it the polish ends lower by the model.
TEST(RoutePolish, APlainDescentAfterFlatteningEndsLower) {
  PolishOptions without;
  without.passes_after_flattening = 0;
  const Scenario sc = single_arc();
  const auto a = polish_best(sc, true, without, true), b = polish_best(sc, true, {}, true);
  ASSERT_TRUE(a.has_value());
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(b->gap_free, Certainty::yes);
  EXPECT_LT(b->after, a->after - 1e-9) << "without " << a->after << ", with " << b->after;
}

// The lanes of a lane block, and the inner ends of partial traversals,
// shifted across the path: routes that column moves cannot reach. With row
// moves the polish ends lower by the model, the exact plan still gap-free,
// and no stop at an extreme offset moved off it.
TEST(RoutePolish, ShiftingRowsEndsBelowColumnMovesAlone) {
  PolishOptions columns_only;
  columns_only.move_rows = false;
  const Scenario sc = single_arc();
  const auto a = polish_best(sc, true, columns_only, true), b = polish_best(sc, true, {}, true);
  ASSERT_TRUE(a.has_value());
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(b->gap_free, Certainty::yes);
  EXPECT_LT(b->after, a->after - 1e-9) << "columns only " << a->after << ", with rows " << b->after;
  const Rational extreme = (sc.w - sc.f) / 2;
  ASSERT_EQ(b->raw.stops.size(), b->start.stops.size());
  bool shifted = false;
  for (std::size_t i = 0; i < b->raw.stops.size(); ++i) {
    const Rational& before = b->start.stops[i].offset;
    if (before == extreme || before == -extreme) {
      EXPECT_EQ(b->raw.stops[i].offset, before) << "stop " << i;
    }
    shifted = shifted || b->raw.stops[i].offset != before;
  }
  EXPECT_TRUE(shifted);
}

// A suffix of columns shifted forward together widens one gap and moves
// every later traversal ahead of its deadline at the same flight, which no
// move of one or two columns does: with suffix moves the polish ends lower
// by the model. Checked by the gap check on its grid alone, it can leave
// slivers narrower than that grid; here the exact verifier's gaps are such
// slivers (their area below a strip of the check's spacing along 2 f),
// which the certified planners' gap repair then closes or rejects.
TEST(RoutePolish, ShiftingSuffixesEndsBelowBlockMovesAlone) {
  PolishOptions without, with;
  with.move_suffixes = true;
  const Scenario sc = half_turn();
  const auto a = polish_best(sc, true, without), b = polish_best(sc, true, with);
  ASSERT_TRUE(a.has_value());
  ASSERT_TRUE(b.has_value());
  EXPECT_LT(b->after, a->after - 1e-9) << "without " << a->after << ", with " << b->after;
  const Corridor corridor(sc.path, sc.w);
  const SpatialResult spatial = verify_spatial(corridor, exact_plan(sc.path, b->route, "test"), sc.f);
  EXPECT_LT(spatial.gap_area.hi_rational(), Rational(1, 2) * 2 * sc.f);
}

// The scoring grid (f/25) does not see every sliver a moved column opens;
// the gap check (f/200) does, and its reverts close them.
TEST(RoutePolish, WithoutTheGapCheckThePolishOpensAGap) {
  const auto polished = polish_best(half_turn(), false);
  ASSERT_TRUE(polished.has_value());
  EXPECT_EQ(polished->gap_free, Certainty::no);
}

// The gap check over a stretch of stations: a traversal across a straight
// corridor at s = 150 covers the stations within f/2 of it, not one
// further.
TEST(RoutePolish, TheGapCheckTestsOnlyItsStations) {
  const Scenario sc{"line", Path({0, 0}, {1, 0}, {LinePiece{400}}), 400, 100, 5, 25};
  const CoverModel checker(sc, 0.5);
  const std::vector<FloatLeg> legs = {line_leg({150, 200}, {150, -200})};
  const auto station = [&](double s) { return static_cast<std::size_t>(s / checker.station_spacing()); };
  EXPECT_TRUE(checker.covers_stations(legs, station(101), station(199)));
  EXPECT_FALSE(checker.covers_stations(legs, station(101), station(201)));
  EXPECT_FALSE(checker.covers_stations(legs, station(99), station(150)));
  EXPECT_TRUE(checker.covers_stations(legs, station(300), station(300)));  // no station
  EXPECT_FALSE(checker.covers_stations({}, station(150), station(151)));
}

}  // namespace
}  // namespace clm::approx
