#pragma once
/// \file Search guidance only: a beam search over staircase routes, scored
/// by the approximate cover model. What it returns are candidates; the
/// certified planners of proofs/ verify them exactly and keep what holds.
///
/// A staircase route alternates a move across the path (a traversal at
/// position s_k from offset b_k to b_{k+1}) and a move along it (a transit,
/// or a lane, at offset b_{k+1} from s_k to s_{k+1}). CLM is the route with
/// b alternating between -(w-f)/2 and (w-f)/2 and s_k by the chord rule;
/// the search also places traversals closer or at junctions, stops them
/// part way across (partial traversals on the outer side of curves, whose
/// inner part the neighbours already cover), starts the first one half a
/// footprint in (the head start t0 = f / v_gv buys the strip behind it), and,
/// for coverage, narrows or skips strips it cannot reach in time.

#include "planner/internal/cover_model.h"
#include "planner/internal/route.h"

#include <string>
#include <vector>

namespace clm::approx {

enum class SearchObjective {
  least_speed,  ///< minimise sup D(x) / e(x) (every sample covered)
  timely_area,  ///< maximise the area mapped in time at `v_uav`
};

struct RouteSearchOptions {
  SearchObjective objective = SearchObjective::least_speed;
  double v_uav = 0;  ///< timely_area: the UAV speed
  std::size_t beam_width = 64;
  /// Largest outer-end chord between consecutive traversals, as fractions of f.
  std::vector<double> spacing_factors = {1.0, 0.875, 0.75, 0.5};
  /// Larger spacings (skipped strips), for timely_area only.
  std::vector<double> skip_factors = {};
  /// Offsets a traversal may end at, metres to the left of the path (exact,
  /// so that routes are exactly representable).
  std::vector<Rational> offsets;
  /// Lane blocks: from a stop, lanes along the path at offsets f apart,
  /// flown forward and back in turn over this many f of arc length (the
  /// paper's handcrafted device on tight curves, where traversals across fan
  /// out), proposed where the block meets an arc of radius at most
  /// `lane_block_max_radius`. Empty: none.
  std::vector<double> lane_block_lengths = {};
  double lane_block_max_radius = 0;
  /// Junctions beyond the chord rule's reach as traversal positions when
  /// the two strips meet, and traversal ends flown out by outer_overhang
  /// (route.h), as with_outer_edge_extensions flies them. Off in a team's
  /// lanes: worst_alternating_chord's K = 2 team certified 14.08 m/s with
  /// them, 12.88 without.
  bool junction_skips = true;
  /// After a full traversal to an extreme offset on an arc, also the next
  /// full traversal back beyond the chord rule's reach: the move along that
  /// edge between the two maps the f-wide band there itself, so their strips
  /// need only meet inside it (r600: 0.1405 rad against 0.1251; see
  /// transfer_chord_position in route_search.cpp). With lane blocks only in
  /// a beam whose routes are a family of their own (plan_search.cpp: in the
  /// lane-block beam itself r200's best fell from 23.86 to 24.01 m/s, the
  /// beam is not monotone in its options); off in a team's lanes (not
  /// measured).
  bool transfer_chords = false;
  /// How many complete routes to return, best first.
  std::size_t keep = 8;
  /// A plan whose progress (length flown against area covered) prices the
  /// work still ahead of a prefix; the search ranks prefixes by the speed
  /// they would need if they went on as efficiently as this plan does.
  std::vector<FloatLeg> reference;
};

struct SearchedRoute {
  Route route;
  double least_speed = 0;  ///< model's sup D / e (infinity with gaps)
  double timely_area = 0;  ///< model's area mapped in time at v_uav
  double length = 0;
};

/// The traversal offsets the search uses by default: -(w-f)/2, (w-f)/2 and
/// the levels a whole footprint apart from -(w-f)/2 between them; with
/// `half_steps`, also the levels half a footprint apart.
std::vector<Rational> default_offsets(const Scenario& scenario, bool half_steps);

/// The best complete routes found, best first (at most options.keep).
std::vector<SearchedRoute> search_routes(const CoverModel& model, const Scenario& scenario,
                                         const RouteSearchOptions& options);

/// Conformal-lawn-mower routes, for seeding and comparison: traversals
/// across the whole width (-(w-f)/2 to (w-f)/2, alternating), the first
/// half a footprint in from the path start (chord f/2), each next one at
/// the largest outer-end chord f from the last (with `junctions`, also at
/// every junction next to an arc, the spacing restarting there), the last
/// where its rectangle reaches the path end (chord f/2 to D(d)).
Route conformal_route(const CoverModel& model, const Scenario& scenario, bool junctions);

/// How a conformal comb treats one path piece. A traversal that heads for
/// the inner side of an arc (left of a left turn) stops at `inner_reach`
/// (an offset magnitude, at most (w-f)/2), except that only every
/// `period`-th such traversal on the piece goes that deep and the others
/// stop at `partial_reach` (partial traversals: their neighbours cover the
/// inner part). A traversal heading for the outer side, or either side of
/// a line, stops at `outer_reach`.
struct CombPiece {
  Rational inner_reach;
  Rational partial_reach;
  std::size_t period = 1;
  Rational outer_reach;
};

/// The comb over conformal_route's traversal positions with per-piece
/// reaches (pieces.size() == path.piece_count()).
Route comb_route(const CoverModel& model, const Scenario& scenario, bool junctions, const std::vector<CombPiece>& pieces);

/// The model's figures for a route.
SearchedRoute evaluate_route(const CoverModel& model, const Route& route, double v_uav);

}  // namespace clm::approx
