#pragma once
/// \file Candidate plans for the certified planners "least-speed" and
/// "max-coverage" (proofs/certified_planners.h). Search guidance only: the
/// figures here come from an approximate model in doubles
/// (planner/internal/cover_model.h); a candidate is a proposal that the
/// exact verifier accepts or rejects, never a result.

#include "planner/plan.h"
#include "planner/scenario.h"

#include <optional>
#include <string>
#include <vector>

namespace clm {

/// Which search made a candidate (least-speed verifies each family apart).
enum class CandidateFamily : std::size_t {
  plain = 0,            ///< searches without lane blocks, combs, seeds
  lane_blocks = 1,      ///< the search with lane blocks (tight curves)
  lane_blocks_chords = 2,  ///< ... with transfer chords too (route_search.h)
};
constexpr std::size_t kCandidateFamilies = 3;

/// A proposed plan and what the model expects of it.
struct PlanCandidate {
  Plan plan;
  /// The model's least complete speed sup D(x) / e(x), m/s, over the
  /// samples the plan covers.
  double estimated_speed = 0;
  /// Area of the model's samples the plan never covers, m^2 (thin gaps the
  /// certifier may repair: extend_traversals_toward).
  double estimated_gap_area = 0;
  /// The model's percentage of the corridor mapped in time at the
  /// scenario's v_uav.
  double estimated_coverage = 0;
  /// How it was made ("route search", "clm-certified, first traversal half a
  /// footprint in", ...).
  std::string origin;
  /// The search family that made it; the certifier verifies the first few
  /// of each family apart, so that one family never costs a plan another
  /// one finds.
  CandidateFamily family = CandidateFamily::plain;
};

/// What a search looked at, for the plan file.
struct PlanSearchSummary {
  std::string family;           ///< the plans searched, in words
  std::size_t routes_kept = 0;  ///< complete routes the beam kept
};

struct PlanSearchResult {
  std::vector<PlanCandidate> candidates;  ///< best first
  PlanSearchSummary summary;
};

/// Candidates for the least complete speed, best estimate first (horizon
/// "full" only: with a finite horizon the model does not apply and the
/// result is empty). With workers > 1 the independent beams run in up to
/// that many forked processes at once; the candidates are the same.
PlanSearchResult least_speed_candidates(const Scenario& scenario, std::size_t workers = 1);

/// Candidates for the most area mapped in time at scenario.v_uav, best
/// estimate first.
PlanSearchResult max_coverage_candidates(const Scenario& scenario, std::size_t workers = 1);

/// A repair for thin gaps the exact verifier finds where a traversal's end
/// stops short of a corridor edge that bends away from it (rectangles of
/// two different pieces, or a convex outer edge met at an angle): for each
/// point, the traversal end it lies beyond (within half a footprint
/// sideways, the least distance ahead) reaches further, out and back, by
/// that distance plus `margin`, rounded up to 1 cm. Traversals are the legs
/// with role `traversal` whose length is rational; the rest stay as they
/// are. Returns the plan unchanged when no end lies before a point.
Plan extend_traversals_toward(const Plan& plan, const Rational& f, const std::vector<Point2>& points, const Rational& margin);

/// The traversal end of `plan` that `point` lies beyond by the least
/// distance (within half a footprint sideways), as extend_traversals_toward
/// chooses it: leg index, end (0 its start, 1 its end), distance ahead.
struct TraversalEndAhead {
  std::size_t leg = 0;
  int end = 0;
  Rational ahead;
};
std::optional<TraversalEndAhead> nearest_traversal_end(const Plan& plan, const Rational& f, const Point2& point);

}  // namespace clm
