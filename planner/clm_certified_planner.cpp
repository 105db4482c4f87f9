#include "planner/clm_certified_planner.h"

#include "planner/clm_planner.h"
#include "planner/traversal_spacing.h"

#include <algorithm>

namespace clm {

namespace {

/// Sagitta bound for arc piece i (0 when its inner edge is a single point).
Rational sagitta_bound(const ArcPiece& arc, const Rational& w, const Rational& f) {
  const Rational a = arc.radius - w / 2;
  const Rational sigma = f / (2 * (arc.radius + w / 2));
  return a * sigma * sigma / (2 - sigma * sigma);
}

}  // namespace

Plan ClmCertifiedPlanner::plan(const Scenario& scenario) const {
  const Path& path = scenario.path;
  // A traversal at every junction next to an arc, so that every interval
  // between consecutive traversals lies on one piece.
  std::vector<PathPosition> junctions;
  for (std::size_t i = 1; i < path.piece_count(); ++i) {
    if (path.is_arc(i - 1) || path.is_arc(i)) junctions.push_back({i, 0});
  }
  const auto s = traversal_positions(path, scenario.w, scenario.f, junctions);
  std::vector<TraversalExtension> extensions(s.size());
  const auto extend = [&](std::size_t k, std::size_t piece) {
    if (!path.is_arc(piece)) return;
    const ArcPiece& arc = path.arc(piece);
    Rational& side = arc.turn == Turn::left ? extensions[k].left : extensions[k].right;
    side = std::max(side, sagitta_bound(arc, scenario.w, scenario.f));
  };
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (k > 0) extend(k, s[k - 1].piece);        // the interval behind it
    if (k + 1 < s.size()) extend(k, s[k].piece);  // the interval ahead of it
  }
  return build_clm_plan(scenario, s, extensions, name());
}

}  // namespace clm
