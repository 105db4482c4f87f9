#pragma once
/// \file Search guidance only: a route found by the beam (route_search.h),
/// its traversal positions (and its lanes' offsets) moved a little at a
/// time while the cover model prices it lower. The beam places each
/// traversal by a few chord factors from the last one; between them lie
/// routes that need less speed (on
/// r200 the model's 23.89 m/s became 23.41, certified 23.86 -> 23.53). What
/// comes out is a candidate like any other: the certified planners verify
/// it exactly. Each move is priced from the model's state before the first
/// leg it changes, and a move after the binding sample was first covered
/// (the one with the largest D / e) is not flown at all: it cannot lower
/// that sample's D / e.

#include "planner/internal/cover_model.h"
#include "planner/internal/route.h"

#include <functional>
#include <optional>
#include <vector>

namespace clm::approx {

struct PolishOptions {
  /// Moves tried per column, as fractions of f, largest first (each both
  /// ways).
  std::vector<double> steps = {1.0 / 25, 1.0 / 50, 1.0 / 100};
  /// Passes over all columns (a pass that improves nothing ends it).
  int passes = 3;
  /// Each pass of the plain descent moves single columns, then blocks of
  /// up to this many adjacent columns shifted together (a traversal with
  /// the step beside it, a lane's turn with the lane change): where no
  /// single column can make the binding sample earlier, a block often can
  /// (r200 certified 23.094 -> 22.944 m/s before late spurs;
  /// worst_alternating_chord 24.15 -> 23.40 after them). The flattening
  /// descent moves single columns only: blocks there too cost random 112
  /// against 93 s of planning and 24.606 against 24.575 m/s, spiral 123
  /// against 103 s for the same plan. 1: single columns only.
  std::size_t block_columns = 2;
  /// Then a second descent (`flatten_passes` passes) that also takes moves
  /// which keep the least speed and lower the area-weighted excess of D / e
  /// over (1 - flatten_band) times it: the samples nearly as late as the
  /// binding one. A plain descent stops where lowering the binding sample
  /// makes another one the worse; flattening the others first opens moves
  /// for the binding one again (r200: the model's 23.094 m/s -> 22.983,
  /// certified 23.194 -> 23.094 before late spurs), and leaves the plan
  /// slack that late spurs can spend. 0: no second descent.
  double flatten_band = 0.02;
  int flatten_passes = 6;
  /// After flattening, the plain descent again (blocks included) for up to
  /// this many passes: flattening leaves moves open that lower the binding
  /// sample (worst_single_arc certified 25.475 -> 25.406 m/s, r400 23.663
  /// -> 23.619; blocks of three as well gained r400 0.006 more). 0: none.
  int passes_after_flattening = 3;
  /// Each pass also shifts each row (a run of stops at one inner offset:
  /// a lane, the transfer between partial traversals) across the path by
  /// the same steps.
  bool move_rows = true;
  /// Each pass also shifts each suffix of columns (all from one column to
  /// the last but one) forward by the first step. That widens one gap and
  /// moves every later traversal ahead at the same flight: a sample mapped
  /// at D and due at e is then mapped at D + delta and due at e + delta /
  /// v_gv, later relative to its deadline only where D / e < v_gv. After
  /// the binding sample the beam keeps whichever of equally scored
  /// continuations comes first, the tightest spacing (random's radius-500
  /// arc at 71.5 m where 83 m is gap-free); no move of one or two columns
  /// widens those gaps, a suffix shift does. Forward by the first step
  /// only: backward raises the later ratios, and all three steps gave
  /// random the same figure (24.033 m/s) in 152 s against 110. The gap
  /// check covers the whole suffix, but no thin-coverage guard: with one
  /// over the widened gap random ends at 24.297 m/s, over the whole suffix
  /// at 24.414 in 178 s (it rejects nearly every shift); the slivers below
  /// the grid a shift can open are the certifier's (its gap repair, then
  /// the verifier).
  bool move_suffixes = false;
};

/// A column is the set of stops that share one arc length (the ends of a
/// traversal, a step between lanes, the turn of a lane). Coordinate
/// descent: each column in turn, then each block of adjacent columns,
/// moves by the first step (either way) that lowers `model`'s least speed
/// of finish(route), stays between its neighbouring columns and passes the
/// gap check: finish(route) leaves no sample of `checker` uncovered within
/// f of the moved columns' old and new positions. With `move_rows`, each
/// pass then shifts each row (stops in a row at one inner offset) across
/// the path the same way, checked also to thin the coverage nowhere; with
/// `move_suffixes`, it shifts each suffix of columns forward (gap check
/// over the whole suffix).
/// The scoring grid (f/25) misses slivers a moved traversal opens: on r200
/// a strip 1 m wide along the start line and 0.5 m slivers on the outer
/// edge, which the exact verifier then rejected; a checker on a grid of
/// f/200 sees them (null: no check; tests, to see what it guards against).
/// Nothing when no move helps.
std::optional<Route> polish_route(const CoverModel& model, const CoverModel* checker, const Scenario& scenario,
                                  const Route& route, const std::function<Route(const Route&)>& finish,
                                  const PolishOptions& options = {});

}  // namespace clm::approx
