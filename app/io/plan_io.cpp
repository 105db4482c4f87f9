#include "app/io/plan_io.h"

#include "app/io/input_limits.h"
#include "app/io/report_json.h"
#include "app/io/scenario_reader.h"
#include "geometry/input_error.h"
#include "proofs/certified_planners.h"

#include <algorithm>
#include <fstream>

namespace clm {

namespace {

nlohmann::json leg_json(const Leg& leg) {
  if (const auto* line = std::get_if<LineLeg>(&leg)) {
    return {{"line", {{"from", point_json(line->from)}, {"to", point_json(line->to)}}}};
  }
  if (const auto* arc = std::get_if<ArcLeg>(&leg)) {
    return {{"arc",
             {{"center", point_json(arc->center)},
              {"from", point_json(arc->from)},
              {"to", point_json(arc->to)},
              {"ccw", arc->ccw}}}};
  }
  return {{"hover", {{"until_known", position_json(std::get<HoverLeg>(leg).until_known)}}}};
}

PathPosition read_position(const JsonValue& value, const std::string& field) {
  ObjectReader pos(value, field);
  const Rational piece = read_rational(pos.required("piece"), pos.field_of("piece"));
  const Rational at = read_rational(pos.required("at"), pos.field_of("at"));
  pos.reject_unknown();
  if (boost::multiprecision::denominator(piece) != 1 || piece < 0 || piece > 1000000000) {
    throw InputError(pos.field_of("piece"), "must be a piece index (a whole number >= 0)");
  }
  return {boost::multiprecision::numerator(piece).convert_to<std::size_t>(), at};
}

bool read_bool(const JsonValue& value, const std::string& field) {
  if (value.kind != JsonValue::Kind::boolean) throw InputError(field, "must be true or false");
  return value.boolean;
}

Leg read_leg(const JsonValue& value, const std::string& field) {
  ObjectReader leg(value, field);
  const JsonValue* line = leg.optional("line");
  const JsonValue* arc = leg.optional("arc");
  const JsonValue* hover = leg.optional("hover");
  leg.reject_unknown();
  if ((line != nullptr) + (arc != nullptr) + (hover != nullptr) != 1) {
    throw InputError(field, "must be exactly one of {\"line\": ...}, {\"arc\": ...}, {\"hover\": ...}");
  }
  if (line != nullptr) {
    ObjectReader r(*line, leg.field_of("line"));
    LineLeg out{read_point(r.required("from"), r.field_of("from")), read_point(r.required("to"), r.field_of("to"))};
    r.reject_unknown();
    return out;
  }
  if (arc != nullptr) {
    ObjectReader r(*arc, leg.field_of("arc"));
    ArcLeg out{read_point(r.required("center"), r.field_of("center")), read_point(r.required("from"), r.field_of("from")),
               read_point(r.required("to"), r.field_of("to")), read_bool(r.required("ccw"), r.field_of("ccw"))};
    r.reject_unknown();
    return out;
  }
  ObjectReader r(*hover, leg.field_of("hover"));
  HoverLeg out{read_position(r.required("until_known"), r.field_of("until_known"))};
  r.reject_unknown();
  return out;
}

}  // namespace

void check_leg_count(std::uint64_t legs, const std::string& field, const std::string& what) {
  const std::size_t limit = input_limits().max_legs;
  if (legs > limit) throw_limit_error(field, "a plan of " + std::to_string(legs) + " " + what, limit, "--max-legs");
}

std::uint64_t total_legs(const TeamPlan& team) {
  std::uint64_t out = 0;
  for (const Plan& plan : team.uavs) out += plan.legs.size();
  return out;
}

void check_plan_size_bound(const Scenario& scenario) {
  // Refuse before planning what would take too long to plan: the bound is
  // cheap and certain (a line of 1e30 m would otherwise plan forever).
  const std::size_t limit = input_limits().max_legs;
  const auto bound = make_any_planner(scenario.planner)->leg_count_bound(scenario);
  if (!bound) {
    throw InputError("f", "footprint f = " + printable_text(to_exact_string(scenario.f), 40) +
                              " m is at most twice the planner's snap bound of 1e-9 m: its plans have no size bound");
  }
  if (*bound > Rational(Integer(limit))) {
    const Integer legs = boost::multiprecision::numerator(*bound) / boost::multiprecision::denominator(*bound) + 1;
    const std::string team = scenario.uavs == 1 ? "" : " team of " + std::to_string(scenario.uavs);
    throw_limit_error("path", "a " + scenario.planner + team + " plan may need up to " + printable_text(legs.str(), 30) + " legs",
                      limit, "--max-legs");
  }
}

nlohmann::json position_json(const PathPosition& p) { return {{"piece", p.piece}, {"at", exact_json(p.at)}}; }

namespace {

/// A searching planner's claims as the plan file's `complete_at`,
/// `coverage` and `search` fields of `out` (one UAV's object, or a team's).
void add_claims_json(const PlanClaims& claims, nlohmann::json& out) {
  if (claims.complete_at) out["complete_at"] = exact_json(*claims.complete_at);
  if (claims.coverage_percent && claims.coverage_at) {
    out["coverage"] = {{"v_uav", exact_json(*claims.coverage_at)},
                       {"percent", {{"lo", exact_json(claims.coverage_percent->first)},
                                    {"hi", exact_json(claims.coverage_percent->second)}}}};
  }
  if (!claims.searched.empty() || !claims.best.empty() || !claims.fallback.empty()) {
    nlohmann::json search = {{"searched", claims.searched}, {"objective", claims.objective}, {"best", claims.best}};
    if (!claims.fallback.empty()) search["fallback"] = claims.fallback;
    out["search"] = search;
  }
}

}  // namespace

nlohmann::json plan_json(const Plan& plan) {
  nlohmann::json legs = nlohmann::json::array(), traversals = nlohmann::json::array();
  for (const auto& leg : plan.legs) legs.push_back(leg_json(leg));
  for (const auto& s : plan.traversals) traversals.push_back(position_json(s));
  nlohmann::json out = {{"legs", legs}};
  if (!plan.planner.empty()) out["planner"] = plan.planner;
  if (!plan.traversals.empty()) out["traversals"] = traversals;
  add_claims_json(plan.claims, out);
  return out;
}

namespace {

/// A searching planner's claims (`complete_at`, `coverage`, `search`) of
/// one UAV's object or a team's: read back, never trusted.
PlanClaims read_claims(ObjectReader& reader) {
  PlanClaims claims;
  if (const auto* complete_at = reader.optional("complete_at")) {
    claims.complete_at = read_rational(*complete_at, reader.field_of("complete_at"));
    if (*claims.complete_at <= 0) throw InputError(reader.field_of("complete_at"), "must be > 0");
  }
  if (const auto* coverage = reader.optional("coverage")) {
    ObjectReader c(*coverage, reader.field_of("coverage"));
    claims.coverage_at = read_rational(c.required("v_uav"), c.field_of("v_uav"));
    ObjectReader percent(c.required("percent"), c.field_of("percent"));
    const Rational lo = read_rational(percent.required("lo"), percent.field_of("lo"));
    const Rational hi = read_rational(percent.required("hi"), percent.field_of("hi"));
    percent.reject_unknown();
    c.reject_unknown();
    if (!(0 <= lo && lo <= hi && hi <= 100)) {
      throw InputError(c.field_of("percent"), "must satisfy 0 <= lo <= hi <= 100");
    }
    claims.coverage_percent = std::make_pair(lo, hi);
  }
  if (const auto* search = reader.optional("search")) {
    ObjectReader r(*search, reader.field_of("search"));
    if (const auto* v = r.optional("searched")) claims.searched = read_string(*v, r.field_of("searched"));
    if (const auto* v = r.optional("objective")) claims.objective = read_string(*v, r.field_of("objective"));
    if (const auto* v = r.optional("best")) claims.best = read_string(*v, r.field_of("best"));
    if (const auto* v = r.optional("fallback")) claims.fallback = read_string(*v, r.field_of("fallback"));
    r.reject_unknown();
  }
  return claims;
}

/// One UAV's plan: `{"planner"?, "traversals"?, "legs"}` under `prefix`
/// ("" for a single-UAV file, "uavs[j]" in a team file). Not yet checked.
Plan read_plan_object(ObjectReader& reader, const Path& path) {
  Plan plan;
  if (const auto* name = reader.optional("planner")) plan.planner = read_string(*name, reader.field_of("planner"));
  if (const auto* traversals = reader.optional("traversals")) {
    const auto& items = read_array(*traversals, reader.field_of("traversals"));
    check_leg_count(items.size(), reader.field_of("traversals"), "traversals");
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::string field = reader.field_of("traversals") + "[" + std::to_string(i) + "]";
      plan.traversals.push_back(read_position(items[i], field));
      path.check_position(plan.traversals.back(), field);
    }
  }
  plan.claims = read_claims(reader);
  const auto& legs = read_array(reader.required("legs"), reader.field_of("legs"));
  check_leg_count(legs.size(), reader.field_of("legs"), "legs");
  for (std::size_t i = 0; i < legs.size(); ++i) {
    plan.legs.push_back(read_leg(legs[i], reader.field_of("legs") + "[" + std::to_string(i) + "]"));
  }
  const auto first_moving = std::find_if(plan.legs.begin(), plan.legs.end(),
                                         [](const Leg& leg) { return !std::holds_alternative<HoverLeg>(leg); });
  if (first_moving == plan.legs.end()) throw InputError(reader.field_of("legs"), "must hold at least one line or arc leg");
  plan.start = leg_start(*first_moving, {});
  return plan;
}

}  // namespace

