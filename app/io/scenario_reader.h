#pragma once
/// \file Reading a scenario file, with command-line overrides of
/// its fields.

#include "app/io/json_document.h"
#include "planner/scenario.h"

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace clm {

/// Command-line overrides: scenario field name (`v_uav`) to the flag's text.
using ScenarioOverrides = std::map<std::string, std::string>;

/// The scenario's scalar fields, the ones a command-line flag may override
/// (every field but "path" and "geo"), in the order `--help` lists them.
const std::vector<std::string>& scenario_override_fields();

/// The scenario fields a flag may override, as flag names (`--v-uav`).
std::string override_flag(const std::string& field);

/// Where a scenario's local frame sits on the earth: the origin of its
/// east/north tangent plane, decimal degrees (WGS84), exact as written in
/// its "geo" field (routes imported from WGS84 have one).
struct GeoOrigin {
  Rational lat;
  Rational lon;
};

/// The scenario file's "geo" field, checked (latitude in [-90, 90],
/// longitude in [-180, 180]), if it has one.
std::optional<GeoOrigin> read_scenario_geo(const std::filesystem::path& file);

/// Reads and checks a scenario (its "geo" field is checked, and left to
/// read_scenario_geo). Overridden fields are taken from
/// `overrides` (and errors then name the flag). Throws InputError.
Scenario read_scenario(const JsonValue& value, const ScenarioOverrides& overrides);
Scenario read_scenario_file(const std::filesystem::path& file, const ScenarioOverrides& overrides);

}  // namespace clm
