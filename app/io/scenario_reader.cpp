#include "app/io/scenario_reader.h"

#include "app/io/number_text.h"
#include "app/io/path_reader.h"
#include "geometry/input_error.h"
#include "proofs/certified_planners.h"

#include <algorithm>

namespace clm {

namespace {

/// One scalar field: from its flag when overridden, else from the JSON.
class FieldSource {
 public:
  FieldSource(ObjectReader& reader, const ScenarioOverrides& overrides) : reader_(reader), overrides_(overrides) {}

  /// The field's text and the name to report errors under; nullopt if absent.
  std::optional<std::pair<JsonValue, std::string>> get(const std::string& name) {
    const JsonValue* json = reader_.optional(name);
    if (const auto it = overrides_.find(name); it != overrides_.end()) {
      JsonValue v;
      v.kind = JsonValue::Kind::string;
      v.text = it->second;
      return std::make_pair(v, override_flag(name));
    }
    if (json == nullptr) return std::nullopt;
    return std::make_pair(*json, reader_.field_of(name));
  }

  Rational rational(const std::string& name, std::optional<Rational> fallback) {
    const auto v = get(name);
    if (!v) {
      if (!fallback) throw InputError(reader_.field_of(name), "required field is missing");
      return *fallback;
    }
    return read_rational(v->first, v->second);
  }

 private:
  ObjectReader& reader_;
  const ScenarioOverrides& overrides_;
};

void require_positive(const Rational& x, const std::string& field) {
  if (x <= 0) throw InputError(field, "must be > 0");
}

/// `{"lat": a, "lon": b}`, decimal degrees in range.
GeoOrigin read_geo(const JsonValue& value, const std::string& field) {
  ObjectReader geo(value, field);
  const Rational lat = read_rational(geo.required("lat"), geo.field_of("lat"));
  const Rational lon = read_rational(geo.required("lon"), geo.field_of("lon"));
  geo.reject_unknown();
  if (lat < -90 || lat > 90) throw InputError(geo.field_of("lat"), "must lie in [-90, 90] (decimal degrees)");
  if (lon < -180 || lon > 180) throw InputError(geo.field_of("lon"), "must lie in [-180, 180] (decimal degrees)");
  return {lat, lon};
}

std::string field_name(FieldSource& source, const std::string& name) {
  const auto v = source.get(name);
  return v ? v->second : name;
}

}  // namespace

const std::vector<std::string>& scenario_override_fields() {
  static const std::vector<std::string> fields = {"name", "w", "f", "v_gv", "v_uav", "d_map", "horizon", "planner", "start_side", "uavs"};
  return fields;
}

std::string override_flag(const std::string& field) {
  std::string flag = "--" + field;
  for (auto& c : flag) {
    if (c == '_') c = '-';
  }
  return flag;
}

Scenario read_scenario(const JsonValue& value, const ScenarioOverrides& overrides) {
  ObjectReader reader(value, "");
  FieldSource source(reader, overrides);
  const Rational w = source.rational("w", std::nullopt);
  require_positive(w, field_name(source, "w"));
  const Rational f = source.rational("f", std::nullopt);
  require_positive(f, field_name(source, "f"));
  if (f >= w) {
    throw InputError(field_name(source, "f"), "footprint f = " + to_exact_string(f) + " must be below the corridor width w = " +
                                                  to_exact_string(w) + " (from " + field_name(source, "w") +
                                                  "; f >= w is the paper's trivial case)");
  }
  const Rational v_gv = source.rational("v_gv", std::nullopt);
  require_positive(v_gv, field_name(source, "v_gv"));
  const Rational v_uav = source.rational("v_uav", std::nullopt);
  require_positive(v_uav, field_name(source, "v_uav"));
  const Rational d_map = source.rational("d_map", Rational(0));
  if (d_map < 0) throw InputError(field_name(source, "d_map"), "must be >= 0");

  std::optional<Rational> horizon;
  if (const auto h = source.get("horizon"); h && h->first.text != "full") {
    horizon = read_rational(h->first, h->second);
    require_positive(*horizon, h->second);
  }
  std::string name;
  if (const auto n = source.get("name")) name = read_string(n->first, n->second);
  std::string planner = "clm";
  if (const auto p = source.get("planner")) {
    planner = read_string(p->first, p->second);
    const auto names = any_planner_names();
    if (std::find(names.begin(), names.end(), planner) == names.end()) make_any_planner(planner, {}, p->second);  // throws, naming the known ones
  }
  Side side = Side::right;
  if (const auto s = source.get("start_side")) {
    const std::string text = read_string(s->first, s->second);
    if (text == "left") {
      side = Side::left;
    } else if (text != "right") {
      throw InputError(s->second, "must be \"left\" or \"right\"");
    }
  }
  std::size_t uavs = 1;
  if (const auto k = source.get("uavs")) {
    const Rational count = read_rational(k->first, k->second);
    if (boost::multiprecision::denominator(count) != 1 || count < 1 || count > kMostUavs) {
      throw InputError(k->second, "must be a whole number of UAVs from 1 to " + std::to_string(kMostUavs));
    }
    uavs = boost::multiprecision::numerator(count).convert_to<std::size_t>();
  }
  if (const JsonValue* g = reader.optional("geo")) read_geo(*g, reader.field_of("geo"));
  const JsonValue& path_json = reader.required("path");
  reader.reject_unknown();
  const auto& known = scenario_override_fields();
  for (const auto& [field, text] : overrides) {
    if (std::find(known.begin(), known.end(), field) == known.end()) throw InputError(override_flag(field), "not a scenario field");
  }
  Path path = read_path(path_json, "path", w);
  return Scenario{name, std::move(path), w, f, v_gv, v_uav, d_map, horizon, planner, side, uavs};
}

std::optional<GeoOrigin> read_scenario_geo(const std::filesystem::path& file) {
  const JsonValue value = read_json_file(file);
  ObjectReader reader(value, "");
  const JsonValue* g = reader.optional("geo");
  if (g == nullptr) return std::nullopt;
  return read_geo(*g, "geo");
}

Scenario read_scenario_file(const std::filesystem::path& file, const ScenarioOverrides& overrides) {
  Scenario out = read_scenario(read_json_file(file), overrides);
  if (out.name.empty()) out.name = file.stem().string();
  return out;
}

}  // namespace clm
