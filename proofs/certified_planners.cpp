#include "proofs/certified_planners.h"

#include "geometry/input_error.h"
#include "planner/clm_certified_planner.h"
#include "planner/gap_spurs.h"
#include "planner/plan_search.h"
#include "planner/timeline.h"
#include "planner/team_planner.h"
#include "planner/team_search.h"
#include "proofs/spatial_verifier.h"
#include "proofs/min_speed.h"
#include "proofs/temporal_verifier.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace clm {

namespace {

/// First step when a least-speed bracket is widened from a guess, m/s.
const Rational kBracketStep{1, 4};

/// A rational guess at or just above a model estimate, on the tolerance grid.
Rational guess_from(double estimate, const Rational& tolerance, const Scenario& scenario) {
  if (!std::isfinite(estimate) || estimate <= 0) return 2 * scenario.w / scenario.f * scenario.v_gv;
  const double steps = std::ceil(estimate / tolerance.convert_to<double>());
  return Rational(static_cast<long long>(steps)) * tolerance;
}

std::string decimal(const Rational& q) {
  char text[64];
  std::snprintf(text, sizeof text, "%.3f", q.convert_to<double>());
  return text;
}

/// Rounds of gap repair (extensions toward the exact verifier's gap
/// witnesses) before a candidate is given up, and the margin beyond each.
constexpr int kRepairRounds = 3;
Rational repair_margin(const Scenario& scenario) { return scenario.f / 50; }

/// Whether a candidate's gaps are repaired before it is judged.
enum class GapRepair { off, on };

/// The exact spatial verdict of a plan, after up to kRepairRounds repairs
/// of the gaps it finds (each repair re-verified from scratch) when asked.
SpatialResult verify_with_repairs(const Scenario& scenario, const Corridor& corridor, Plan& plan, GapRepair repair) {
  SpatialResult spatial = verify_spatial(corridor, plan, scenario.f);
  for (int round = 0; repair == GapRepair::on && round < kRepairRounds && spatial.gap_free == Certainty::no; ++round) {
    // Each gap gets the shorter of two repairs: the traversal end it lies
    // beyond reaches further, or a spur from the leg beside it (a sliver
    // beside a lane). On random a witness 248 m beyond a traversal's end
    // was repaired by a 250 m extension, out and back (certified 26.09 m/s
    // for a candidate the model put at 24.74); a spur of 21 m reaches it.
    std::vector<Point2> beyond_ends, beside_legs;
    for (const auto& gap : spatial.gaps) {
      const auto end = nearest_traversal_end(plan, scenario.f, gap.witness);
      const auto spur = spur_reach(plan, scenario.f, gap.witness, repair_margin(scenario));
      (end && (!spur || end->ahead <= *spur) ? beyond_ends : beside_legs).push_back(gap.witness);
    }
    Plan repaired = extend_traversals_toward(plan, scenario.f, beyond_ends, repair_margin(scenario));
    repaired = add_spurs_toward(repaired, scenario.f, beside_legs, repair_margin(scenario));
    if (repaired.legs.size() == plan.legs.size()) break;  // nothing to extend or spur
    plan = std::move(repaired);
    spatial = verify_spatial(corridor, plan, scenario.f);
  }
  return spatial;
}

/// One plan through the exact verifier: gap-free, then the least speed at
/// which it is complete, bracketed; the bracket's upper end is certified.
struct SpeedVerdict {
  std::optional<Rational> complete_at;
  Rational fails_at;  ///< the bracket's lower end, when complete_at is set
  std::string reason;
  bool holds() const { return complete_at.has_value(); }
};

/// The bracket of a plan (a team, or one UAV) whose spatial verdict is known.
SpeedVerdict speed_verdict(const Scenario& scenario, const Corridor& corridor, const TeamPlan& team, const SpatialResult& spatial,
                           double estimate, const CertifiedPlanningOptions& options) {
  SpeedVerdict out;
  if (spatial.gap_free != Certainty::yes) {
    out.reason = spatial.gap_free == Certainty::no
                     ? "spatial gaps (" + std::to_string(spatial.gaps.size()) + ", " + spatial.gap_area.text() + " m^2)"
                     : "spatial part undecided: " + spatial.reason;
    return out;
  }
  const Rational guess = guess_from(estimate, options.speed_tolerance, scenario);
  const MinSpeedResult r =
      min_speed_near(corridor, team, scenario, spatial, SpeedCriterion::complete, options.speed_tolerance, guess, kBracketStep);
  if (!r.bracket) {
    out.reason = r.reason;
    return out;
  }
  out.complete_at = r.bracket->hi;
  out.fails_at = r.bracket->lo;
  return out;
}

SpeedVerdict certify_speed(const Scenario& scenario, const Corridor& corridor, Plan& plan, double estimate,
                           const CertifiedPlanningOptions& options, GapRepair repair) {
  const SpatialResult spatial = verify_with_repairs(scenario, corridor, plan, repair);
  return speed_verdict(scenario, corridor, plan, spatial, estimate, options);
}

/// A plan's certified coverage enclosure at the scenario's v_uav.
struct CoverageVerdict {
  std::optional<std::pair<Rational, Rational>> percent;
  bool complete = false;
  std::string reason;
  bool holds() const { return percent.has_value(); }
};

/// The coverage enclosure of a plan (a team, or one UAV) whose spatial
/// verdict is known.
CoverageVerdict coverage_verdict(const Scenario& scenario, const Corridor& corridor, const TeamPlan& team,
                                 const SpatialResult& spatial, const CertifiedPlanningOptions& options) {
  CoverageVerdict out;
  if (spatial.gap_free == Certainty::undecided) {
    out.reason = "spatial part undecided: " + spatial.reason;
    return out;
  }
  TemporalOptions temporal;
  temporal.tolerance_percent = options.coverage_tolerance;
  temporal.workers = options.workers;
  const TemporalResult r = verify_temporal(corridor, team, scenario, spatial, temporal);
  if (r.status == TemporalStatus::undecided) {
    out.reason = "temporal part undecided: " + r.reason;
    return out;
  }
  out.complete = r.status == TemporalStatus::complete;
  // Rounded outward to 1e-6 points, so that plan files stay short.
  const Rational scale(1000000);
  const auto floor_of = [](const Rational& q) {
    return Rational(boost::multiprecision::numerator(q) / boost::multiprecision::denominator(q) -
                    (q < 0 && boost::multiprecision::numerator(q) % boost::multiprecision::denominator(q) != 0 ? 1 : 0));
  };
  const Rational lo = floor_of(r.coverage_percent.lo_rational() * scale) / scale;
  const Rational hi = -floor_of(-r.coverage_percent.hi_rational() * scale) / scale;
  out.percent = std::make_pair(lo, hi);
  return out;
}

CoverageVerdict certify_coverage(const Scenario& scenario, const Corridor& corridor, Plan& plan,
                                 const CertifiedPlanningOptions& options, GapRepair repair) {
  const SpatialResult spatial = verify_with_repairs(scenario, corridor, plan, repair);
  return coverage_verdict(scenario, corridor, plan, spatial, options);
}

/// max-coverage also verifies least-speed's plan once the coverage search's
/// best certified coverage reaches this percent.
const Rational kLeastSpeedFromPercent = 95;
/// From v_uav at this times (w/f) v_gv on, max-coverage plans least-speed's
/// plan first, and when that is complete at v_uav returns it without its
/// own search. least-speed's plans of data/ are complete from 0.99-1.27
/// times (w/f) v_gv, while the coverage search there can stop short:
/// worst_alternating_chord at 25 m/s (1.17 times) certified 92.8 %, below
/// kLeastSpeedFromPercent, though least-speed's plan is complete from 23.41
/// m/s; random at 25 m/s took 142 s, both searches.
const Rational kLeastSpeedFirstFromAreaRate{23, 20};

const PlanCandidate* find_origin(const PlanSearchResult& search, const std::string& origin) {
  for (const auto& c : search.candidates) {
    if (c.origin == origin) return &c;
  }
  return nullptr;
}

/// Late spurs (lower_by_late_spurs): most verifications one plan gets, most
/// failed ones in a row, the effort spent on each earliest failure (a late
/// region of r200's plan took 77 s to narrow at the default 20000 cells),
/// and the first step below a speed it holds at.
constexpr int kLateSpurVerifications = 12;
constexpr int kLateSpurMisses = 8;
/// ... before one UAV's first hold: on spiral and random the 6th to 8th
/// misses held nowhere (planning 113 -> 100 s and 105 -> 92 s, the same
/// plans); where spurs pay, the first hold came after at most 3 (r200,
/// worst_alternating_chord). Teams keep 8 (not measured again).
constexpr int kLateSpurMissesOneUav = 5;
/// ... once the plan has held at some target: on spiral the 8 failures
/// after its one hold cost 40 s and held nowhere (planning 121 s).
constexpr int kLateSpurMissesAfterHold = 5;
constexpr std::size_t kLateSpurFailureEvaluations = 2000;
const Rational kLateSpurStep{1, 10};
/// Rounds of late spurs, each from the bracket the last one certified.
constexpr int kLateSpurRounds = 3;

/// The first failure of a plan at speed v, found exactly, or nothing when
/// the plan is complete there (or the verdict is undecided: `complete`).
struct FailureAt {
  bool complete = false;
  std::optional<FailureWitness> failure;
};

FailureAt failure_at(const Scenario& scenario, const Corridor& corridor, const TeamPlan& team, const Rational& v,
                     const CertifiedPlanningOptions& options) {
  Scenario at = scenario;
  at.v_uav = v;
  const SpatialResult spatial = verify_spatial(corridor, team, scenario.f);
  if (spatial.gap_free != Certainty::yes) return {};
  // The earliest failure narrowed, the coverage enclosure not.
  TemporalOptions temporal;
  temporal.tolerance_percent = 100;
  temporal.max_failure_evaluations = kLateSpurFailureEvaluations;
  temporal.workers = options.workers;
  const TemporalResult r = verify_temporal(corridor, team, at, spatial, temporal);
  return FailureAt{r.status == TemporalStatus::complete, r.status == TemporalStatus::failed ? r.first_failure : std::nullopt};
}

/// The team with one spur toward a late point x, from the UAV and leg
/// whose spur is shortest among those whose tip the UAV reaches by `due`
/// at speed v; nullopt when none qualifies.
std::optional<TeamPlan> with_late_spur(const Scenario& scenario, const TeamPlan& team, const Point2& x, const Rational& margin,
                                       const Rational& v, double due, SpurShapes shapes) {
  Scenario at = scenario;
  at.v_uav = v;
  const double speed = v.convert_to<double>();
  std::optional<std::size_t> best;
  Rational shortest;
  std::vector<UavTimeline> timelines;
  for (std::size_t u = 0; u < team.size(); ++u) timelines.push_back(uav_timeline(team.uavs[u], at));
  const auto in_time = [&](std::size_t u) -> SpurAllowed {
    return [&, u](std::size_t leg, double along, double reach) {
      return timelines[u].legs[leg].start.hi_rational().convert_to<double>() + (along + reach) / speed <= due;
    };
  };
  for (std::size_t u = 0; u < team.size(); ++u) {
    const auto reach = spur_reach(team.uavs[u], scenario.f, x, margin, in_time(u), shapes);
    if (reach && (!best || *reach < shortest)) best = u, shortest = *reach;
  }
  if (!best) return std::nullopt;
  TeamPlan out = team;
  out.uavs[*best] = *add_spur_toward(team.uavs[*best], scenario.f, x, margin, in_time(*best), shapes);
  return out;
}

/// One round of lower_by_late_spurs (certified_planners.h) on a plan or
/// team whose verdict is known, from just below its bracket; improves both
/// in place. Whether it did.
bool late_spur_round(const Scenario& scenario, const Corridor& corridor, TeamPlan& team, SpeedVerdict& verdict,
                     const CertifiedPlanningOptions& options, int max_misses, SpurShapes shapes) {
  if (!verdict.complete_at) return false;
  // The spurs since the last plan that held (`base`): each late point, its
  // margin and when it expires. A late strip moves its earliest point only
  // by the margin each spur (2 m on r1000), so a witness within f/4 of an
  // earlier one doubles that spur's margin instead of adding one beside it.
  struct LateSpur {
    Point2 point;
    Rational margin;
    double due;
  };
  std::vector<LateSpur> spurs;
  TeamPlan base = team, trial = team;
  std::optional<TeamPlan> held;
  Rational target = verdict.fails_at, held_at, step = kLateSpurStep;
  for (int k = 0, misses = 0; k < kLateSpurVerifications && misses < (held ? kLateSpurMissesAfterHold : max_misses) && target > 0;
       ++k) {
    const FailureAt r = failure_at(scenario, corridor, trial, target, options);
    misses = r.complete ? 0 : misses + 1;
    if (r.complete) {
      held = base = trial;
      held_at = target;
      spurs.clear();
      target -= step;  // the steps double: 0.1, 0.2, 0.4, ... m/s
      step *= 2;
      continue;
    }
    if (!r.failure) break;
    const Point2& x = r.failure->witness;
    const auto near = std::find_if(spurs.begin(), spurs.end(), [&](const LateSpur& s) {
      return squared_length(x - s.point) * 16 < scenario.f * scenario.f && s.margin * 2 <= scenario.f / 2;
    });
    if (near != spurs.end()) {
      near->margin *= 2;
    } else {
      // Due at the witness's expiry, the upper end of the failure time: its
      // lower end bounds every cell's, and on r200 was 136 s for a corner
      // that expires at 193.6 s, so that no spur toward it qualified.
      spurs.push_back({x, repair_margin(scenario), r.failure->time.hi_rational().convert_to<double>()});
    }
    TeamPlan next = base;
    for (const auto& spur : spurs) {
      if (auto with = with_late_spur(scenario, next, spur.point, spur.margin, target, spur.due, shapes)) next = std::move(*with);
    }
    if (next == trial) break;  // no spur reaches the point in time
    trial = std::move(next);
  }
  if (!held) return false;
  const SpatialResult spatial = verify_spatial(corridor, *held, scenario.f);
  const SpeedVerdict v = speed_verdict(scenario, corridor, *held, spatial, held_at.convert_to<double>(), options);
  if (!v.complete_at || *v.complete_at >= *verdict.complete_at) return false;
  team = std::move(*held);
  verdict = v;
  return true;
}

/// lower_by_late_spurs (certified_planners.h): rounds while they lower the
/// speed, spurs along arcs allowed in all but a team's first. A round's
/// target drops by 0.1, 0.2, 0.4, ... m/s once the plan holds, and the
/// round ends at a target whose late points need more
/// spurs than it allows, often far below the speed the plan that held
/// turns out to need; the next round starts from the lower end of that
/// plan's certified bracket (worst_alternating_chord: held at 24.913,
/// failed at 24.113, bracketed at [24.731, 24.762]; the second round holds
/// at 24.731 with one more spur). Each round is greedy, so which spurs it
/// may fly changes where it ends: a team's first round flies straight
/// spurs only (with arcs random's team of two kept 13.575 m/s, 13.55 with
/// straight ones, and r800's of three went 6.9 -> 6.90625), one UAV's may
/// fly along arcs from the first (r200 23.169 -> 23.150 m/s; after a
/// straight round, arcs find nothing there; no single-UAV plan of the
/// twelve scenarios got slower). Improves the plan in place and says so
/// for the plan file's `searched` ("" when nothing changed).
std::string add_late_spurs(const Scenario& scenario, const Corridor& corridor, TeamPlan& team, SpeedVerdict& verdict,
                           const CertifiedPlanningOptions& options) {
  if (!verdict.complete_at) return {};
  const Rational before = *verdict.complete_at;
  const SpurShapes first = team.size() == 1 ? SpurShapes::also_along_arcs : SpurShapes::straight;
  const int misses = team.size() == 1 ? kLateSpurMissesOneUav : kLateSpurMisses;
  bool lowered = late_spur_round(scenario, corridor, team, verdict, options, misses, first);
  // A first round that flew arcs too and found nothing would only be
  // repeated from the same bracket, with fewer misses allowed.
  if (!lowered && first == SpurShapes::also_along_arcs) return {};
  for (int round = 1; round < kLateSpurRounds; ++round) {
    if (!late_spur_round(scenario, corridor, team, verdict, options, kLateSpurMissesAfterHold, SpurShapes::also_along_arcs)) break;
    lowered = true;
  }
  if (!lowered) return {};
  return "; spurs toward the points it mapped late took the best from " + decimal(before) + " to " +
         decimal(*verdict.complete_at) + " m/s";
}

/// The same for one UAV's plan.
std::string add_late_spurs(const Scenario& scenario, const Corridor& corridor, Plan& plan, SpeedVerdict& verdict,
                           const CertifiedPlanningOptions& options) {
  TeamPlan team(plan);
  std::string text = add_late_spurs(scenario, corridor, team, verdict, options);
  plan = std::move(team.uavs.front());
  return text;
}

}  // namespace

