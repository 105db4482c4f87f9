#include "planner/plan_search.h"

#include "geometry/quadratic_root.h"
#include "geometry/tolerances.h"
#include "planner/clm_certified_planner.h"
#include "planner/internal/cover_model.h"
#include "planner/internal/route_polish.h"
#include "planner/internal/route_search.h"
#include "planner/internal/route_searches_in_workers.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

namespace clm {

namespace {

/// Sample spacing of the model inside the search, and for the final ranking
/// of its routes, as fractions of f (4 m and 2 m at f = 100 m).
constexpr double kSearchSpacing = 1.0 / 25;
constexpr double kRankingSpacing = 1.0 / 50;
/// ... and of the gap check of polished routes (route_polish.h).
constexpr double kGapCheckSpacing = 1.0 / 200;
/// The polish scores on the ranking grid where it has at most this many
/// samples, else on the search grid: on r400 (166000) the finer grid's
/// polish certifies 23.92 m/s against 24.00, at four times the cost, which
/// random (449000) or spiral (276000) could not afford within 2 minutes.
constexpr std::size_t kFinePolishMaxSamples = 200000;
/// Lane block lengths the least-speed search proposes, arc length in f.
const std::vector<double> kLaneBlockLengths = {1.0, 1.5, 2.0, 3.0, 4.0};
/// Beam width of the coverage search: at 20 m/s, against 64, r200 88.72 %
/// (88.22), r400 90.04 (88.49), r600 88.12 (87.56), worst_alternating_chord
/// 85.29 (84.87), the others equal; at 15 m/s within 0.9 points either way.
constexpr std::size_t kCoverageBeamWidth = 96;
/// Beam widths of the search with lane blocks (besides the default 64):
/// r400's best route by the model is 25.21 m/s at width 64, 24.75 at 96;
/// r200's 23.79 at 64, 23.91 at 96, 25.16 at 48.
const std::vector<std::size_t> kLaneBlockBeamWidths = {96};
/// ... on paths with at most this many such arcs: on worst_alternating (24)
/// and worst_alternating_chord (40) the wider beam found nothing better and
/// cost 9 and 94 s of CPU.
constexpr std::size_t kWideBeamMaxTightArcs = 4;
/// Lane blocks are proposed on arcs of radius at most this times w: on
/// random's arc of radius 5/4 w they take its least speed 24.575 -> 24.4625
/// m/s (certified); on r600 (3/2 w) they gained nothing.
constexpr double kLaneBlockMaxRadiusOverW = 1.25;

std::vector<approx::FloatLeg> float_legs_of(const Plan& plan) {
  std::vector<approx::FloatLeg> out;
  for (const auto& leg : plan.legs) {
    if (auto l = approx::float_leg(leg)) out.push_back(*l);
  }
  return out;
}

PlanCandidate candidate_of(const approx::CoverModel& model, Plan plan, double v_uav, std::string origin) {
  approx::CoverState state = model.empty_state();
  model.append(state, float_legs_of(plan));
  PlanCandidate out;
  out.estimated_speed = model.least_speed_of_covered(state);
  out.estimated_gap_area = model.uncovered_area(state);
  out.estimated_coverage = 100 * model.timely_area(state, v_uav) / model.corridor_area();
  out.plan = std::move(plan);
  out.origin = std::move(origin);
  return out;
}

/// Coordinate descent over the comb's per-piece reaches: each piece's
/// options tried in turn with the others fixed, twice over, scored by the
/// model (least speed, or minus the timely area). Returns the routes it
/// kept improving to, best last.
std::vector<approx::Route> comb_descent(const approx::CoverModel& model, const Scenario& scenario,
                                        approx::SearchObjective objective, double v, bool junctions) {
  const Rational a = (scenario.w - scenario.f) / 2, f = scenario.f;
  const Path& path = scenario.path;
  const bool coverage = objective == approx::SearchObjective::timely_area;
  std::vector<approx::CombPiece> pieces(path.piece_count(), approx::CombPiece{a, a, 1, a});
  const auto score = [&](const std::vector<approx::CombPiece>& p, approx::Route* route) {
    approx::Route r = approx::comb_route(model, scenario, junctions, p);
    approx::CoverState state = model.empty_state();
    model.append(state, approx::float_legs(model.path(), r));
    if (route) *route = std::move(r);
    return coverage ? -model.timely_area(state, v) : model.least_speed(state);
  };
  std::vector<approx::Route> kept;
  approx::Route route;
  double best = score(pieces, &route);
  kept.push_back(route);
  // Options per piece.
  const auto options_for = [&](std::size_t i) {
    std::vector<approx::CombPiece> out;
    if (coverage) {
      for (int j = 0; j <= 4; ++j) {
        const Rational reach = a - Rational(j) * f / 2;
        if (reach <= -a) break;
        if (path.is_arc(i)) {
          out.push_back({reach, reach, 1, a});
        } else {
          out.push_back({a, a, 1, reach});
        }
      }
    } else if (path.is_arc(i)) {
      for (std::size_t period = 1; period <= 4; ++period) {
        for (int j = 1; j <= 3; ++j) {
          const Rational partial = a - Rational(j) * f;
          if (partial <= -a) break;
          out.push_back({a, period == 1 ? a : partial, period, a});
          if (period == 1) break;
        }
      }
    }
    return out;
  };
  // First every arc (then every line) alike, then piece by piece.
  for (const bool arcs : {true, false}) {
    std::size_t sample = pieces.size();
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      if (path.is_arc(i) == arcs) sample = i;
    }
    if (sample == pieces.size()) continue;
    for (const auto& option : options_for(sample)) {
      auto trial = pieces;
      for (std::size_t i = 0; i < pieces.size(); ++i) {
        if (path.is_arc(i) == arcs) trial[i] = option;
      }
      approx::Route r;
      const double value = score(trial, &r);
      if (value < best - tolerance::kSearchScoreSlack) {
        best = value;
        pieces = trial;
        kept.push_back(std::move(r));
      }
    }
  }
  for (int sweep = 0; sweep < 2; ++sweep) {
    bool improved = false;
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      for (const auto& option : options_for(i)) {
        auto trial = pieces;
        trial[i] = option;
        approx::Route r;
        const double value = score(trial, &r);
        if (value < best - tolerance::kSearchScoreSlack) {
          best = value;
          pieces = trial;
          kept.push_back(std::move(r));
          improved = true;
        }
      }
    }
    if (!improved) break;
  }
  return kept;
}

