#include "app/geo/geojson_export.h"

#include "app/geo/local_frame.h"
#include "app/io/report_json.h"
#include "geometry/input_error.h"
#include "planner/timeline.h"
#include "proofs/mapped_at_time.h"
#include "proofs/spatial_verifier.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <functional>
#include <memory>

namespace clm::geo {

namespace {

using json = nlohmann::json;
double to_double(const Rational& q) { return q.convert_to<double>(); }

struct XY {
  double x, y;
};

/// Points along an arc about c from a to b (excluding a), within `sagitta`.
void arc_points(double cx, double cy, double r, double ax, double ay, double bx, double by, bool ccw, double sagitta,
                std::vector<XY>& out) {
  const double a0 = std::atan2(ay - cy, ax - cx), a1 = std::atan2(by - cy, bx - cx);
  double sweep = a1 - a0;
  if (ccw && sweep <= 0) sweep += 2 * M_PI;
  if (!ccw && sweep >= 0) sweep -= 2 * M_PI;
  const double step = r > sagitta ? 2 * std::acos(1 - sagitta / r) : M_PI / 8;
  const int n = std::max(1, static_cast<int>(std::ceil(std::fabs(sweep) / std::min(step, M_PI / 8))));
  for (int k = 1; k < n; ++k) {
    const double a = a0 + sweep * k / n;
    out.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
  }
  out.push_back({bx, by});
}

class Writer {
 public:
  Writer(const std::optional<GeoOrigin>& origin, double sagitta) : sagitta_(sagitta) {
    if (origin) frame_ = std::make_unique<LocalFrame>(LatLon{to_double(origin->lat), to_double(origin->lon)});
  }
  bool is_wgs84() const { return frame_ != nullptr; }
  double sagitta() const { return sagitta_; }

  json position(const XY& p) const {
    if (!frame_) return json::array({p.x, p.y});
    const LatLon g = frame_->reverse({p.x, p.y});
    return json::array({g.lon, g.lat});
  }
  json line(const std::vector<XY>& points) const {
    json coordinates = json::array();
    for (const auto& p : points) coordinates.push_back(position(p));
    return {{"type", "LineString"}, {"coordinates", coordinates}};
  }
  /// A region's boundary as a MultiPolygon: outer rings counter-clockwise,
  /// each followed by its holes (clockwise), as drawing_loops gives them.
  json polygons(const Region& region) const {
    json out = json::array();
    for (const auto& loop : region.drawing_loops()) {
      if (loop.empty()) continue;
      std::vector<XY> ring = {{loop.front().x0, loop.front().y0}};
      for (const auto& e : loop) {
        if (e.is_arc) {
          arc_points(e.cx, e.cy, e.r, e.x0, e.y0, e.x1, e.y1, e.ccw, sagitta_, ring);
        } else {
          ring.push_back({e.x1, e.y1});
        }
      }
      ring.back() = ring.front();  // closed exactly
      double area2 = 0;
      for (std::size_t i = 0; i + 1 < ring.size(); ++i) area2 += ring[i].x * ring[i + 1].y - ring[i + 1].x * ring[i].y;
      json coordinates = json::array();
      for (const auto& p : ring) coordinates.push_back(position(p));
      if (area2 >= 0 || out.empty()) {
        out.push_back(json::array({coordinates}));
      } else {
        out.back().push_back(coordinates);
      }
    }
    return {{"type", "MultiPolygon"}, {"coordinates", out}};
  }