std::optional<LateSpurResult> lower_by_late_spurs(const Scenario& scenario, const TeamPlan& team, const SpeedBracket& bracket,
                                                  const CertifiedPlanningOptions& options) {
  const Corridor corridor(scenario.path, scenario.w);
  TeamPlan out = team;
  SpeedVerdict verdict;
  verdict.complete_at = bracket.hi;
  verdict.fails_at = bracket.lo;
  add_late_spurs(scenario, corridor, out, verdict, options);
  if (*verdict.complete_at >= bracket.hi) return std::nullopt;
  return LateSpurResult{std::move(out), SpeedBracket{verdict.fails_at, *verdict.complete_at}};
}

Plan LeastSpeedPlanner::plan(const Scenario& scenario) const {
  const Corridor corridor(scenario.path, scenario.w);
  const PlanSearchResult search = least_speed_candidates(scenario, options_.workers);
  Plan base = ClmCertifiedPlanner().plan(scenario);
  const PlanCandidate* base_candidate = find_origin(search, "clm-certified");
  const SpeedVerdict base_verdict =
      certify_speed(scenario, corridor, base, base_candidate ? base_candidate->estimated_speed : 0, options_, GapRepair::off);

  std::optional<Plan> best;
  SpeedVerdict best_verdict;
  std::size_t verified = 0;
  std::string rejected;
  // Each search family's candidates are verified apart (the first few of
  // each, each family skipping what its own best already beats), so that
  // lane blocks never cost a plan the search without them finds.
  std::array<std::size_t, kCandidateFamilies> verified_of{};
  std::array<std::optional<Rational>, kCandidateFamilies> best_of;
  // The beam keeps near-twins (the same plan but for a stop a centimetre
  // off): a candidate the model prices exactly like one already verified
  // almost always certifies alike, so its slot goes to the next different one.
  std::array<std::vector<double>, kCandidateFamilies> estimates_of;
  const auto twin = [&](std::size_t kind, double estimate) {
    return std::any_of(estimates_of[kind].begin(), estimates_of[kind].end(),
                       [&](double e) { return std::abs(e - estimate) <= 1e-9 * estimate; });
  };
  for (const auto& c : search.candidates) {
    if (c.origin == "clm-certified") continue;
    const auto kind = static_cast<std::size_t>(c.family);
    // The model never claims more than it sees; a candidate it already puts
    // above clm-certified's certified speed cannot win.
    if (base_verdict.complete_at && c.estimated_speed >= base_verdict.complete_at->convert_to<double>()) continue;
    if (best_of[kind] && c.estimated_speed >= best_of[kind]->convert_to<double>()) continue;
    if (verified_of[kind] == options_.max_candidates || twin(kind, c.estimated_speed)) continue;
    ++verified_of[kind];
    estimates_of[kind].push_back(c.estimated_speed);
    ++verified;
    Plan plan = c.plan;
    SpeedVerdict v = certify_speed(scenario, corridor, plan, c.estimated_speed, options_, GapRepair::on);
    if (!v.complete_at) {
      rejected += (rejected.empty() ? "" : "; ") + std::string("candidate ") + std::to_string(verified) + ": " + v.reason;
      continue;
    }
    if (!best_of[kind] || *v.complete_at < *best_of[kind]) best_of[kind] = v.complete_at;
    if (!best_verdict.complete_at || *v.complete_at < *best_verdict.complete_at) {
      best = std::move(plan);
      best_verdict = v;
    }
  }

  const std::string late_text = best ? add_late_spurs(scenario, corridor, *best, best_verdict, options_) : std::string();
  const bool searched = !search.candidates.empty();
  const bool wins = best && (!base_verdict.complete_at || *best_verdict.complete_at < *base_verdict.complete_at);
  Plan out = wins ? *best : base;
  out.planner = name();
  PlanClaims& claims = out.claims;
  claims.objective = "least UAV speed at which the plan is complete (m/s), certified to within " +
                     to_exact_string(options_.speed_tolerance) + " m/s";
  claims.searched = searched ? search.summary.family + "; " + std::to_string(verified) + " candidates verified exactly" + late_text
                             : "nothing (the search plans for horizon \"full\" only)";
  const std::string base_text =
      base_verdict.complete_at ? "clm-certified complete at " + decimal(*base_verdict.complete_at) + " m/s"
                               : "clm-certified: " + base_verdict.reason;
  if (wins) {
    claims.complete_at = best_verdict.complete_at;
    claims.best = "complete at " + decimal(*best_verdict.complete_at) + " m/s (certified); " + base_text;
  } else {
    claims.complete_at = base_verdict.complete_at;
    claims.best = base_text;
    if (!searched) {
      claims.fallback = "clm-certified's plan: the search needs horizon \"full\"";
    } else if (best) {
      claims.fallback = "clm-certified's plan: the best searched plan was certified complete only at " +
                        decimal(*best_verdict.complete_at) + " m/s";
    } else {
      claims.fallback = "clm-certified's plan: no searched plan beat it" + (rejected.empty() ? std::string() : " (" + rejected + ")");
    }
  }
  return out;
}

