#include "app/geo/route_reader.h"

#include "app/io/json_document.h"
#include "app/io/number_text.h"
#include "geometry/input_error.h"

#include <pugixml.hpp>

#include <cctype>
#include <fstream>
#include <sstream>

namespace clm::geo {

namespace {

/// Which coordinate a number is: its range and its name in errors.
enum class Axis { latitude, longitude };

Rational coordinate(const std::string& text, const std::string& field, Axis axis) {
  const bool latitude = axis == Axis::latitude;
  Rational v;
  try {
    v = parse_rational_text(text, field);
  } catch (const InputError&) {
    throw InputError(field, "'" + text.substr(0, 40) + "' is not a number (decimal degrees)");
  }
  const int limit = latitude ? 90 : 180;
  if (v < -limit || v > limit) {
    throw InputError(field, std::string(latitude ? "latitude " : "longitude ") + text + " is outside [-" +
                                std::to_string(limit) + ", " + std::to_string(limit) + "]");
  }
  return v;
}

// --- GeoJSON ----------------------------------------------------------------

std::string json_text(const JsonValue& v, const std::string& field) {
  if (v.kind != JsonValue::Kind::number) throw InputError(field, "must be a number (decimal degrees)");
  return v.text;
}

const JsonValue* member(const JsonValue& object, const std::string& name) {
  for (const auto& [key, value] : object.members) {
    if (key == name) return &value;
  }
  return nullptr;
}

std::string type_of(const JsonValue& object, const std::string& field) {
  if (object.kind != JsonValue::Kind::object) throw InputError(field, "must be a GeoJSON object");
  const JsonValue* type = member(object, "type");
  if (type == nullptr || type->kind != JsonValue::Kind::string) throw InputError(field + ".type", "missing (a GeoJSON object names its type)");
  return type->text;
}

void read_line_string(const JsonValue& geometry, const std::string& field, Route& route) {
  const std::string type = type_of(geometry, field);
  if (type != "LineString") {
    throw InputError(field + ".type", "is \"" + type + "\"; a route must be a LineString");
  }
  const JsonValue* coordinates = member(geometry, "coordinates");
  const std::string cfield = field + ".coordinates";
  if (coordinates == nullptr || coordinates->kind != JsonValue::Kind::array) throw InputError(cfield, "must be an array of positions");
  for (std::size_t i = 0; i < coordinates->items.size(); ++i) {
    const JsonValue& position = coordinates->items[i];
    const std::string pfield = cfield + "[" + std::to_string(i) + "]";
    if (position.kind != JsonValue::Kind::array || position.items.size() < 2 || position.items.size() > 3) {
      throw InputError(pfield, "must be a position [longitude, latitude] or [longitude, latitude, altitude]");
    }
    const Rational lon = coordinate(json_text(position.items[0], pfield + "[0]"), pfield + "[0] (longitude)", Axis::longitude);
    const Rational lat = coordinate(json_text(position.items[1], pfield + "[1]"), pfield + "[1] (latitude)", Axis::latitude);
    if (position.items.size() == 3) json_text(position.items[2], pfield + "[2]");
    route.points.push_back({lat, lon});
  }
}

std::string feature_name(const JsonValue& feature) {
  const JsonValue* properties = member(feature, "properties");
  if (properties == nullptr || properties->kind != JsonValue::Kind::object) return "";
  const JsonValue* name = member(*properties, "name");
  return name != nullptr && name->kind == JsonValue::Kind::string ? name->text : "";
}

void read_feature(const JsonValue& feature, const std::string& field, Route& route) {
  const JsonValue* geometry = member(feature, "geometry");
  if (geometry == nullptr || geometry->kind == JsonValue::Kind::null) throw InputError(field + ".geometry", "missing: the feature has no geometry");
  read_line_string(*geometry, field + ".geometry", route);
  route.name = feature_name(feature);
}

Route read_geojson(const std::string& text, const std::string& source) {
  const JsonValue root = parse_json(text, source);
  Route route;
  route.format = "GeoJSON";
  const std::string type = type_of(root, source);
  if (type == "FeatureCollection") {
    const JsonValue* features = member(root, "features");
    if (features == nullptr || features->kind != JsonValue::Kind::array) throw InputError(source + ": features", "must be an array");
    if (features->items.size() != 1) {
      throw InputError(source + ": features", "holds " + std::to_string(features->items.size()) +
                                                  " features; a route file holds exactly one LineString feature");
    }
    if (type_of(features->items[0], source + ": features[0]") != "Feature") throw InputError(source + ": features[0].type", "must be \"Feature\"");
    read_feature(features->items[0], source + ": features[0]", route);
  } else if (type == "Feature") {
    read_feature(root, source + ": (feature)", route);
  } else {
    read_line_string(root, source + ": (geometry)", route);
  }
  return route;
}

// --- XML: GPX and KML --------------------------------------------------------

/// Element name without a namespace prefix.
std::string local_name(const pugi::xml_node& node) {
  const std::string name = node.name();
  const auto colon = name.find(':');
  return colon == std::string::npos ? name : name.substr(colon + 1);
}

std::vector<pugi::xml_node> children_named(const pugi::xml_node& node, const std::string& name) {
  std::vector<pugi::xml_node> out;
  for (const auto& child : node.children()) {
    if (child.type() == pugi::node_element && local_name(child) == name) out.push_back(child);
  }
  return out;
}

std::string child_text(const pugi::xml_node& node, const std::string& name) {
  for (const auto& child : children_named(node, name)) return child.text().get();
  return "";
}

void read_gpx_point(const pugi::xml_node& point, const std::string& field, Route& route) {
  const auto lat = point.attribute("lat"), lon = point.attribute("lon");
  if (!lat) throw InputError(field + ".lat", "missing attribute");
  if (!lon) throw InputError(field + ".lon", "missing attribute");
  route.points.push_back({coordinate(lat.value(), field + ".lat", Axis::latitude), coordinate(lon.value(), field + ".lon", Axis::longitude)});
}

Route read_gpx(const pugi::xml_node& gpx, const std::string& source) {
  Route route;
  const auto tracks = children_named(gpx, "trk");
  const auto routes = children_named(gpx, "rte");
  if (tracks.size() + routes.size() != 1) {
    throw InputError(source, "GPX holds " + std::to_string(tracks.size()) + " tracks and " + std::to_string(routes.size()) +
                                 " routes; a route file holds exactly one track or one route");
  }
  if (!tracks.empty()) {
    route.format = "GPX track";
    route.name = child_text(tracks[0], "name");
    std::size_t k = 0;
    for (const auto& segment : children_named(tracks[0], "trkseg")) {
      for (const auto& point : children_named(segment, "trkpt")) {
        read_gpx_point(point, source + ": trkpt[" + std::to_string(k++) + "]", route);
      }
    }
  } else {
    route.format = "GPX route";
    route.name = child_text(routes[0], "name");
    std::size_t k = 0;
    for (const auto& point : children_named(routes[0], "rtept")) {
      read_gpx_point(point, source + ": rtept[" + std::to_string(k++) + "]", route);
    }
  }
  return route;
}

void collect(const pugi::xml_node& node, const std::string& name, std::vector<pugi::xml_node>& out) {
  for (const auto& child : node.children()) {
    if (child.type() != pugi::node_element) continue;
    if (local_name(child) == name) out.push_back(child);
    collect(child, name, out);
  }
}

Route read_kml(const pugi::xml_node& kml, const std::string& source) {
  Route route;
  route.format = "KML";
  std::vector<pugi::xml_node> lines;
  collect(kml, "LineString", lines);
  if (lines.size() != 1) {
    std::string found;
    for (const char* other : {"Point", "Polygon", "LinearRing", "MultiGeometry", "gx:Track"}) {
      std::vector<pugi::xml_node> nodes;
      collect(kml, other, nodes);
      if (!nodes.empty()) found += std::string(found.empty() ? " (it holds " : ", ") + other;
    }
    if (!found.empty()) found += ")";
    throw InputError(source, "KML holds " + std::to_string(lines.size()) + " LineStrings" + found +
                                 "; a route file holds exactly one LineString");
  }
  for (pugi::xml_node up = lines[0].parent(); up; up = up.parent()) {
    if (local_name(up) == "Placemark") {
      route.name = child_text(up, "name");
      break;
    }
  }
  std::istringstream tuples(child_text(lines[0], "coordinates"));
  std::string tuple;
  for (std::size_t i = 0; tuples >> tuple; ++i) {
    const std::string field = source + ": coordinates[" + std::to_string(i) + "]";
    std::vector<std::string> parts;
    std::stringstream split(tuple);
    for (std::string part; std::getline(split, part, ',');) parts.push_back(part);
    if (parts.size() < 2 || parts.size() > 3) throw InputError(field, "'" + tuple.substr(0, 60) + "' is not lon,lat[,alt]");
    const Rational lon = coordinate(parts[0], field + " (longitude)", Axis::longitude);
    const Rational lat = coordinate(parts[1], field + " (latitude)", Axis::latitude);
    route.points.push_back({lat, lon});
  }
  return route;
}

}  // namespace

Route read_route_text(const std::string& text, const std::string& source) {
  const auto first = text.find_first_not_of(" \t\r\n\xEF\xBB\xBF");
  if (first == std::string::npos) throw InputError(source, "is empty");
  Route route;
  if (text[first] == '{') {
    route = read_geojson(text, source);
  } else if (text[first] == '<') {
    pugi::xml_document document;
    const pugi::xml_parse_result parsed = document.load_string(text.c_str());
    if (!parsed) throw InputError(source, std::string("malformed XML at byte ") + std::to_string(parsed.offset) + ": " + parsed.description());
    const pugi::xml_node root = document.document_element();
    if (local_name(root) == "gpx") {
      route = read_gpx(root, source);
    } else if (local_name(root) == "kml") {
      route = read_kml(root, source);
    } else {
      throw InputError(source, "XML root <" + std::string(root.name()) + "> is neither <gpx> nor <kml>");
    }
  } else {
    throw InputError(source, "is neither GeoJSON nor XML (GPX, KML)");
  }
  if (route.points.empty()) throw InputError(source, "the " + route.format + " holds no points");
  return route;
}

Route read_route_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), "cannot open file for reading");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return read_route_text(buffer.str(), file.string());
}

}  // namespace clm::geo
