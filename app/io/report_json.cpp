#include "app/io/report_json.h"

namespace clm {

nlohmann::json interval_json(const Interval& x) {
  return {{"lo", x.lo_decimal()}, {"hi", x.hi_decimal()}, {"approx", x.approx()}};
}

nlohmann::json exact_json(const Rational& q) { return to_exact_string(q); }

nlohmann::json point_json(const Point2& p) { return nlohmann::json::array({to_exact_string(p.x), to_exact_string(p.y)}); }

nlohmann::json path_report_json(const Path& path) {
  nlohmann::json out = {{"length", interval_json(path.length())},
                        {"pieces", path.piece_count()},
                        {"start", point_json(path.start_frame().point)},
                        {"heading", point_json(path.start_frame().tangent)}};
  const auto r = path.min_radius();
  out["min_radius"] = r ? exact_json(*r) : nlohmann::json(nullptr);
  nlohmann::json snapped = nlohmann::json::array();
  for (std::size_t i = 0; i < path.piece_count(); ++i) {
    if (!path.is_arc(i) || !path.arc(i).requested_degrees) continue;
    const Interval used = Interval(Rational(360)) * atan(Interval(path.arc(i).tan_half)) / Interval::pi();
    snapped.push_back({{"piece", i},
                       {"requested_deg", exact_json(*path.arc(i).requested_degrees)},
                       {"tan_half", exact_json(path.arc(i).tan_half)},
                       {"used_deg", interval_json(used)}});
  }
  out["snapped_arcs"] = snapped;
  return out;
}

std::string interval_text(const Interval& x) {
  return x.text();
}

}  // namespace clm