Plan MaxCoveragePlanner::plan(const Scenario& scenario) const {
  const Corridor corridor(scenario.path, scenario.w);
  Plan base = ClmCertifiedPlanner().plan(scenario);
  const CoverageVerdict base_verdict = certify_coverage(scenario, corridor, base, options_, GapRepair::off);

  std::optional<Plan> best;
  CoverageVerdict best_verdict;
  std::size_t verified = 0;
  std::string rejected, origin;
  const auto lo_of = [](const CoverageVerdict& v) { return v.percent ? v.percent->first : Rational(-1); };
  bool least_speed_tried = false;
  const auto try_least_speed = [&] {
    least_speed_tried = true;
    Plan plan = LeastSpeedPlanner(options_).plan(scenario);
    plan.claims = {};
    ++verified;
    CoverageVerdict v = certify_coverage(scenario, corridor, plan, options_, GapRepair::off);
    if (v.percent && v.percent->first > std::max(lo_of(best_verdict), lo_of(base_verdict))) {
      best = std::move(plan);
      best_verdict = v;
      origin = "least-speed's plan; ";
    }
  };
  // Where clm-certified's plan is complete nothing can cover more, and no
  // search runs (r800 at 25 m/s: 37 s with both searches, for its plan).
  // Fast enough, least-speed's plan first: complete, it is the answer and
  // the coverage search is not run.
  const bool base_complete = base_verdict.complete;
  const bool fast = !scenario.horizon && !base_complete &&
                    scenario.v_uav >= kLeastSpeedFirstFromAreaRate * scenario.w / scenario.f * scenario.v_gv;
  if (fast) try_least_speed();
  const bool skip_search = base_complete || (best && best_verdict.complete);
  const PlanSearchResult search = skip_search ? PlanSearchResult{} : max_coverage_candidates(scenario, options_.workers);

  const double base_lo = base_verdict.percent ? base_verdict.percent->first.convert_to<double>() : -1;
  for (const auto& c : search.candidates) {
    if (c.origin == "clm-certified") continue;
    if (c.estimated_coverage <= base_lo) continue;
    if (best_verdict.percent && c.estimated_coverage <= best_verdict.percent->first.convert_to<double>()) continue;
    // least-speed's plan, verified first, takes none of the search's slots.
    if (verified - (least_speed_tried ? 1 : 0) >= options_.max_candidates) break;
    ++verified;
    Plan plan = c.plan;
    // No gap repair: a coverage plan leaves out on purpose what it cannot map in time.
    CoverageVerdict v = certify_coverage(scenario, corridor, plan, options_, GapRepair::off);
    if (!v.percent) {
      rejected += (rejected.empty() ? "" : "; ") + std::string("candidate ") + std::to_string(verified) + ": " + v.reason;
      continue;
    }
    if (!best_verdict.percent || v.percent->first > best_verdict.percent->first) {
      best = std::move(plan);
      best_verdict = v;
      origin.clear();
    }
  }
  // Near complete, least-speed's plan may be complete at v_uav: its search
  // has lane blocks, the coverage search none (on
  // r200 at 25 m/s the coverage search's best is 97.9 %, least-speed's plan
  // complete from 23.86 m/s). It costs least-speed's planning time, so only
  // from kLeastSpeedFromPercent on.
  const Rational so_far = std::max(lo_of(best_verdict), lo_of(base_verdict));
  if (!least_speed_tried && !search.candidates.empty() && so_far >= kLeastSpeedFromPercent && so_far < 100) {
    try_least_speed();
  }

  const bool searched = !search.candidates.empty() || (skip_search && !base_complete);
  const bool wins = best && (!base_verdict.percent || best_verdict.percent->first > base_verdict.percent->first);
  Plan out = wins ? *best : base;
  const CoverageVerdict& verdict = wins ? best_verdict : base_verdict;
  out.planner = name();
  PlanClaims& claims = out.claims;
  claims.objective = "certified coverage percent at v_uav = " + to_exact_string(scenario.v_uav) +
                     " m/s (lower end of an enclosure at most " + to_exact_string(options_.coverage_tolerance) +
                     " percentage points wide)";
  const std::string first_text = fast ? "least-speed's plan first (v_uav at least " +
                                             to_exact_string(kLeastSpeedFirstFromAreaRate) + " (w/f) v_gv)" +
                                             (skip_search ? ", complete, so no coverage search" : std::string())
                                       : std::string();
  if (base_complete) {
    claims.searched = "nothing: clm-certified's plan is complete at v_uav";
  } else if (skip_search) {
    claims.searched = first_text + "; least-speed's plan verified exactly";
  } else if (!searched) {
    claims.searched = "nothing (the search plans for horizon \"full\" only)";
  } else {
    claims.searched = (fast ? first_text + "; " : std::string()) + search.summary.family + "; " + std::to_string(verified) +
                      " candidates verified exactly";
  }
  if (verdict.percent) {
    claims.coverage_at = scenario.v_uav;
    claims.coverage_percent = verdict.percent;
    if (verdict.complete) claims.complete_at = scenario.v_uav;
  }
  const auto percent_text = [](const CoverageVerdict& v) {
    return v.percent ? "[" + decimal(v.percent->first) + ", " + decimal(v.percent->second) + "] %" : "none (" + v.reason + ")";
  };
  claims.best = (wins ? origin : std::string()) + "coverage " + percent_text(verdict) + " (certified)" +
                (wins ? "; clm-certified " + percent_text(base_verdict) : std::string());
  if (!wins) {
    if (base_complete) {
      claims.fallback = "clm-certified's plan: complete at v_uav, so nothing covers more";
    } else if (!searched) {
      claims.fallback = "clm-certified's plan: the search needs horizon \"full\"";
    } else if (best) {
      claims.fallback = "clm-certified's plan: the best searched plan was certified at " + percent_text(best_verdict);
    } else {
      claims.fallback = "clm-certified's plan: no searched plan beat it" + (rejected.empty() ? std::string() : " (" + rejected + ")");
    }
  }
  return out;
}