/// "f/25 (4 m)": a grid spacing as the fraction of f it is and in metres
/// (worst_alternating_chord's f = 17 m read "0 m" when rounded to metres).
std::string grid_text(double f, double fraction) {
  char text[64];
  std::snprintf(text, sizeof text, "f/%d (%.3g m)", static_cast<int>(std::lround(1 / fraction)), f * fraction);
  return text;
}

/// Searches, re-ranks on the finer model and turns routes into exact plans.
PlanSearchResult run_search(const Scenario& scenario, approx::SearchObjective objective, const std::string& name,
                            std::size_t workers) {
  PlanSearchResult out;
  const double f = scenario.f.convert_to<double>();
  const double v = scenario.v_uav.convert_to<double>();
  const approx::CoverModel coarse(scenario, f * kSearchSpacing);
  const approx::CoverModel fine(scenario, f * kRankingSpacing);
  approx::RouteSearchOptions options;
  options.objective = objective;
  if (objective == approx::SearchObjective::timely_area) options.beam_width = kCoverageBeamWidth;
  options.v_uav = v;
  options.offsets = approx::default_offsets(scenario, objective == approx::SearchObjective::timely_area);
  if (objective == approx::SearchObjective::timely_area) options.skip_factors = {1.5, 2.0};
  if (objective == approx::SearchObjective::least_speed) {
    // Lane blocks on tight curves (the corridor there is (nearly) a
    // half-disc and traversals across it fan out).
    options.lane_block_lengths = kLaneBlockLengths;
    options.lane_block_max_radius = kLaneBlockMaxRadiusOverW * scenario.w.convert_to<double>();
  }
  // Junction skips (on by default) and their outer-edge extensions for both
  // objectives: with the coverage score of route_search.cpp (given-up
  // strips and the sweep bound) they gain worst_alternating_chord at 20 m/s
  // 84.60 % -> 84.87 % (with the score before, they cost it 75.1 -> 73.7 %).
  const auto extended = [&](const approx::Route& route) {
    return approx::with_edge_extensions(scenario.path, coarse.path(), scenario.w, scenario.f, route);
  };
  // Each route's plan with its edge extensions (gap-free where the route's
  // traversals meet at the inner edge), and for coverage also without: a
  // coverage route that leaves out a stretch of the inner edge extends the
  // ends beside it over the whole bulge between them (on r1000 at 15 m/s,
  // 83-334 m out and back), flight it cannot spare. The finer model ranks
  // the two.
  const auto add_candidates = [&](const approx::Route& route, const std::string& origin, CandidateFamily family) {
    out.candidates.push_back(candidate_of(fine, approx::exact_plan(scenario.path, extended(route), name), v, origin));
    out.candidates.back().family = family;
    if (objective != approx::SearchObjective::timely_area) return;
    out.candidates.push_back(candidate_of(fine, approx::exact_plan(scenario.path, route, name), v, origin + ", no edge extensions"));
    out.candidates.back().family = family;
  };
  const Plan reference = ClmCertifiedPlanner().plan(scenario);
  options.reference = float_legs_of(reference);
  // The polish's gap check (route_polish.h), made before the workers fork
  // so that they share it.
  std::unique_ptr<approx::CoverModel> checker;
  if (objective == approx::SearchObjective::least_speed) checker = std::make_unique<approx::CoverModel>(scenario, f * kGapCheckSpacing);
  const auto search_twice = [&](approx::RouteSearchOptions o) {
    std::vector<approx::SearchedRoute> found = approx::search_routes(coarse, scenario, o);
    if (!found.empty()) {
      // Once more, priced by the best route found instead of clm-certified.
      o.reference = approx::float_legs(coarse.path(), found.front().route);
      auto again = approx::search_routes(coarse, scenario, o);
      found.insert(found.end(), again.begin(), again.end());
    }
    // The best route's traversals moved between the beam's chord positions
    // (route_polish.h), a candidate of the same family.
    if (objective == approx::SearchObjective::least_speed && !found.empty()) {
      const auto best = std::min_element(found.begin(), found.end(), [](const auto& a, const auto& b) {
        return a.least_speed < b.least_speed;
      });
      const approx::CoverModel& scoring = fine.samples().size() <= kFinePolishMaxSamples ? fine : coarse;
      // Copied: inserting into `found` invalidates `best`.
      const approx::Route start = best->route;
      // The descent is greedy, and with blocks it can end worse than with
      // single columns only (worst_single_arc_chord certified 26.08 against
      // 25.86 m/s): on the fine grid both routes are kept, at 4-12 s more
      // (r400 55 -> 67 s). On the coarse grid (random, spiral) only the
      // blocks', and without the plain descent after flattening: a second
      // polish would cost 40-60 s, that descent random 92 -> 124 s for the
      // same plan.
      // The first (with blocks) also shifts suffixes (route_polish.h).
      std::vector<approx::PolishOptions> polishes(1);
      polishes.front().move_suffixes = true;
      if (&scoring == &coarse) {
        polishes.front().passes_after_flattening = 0;
      } else {
        // Without row moves: with them too r400 took 113 s instead of 100
        // for the same plan (worst_single_arc_chord 25.662 against 25.856).
        polishes.emplace_back().block_columns = 1;
        polishes.back().move_rows = false;
      }
      for (const auto& polish : polishes) {
        if (auto polished = approx::polish_route(scoring, checker.get(), scenario, start, extended, polish)) {
          found.insert(found.begin(), approx::evaluate_route(coarse, *polished, v));
        }
      }
    }
    return found;
  };
  // Lane blocks proposed somewhere (tight), and the wider beams on paths of
  // few such arcs of radius at most w (the arcs up to 5/4 w not counted:
  // random's fifth would take the wider beams away, 24.58 -> 26.42 m/s).
  const double w = scenario.w.convert_to<double>();
  std::size_t arcs_within_w = 0;
  bool tight = false;
  for (const auto& piece : coarse.path().pieces()) {
    if (!piece.arc || piece.radius > options.lane_block_max_radius) continue;
    tight = true;
    arcs_within_w += piece.radius <= w;
  }
  const bool wide = arcs_within_w > 0 && arcs_within_w <= kWideBeamMaxTightArcs;
  // The beams, each searched twice (search_twice), run at once in up to
  // `workers` processes; their routes are the same as one after another.
  std::vector<approx::RouteSearchTask> tasks;
  const auto add_task = [&](approx::RouteSearchOptions o) {
    tasks.push_back([o, &search_twice] { return search_twice(o); });
    return tasks.size() - 1;
  };
  // Wider spacing where an outer transfer joins two traversals, in the
  // searches without lane blocks (route_search.h, transfer_chords). The
  // coverage search proposes no lane blocks (its lane_block_max_radius is 0,
  // so `tight` is false), so max-coverage's one beam spaces traversals so on
  // every path (r600 at 20 m/s: 88.12 -> 89.13 %); its coverage table was
  // measured with it.
  approx::RouteSearchOptions first = options;
  first.transfer_chords = !tight;
  std::vector<std::size_t> lane_block_tasks = {add_task(first)};
  // Where lane blocks are proposed the beam runs at more widths, its routes
  // ranked together by the model: it is not monotone in its width.
  for (const std::size_t width : kLaneBlockBeamWidths) {
    if (!wide || width == options.beam_width) continue;
    approx::RouteSearchOptions wider = options;
    wider.beam_width = width;
    lane_block_tasks.push_back(add_task(wider));
  }
  // The lane-block beam with transfer chords too, its routes a family of
  // their own (verified apart): on r400 it finds 24.33 m/s where the
  // lane-block beam finds 24.50, but in the lane-block beam itself the
  // chords cost r200 23.86 -> 24.01 (the beam is not monotone in its
  // options).
  std::optional<std::size_t> chord_task;
  if (wide && objective == approx::SearchObjective::least_speed) {
    approx::RouteSearchOptions chords = options;
    chords.transfer_chords = true;
    chord_task = add_task(chords);
  }
  // The beam without lane blocks too, where they were proposed: lane blocks
  // crowd its beam, and on curves where they do not pay (r400) the search
  // without them finds the better plans.
  std::optional<std::size_t> plain_task;
  if (tight) {
    approx::RouteSearchOptions plain = options;
    plain.lane_block_lengths.clear();
    plain.transfer_chords = objective == approx::SearchObjective::least_speed;
    plain_task = add_task(plain);
  }
  const auto found = approx::run_route_searches(tasks, workers);
  std::vector<approx::SearchedRoute> routes, chord_routes, plain_routes;
  for (const std::size_t k : lane_block_tasks) routes.insert(routes.end(), found[k].begin(), found[k].end());
  if (chord_task) chord_routes = found[*chord_task];
  if (plain_task) plain_routes = found[*plain_task];
  out.summary.routes_kept = routes.size() + chord_routes.size() + plain_routes.size();
  const auto widths_text = [](bool wider) {
    std::string text;
    for (const std::size_t width : kLaneBlockBeamWidths) text += (text.empty() ? "" : ", ") + std::to_string(width);
    return wider && !text.empty() ? " (and " + text + " with lane blocks)" : std::string();
  };
  out.summary.family =
      "staircase routes in path coordinates (traversals across the path at chosen positions, ending at offsets " +
      std::string(objective == approx::SearchObjective::timely_area ? "f/2" : "f") +
      " apart, so partial traversals and narrower bands; transits and lanes along it" +
      std::string(options.lane_block_lengths.empty() ? "" : "; lane blocks, forward and back, on arcs of radius at most 5/4 w") +
      std::string(objective == approx::SearchObjective::least_speed || !tight
                      ? "; on arcs, traversals joined by a transfer along an edge spaced by the chord inside the band it maps"
                      : "") +
      "), beam search of width " +
      std::to_string(options.beam_width) + widths_text(wide) + " on a sample grid of " + grid_text(f, kSearchSpacing) +
      ", ranked on one of " + grid_text(f, kRankingSpacing);
  for (const auto& route : routes) {
    add_candidates(route.route, tight ? "route search, lane blocks" : "route search",
                   tight ? CandidateFamily::lane_blocks : CandidateFamily::plain);
  }
  for (const auto& route : chord_routes) {
    add_candidates(route.route, "route search, lane blocks, transfer chords", CandidateFamily::lane_blocks_chords);
  }
  for (const auto& route : plain_routes) add_candidates(route.route, "route search", CandidateFamily::plain);
  // Conformal combs, per-piece reaches by coordinate descent.
  for (const bool junctions : {false, true}) {
    auto combs = comb_descent(coarse, scenario, objective, v, junctions);
    // The last few improvements (the best is last).
    const std::size_t from = combs.size() > 3 ? combs.size() - 3 : 0;
    for (std::size_t k = from; k < combs.size(); ++k) {
      add_candidates(combs[k], junctions ? "conformal comb, junction traversals" : "conformal comb", CandidateFamily::plain);
    }
  }
  // Conformal routes with the head start used, as seeds.
  for (const bool junctions : {false, true}) {
    add_candidates(approx::conformal_route(coarse, scenario, junctions),
                   junctions ? "conformal, junction traversals, head start used" : "conformal, chord rule only, head start used",
                   CandidateFamily::plain);
  }
  // The clm-certified plan itself competes (the certifier falls back to it
  // anyway), so that a search that finds nothing better says so.
  out.candidates.push_back(candidate_of(fine, reference, v, "clm-certified"));
  if (objective == approx::SearchObjective::least_speed) {
    std::stable_sort(out.candidates.begin(), out.candidates.end(),
                     [](const PlanCandidate& a, const PlanCandidate& b) { return a.estimated_speed < b.estimated_speed; });
  } else {
    std::stable_sort(out.candidates.begin(), out.candidates.end(), [](const PlanCandidate& a, const PlanCandidate& b) {
      return a.estimated_coverage > b.estimated_coverage;
    });
  }
  // Drop repeats (the second search often finds the first one's routes); a
  // plan two families found counts as one of the first of them (plain, then
  // lane blocks), so that each family's candidates are those of its own
  // search, in its order.
  std::vector<PlanCandidate> unique;
  for (auto& c : out.candidates) {
    const auto seen = std::find_if(unique.begin(), unique.end(), [&](const PlanCandidate& u) { return u.plan == c.plan; });
    if (seen == unique.end()) {
      unique.push_back(std::move(c));
    } else if (c.family < seen->family) {
      seen->family = c.family;
      seen->origin = c.origin;
    }
  }
  out.candidates = std::move(unique);
  return out;
}

}  // namespace

