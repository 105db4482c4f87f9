#include "geometry/route_fit.h"

#include "geometry/internal/unit_vector_grid.h"
#include "geometry/tolerances.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

namespace clm {

namespace {

struct XY {
  double x;
  double y;
};
XY operator-(const XY& a, const XY& b) { return {a.x - b.x, a.y - b.y}; }
XY operator+(const XY& a, const XY& b) { return {a.x + b.x, a.y + b.y}; }
XY operator*(double k, const XY& a) { return {k * a.x, k * a.y}; }
double dot(const XY& a, const XY& b) { return a.x * b.x + a.y * b.y; }
double cross(const XY& a, const XY& b) { return a.x * b.y - a.y * b.x; }
double norm(const XY& a) { return std::sqrt(a.x * a.x + a.y * a.y); }
XY unit(const XY& a) { return (1 / norm(a)) * a; }

double to_double(const Rational& q) { return q.convert_to<double>(); }
XY to_xy(const Point2& p) { return {to_double(p.x), to_double(p.y)}; }

/// Points closer than this to the previous kept one are repeats (metres).
constexpr double kRepeatDistance = 1e-3;

double segment_distance(const XY& p, const XY& a, const XY& b) {
  const XY d = b - a;
  const double l2 = dot(d, d);
  if (l2 == 0) return norm(p - a);
  const double u = std::clamp(dot(p - a, d) / l2, 0.0, 1.0);
  return norm(p - (a + u * d));
}

/// Douglas-Peucker: indices (into pts) of the kept vertices.
std::vector<std::size_t> simplify(const std::vector<XY>& pts, double tolerance) {
  std::vector<bool> keep(pts.size(), false);
  keep.front() = keep.back() = true;
  std::vector<std::pair<std::size_t, std::size_t>> stack = {{0, pts.size() - 1}};
  while (!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    double worst = -1;
    std::size_t at = a;
    for (std::size_t i = a + 1; i < b; ++i) {
      const double d = segment_distance(pts[i], pts[a], pts[b]);
      if (d > worst) {
        worst = d;
        at = i;
      }
    }
    if (worst > tolerance) {
      keep[at] = true;
      stack.push_back({a, at});
      stack.push_back({at, b});
    }
  }
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (keep[i]) out.push_back(i);
  }
  return out;
}

/// One rounded corner of the simplified polyline, in doubles.
struct Corner {
  std::size_t vertex;  // index into the cleaned points
  XY at;
  XY in, out;          // unit directions
  double turn;         // radians, > 0
  int sign;            // +1 left, -1 right
  double radius = 0;
  double tangent = 0;  // distance from the corner to the arc's ends
};

/// The plan in doubles: the simplified vertices and their corners.
struct DoublePlan {
  std::vector<XY> vertices;
  std::vector<std::size_t> vertex_index;  // cleaned index of each vertex
  std::vector<Corner> corners;
  double simplification;
};

struct Failure {
  std::size_t vertex;  // cleaned index
  double needed_radius;
  double turn_deg;
  std::string why;
};

/// Fillets for the simplified polyline; a Failure when a corner cannot be
/// rounded with radius >= r_min within corner_tolerance and the space the
/// neighbouring corners leave.
std::variant<DoublePlan, Failure> fillet(const std::vector<XY>& pts, const std::vector<std::size_t>& kept,
                                         double r_min, double corner_tolerance, double simplification) {
  DoublePlan plan;
  plan.simplification = simplification;
  for (const auto i : kept) plan.vertices.push_back(pts[i]);
  plan.vertex_index = kept;
  const std::size_t m = plan.vertices.size() - 1;  // segments
  std::vector<double> length(m);
  for (std::size_t k = 0; k < m; ++k) length[k] = norm(plan.vertices[k + 1] - plan.vertices[k]);
  // Corner 1..m-1, with the largest tangent the tolerance allows and the least the bound needs.
  std::vector<double> t_tol(m + 1, 0), t_min(m + 1, 0);
  std::vector<Corner> corners(m + 1);
  // The worst corner decides the error: the one needing the least radius.
  std::optional<Failure> worst;
  const auto fail = [&worst](Failure f) {
    if (!worst || f.needed_radius < worst->needed_radius) worst = std::move(f);
  };
  for (std::size_t k = 1; k < m; ++k) {
    Corner& c = corners[k];
    c.vertex = kept[k];
    c.at = plan.vertices[k];
    c.in = unit(plan.vertices[k] - plan.vertices[k - 1]);
    c.out = unit(plan.vertices[k + 1] - plan.vertices[k]);
    const double angle = std::atan2(cross(c.in, c.out), dot(c.in, c.out));
    c.turn = std::fabs(angle);
    c.sign = angle >= 0 ? 1 : -1;
    const double half = c.turn / 2;
    if (c.turn > M_PI * (1 - 1e-9)) {
      fail(Failure{c.vertex, 0, 180, "the route reverses there"});
      continue;
    }
    // R (1/cos(a) - 1) = R 2 sin^2(a/2) / cos(a) <= corner_tolerance, a = turn / 2.
    const double excess = 2 * std::pow(std::sin(half / 2), 2) / std::cos(half);
    const double r_tol = excess > 0 ? corner_tolerance / excess : 1e300;
    if (r_tol < r_min) {
      std::ostringstream why;
      why << "within the tolerance this corner needs a radius of at most " << r_tol << " m";
      fail(Failure{c.vertex, r_tol, c.turn * 180 / M_PI, why.str()});
      continue;
    }
    t_tol[k] = std::min(r_tol * std::tan(half), 1e12);
    t_min[k] = r_min * std::tan(half);
  }
  if (worst) return *worst;
  // Share each segment between the corners at its ends.
  std::vector<double> from_left(m + 1, 1e300), from_right(m + 1, 1e300);  // corner k's allowance on segment k-1 / k
  for (std::size_t k = 0; k < m; ++k) {
    const double need = t_min[k] + t_min[k + 1];
    if (need > length[k]) {
      const std::size_t sharper = corners[k].turn >= corners[k + 1].turn ? k : k + 1;
      const double tans = (k >= 1 ? std::tan(corners[k].turn / 2) : 0) + (k + 1 < m ? std::tan(corners[k + 1].turn / 2) : 0);
      const double radius = length[k] / tans;
      std::ostringstream why;
      why << "with the next corner " << length[k] << " m away this corner needs a radius of at most " << radius << " m";
      fail(Failure{corners[sharper].vertex, radius, corners[sharper].turn * 180 / M_PI, why.str()});
      continue;
    }
    const double want = t_tol[k] + t_tol[k + 1];
    double left = t_tol[k], right = t_tol[k + 1];
    if (want > length[k]) {
      const double spare = length[k] - need, slack = want - need;
      left = t_min[k] + spare * (t_tol[k] - t_min[k]) / slack;
      right = t_min[k + 1] + spare * (t_tol[k + 1] - t_min[k + 1]) / slack;
    }
    from_right[k] = left;      // corner k, on the segment to its right (after it)
    from_left[k + 1] = right;  // corner k+1, on the segment before it
  }
  if (worst) return *worst;
  for (std::size_t k = 1; k < m; ++k) {
    Corner& c = corners[k];
    c.tangent = std::min(from_left[k], from_right[k]);
    c.radius = std::max(r_min, c.tangent / std::tan(c.turn / 2));
    plan.corners.push_back(c);
  }
  return plan;
}


/// Distance from q to the arc about c from a (radius r) turning `sign` by `turn`.
double arc_distance(const XY& q, const XY& c, const XY& a, double r, int sign, double turn) {
  const XY u = a - c, v = q - c;
  double phi = sign * std::atan2(cross(u, v), dot(u, v));
  if (phi < 0) phi += 2 * M_PI;
  if (phi <= turn) return std::fabs(norm(v) - r);
  const double angle = sign * turn;
  const XY b = c + XY{std::cos(angle) * u.x - std::sin(angle) * u.y, std::sin(angle) * u.x + std::cos(angle) * u.y};
  return std::min(norm(q - a), norm(q - b));
}

/// A corner replacing a run of corners of one turn direction by one arc,
/// tangent to the run's first incoming and last outgoing line, between
/// `before` (the previous arc's exit, on the incoming line) and `after` (the
/// next arc's entry, on the outgoing line); nothing when no radius >= r_min
/// keeps the sampled distance to the input points first..last (cleaned
/// indices) within `budget`. The radius is chosen to minimise that distance.
std::optional<Corner> merged_corner(const std::vector<Corner>& run, const XY& before, const XY& after,
                                    const std::vector<XY>& pts, std::size_t first, std::size_t last, double r_min,
                                    double budget) {
  const Corner& a = run.front();
  const Corner& b = run.back();
  double turn = 0;
  for (const Corner& c : run) turn += c.turn;
  if (turn >= M_PI * 0.95) return std::nullopt;
  // X = a.at + s a.in = b.at + t b.out.
  const double det = cross(a.in, b.out);
  if (std::fabs(det) < 1e-9) return std::nullopt;
  const double s = cross(b.at - a.at, b.out) / det;
  const XY x = a.at + s * a.in;
  const double room = std::min(dot(x - before, a.in), dot(after - x, b.out));
  const double tan_half = std::tan(turn / 2);
  const double r_max = room / tan_half;
  if (!(r_max >= r_min)) return std::nullopt;
  const int sign = a.sign;
  const auto deviation = [&](double r) {
    const double t = r * tan_half;
    const XY start = x - t * a.in, end = x + t * b.out;
    const XY center = start + (sign * r) * XY{-a.in.y, a.in.x};
    double worst = 0;
    for (std::size_t i = first; i <= last; ++i) {
      // Beyond `before` and `after` the neighbouring arcs follow the
      // simplified polyline; the points there are measured against it.
      const double d = std::min({segment_distance(pts[i], pts[first], before), segment_distance(pts[i], before, start),
                                 arc_distance(pts[i], center, start, r, sign, turn), segment_distance(pts[i], end, after),
                                 segment_distance(pts[i], after, pts[last])});
      worst = std::max(worst, d);
    }
    constexpr int kSamples = 32;
    for (int k = 0; k <= kSamples; ++k) {
      const double angle = sign * turn * k / kSamples;
      const XY u = start - center;
      const XY q = center + XY{std::cos(angle) * u.x - std::sin(angle) * u.y, std::sin(angle) * u.x + std::cos(angle) * u.y};
      double d = 1e300;
      for (std::size_t i = first; i < last; ++i) d = std::min(d, segment_distance(q, pts[i], pts[i + 1]));
      worst = std::max(worst, d);
    }
    return worst;
  };
  // Golden-section search on log r.
  double lo = std::log(r_min), hi = std::log(std::min(r_max, r_min * 1e6));
  const double g = (std::sqrt(5.0) - 1) / 2;
  double m1 = hi - g * (hi - lo), m2 = lo + g * (hi - lo);
  double f1 = deviation(std::exp(m1)), f2 = deviation(std::exp(m2));
  for (int k = 0; k < 30 && hi - lo > 1e-3; ++k) {
    if (f1 <= f2) {
      hi = m2, m2 = m1, f2 = f1, m1 = hi - g * (hi - lo), f1 = deviation(std::exp(m1));
    } else {
      lo = m1, m1 = m2, f1 = f2, m2 = lo + g * (hi - lo), f2 = deviation(std::exp(m2));
    }
  }
  const double r = f1 <= f2 ? std::exp(m1) : std::exp(m2);
  const double best = std::min(f1, f2);
  const double at_min = deviation(r_min);
  const double radius = at_min <= best ? r_min : std::max(r, r_min);
  if (std::min(at_min, best) > budget) return std::nullopt;
  Corner out = a;
  out.vertex = run[run.size() / 2].vertex;
  out.at = x;
  out.out = b.out;
  out.turn = turn;
  out.radius = radius;
  out.tangent = radius * tan_half;
  return out;
}

/// Fewer pieces: greedily replaces runs of corners turning the same way by
/// one arc each (a road's curve that the simplification cut into several
/// corners), as long as the sampled distance to the input stays in budget.
DoublePlan merge_corners(const DoublePlan& plan, const std::vector<XY>& pts, double r_min, double budget) {
  DoublePlan out = plan;
  out.corners.clear();
  const std::size_t n = plan.corners.size();
  const auto exit_of = [](const Corner& c) { return c.at + c.tangent * c.out; };
  const auto entry_of = [](const Corner& c) { return c.at - c.tangent * c.in; };
  for (std::size_t k = 0; k < n;) {
    const XY before = out.corners.empty() ? plan.vertices.front() : exit_of(out.corners.back());
    // Input range: from the vertex before the run to the vertex after it.
    const std::size_t first = plan.vertex_index[k];
    Corner best = plan.corners[k];
    std::size_t end = k;
    for (std::size_t e = k + 1; e < n && plan.corners[e].sign == plan.corners[k].sign; ++e) {
      const XY after = e + 1 < n ? entry_of(plan.corners[e + 1]) : plan.vertices.back();
      const std::size_t last = plan.vertex_index[e + 2];
      const std::vector<Corner> run(plan.corners.begin() + static_cast<long>(k), plan.corners.begin() + static_cast<long>(e) + 1);
      auto merged = merged_corner(run, before, after, pts, first, last, r_min, budget);
      if (!merged) break;
      best = *merged;
      end = e;
    }
    out.corners.push_back(best);
    k = end + 1;
  }
  return out;
}

Rational millimetres(double metres) { return Rational(static_cast<long long>(std::llround(metres * 1000)), 1000); }
Rational millimetres_at_least(const Rational& bound, double metres) {
  const Rational r = millimetres(metres);
  if (r >= bound) return r;
  const Rational scaled = bound * 1000;
  Integer q = boost::multiprecision::numerator(scaled) / boost::multiprecision::denominator(scaled);
  if (Rational(q) < scaled) q += 1;
  return Rational(q, 1000);
}

struct ExactPlan {
  Point2 start;
  Vec2 heading;
  std::vector<Piece> pieces;
};

/// The exact path: headings on the shared grid, lengths and radii in whole
/// millimetres. Each corner's arc takes the grid heading nearest to the
/// simplified polyline's next segment, and starts where its exit line falls
/// on that segment's line: position and heading errors of one corner never
/// pass to the next (only the grid's 9.1e-5 rad and a millimetre remain).
ExactPlan exactify(const DoublePlan& plan, const Rational& r_min) {
  const auto& grid = internal::UnitVectorGrid::instance();
  ExactPlan out;
  const XY first = plan.vertices.front();
  out.start = {millimetres(first.x), millimetres(first.y)};
  Point2 p = out.start;
  {
    const XY d = unit(plan.vertices[1] - plan.vertices[0]);
    out.heading = grid.nearest(d.x, d.y);
  }
  Vec2 h = out.heading;
  const auto add_line = [&](const Rational& length) {
    if (length > 0) {
      out.pieces.emplace_back(std::in_place_type<LinePiece>, LinePiece{length});
      p = p + length * h;
    }
  };
  for (const Corner& c : plan.corners) {
    const Rational radius = millimetres_at_least(r_min, c.radius);
    const Rational signed_radius = c.sign > 0 ? radius : Rational(-radius);
    const Vec2 h_next = grid.nearest(c.out.x, c.out.y);
    const Rational cos_turn = clm::dot(h, h_next), sin_turn = clm::cross(h, h_next);
    const Rational tan_half = cos_turn > -1 ? Rational((c.sign > 0 ? sin_turn : Rational(-sin_turn)) / (1 + cos_turn)) : Rational(0);
    const XY hd = to_xy(h), hn = to_xy(h_next);
    if (tan_half <= 0) {
      // The turn is below the grid's resolution (or points the other way after
      // rounding): go straight on; the next corner starts from the line.
      continue;
    }
    // Exit B(L) = p + L h + s R (n(h) - n(h')) on the line through the corner along h'.
    double length = dot(c.at - c.tangent * c.in - to_xy(p), hd);
    const double sine = cross(hd, hn);
    if (std::fabs(sine) > 1e-3) {
      const XY offset = to_xy(p) + to_double(signed_radius) * (XY{-hd.y, hd.x} - XY{-hn.y, hn.x}) - c.at;
      length = -cross(hn, offset) / cross(hn, hd);
    }
    add_line(millimetres(std::max(0.0, length)));
    const Point2 center = p + signed_radius * left_normal(h);
    // Merge with a preceding arc of the same circle.
    auto* prev = out.pieces.empty() ? nullptr : std::get_if<ArcPiece>(&out.pieces.back());
    if (prev != nullptr && prev->radius == radius && (prev->turn == Turn::left) == (c.sign > 0) && prev->tan_half * tan_half < 1) {
      prev->tan_half = (prev->tan_half + tan_half) / (1 - prev->tan_half * tan_half);
    } else {
      out.pieces.push_back(ArcPiece{radius, c.sign > 0 ? Turn::left : Turn::right, tan_half, std::nullopt});
    }
    p = center - signed_radius * left_normal(h_next);
    h = h_next;
  }
  add_line(millimetres(dot(plan.vertices.back() - to_xy(p), to_xy(h))));
  return out;
}

/// A quick estimate (from below) of the Hausdorff distance in doubles, to
/// skip candidates the certificate would reject: every input point's
/// distance to the path, and path points every `step` metres to the input.
double estimated_deviation(const Path& path, const std::vector<XY>& pts, double step, double limit) {
  struct Piece {
    bool arc;
    XY a, b, c;
    double r, start, sweep;
  };
  std::vector<Piece> pieces;
  for (std::size_t i = 0; i < path.piece_count(); ++i) {
    Piece p{path.is_arc(i), to_xy(path.junction(i).point), to_xy(path.junction(i + 1).point), {0, 0}, 0, 0, 0};
    if (p.arc) {
      p.c = to_xy(path.arc_center(i));
      p.r = to_double(path.arc(i).radius);
      p.start = std::atan2(p.a.y - p.c.y, p.a.x - p.c.x);
      p.sweep = (path.arc(i).turn == Turn::left ? 2 : -2) * std::atan(to_double(path.arc(i).tan_half));
    }
    pieces.push_back(p);
  }
  double worst = 0;
  for (const XY& q : pts) {
    double best = 1e300;
    for (const Piece& p : pieces) {
      best = std::min(best, p.arc ? arc_distance(q, p.c, p.a, p.r, p.sweep > 0 ? 1 : -1, std::fabs(p.sweep))
                                  : segment_distance(q, p.a, p.b));
    }
    worst = std::max(worst, best);
    if (worst > limit) return worst;
  }
  std::size_t near = 0;
  for (const Piece& p : pieces) {
    const double length = p.arc ? p.r * std::fabs(p.sweep) : norm(p.b - p.a);
    const int n = std::max(1, static_cast<int>(std::ceil(length / step)));
    for (int k = 0; k <= n; ++k) {
      const double u = static_cast<double>(k) / n;
      const XY q = p.arc ? XY{p.c.x + p.r * std::cos(p.start + u * p.sweep), p.c.y + p.r * std::sin(p.start + u * p.sweep)}
                         : p.a + u * (p.b - p.a);
      // A sample nearer than `worst` to any segment cannot raise the
      // maximum: try the last nearest segment first.
      if (segment_distance(q, pts[near], pts[near + 1]) <= worst) continue;
      double best = 1e300;
      for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
        const double d = segment_distance(q, pts[i], pts[i + 1]);
        if (d < best) {
          best = d;
          near = i;
        }
      }
      worst = std::max(worst, best);
      if (worst > limit) return worst;
    }
  }
  return worst;
}

}  // namespace