namespace {

/// A team planner's fallback when the search has nothing (a finite
/// horizon): clm-balanced's lanes.
TeamSearchResult named_team(const Scenario& scenario, const std::string& planner) {
  TeamSearchResult out;
  TeamCandidate c;
  c.team = BalancedLanesPlanner().plan_team(scenario);
  c.team.planner = planner;
  for (Plan& uav : c.team.uavs) uav.planner = planner;
  c.origin = "clm-balanced's lanes (the search needs horizon \"full\")";
  out.candidates.push_back(std::move(c));
  out.family = "clm-balanced's lanes only (the search needs horizon \"full\")";
  return out;
}

/// verify_with_repairs for a team: each gap witness gets the shortest
/// repair of any UAV's plan, an extension of the traversal end it lies
/// beyond or a spur from the leg beside it.
SpatialResult verify_team_with_repairs(const Scenario& scenario, const Corridor& corridor, TeamPlan& team) {
  SpatialResult spatial = verify_spatial(corridor, team, scenario.f);
  const Rational margin = repair_margin(scenario);
  for (int round = 0; round < kRepairRounds && spatial.gap_free == Certainty::no; ++round) {
    std::vector<std::vector<Point2>> beyond_ends(team.size()), beside_legs(team.size());
    for (const auto& gap : spatial.gaps) {
      std::optional<std::pair<std::size_t, Rational>> best;  // UAV, length
      bool spur = false;
      for (std::size_t j = 0; j < team.size(); ++j) {
        const auto end = nearest_traversal_end(team.uavs[j], scenario.f, gap.witness);
        if (end && (!best || end->ahead < best->second)) best = std::make_pair(j, end->ahead), spur = false;
        const auto reach = spur_reach(team.uavs[j], scenario.f, gap.witness, margin);
        if (reach && (!best || *reach < best->second)) best = std::make_pair(j, *reach), spur = true;
      }
      if (best) (spur ? beside_legs : beyond_ends)[best->first].push_back(gap.witness);
    }
    bool changed = false;
    for (std::size_t j = 0; j < team.size(); ++j) {
      if (beyond_ends[j].empty() && beside_legs[j].empty()) continue;
      Plan repaired = extend_traversals_toward(team.uavs[j], scenario.f, beyond_ends[j], margin);
      repaired = add_spurs_toward(repaired, scenario.f, beside_legs[j], margin);
      changed = changed || repaired.legs.size() != team.uavs[j].legs.size();
      team.uavs[j] = std::move(repaired);
    }
    if (!changed) break;
    spatial = verify_spatial(corridor, team, scenario.f);
  }
  return spatial;
}

/// Candidates are verified family by family, the best few of each: plain
/// lanes (Algorithm 1, gaps repaired) often promise more than their repairs
/// keep, and must not crowd out the gap-free families; the route search's
/// lanes (gaps repaired too) are two families of their own (lanes that meet
/// at their edges, lanes that overlap), so that they cost the others nothing.
constexpr std::size_t kTeamFamilies = 4;
std::size_t family_of(const TeamCandidate& c) {
  if (c.origin.find("route search in each lane") != std::string::npos) {
    return c.origin.find("overlapping") != std::string::npos ? 3 : 2;
  }
  return c.origin.find("Algorithm 1") != std::string::npos ? 1 : 0;
}

void append_reason(std::string& text, std::size_t candidate, const std::string& reason) {
  text += (text.empty() ? "" : "; ") + std::string("candidate ") + std::to_string(candidate) + ": " + reason;
}

/// The best certified candidate of a team search: candidates are taken
/// best estimate first, at most `cap` of each family, skipped when
/// `promising` says they cannot beat the best verdict so far; `certify`
/// repairs and verifies one (a verdict whose `holds()` is false carries
/// its reason), `better` compares two certified verdicts.
template <class Verdict>
struct TeamChoice {
  std::optional<TeamCandidate> best;
  Verdict verdict;
  std::size_t verified = 0;
  std::string rejected;
};

template <class Verdict, class Certify, class Promising, class Better>
TeamChoice<Verdict> choose_team(const std::vector<TeamCandidate>& candidates, std::size_t cap, const Certify& certify,
                                const Promising& promising, const Better& better) {
  TeamChoice<Verdict> out;
  std::array<std::size_t, kTeamFamilies> per_family{};
  for (const auto& c : candidates) {
    if (out.best && !promising(c, out.verdict)) continue;
    if (per_family[family_of(c)] == cap) continue;
    ++per_family[family_of(c)];
    ++out.verified;
    TeamCandidate candidate = c;
    Verdict v = certify(candidate);
    if (!v.holds()) {
      append_reason(out.rejected, out.verified, v.reason);
      continue;
    }
    if (!out.best || better(v, out.verdict)) {
      out.best = std::move(candidate);
      out.verdict = std::move(v);
    }
  }
  return out;
}

}  // namespace

