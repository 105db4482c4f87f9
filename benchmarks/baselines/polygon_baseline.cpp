#include "baselines/polygon_baseline.h"

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/box.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/index/rtree.hpp>

#include <algorithm>
#include <cmath>

namespace clm::baseline {

namespace {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using BPoint = bg::model::d2::point_xy<double>;
using BPolygon = bg::model::polygon<BPoint>;  // clockwise, closed
using BMulti = bg::model::multi_polygon<BPolygon>;
using BBox = bg::model::box<BPoint>;

constexpr double kCentreGap = 0.01;

/// Angle step whose chord stays within `chord` of a circle of radius r.
double angle_step(double r, double chord) { return 2 * std::acos(std::max(-1.0, 1 - chord / std::max(r, chord))); }

void add_square(std::vector<BPoint>& points, const Pose& pose, double f) {
  const double h = f / 2;
  for (const auto& [a, b] : {std::pair{h, h}, {h, -h}, {-h, -h}, {-h, h}}) {
    points.emplace_back(pose.at.x + a * pose.heading.x - b * pose.heading.y, pose.at.y + a * pose.heading.y + b * pose.heading.x);
  }
}

struct SweepPiece {
  BPolygon polygon;
  double done = 0;  ///< when the UAV has flown all of it
};

/// Hulls of consecutive footprints along every leg, short enough in time
/// (the deadline moves at most `step` meanwhile) and in angle (`chord`).
std::vector<SweepPiece> sweep_pieces(const FloatScene& scene, double chord, double step) {
  std::vector<SweepPiece> out;
  const double max_flight = step / scene.v_gv * scene.v_uav;
  for (const auto& leg : scene.legs) {
    double dq = max_flight;
    if (leg.is_arc) dq = std::min(dq, leg.rho * angle_step(leg.rho + scene.f, chord));
    const long steps = std::max(1L, static_cast<long>(std::ceil(leg.length / dq)));
    for (long k = 0; k < steps; ++k) {
      const double q0 = leg.length * k / steps, q1 = leg.length * (k + 1) / steps;
      std::vector<BPoint> points;
      add_square(points, scene.pose(leg, q0), scene.f);
      add_square(points, scene.pose(leg, q1), scene.f);
      bg::model::multi_point<BPoint> cloud(points.begin(), points.end());
      SweepPiece piece;
      bg::convex_hull(cloud, piece.polygon);
      piece.done = leg.start + q1 / scene.v_uav;
      out.push_back(std::move(piece));
    }
  }
  return out;
}

/// The corridor between arc lengths s0 < s1 on one piece, linearised.
BPolygon band_on_piece(const FloatScene& scene, std::size_t i, double s0, double s1, double chord) {
  const FloatPiece& piece = scene.pieces[i];
  long parts = 1;
  if (piece.is_arc) {
    const double angle = (s1 - s0) / piece.radius;
    parts = std::max(1L, static_cast<long>(std::ceil(angle / angle_step(piece.radius + scene.w / 2, chord))));
  }
  // A pie slice (R = w/2) would meet every other slice at the arc's centre,
  // where the inner transit's footprints have edges too: Boost.Geometry
  // dropped whole remainders there, so the slice stops 1 cm short of it.
  double right = -scene.w / 2, left = scene.w / 2;
  if (piece.is_arc && piece.radius - scene.w / 2 < kCentreGap) {
    (piece.sign > 0 ? left : right) = piece.sign * (piece.radius - kCentreGap);
  }
  BPolygon polygon;
  for (long k = 0; k <= parts; ++k) {
    const XY p = scene.at(i, s0 + (s1 - s0) * k / parts, right);
    polygon.outer().emplace_back(p.x, p.y);
  }
  for (long k = parts; k >= 0; --k) {
    const XY p = scene.at(i, s0 + (s1 - s0) * k / parts, left);
    polygon.outer().emplace_back(p.x, p.y);
  }
  auto& ring = polygon.outer();
  ring.erase(std::unique(ring.begin(), ring.end(), [](const BPoint& a, const BPoint& b) { return bg::distance(a, b) < 1e-9; }),
             ring.end());
  bg::correct(polygon);
  return polygon;
}

}  // namespace

PolygonResult polygon_coverage(const FloatScene& scene, double chord, double step) {
  PolygonResult out;
  const std::vector<SweepPiece> pieces = sweep_pieces(scene, chord, step);
  out.sweep_pieces = pieces.size();
  using Entry = std::pair<BBox, std::size_t>;
  std::vector<Entry> entries;
  for (std::size_t k = 0; k < pieces.size(); ++k) entries.emplace_back(bg::return_envelope<BBox>(pieces[k].polygon), k);
  const bgi::rtree<Entry, bgi::rstar<16>> index(entries.begin(), entries.end());

  for (std::size_t i = 0; i < scene.pieces.size(); ++i) {
    const FloatPiece& piece = scene.pieces[i];
    const long bands = std::max(1L, static_cast<long>(std::ceil(piece.length / step)));
    for (long k = 0; k < bands; ++k) {
      const double s0 = piece.s0 + piece.length * k / bands, s1 = piece.s0 + piece.length * (k + 1) / bands;
      const BPolygon band = band_on_piece(scene, i, s0, s1, chord);
      const double expires = scene.t0 + s1 / scene.v_gv;
      std::vector<Entry> near;
      index.query(bgi::intersects(bg::return_envelope<BBox>(band)), std::back_inserter(near));
      // What is left of the band after taking away every piece flown in
      // time. (Uniting the pieces' parts of the band first lost area: their
      // edges along the band's edges coincide, a known weak spot of
      // floating-point overlays.)
      BMulti missed{band};
      for (const auto& [box, id] : near) {
        if (pieces[id].done > expires) continue;
        BMulti rest;
        bg::difference(missed, pieces[id].polygon, rest);
        missed = std::move(rest);
        if (missed.empty()) break;
      }
      const double missed_area = bg::area(missed);
      out.failed_area += missed_area;
      out.corridor_area += bg::area(band);
      ++out.bands;
    }
  }
  out.coverage_percent = 100 * (1 - out.failed_area / out.corridor_area);
  return out;
}

}  // namespace clm::baseline