Plan read_plan(const JsonValue& value, const Path& path) {
  ObjectReader reader(value, "");
  Plan plan = read_plan_object(reader, path);
  reader.reject_unknown();
  check_plan(plan, path);
  return plan;
}

TeamPlan read_team_plan(const JsonValue& value, const Path& path) {
  ObjectReader reader(value, "");
  const JsonValue* uavs = reader.optional("uavs");
  if (uavs == nullptr) {
    TeamPlan team(read_plan_object(reader, path));
    reader.reject_unknown();
    check_team_plan(team, path);
    return team;
  }
  TeamPlan team;
  if (const auto* name = reader.optional("planner")) team.planner = read_string(*name, "planner");
  team.claims = read_claims(reader);
  reader.reject_unknown();
  const auto& items = read_array(*uavs, "uavs");
  if (items.empty()) throw InputError("uavs", "must hold at least one UAV");
  if (items.size() > kMostUavs) throw InputError("uavs", "must hold at most " + std::to_string(kMostUavs) + " UAVs");
  std::uint64_t legs = 0;
  for (std::size_t j = 0; j < items.size(); ++j) {
    ObjectReader uav(items[j], "uavs[" + std::to_string(j) + "]");
    team.uavs.push_back(read_plan_object(uav, path));
    uav.reject_unknown();
    legs += team.uavs.back().legs.size();
    check_leg_count(legs, "uavs", "legs");
    if (team.uavs.back().planner.empty()) team.uavs.back().planner = team.planner;
  }
  check_team_plan(team, path);
  return team;
}