TeamPlan LeastSpeedPlanner::plan_team(const Scenario& scenario) const {
  if (scenario.uavs == 1) return plan(scenario);
  const Corridor corridor(scenario.path, scenario.w);
  TeamSearchResult search = team_least_speed_candidates(scenario);
  if (search.candidates.empty()) search = named_team(scenario, name());
  const auto choice = choose_team<SpeedVerdict>(
      search.candidates, options_.max_candidates,
      [&](TeamCandidate& c) {
        const SpatialResult spatial = verify_team_with_repairs(scenario, corridor, c.team);
        return speed_verdict(scenario, corridor, c.team, spatial, c.estimated_speed, options_);
      },
      [](const TeamCandidate& c, const SpeedVerdict& best) { return c.estimated_speed < best.complete_at->convert_to<double>(); },
      [](const SpeedVerdict& a, const SpeedVerdict& b) { return *a.complete_at < *b.complete_at; });
  TeamPlan out = choice.best ? choice.best->team : search.candidates.front().team;
  SpeedVerdict verdict = choice.verdict;
  const std::string late_text = choice.best ? add_late_spurs(scenario, corridor, out, verdict, options_) : std::string();
  out.planner = name();
  PlanClaims& claims = out.claims;
  claims.objective = "least common UAV speed at which the team is complete (m/s), certified to within " +
                     to_exact_string(options_.speed_tolerance) + " m/s";
  claims.searched = search.family + "; " + std::to_string(choice.verified) + " candidates verified exactly" + late_text;
  if (choice.best) {
    claims.complete_at = verdict.complete_at;
    claims.best = choice.best->origin + ": complete at " + decimal(*verdict.complete_at) + " m/s (certified)";
  } else {
    claims.fallback = "no candidate was certified complete (" + choice.rejected + "); the model's best is returned uncertified";
  }
  return out;
}

