#include "planner/lane_route_search.h"

#include "planner/clm_certified_planner.h"
#include "planner/internal/cover_model.h"
#include "planner/internal/route_search.h"

#include <algorithm>

namespace clm {

namespace {

/// Sample spacing of the lane's model, as a fraction of f (4 m at f = 100
/// m), as the single UAV's search.
constexpr double kSpacing = 1.0 / 25;
/// Lane block lengths proposed on tight arcs, arc length in f (as the
/// single UAV's least-speed search).
const std::vector<double> kLaneBlockLengths = {1.0, 1.5, 2.0, 3.0, 4.0};

/// Traversal end offsets within the lane: its two sides (f/2 in from its
/// edges) and the levels f apart from the right one between them, exact.
std::vector<Rational> lane_offsets(const OffsetBand& lane, const Rational& f) {
  std::vector<Rational> out;
  const Rational top = lane.hi - f / 2;
  for (Rational x = lane.lo + f / 2; x < top; x += f) out.push_back(x);
  out.push_back(top);
  return out;
}

std::vector<approx::FloatLeg> float_legs_of(const Plan& plan) {
  std::vector<approx::FloatLeg> out;
  for (const auto& leg : plan.legs) {
    if (auto l = approx::float_leg(leg)) out.push_back(*l);
  }
  return out;
}

/// Whether the path has an arc of radius at most w (where the single
/// search proposes lane blocks).
bool has_tight_arc(const approx::CoverModel& model) {
  return std::any_of(model.path().pieces().begin(), model.path().pieces().end(),
                     [&](const approx::FloatPiece& p) { return p.arc && p.radius <= model.w(); });
}

}  // namespace

std::vector<LaneRoutePlan> lane_route_plans(const Scenario& scenario, const OffsetBand& lane, std::size_t keep,
                                            const std::string& planner) {
  std::vector<LaneRoutePlan> out;
  if (lane.hi - lane.lo <= scenario.f) return out;
  const approx::CoverModel model(scenario, scenario.f.convert_to<double>() * kSpacing, lane.lo.convert_to<double>(),
                                 lane.hi.convert_to<double>());
  approx::RouteSearchOptions options;
  options.v_uav = scenario.v_uav.convert_to<double>();
  options.offsets = lane_offsets(lane, scenario.f);
  options.keep = keep;
  options.junction_skips = false;  // see RouteSearchOptions
  // Prefixes priced by clm-certified's plan of the lane.
  options.reference = float_legs_of(certified_lane_plan(scenario, lane, planner));
  std::vector<approx::SearchedRoute> routes = approx::search_routes(model, scenario, options);
  if (has_tight_arc(model)) {
    // With lane blocks too, apart: they crowd the beam where they do not pay.
    approx::RouteSearchOptions blocks = options;
    blocks.lane_block_lengths = kLaneBlockLengths;
    blocks.lane_block_max_radius = model.w();
    auto more = approx::search_routes(model, scenario, blocks);
    routes.insert(routes.end(), more.begin(), more.end());
  }
  std::stable_sort(routes.begin(), routes.end(),
                   [](const approx::SearchedRoute& a, const approx::SearchedRoute& b) { return a.least_speed < b.least_speed; });
  for (const auto& route : routes) {
    if (out.size() == keep) break;
    // Only the lanes at the corridor's sides reach +-(w - f)/2, where the
    // inner edge extensions apply.
    const auto extended = approx::with_inner_edge_extensions(scenario.path, scenario.w, scenario.f, route.route);
    Plan plan = approx::exact_plan(scenario.path, extended, planner);
    const bool seen = std::any_of(out.begin(), out.end(), [&](const LaneRoutePlan& p) { return p.plan == plan; });
    if (!seen) out.push_back({std::move(plan), route.least_speed});
  }
  return out;
}

}  // namespace clm
