#include "app/io/render.h"

#include "app/io/svg_writer.h"
#include "geometry/input_error.h"
#include "proofs/mapped_at_time.h"
#include "proofs/spatial_verifier.h"

#include <algorithm>
#include <cmath>

namespace clm {

namespace {


double to_double(const Rational& q) { return q.convert_to<double>(); }

void draw_path(SvgCanvas& svg, const Path& path, double width) {
  for (std::size_t i = 0; i < path.piece_count(); ++i) {
    const Point2 a = path.junction(i).point, b = path.junction(i + 1).point;
    if (!path.is_arc(i)) {
      svg.segment(to_double(a.x), to_double(a.y), to_double(b.x), to_double(b.y), "#1f77b4", width);
    } else {
      const Point2 c = path.arc_center(i);
      svg.arc(to_double(c.x), to_double(c.y), to_double(path.arc(i).radius), to_double(a.x), to_double(a.y), to_double(b.x),
              to_double(b.y), path.arc(i).turn == Turn::left, "#1f77b4", width);
    }
  }
}

/// Plan legs in dark grey for one UAV, one colour per UAV in a team.
const char* uav_colour(std::size_t j, std::size_t team_size) {
  static const char* colours[] = {"#222222", "#9467bd", "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#7f7f7f", "#ff9896"};
  return team_size == 1 ? colours[0] : colours[(j + 1) % 8];
}

void draw_plan(SvgCanvas& svg, const Plan& plan, double width, const char* colour) {
  for (const auto& leg : plan.legs) {
    if (const auto* line = std::get_if<LineLeg>(&leg)) {
      svg.segment(to_double(line->from.x), to_double(line->from.y), to_double(line->to.x), to_double(line->to.y), colour,
                  width, true);
    } else if (const auto* arc = std::get_if<ArcLeg>(&leg)) {
      const double r = std::sqrt(to_double(squared_length(arc->from - arc->center)));
      svg.arc(to_double(arc->center.x), to_double(arc->center.y), r, to_double(arc->from.x), to_double(arc->from.y),
              to_double(arc->to.x), to_double(arc->to.y), arc->ccw, colour, width, true);
    }
  }
}

}  // namespace

std::string render_svg(const Scenario& scenario, const TeamPlan& plan, const Rational& t) {
  const Corridor corridor(scenario.path, scenario.w);
  const Rational t0 = scenario.f / scenario.v_gv;
  const SpatialResult spatial = verify_spatial(corridor, plan, scenario.f);
  if (!spatial.swaths) throw InputError("plan", "cannot draw the mapped area exactly: " + spatial.reason);
  const MappedAtTime mapped(plan, scenario, *spatial.swaths);
  const Box box = corridor.bounding_box();
  const Box all = box.grown_by(10 * scenario.f);
  const Region mapped_now = mapped.at_most(t, all).intersected(corridor.region());
  const PathPosition deadline = position_at_most(scenario.path, std::max(Rational(0), Rational(scenario.v_gv * (t - t0))));
  const Region failed = corridor.prefix(deadline).minus(mapped_now);
  const Region gaps = corridor.region().minus(mapped.eventually(all));

  SvgCanvas svg(to_double(box.lo.x), to_double(box.lo.y), to_double(box.hi.x), to_double(box.hi.y));
  const double span = std::max(to_double(box.hi.x - box.lo.x), to_double(box.hi.y - box.lo.y));
  const double line = span / 700;
  svg.layer("corridor");
  svg.region(corridor.region(), "#ffffff", "#000", line);
  svg.layer("mapped");
  svg.region(mapped_now, "#5a5a5a", "none", 0);
  svg.layer("failed");
  svg.region(failed, "#c8c8c8", "none", 0);
  svg.layer("gaps");
  svg.region(gaps, "#d62728", "#d62728", line / 2);
  for (const auto& g : spatial.gaps) svg.circle(to_double(g.witness.x), to_double(g.witness.y), span / 250, "#d62728", "#000");
  svg.layer("path");
  draw_path(svg, scenario.path, line * 1.5);
  svg.layer("plan");
  for (std::size_t j = 0; j < plan.size(); ++j) draw_plan(svg, plan.uavs[j], line * 0.6, uav_colour(j, plan.size()));
  svg.layer("traversals");
  const double label = span / 90;
  std::vector<std::pair<double, double>> placed;
  const auto is_free = [&](double x, double y) {
    return std::none_of(placed.begin(), placed.end(), [&](const auto& q) {
      return std::abs(q.first - x) < 1.6 * label && std::abs(q.second - y) < 1.1 * label;
    });
  };
  std::vector<PathPosition> traversals;
  for (const auto& one : plan.uavs) traversals.insert(traversals.end(), one.traversals.begin(), one.traversals.end());
  if (plan.size() > 1) traversals.clear();  // lanes repeat positions; numbers would pile up
  for (std::size_t k = 0; k < traversals.size(); ++k) {
    // Numbers go just outside the corridor, on the outer side of a turn
    // (the inner edge is where traversals crowd).
    const PathPosition& s = traversals[k];
    const Frame f = scenario.path.frame_at(s);
    const bool left_turn = scenario.path.is_arc(s.piece) && scenario.path.arc(s.piece).turn == Turn::left;
    const Rational side = left_turn ? Rational(-1) : Rational(1);
    const Point2 p = f.point + side * (scenario.w / 2 + scenario.f / 3) * f.normal();
    // Step further out along the traversal line until the label is clear of the others.
    const double nx = to_double(side) * to_double(f.normal().x), ny = to_double(side) * to_double(f.normal().y);
    double x = to_double(p.x), y = to_double(p.y);
    for (int step = 0; step < 4 && !is_free(x, y); ++step) {
      x += nx * 1.2 * label;
      y += ny * 1.2 * label;
    }
    placed.emplace_back(x, y);
    svg.text(x, y, std::to_string(k), label);
  }
  svg.layer("vehicle");
  const Frame d = scenario.path.frame_at(deadline);
  const Point2 left = d.point + (scenario.w / 2) * d.normal(), right = d.point - (scenario.w / 2) * d.normal();
  svg.segment(to_double(left.x), to_double(left.y), to_double(right.x), to_double(right.y), "#ff7f0e", line * 3);
  const Rational gv_s = std::max(Rational(0), Rational(scenario.v_gv * (t - t0) - scenario.d_map));
  const Frame gv = scenario.path.frame_at(position_at_most(scenario.path, gv_s));
  const double gx = to_double(gv.point.x), gy = to_double(gv.point.y), tx = to_double(gv.tangent.x), ty = to_double(gv.tangent.y);
  const double size = span / 80;
  svg.polygon({{gx + tx * size, gy + ty * size}, {gx - tx * size - ty * size / 2, gy - ty * size + tx * size / 2},
               {gx - tx * size + ty * size / 2, gy - ty * size - tx * size / 2}},
              "#2ca02c");
  svg.scale_bar();
  std::vector<std::pair<std::string, std::string>> legend = {{"#5a5a5a", "mapped"},       {"#c8c8c8", "expired, unmapped"},
                                                             {"#d62728", "never mapped (gap)"}, {"#1f77b4", "path"},
                                                             {"#ff7f0e", "deadline"},          {"#2ca02c", "ground vehicle"}};
  for (std::size_t j = 0; plan.size() > 1 && j < plan.size(); ++j) legend.emplace_back(uav_colour(j, plan.size()), "UAV " + std::to_string(j));
  svg.legend(legend);

  return svg.str();
}

}  // namespace clm