RouteFit fit_route(const std::vector<Point2>& points, const Rational& w, const Rational& tol) {
  if (tol <= 0) throw InputError("--tol", "must be > 0");
  std::vector<XY> pts;
  std::vector<std::size_t> index;  // input index of each cleaned point
  for (std::size_t i = 0; i < points.size(); ++i) {
    const XY q = to_xy(points[i]);
    if (!pts.empty() && norm(q - pts.back()) < kRepeatDistance) continue;
    pts.push_back(q);
    index.push_back(i);
  }
  if (pts.size() < 2) throw InputError("route", "needs at least two distinct points (1 mm apart or more)");
  const Rational r_min_exact = w / 2;
  const double r_min = to_double(r_min_exact) * (1 + tolerance::kFitRadiusMargin);
  const double tolerance = to_double(tol);

  struct Candidate {
    DoublePlan plan;
    ExactPlan exact;
  };
  std::vector<Candidate> candidates;
  std::optional<Failure> failure;
  // GPS jitter makes spikes that the simplification keeps as sharp corners:
  // the fit also runs on moving averages of the points (the ends kept);
  // every deviation is still measured against the points as given.
  std::vector<std::vector<XY>> smoothed = {pts};
  for (const std::size_t half : {2, 5}) {
    if (pts.size() < 2 * half + 3) break;
    std::vector<XY> average = pts;
    for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
      const std::size_t reach = std::min({half, i, pts.size() - 1 - i});
      XY sum{0, 0};
      for (std::size_t j = i - reach; j <= i + reach; ++j) sum = sum + pts[j];
      average[i] = (1.0 / static_cast<double>(2 * reach + 1)) * sum;
    }
    smoothed.push_back(std::move(average));
  }
  std::vector<std::pair<DoublePlan, double>> plans;  // with their margin
  for (const auto& base : smoothed)
  for (const double share : {0.5, 0.3, 0.7, 0.15, 0.85, 0.0}) {
    for (const double margin : {0.98, 0.85}) {
      const double simplification = share * tolerance * margin;
      const double corner = (1 - share) * tolerance * margin;
      std::vector<std::size_t> kept = simplify(base, simplification);
      auto result = fillet(base, kept, r_min, corner, simplification);
      // A corner too sharp to round may be noise (a GPS spike the
      // simplification kept): drop it while the points it stood for stay
      // within the tolerance of the chord that replaces it.
      while (auto* f = std::get_if<Failure>(&result)) {
        const auto k = std::find(kept.begin(), kept.end(), f->vertex);
        if (k == kept.begin() || k == kept.end() || k + 1 == kept.end()) break;
        double worst = 0;
        for (std::size_t i = *(k - 1); i <= *(k + 1); ++i) worst = std::max(worst, segment_distance(pts[i], base[*(k - 1)], base[*(k + 1)]));
        if (worst > tolerance * margin * 0.9) break;
        kept.erase(k);
        result = fillet(base, kept, r_min, corner, simplification);
      }
      if (auto* f = std::get_if<Failure>(&result)) {
        // The most nearly feasible split names the corner that stops every split.
        if (!failure || f->needed_radius > failure->needed_radius) failure = *f;
        continue;
      }
      plans.push_back({std::move(std::get<DoublePlan>(result)), margin});
    }
  }
  // Merging costs a search per run of corners: only for the simplest plans
  // (fewest corners, one of each corner count).
  std::stable_sort(plans.begin(), plans.end(),
                   [](const auto& a, const auto& b) { return a.first.corners.size() < b.first.corners.size(); });
  std::size_t merged = 0, last_count = SIZE_MAX;
  for (auto& [plan, margin] : plans) {
    if (merged < 6 && plan.corners.size() != last_count) {
      ++merged;
      last_count = plan.corners.size();
      DoublePlan fewer = merge_corners(plan, pts, r_min, tolerance * margin);
      ExactPlan exact = exactify(fewer, r_min_exact);
      if (!exact.pieces.empty()) candidates.push_back({std::move(fewer), std::move(exact)});
    }
    ExactPlan exact = exactify(plan, r_min_exact);
    if (!exact.pieces.empty()) candidates.push_back({std::move(plan), std::move(exact)});
  }
  if (candidates.empty()) {
    if (!failure) throw InputError("route", "all points lie within a few millimetres of each other");
    std::ostringstream rule;
    rule << "the simplified route turns " << failure->turn_deg << " deg here; " << failure->why << ", below w/2 = " << r_min
         << " m (curvature bound); raise --tol or lower --w";
    throw RouteFitError(index[failure->vertex], failure->needed_radius, rule.str());
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.exact.pieces.size() < b.exact.pieces.size(); });
  std::optional<Interval> best_seen;
  for (auto& c : candidates) {
    Path path(c.exact.start, c.exact.heading, c.exact.pieces);
    if (estimated_deviation(path, pts, tolerance / 2, tolerance) > tolerance) continue;
    PolylineDeviation deviation = polyline_deviation(path, points);
    if (!best_seen || deviation.value.is_certainly_less_than(*best_seen)) best_seen = deviation.value;
    if (deviation.value.hi_rational() > tol) continue;
    RouteFit fit{std::move(path), std::move(deviation), {}, c.plan.simplification};
    for (const Corner& k : c.plan.corners) {
      const double excess = 2 * std::pow(std::sin(k.turn / 4), 2) / std::cos(k.turn / 2);
      fit.corners.push_back({index[k.vertex], k.turn * 180 / M_PI, k.radius, k.radius * excess, r_min * excess});
    }
    return fit;
  }
  std::ostringstream rule;
  rule << "no fit within " << tolerance << " m was found";
  if (best_seen) rule << "; the closest certified deviation is " << best_seen->text(6) << " m";
  throw InputError("--tol", rule.str());
}

}  // namespace clm