TeamPlan MaxCoveragePlanner::plan_team(const Scenario& scenario) const {
  if (scenario.uavs == 1) return plan(scenario);
  const Corridor corridor(scenario.path, scenario.w);
  TeamSearchResult search = team_max_coverage_candidates(scenario);
  if (search.candidates.empty()) search = named_team(scenario, name());
  const auto choice = choose_team<CoverageVerdict>(
      search.candidates, options_.max_candidates,
      [&](TeamCandidate& c) {
        const SpatialResult spatial = verify_team_with_repairs(scenario, corridor, c.team);
        return coverage_verdict(scenario, corridor, c.team, spatial, options_);
      },
      [](const TeamCandidate& c, const CoverageVerdict& best) {
        return c.estimated_coverage > best.percent->first.convert_to<double>();
      },
      [](const CoverageVerdict& a, const CoverageVerdict& b) { return a.percent->first > b.percent->first; });
  TeamPlan out = choice.best ? choice.best->team : search.candidates.front().team;
  out.planner = name();
  PlanClaims& claims = out.claims;
  claims.objective = "certified coverage percent of the team at v_uav = " + to_exact_string(scenario.v_uav) +
                     " m/s (lower end of an enclosure at most " + to_exact_string(options_.coverage_tolerance) +
                     " percentage points wide)";
  claims.searched = search.family + "; " + std::to_string(choice.verified) + " candidates verified exactly";
  if (choice.best) {
    const CoverageVerdict& v = choice.verdict;
    claims.coverage_at = scenario.v_uav;
    claims.coverage_percent = v.percent;
    if (v.complete) claims.complete_at = scenario.v_uav;
    claims.best = choice.best->origin + ": coverage [" + decimal(v.percent->first) + ", " + decimal(v.percent->second) +
                  "] % (certified)";
  } else {
    claims.fallback = "no candidate's coverage was certified (" + choice.rejected + "); the model's best is returned uncertified";
  }
  return out;
}