std::optional<TraversalEndAhead> nearest_traversal_end(const Plan& plan, const Rational& f, const Point2& x) {
  std::optional<TraversalEndAhead> best;
  for (std::size_t i = 0; i < plan.legs.size(); ++i) {
    if (i >= plan.roles.size() || plan.roles[i] != LegRole::traversal) continue;
    const auto* line = std::get_if<LineLeg>(&plan.legs[i]);
    if (line == nullptr) continue;
    const auto u = exact_unit(line->to - line->from);
    if (!u) continue;
    for (int end = 0; end < 2; ++end) {
      const Point2& at = end == 0 ? line->from : line->to;
      const Vec2 out = end == 0 ? -*u : *u;
      const Rational ahead = dot(x - at, out), side = cross(out, x - at);
      if (ahead <= 0 || side > f / 2 || side < -f / 2) continue;
      if (!best || ahead < best->ahead) best = TraversalEndAhead{i, end, ahead};
    }
  }
  return best;
}

Plan extend_traversals_toward(const Plan& plan, const Rational& f, const std::vector<Point2>& points, const Rational& margin) {
  // Extension wanted at each traversal's start (index 0) and end (index 1).
  std::vector<std::array<Rational, 2>> wanted(plan.legs.size(), {Rational(0), Rational(0)});
  for (const Point2& x : points) {
    if (const auto best = nearest_traversal_end(plan, f, x)) {
      Rational& w = wanted[best->leg][best->end];
      w = std::max(w, ceil_centimetres(best->ahead + margin));
    }
  }
  Plan out = plan;
  out.legs.clear();
  out.roles.clear();
  for (std::size_t i = 0; i < plan.legs.size(); ++i) {
    const LegRole role = i < plan.roles.size() ? plan.roles[i] : LegRole::transit;
    const auto* line = std::get_if<LineLeg>(&plan.legs[i]);
    if (line == nullptr || (wanted[i][0] == 0 && wanted[i][1] == 0)) {
      out.legs.push_back(plan.legs[i]);
      out.roles.push_back(role);
      continue;
    }
    const Vec2 u = *exact_unit(line->to - line->from);
    if (wanted[i][0] > 0) {
      const Point2 beyond = line->from - wanted[i][0] * u;
      out.legs.push_back(LineLeg{line->from, beyond});
      out.legs.push_back(LineLeg{beyond, line->from});
      out.roles.insert(out.roles.end(), {LegRole::transit, LegRole::transit});
    }
    out.legs.push_back(*line);
    out.roles.push_back(role);
    if (wanted[i][1] > 0) {
      const Point2 beyond = line->to + wanted[i][1] * u;
      out.legs.push_back(LineLeg{line->to, beyond});
      out.legs.push_back(LineLeg{beyond, line->to});
      out.roles.insert(out.roles.end(), {LegRole::transit, LegRole::transit});
    }
  }
  return out;
}

PlanSearchResult least_speed_candidates(const Scenario& scenario, std::size_t workers) {
  if (scenario.horizon) return {};
  return run_search(scenario, approx::SearchObjective::least_speed, "least-speed", workers);
}

PlanSearchResult max_coverage_candidates(const Scenario& scenario, std::size_t workers) {
  if (scenario.horizon) return {};
  return run_search(scenario, approx::SearchObjective::timely_area, "max-coverage", workers);
}

}  // namespace clm
