#pragma once
/// \file Plans in path coordinates: the UAV flies either across the path at
/// a fixed position (along the normal N(s): a traversal, or a step between
/// lanes) or along it at a fixed offset (a transit or a lane, forward or
/// backward). Every corner is then a right angle, every leg exactly
/// representable (normals at rational positions are rational unit vectors;
/// offsets of arcs are concentric arcs of rational radius), and the plan is
/// the same whether it is built exactly (for the verifier) or in doubles
/// (for the search's cover model).

#include "planner/internal/float_geometry.h"
#include "planner/plan.h"
#include "planner/scenario.h"

#include <vector>

namespace clm::approx {

/// A corner of a route: an exact path position, its arc length (a double,
/// for the search) and an exact left offset.
struct RouteStop {
  PathPosition at;
  double s = 0;
  Rational offset;
};

/// What a route segment is for (reports and pictures).
enum class SegmentRole { traversal, transit };

/// A route: consecutive stops share their position (a move across) or their
/// offset (a move along).
struct Route {
  std::vector<RouteStop> stops;
};

/// The rational path position at about arc length s, with a short rational
/// parameter (the distance to 1e-3 m on a line, tan(phi/2) within 1e-9 on
/// an arc), so that exact plans stay cheap to verify.
PathPosition snap_position(const Path& path, const FloatPath& float_path, double s);
/// A stop at about arc length s.
RouteStop route_stop(const Path& path, const FloatPath& float_path, double s, const Rational& offset);
/// A stop at an exact position.
RouteStop route_stop(const Path& path, const PathPosition& at, const Rational& offset);

/// The route's legs in doubles (moves along the path split at junctions).
std::vector<FloatLeg> float_legs(const FloatPath& path, const Route& route);
/// The legs of one move (from stop i to stop i + 1).
std::vector<FloatLeg> float_move(const FloatPath& path, const RouteStop& from, const RouteStop& to);
/// The legs of a move along the path at `offset` from arc length `from` to `to`
/// (backward when to < from), split at junctions.
std::vector<FloatLeg> float_along(const FloatPath& path, double from, double to, double offset);

/// The route with every traversal that ends (or starts) at the extreme
/// offset +-(w-f)/2 on the inner side of an arc reaching further inward,
/// out and back again, by what the inner edge bulges toward its nearest
/// neighbours along the path: the positions where another across move ends
/// at that offset or a move along it starts or ends (on a monotone route,
/// the traversals before and after; a lane block flies back, so there the
/// nearest may be flown long before or after). Between two traversals the
/// inner edge bulges below a rectangle's inner side by a (1 - cos psi) at
/// angle psi from it (a = R - w/2 > 0 the inner edge radius), and psi <=
/// dphi, the angle between them, for every inner-edge point either reaches
/// tangentially (the inner spacing is below the outer chord, at most f).
/// Toward each neighbour the end covers, when both neighbours are on its
/// arc: nothing where a move along the edge spans the gap, a (1 - cos(dphi
/// / 2)) where the neighbour is another across move's end (extended too),
/// else a (1 - cos dphi); otherwise the whole a (1 - cos dphi) over the arc
/// parts between, plus, next to a junction, what the line's edge left short
/// of it adds. The largest of the two sides is flown, all exact, so that the
/// exact verifier need not find the slivers plain CLM leaves there.
Route with_inner_edge_extensions(const Path& path, const Rational& w, const Rational& f, const Route& route);

/// How far beyond offset side * w/2 (side +1 left, -1 right) the corridor's
/// edge on that side reaches along the traversal line at arc length s,
/// among the edge points within f/2 of the line (the band its swath
/// covers), in doubles, over the outer edges of arcs turning away from that
/// side (a traversal there is not along their radii).
/// On alternating arcs of radius w/2 (worst_alternating_chord) the lines at
/// every other junction are parallel and f apart, and the outer edge of the
/// arc between them bulges up to 1.5 m past a traversal's end there. 0 when
/// it is below f/100 (the certifier's repairs take those), and where an arc
/// turning toward `side` with an inner edge of positive radius is within f
/// (with_inner_edge_extensions extends those ends); else rounded up to whole
/// centimetres after adding f/200.
double outer_overhang(const FloatPath& path, double s, int side, double w, double f);

/// The route with each traversal end at the extreme offset +-(w-f)/2 flown
/// out by its outer_overhang and back (stops at the same position).
Route with_outer_edge_extensions(const FloatPath& float_path, const Rational& w, const Rational& f, const Route& route);

/// Both extensions: the inner edge's first, then the outer edge's.
Route with_edge_extensions(const Path& path, const FloatPath& float_path, const Rational& w, const Rational& f, const Route& route);

/// The exact plan of a route. Throws std::logic_error when two consecutive
/// stops share neither position nor offset.
Plan exact_plan(const Path& path, const Route& route, const std::string& planner);

}  // namespace clm::approx