PlanClaims certify_team_at_speed(const Scenario& scenario, const TeamPlan& team, const CertifiedPlanningOptions& options) {
  const Corridor corridor(scenario.path, scenario.w);
  const CoverageVerdict v = coverage_verdict(scenario, corridor, team, verify_spatial(corridor, team, scenario.f), options);
  PlanClaims claims;
  claims.objective = "none (a fixed strategy); certified at the scenario's v_uav = " + to_exact_string(scenario.v_uav) + " m/s";
  if (!v.percent) {
    claims.fallback = "not certified: " + v.reason;
    return claims;
  }
  claims.coverage_at = scenario.v_uav;
  claims.coverage_percent = v.percent;
  if (v.complete) claims.complete_at = scenario.v_uav;
  return claims;
}

void certify_uncertified_team(const Scenario& scenario, TeamPlan& team, const CertifiedPlanningOptions& options) {
  if (team.size() > 1 && team.claims.empty()) team.claims = certify_team_at_speed(scenario, team, options);
}

std::unique_ptr<Planner> make_any_planner(const std::string& name, const CertifiedPlanningOptions& options,
                                          const std::string& field) {
  if (name == "least-speed") return std::make_unique<LeastSpeedPlanner>(options);
  if (name == "max-coverage") return std::make_unique<MaxCoveragePlanner>(options);
  const auto names = planner_names();
  if (std::find(names.begin(), names.end(), name) != names.end()) return make_planner(name, field);
  std::string known;
  for (const auto& n : any_planner_names()) known += (known.empty() ? "" : ", ") + n;
  throw InputError(field, "unknown planner '" + name + "' (known: " + known + ")");
}

std::vector<std::string> any_planner_names() {
  auto out = planner_names();
  out.push_back("least-speed");
  out.push_back("max-coverage");
  return out;
}

}  // namespace clm
