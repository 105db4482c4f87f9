#include "app/io/plan_io.h"

#include "app/io/report_json.h"
#include "geometry/input_error.h"
#include "planner/planner.h"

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

nlohmann::json position_json(const PathPosition& p) { return {{"piece", p.piece}, {"at", exact_json(p.at)}}; }

nlohmann::json plan_json(const Plan& plan) {
  nlohmann::json legs = nlohmann::json::array(), traversals = nlohmann::json::array();
  for (const auto& leg : plan.legs) legs.push_back(leg_json(leg));
  for (const auto& s : plan.traversals) traversals.push_back(position_json(s));
  nlohmann::json out = {{"legs", legs}};
  if (!plan.planner.empty()) out["planner"] = plan.planner;
  if (!plan.traversals.empty()) out["traversals"] = traversals;
  return out;
}

Plan read_plan(const JsonValue& value, const Path& path) {
  ObjectReader reader(value, "");
  Plan plan;
  if (const auto* name = reader.optional("planner")) plan.planner = read_string(*name, "planner");
  if (const auto* traversals = reader.optional("traversals")) {
    const auto& items = read_array(*traversals, "traversals");
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::string field = "traversals[" + std::to_string(i) + "]";
      plan.traversals.push_back(read_position(items[i], field));
      path.check_position(plan.traversals.back(), field);
    }
  }
  const auto& legs = read_array(reader.required("legs"), "legs");
  reader.reject_unknown();
  for (std::size_t i = 0; i < legs.size(); ++i) plan.legs.push_back(read_leg(legs[i], "legs[" + std::to_string(i) + "]"));
  const auto first_moving = std::find_if(plan.legs.begin(), plan.legs.end(),
                                         [](const Leg& leg) { return !std::holds_alternative<HoverLeg>(leg); });
  if (first_moving == plan.legs.end()) throw InputError("legs", "must hold at least one line or arc leg");
  plan.start = leg_start(*first_moving, {});
  check_plan(plan, path);
  return plan;
}

Plan read_plan_file(const std::filesystem::path& file, const Path& path) { return read_plan(read_json_file(file), path); }

Plan plan_from_file_or_planner(const Scenario& scenario, const std::optional<std::string>& plan_file) {
  if (plan_file) return read_plan_file(*plan_file, scenario.path);
  return make_planner(scenario.planner)->plan(scenario);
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
