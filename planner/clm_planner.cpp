#include "planner/clm_planner.h"

#include "geometry/input_error.h"
#include "planner/traversal_spacing.h"

namespace clm {

namespace {

Point2 offset_point(const Path& path, const PathPosition& s, const Rational& offset) {
  const Frame f = path.frame_at(s);
  return f.point + offset * f.normal();
}

}  // namespace

std::vector<Leg> offset_legs(const Path& path, const Rational& offset, const PathPosition& from, const PathPosition& to) {
  std::vector<Leg> out;
  for (std::size_t piece = from.piece; piece <= to.piece && piece < path.piece_count(); ++piece) {
    const Rational a = piece == from.piece ? from.at : Rational(0);
    const Rational b = piece == to.piece ? to.at : path.at_limit(piece);
    if (a >= b) continue;
    const Point2 p = offset_point(path, {piece, a}, offset), q = offset_point(path, {piece, b}, offset);
    if (path.is_arc(piece)) {
      out.push_back(ArcLeg{path.arc_center(piece), p, q, path.arc(piece).turn == Turn::left});
    } else {
      out.push_back(LineLeg{p, q});
    }
  }
  return out;
}

Plan ClmPlanner::plan(const Scenario& scenario) const {
  const Path& path = scenario.path;
  const Rational inner = (scenario.w - scenario.f) / 2;
  Plan out;
  out.planner = name();
  out.traversals = traversal_positions(path, scenario.w, scenario.f);
  // Traversal 0 flies from the right edge to the left one (start_side
  // "left" mirrors it); directions alternate.
  Rational from_offset = scenario.start_side == Side::right ? -inner : inner;
  for (std::size_t k = 0; k < out.traversals.size(); ++k) {
    const PathPosition& s = out.traversals[k];
    const Point2 from = offset_point(path, s, from_offset), to = offset_point(path, s, -from_offset);
    if (k == 0) out.start = from;
    out.legs.push_back(LineLeg{from, to});
    out.roles.push_back(LegRole::traversal);
    if (k + 1 == out.traversals.size()) break;
    if (scenario.horizon) {
      out.legs.push_back(HoverLeg{out.traversals[k + 1]});
      out.roles.push_back(LegRole::hover);
    }
    for (auto& leg : offset_legs(path, -from_offset, s, out.traversals[k + 1])) {
      out.legs.push_back(std::move(leg));
      out.roles.push_back(LegRole::transit);
    }
    from_offset = -from_offset;
  }
  return out;
}

std::unique_ptr<Planner> make_planner(const std::string& name, const std::string& field) {
  if (name == "clm") return std::make_unique<ClmPlanner>();
  std::string known;
  for (const auto& n : planner_names()) known += (known.empty() ? "" : ", ") + n;
  throw InputError(field, "unknown planner '" + name + "' (known: " + known + ")");
}

std::vector<std::string> planner_names() { return {"clm"}; }

}  // namespace clm