 private:
  double sagitta_;
  std::unique_ptr<LocalFrame> frame_;
};

json feature(const json& geometry, json properties) {
  return {{"type", "Feature"}, {"geometry", geometry}, {"properties", std::move(properties)}};
}

XY xy(const Point2& p) { return {to_double(p.x), to_double(p.y)}; }

const char* role_name(const Plan& plan, std::size_t i) {
  if (i >= plan.roles.size()) return "";
  switch (plan.roles[i]) {
    case LegRole::traversal: return "traversal";
    case LegRole::transit: return "transit";
    default: return "hover";
  }
}

}  // namespace

std::string geojson_text(const Scenario& scenario, const std::optional<GeoOrigin>& origin, const TeamPlan& team,
                         const Rational& t, double sagitta) {
  const Writer w(origin, sagitta);
  const Corridor corridor(scenario.path, scenario.w);
  json features = json::array();
  features.push_back(feature(w.polygons(corridor.region()),
                             {{"kind", "corridor"}, {"w", to_exact_string(scenario.w)}, {"area_m2", corridor.region().area().value().approx()}}));
  {
    std::vector<XY> points = {xy(scenario.path.start_frame().point)};
    for (std::size_t i = 0; i < scenario.path.piece_count(); ++i) {
      const Point2 a = scenario.path.junction(i).point, b = scenario.path.junction(i + 1).point;
      if (scenario.path.is_arc(i)) {
        const Point2 c = scenario.path.arc_center(i);
        arc_points(to_double(c.x), to_double(c.y), to_double(scenario.path.arc(i).radius), to_double(a.x), to_double(a.y),
                   to_double(b.x), to_double(b.y), scenario.path.arc(i).turn == Turn::left, sagitta, points);
      } else {
        points.push_back(xy(b));
      }
    }
    features.push_back(feature(w.line(points), {{"kind", "path"},
                                                {"pieces", scenario.path.piece_count()},
                                                {"length_m", scenario.path.length().approx()}}));
  }
  for (std::size_t j = 0; j < team.size(); ++j) {
    const Plan& plan = team.uavs[j];
    const UavTimeline timeline = uav_timeline(plan, scenario);
    Point2 here = plan.start;
    for (std::size_t i = 0; i < plan.legs.size(); ++i) {
      const Leg& leg = plan.legs[i];
      json properties = {{"kind", "leg"},
                         {"uav", j},
                         {"leg", i},
                         {"role", role_name(plan, i)},
                         {"t_start_s", timeline.legs[i].start.approx()},
                         {"t_end_s", timeline.legs[i].end.approx()},
                         {"t_start", interval_json(timeline.legs[i].start)},
                         {"t_end", interval_json(timeline.legs[i].end)}};
      if (const auto* line = std::get_if<LineLeg>(&leg)) {
        properties["type"] = "line";
        features.push_back(feature(w.line({xy(line->from), xy(line->to)}), properties));
        here = line->to;
      } else if (const auto* arc = std::get_if<ArcLeg>(&leg)) {
        properties["type"] = "arc";
        std::vector<XY> points = {xy(arc->from)};
        const double r = std::sqrt(to_double(squared_length(arc->from - arc->center)));
        arc_points(to_double(arc->center.x), to_double(arc->center.y), r, to_double(arc->from.x), to_double(arc->from.y),
                   to_double(arc->to.x), to_double(arc->to.y), arc->ccw, sagitta, points);
        features.push_back(feature(w.line(points), properties));
        here = arc->to;
      } else {
        properties["type"] = "hover";
        features.push_back(feature({{"type", "Point"}, {"coordinates", w.position(xy(here))}}, properties));
      }
    }
  }
  const SpatialResult spatial = verify_spatial(corridor, team, scenario.f);
  if (!spatial.swaths) throw InputError("plan", "cannot export the mapped area exactly: " + spatial.reason);
  const MappedAtTime mapped(team, scenario, *spatial.swaths);
  const Box box = corridor.bounding_box().grown_by(10 * scenario.f);
  const Region gaps = corridor.region().minus(mapped.eventually(box));
  if (!gaps.is_empty()) {
    features.push_back(feature(w.polygons(gaps), {{"kind", "gaps"}, {"area", interval_json(spatial.gap_area)}}));
  }
  for (std::size_t k = 0; k < spatial.gaps.size(); ++k) {
    const Gap& g = spatial.gaps[k];
    features.push_back(feature({{"type", "Point"}, {"coordinates", w.position(xy(g.witness))}},
                               {{"kind", "gap_witness"},
                                {"gap", k},
                                {"area_m2", g.area.approx()},
                                {"area", interval_json(g.area)},
                                {"witness", point_json(g.witness)}}));
  }
  const Rational t0 = scenario.f / scenario.v_gv;
  const Region mapped_now = mapped.at_most(t, box).intersected(corridor.region());
  const PathPosition deadline = position_at_most(scenario.path, std::max(Rational(0), Rational(scenario.v_gv * (t - t0))));
  const Region expired = corridor.prefix(deadline).minus(mapped_now);
  if (!expired.is_empty()) {
    features.push_back(feature(w.polygons(expired), {{"kind", "expired_unmapped"},
                                                     {"at_s", to_double(t)},
                                                     {"at", to_exact_string(t)},
                                                     {"area_m2", expired.area().value().approx()}}));
  }
  json out = {{"type", "FeatureCollection"}, {"name", scenario.name.empty() ? "clm" : scenario.name}, {"features", features}};
  out["clm_arcs"] = "arcs drawn as polylines within " + std::to_string(sagitta) + " m of them";
  if (!w.is_wgs84()) {
    out["clm_frame"] = "local";
    out["clm_note"] = "the scenario has no \"geo\" origin: coordinates are the local frame's metres (east, north), not WGS84";
  }
  return out.dump(1) + "\n";
}

}  // namespace clm::geo