nlohmann::json team_plan_json(const TeamPlan& team) {
  if (team.size() == 1) return plan_json(team.uavs.front());
  nlohmann::json uavs = nlohmann::json::array();
  for (const Plan& plan : team.uavs) {
    nlohmann::json one = plan_json(plan);
    one.erase("planner");
    uavs.push_back(std::move(one));
  }
  nlohmann::json out = {{"uavs", uavs}};
  if (!team.planner.empty()) out["planner"] = team.planner;
  add_claims_json(team.claims, out);
  return out;
}

Plan read_plan_file(const std::filesystem::path& file, const Path& path) { return read_plan(read_json_file(file), path); }

TeamPlan plan_from_file_or_planner(const Scenario& scenario, const std::optional<std::string>& plan_file,
                                   std::size_t workers) {
  if (!plan_file) return plan_from_json_or_planner(scenario, nullptr, workers);
  const JsonValue document = read_json_file(*plan_file);
  return plan_from_json_or_planner(scenario, &document, workers);
}

TeamPlan plan_from_json_or_planner(const Scenario& scenario, const JsonValue* plan, std::size_t workers) {
  if (plan == nullptr) {
    check_plan_size_bound(scenario);
    CertifiedPlanningOptions options;
    options.workers = workers;
    TeamPlan team = make_any_planner(scenario.planner, options)->plan_team(scenario);
    check_leg_count(total_legs(team), "path", "legs");
    return team;
  }
  TeamPlan team = read_team_plan(*plan, scenario.path);
  if (team.size() != scenario.uavs) {
    throw InputError("uavs", "the plan file has " + std::to_string(team.size()) + " UAV(s), the scenario " +
                                 std::to_string(scenario.uavs) + " (set --uavs " + std::to_string(team.size()) + ")");
  }
  return team;
}

void write_file_atomically(const std::filesystem::path& file, const std::string& text) {
  const std::filesystem::path temp = file.string() + ".tmp";
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(file.string(), "cannot open file for writing");
    out << text;
    if (!out.flush()) throw InputError(file.string(), "write failed");
  }
  std::error_code error;
  std::filesystem::rename(temp, file, error);
  if (error) {
    std::filesystem::remove(temp, error);
    throw InputError(file.string(), "cannot write file");
  }
}

}  // namespace clm
