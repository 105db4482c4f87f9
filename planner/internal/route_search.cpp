#include "planner/internal/route_search.h"

#include "geometry/tolerances.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <unordered_map>

namespace clm::approx {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
/// Chords are kept this fraction below their limit (2 cm at f = 100 m), so
/// that snapping both positions to a short rational (1 cm) never opens a gap.
constexpr double kChordMargin = 2e-4;
/// How far ahead (in arc length, times f) junctions beyond the chord rule's
/// reach are proposed as traversal positions.
constexpr double kJunctionReach = 1.25;

double distance(const XY& a, const XY& b) { return std::hypot(a.x - b.x, a.y - b.y); }

/// Path geometry the search needs, in doubles, over the band of offsets
/// [lo, hi] the model samples (the corridor, or one UAV's lane).
class SearchGeometry {
 public:
  SearchGeometry(const FloatPath& path, double lo, double hi, double f) : path_(path), lo_(lo), hi_(hi), f_(f) {}
  explicit SearchGeometry(const CoverModel& model) : SearchGeometry(model.path(), model.lo(), model.hi(), model.f()) {}

  /// Largest end-to-end chord between the traversal lines at s and t.
  double chord(double s, double t) const { return band_chord(s, t, lo_, hi_); }

  /// The same for the part of the lines between offsets lo and hi.
  double band_chord(double s, double t, double lo, double hi) const {
    return std::max(distance(path_.point(s, lo), path_.point(t, lo)), distance(path_.point(s, hi), path_.point(t, hi)));
  }

  /// The largest t in (s, d] with chord(s, t) <= limit (d when the end is
  /// nearer): marched in steps below limit, then bisected.
  double chord_position(double s, double limit) const { return band_chord_position(s, limit, lo_, hi_); }

  /// The same for the band between offsets lo and hi.
  double band_chord_position(double s, double limit, double lo_edge, double hi_edge) const {
    return march(s, path_.length(), limit, [&](double a, double b) { return band_chord(a, b, lo_edge, hi_edge); });
  }

  /// The largest t in (s, end] with measure(s, t) <= limit (end when it
  /// never exceeds it): marched in steps of limit/16, then bisected.
  template <class Measure>
  double march(double s, double end, double limit, const Measure& measure) const {
    const double step = limit / 16;
    double ok = s;
    while (ok < end) {
      const double next = std::min(end, ok + step);
      if (measure(s, next) > limit) {
        double lo = ok, hi = next;
        for (int i = 0; i < 50; ++i) {
          const double mid = (lo + hi) / 2;
          (measure(s, mid) > limit ? hi : lo) = mid;
        }
        return lo;
      }
      ok = next;
    }
    return end;
  }

  /// The least s whose traversal covers the end line: chord to D(d) <= f/2.
  double end_cover_position() const {
    const double d = path_.length(), limit = f_ / 2 * (1 - kChordMargin), step = limit / 16;
    double ok = d;
    while (ok > 0) {
      const double next = std::max(0.0, ok - step);
      if (chord(d, next) > limit) {
        double lo = next, hi = ok;
        for (int i = 0; i < 50; ++i) {
          const double mid = (lo + hi) / 2;
          (chord(d, mid) > limit ? lo : hi) = mid;
        }
        return hi;
      }
      ok = next;
    }
    return 0;
  }

  /// How far apart the traversal lines at s and t are, measured at the
  /// band's two edges across their mean direction (the spacing when they
  /// are parallel; the outer chord on an arc): the f-wide strips along the
  /// two leave nothing between them when this is at most f.
  double strip_separation(double s, double t) const {
    const XY a = path_.tangent(s), b = path_.tangent(t);
    XY mean{a.x + b.x, a.y + b.y};
    const double norm = std::hypot(mean.x, mean.y);
    if (norm < 1e-9) return kInfinity;  // opposite directions
    mean = {mean.x / norm, mean.y / norm};
    double out = 0;
    for (const double offset : {lo_, hi_}) {
      const XY p = path_.point(s, offset), q = path_.point(t, offset);
      out = std::max(out, std::abs((q.x - p.x) * mean.x + (q.y - p.y) * mean.y));
    }
    return out;
  }

  /// Every arc of [a, b] keeps a radius of at least f/2 at this offset.
  bool offset_allowed(double a, double b, double offset) const {
    const double lo = std::min(a, b), hi = std::max(a, b);
    for (const auto& piece : path_.pieces()) {
      if (!piece.arc || piece.s0 + piece.length < lo || piece.s0 > hi) continue;
      if (piece.radius - piece.sign * offset < f_ / 2 - tolerance::kSearchScoreSlack) return false;
    }
    return true;
  }

  const FloatPath& path() const { return path_; }

 private:
  const FloatPath& path_;
  double lo_, hi_, f_;
};

/// Whether a point lies behind the traversal line at arc length `next` by
/// more than half a footprint (beyond reach of every later leg of a route
/// that only moves forward along the path).
class BehindTest {
 public:
  BehindTest(const FloatPath& path, double next, double f)
      : p_(path.point(next, 0)), t_(path.tangent(next)), piece_(path.pieces()[path.piece_at(next)]), reach_(f / 2 + 1) {}

  bool operator()(const XY& x) const {
    const double along = (x.x - p_.x) * t_.x + (x.y - p_.y) * t_.y;
    if (along < -reach_) return true;
    if (!piece_.arc) return false;
    const double cx = x.x - piece_.center.x, cy = x.y - piece_.center.y;
    return cx * (p_.x - piece_.center.x) + cy * (p_.y - piece_.center.y) < 0 && std::hypot(cx, cy) > reach_;
  }

 private:
  XY p_, t_;
  const FloatPiece& piece_;
  double reach_;
};

/// A route prefix: stops (arc length, offset index) and its cover state.
struct Node {
  std::vector<std::pair<double, std::size_t>> stops;
  CoverState state;
  double max_ratio = 0;       ///< sup D/e over covered samples
  std::size_t cursor = 0;     ///< position in by_expiry() of the first uncovered sample
  std::size_t lost_cursor = 0;  ///< timely_area: by_expiry() prefix already counted
  double timely = 0;          ///< area mapped in time (timely_area)
  double lost = 0;            ///< area certainly not mapped in time (timely_area)
  double covered_area = 0;    ///< area of the covered samples
  double score = 0;           ///< lower is better
  bool terminal = false;
  bool block_back = false;    ///< ends with a lane block back at its start (none follows)
};

/// A child before it is materialised: its parent, its new stops (the last
/// one at arc length s and offset index `offset`), what it covers first and
/// its figures.
struct Child {
  std::size_t parent;
  std::vector<std::pair<double, std::size_t>> stops;
  double s;
  std::size_t offset;
  std::vector<std::pair<std::size_t, float>> covered;
  double flown, max_ratio, timely, lost, covered_area;
  std::size_t cursor, lost_cursor;
  double score;
  bool terminal;
  bool block_back = false;
};

class Search {
 public:
  Search(const CoverModel& model, const Scenario& scenario, const RouteSearchOptions& options)
      : model_(model),
        scenario_(scenario),
        options_(options),
        geometry_(model),
        marks_(model.samples().size(), 0) {
    for (const auto& q : options_.offsets) offsets_.push_back(q.convert_to<double>());
    w_ = scenario.w.convert_to<double>();
    extreme_ = Rational((scenario.w - scenario.f) / 2).convert_to<double>();
    end_cover_ = geometry_.end_cover_position();
    t_end_ = model.t0() + model.path().length() / model.v_gv();
    for (const auto& s : model.samples()) total_area_ += s.weight;
    for (const auto& piece : model.path().pieces()) junctions_.push_back(piece.s0);
    build_reference();
    build_sweep_bound();
  }

  std::vector<SearchedRoute> run() {
    std::vector<Node> beam = initial_nodes();
    std::vector<Node> finished;
    while (!beam.empty()) {
      std::vector<Child> children;
      for (std::size_t i = 0; i < beam.size(); ++i) expand(beam, i, children, finished_bound(finished));
      // Best first; at most two children per (position, offset) key.
      std::sort(children.begin(), children.end(), [](const Child& a, const Child& b) { return a.score < b.score; });
      std::map<std::pair<long, std::size_t>, int> seen;
      std::vector<Node> next;
      for (auto& child : children) {
        if (!std::isfinite(child.score) && options_.objective == SearchObjective::least_speed) break;
        const auto key = std::make_pair(std::lround(child.s), child.offset);
        if (++seen[key] > 2) continue;
        Node node = materialise(beam[child.parent], child);
        if (node.terminal) {
          finished.push_back(std::move(node));
          continue;
        }
        if (next.size() < options_.beam_width) next.push_back(std::move(node));
        if (next.size() >= options_.beam_width && finished.size() >= options_.keep) break;
      }
      beam = std::move(next);
    }
    std::sort(finished.begin(), finished.end(), [](const Node& a, const Node& b) { return a.score < b.score; });
    std::vector<SearchedRoute> out;
    for (auto& node : finished) {
      if (out.size() >= options_.keep) break;
      if (options_.objective == SearchObjective::least_speed && !std::isfinite(node.score)) continue;
      out.push_back(to_route(node));
    }
    return out;
  }

 private:
  /// The reference's length flown as a function of area covered, and the
  /// checkpoints (area of A(s), expiry) the projection looks at.
  void build_reference() {
    CoverState state = model_.empty_state();
    double covered = 0;
    reference_.push_back({0.0, 0.0});
    for (const auto& leg : options_.reference) {
      const auto fresh = model_.newly_covered(state, {leg});
      for (const auto& [k, d] : fresh) {
        state.distance[k] = d;
        covered += model_.samples()[k].weight;
      }
      state.flown += leg.length;
      state.started = true;
      reference_.push_back({covered, state.flown});
    }
    const auto& order = model_.by_expiry();
    double area = 0;
    const double step = model_.f() / 4;
    double next_expiry = model_.t0() + step / model_.v_gv();
    for (std::size_t j = 0; j < order.size(); ++j) {
      const Sample& sample = model_.samples()[order[j]];
      while (sample.expiry > next_expiry) {
        checkpoints_.push_back({area, next_expiry});
        next_expiry += step / model_.v_gv();
      }
      area += sample.weight;
    }
    checkpoints_.push_back({area, t_end_});
  }

  /// timely_area: suffix maxima over the checkpoints of A(T) - f v T, for
  /// the future-loss bound of sweep_bound_loss.
  void build_sweep_bound() {
    const double rate = model_.f() * options_.v_uav;
    sweep_suffix_max_.assign(checkpoints_.size() + 1, -kInfinity);
    for (std::size_t i = checkpoints_.size(); i-- > 0;) {
      const auto& [area, expiry] = checkpoints_[i];
      sweep_suffix_max_[i] = std::max(sweep_suffix_max_[i + 1], area - rate * expiry);
    }
  }

  /// timely_area: area a prefix will certainly map late or never, beyond
  /// what it has already lost or given up. A footprint sweeps at most f per
  /// metre, so from the prefix's time `now` to T it maps at most f v (T -
  /// now) of the area not yet counted that expires by T; every counted
  /// sample (mapped in time, lost or given up: `counted` in all) expires
  /// before T_front, the deadline's time at a footprint past the last
  /// traversal, so for T >= T_front the uncounted area expiring by T is
  /// A(T) - counted (see given_up_area for what it gains).
  double sweep_bound_loss(double flown, double next, double counted) const {
    const double t_front = model_.t0() + (next + model_.f()) / model_.v_gv();
    const auto it = std::lower_bound(checkpoints_.begin(), checkpoints_.end(), t_front,
                                     [](const std::pair<double, double>& c, double t) { return c.second < t; });
    const double best = sweep_suffix_max_[static_cast<std::size_t>(it - checkpoints_.begin())];
    return std::max(0.0, best + model_.f() * flown - counted);
  }

  /// Reference length flown when it has covered `area` (linear between legs;
  /// beyond its end, at f per metre).
  double reference_length(double area) const {
    if (reference_.size() < 2) return area / model_.f();
    auto it = std::lower_bound(reference_.begin(), reference_.end(), area,
                               [](const std::pair<double, double>& p, double a) { return p.first < a; });
    if (it == reference_.end()) return reference_.back().second + (area - reference_.back().first) / model_.f();
    if (it == reference_.begin()) return it->second;
    const auto& [a1, l1] = *it;
    const auto& [a0, l0] = *(it - 1);
    return a1 > a0 ? l0 + (l1 - l0) * (area - a0) / (a1 - a0) : l1;
  }

  /// The speed a prefix would need if it went on like the reference.
  double projected_speed(double flown, double covered_area) const {
    const double base = reference_length(covered_area);
    double worst = 0;
    for (const auto& [area, expiry] : checkpoints_) {
      if (area <= covered_area) continue;
      worst = std::max(worst, (flown + reference_length(area) - base) / expiry);
    }
    return worst;
  }

  double finished_bound(const std::vector<Node>& finished) const {
    if (options_.objective != SearchObjective::least_speed || finished.size() < options_.keep) return kInfinity;
    double worst = 0;
    std::vector<double> scores;
    for (const auto& n : finished) scores.push_back(n.score);
    std::sort(scores.begin(), scores.end());
    worst = scores[options_.keep - 1];
    return worst;
  }

  std::vector<Node> initial_nodes() {
    std::vector<Node> out;
    const double half = model_.f() / 2 * (1 - kChordMargin);
    std::vector<double> starts = {geometry_.chord_position(0, half), 0.0};
    const double a_max = offsets_.back();
    for (const double s0 : starts) {
      for (std::size_t from = 0; from < offsets_.size(); ++from) {
        // The first traversal starts at an edge offset.
        if (offsets_[from] != a_max && offsets_[from] != offsets_.front()) continue;
        for (std::size_t to = 0; to < offsets_.size(); ++to) {
          if (to == from) continue;
          Node root;
          root.state = model_.empty_state();
          root.stops = {{s0, from}};
          Child child = evaluate(root, 0, s0, to, /*across_only=*/true);
          out.push_back(materialise(root, child));
        }
      }
    }
    std::sort(out.begin(), out.end(), [](const Node& a, const Node& b) { return a.score < b.score; });
    if (out.size() > options_.beam_width) out.resize(options_.beam_width);
    return out;
  }

  /// The extreme offset index across from `at` (at an extreme).
  std::size_t opposite(std::size_t at) const { return at == 0 ? offsets_.size() - 1 : 0; }

  /// Where the node's last move was a full traversal to an extreme offset on
  /// an arc, the next full traversal back may lie further than the chord
  /// rule puts it: the move along that edge between the two maps the f-wide
  /// band there itself (an outer transfer), so their strips need only meet
  /// inside it. On r600 that is the chord at 700 m from the centre instead
  /// of 800 m: 0.1430 rad instead of 0.1251 (0.1405 with the margin below).
  /// Only on one arc (across a junction the two lines' separation is not
  /// the end-to-end chord's), measured f/8 inside the band (a gap of 0.001
  /// m^2 on the band's inner boundary appeared on spiral without it). -1
  /// when none applies (options_.transfer_chords off).
  double transfer_chord_position(const Node& node) const {
    if (!options_.transfer_chords || node.stops.size() < 2) return -1;
    const auto [s, at] = node.stops.back();
    const auto [s_from, from] = node.stops[node.stops.size() - 2];
    const bool extreme = at == 0 || at == offsets_.size() - 1;
    if (!extreme || s_from != s || from != opposite(at)) return -1;
    const FloatPath& path = model_.path();
    const std::size_t piece = path.piece_at(s);
    if (!path.pieces()[piece].arc) return -1;
    const double f = model_.f(), inside = f * 7 / 8;
    const double lo = model_.lo() + (at == 0 ? inside : 0), hi = model_.hi() - (at == 0 ? 0 : inside);
    const double next = geometry_.band_chord_position(s, f * (1 - kChordMargin), lo, hi);
    return path.piece_at(next) == piece && next < path.pieces()[piece].s0 + path.pieces()[piece].length ? next : -1;
  }

  void expand(const std::vector<Node>& beam, std::size_t index, std::vector<Child>& children, double bound) {
    const Node& node = beam[index];
    const double s = node.stops.back().first;
    const std::size_t at = node.stops.back().second;
    const double f = model_.f();
    std::vector<double> positions;
    std::vector<double> factors = options_.spacing_factors;
    if (options_.objective == SearchObjective::timely_area) {
      factors.insert(factors.end(), options_.skip_factors.begin(), options_.skip_factors.end());
    }
    for (const double c : factors) positions.push_back(geometry_.chord_position(s, c * f * (1 - kChordMargin)));
    const double reach = positions.front();
    const double transfer_chord = transfer_chord_position(node);
    if (transfer_chord > s) positions.push_back(transfer_chord);
    for (const double j : junctions_) {
      if (j > s + tolerance::kSearchPositionMeters && j < reach - tolerance::kSearchPositionMeters) positions.push_back(j);
    }
    // Junctions beyond the chord rule's reach whose strip meets this one's:
    // where arcs of radius w/2 alternate (worst_alternating_chord), the
    // lines at every other junction are parallel and 17 * 144/145 apart,
    // but the one between meets both at the inner point, so the chord rule
    // (end to end) stops at every junction, twice the length.
    for (const double j : junctions_) {
      if (!options_.junction_skips) break;
      if (j < reach + tolerance::kSearchPositionMeters || j > s + kJunctionReach * f) continue;
      if (geometry_.strip_separation(s, j) <= f * (1 - kChordMargin)) positions.push_back(j);
    }
    if (end_cover_ > s + tolerance::kSearchPositionMeters && end_cover_ <= reach) positions.push_back(end_cover_);
    std::sort(positions.begin(), positions.end());
    positions.erase(std::unique(positions.begin(), positions.end(),
                                [](double a, double b) { return std::abs(a - b) < tolerance::kSearchPositionMeters; }),
                    positions.end());
    for (const double next : positions) {
      if (next <= s + tolerance::kSearchPositionMeters) continue;
      if (!geometry_.offset_allowed(s, next, offsets_[at])) continue;
      // Beyond the chord rule's reach only a full traversal back follows.
      const bool full_only = next > reach + tolerance::kSearchPositionMeters && std::abs(next - transfer_chord) < tolerance::kSearchPositionMeters;
      for (std::size_t to = 0; to < offsets_.size(); ++to) {
        if (to == at) continue;
        if (full_only && to != opposite(at)) continue;
        Child child = evaluate(node, index, next, to, false);
        if (options_.objective == SearchObjective::least_speed && child.score >= bound) continue;
        children.push_back(std::move(child));
      }
    }
    expand_lane_blocks(node, index, children, bound);
    expand_band_blocks(node, index, children, bound);
  }

  /// Whether [a, b] meets an arc of radius at most the lane-block limit.
  bool tight_arc_between(double a, double b) const {
    for (const auto& piece : model_.path().pieces()) {
      if (!piece.arc || piece.s0 + piece.length <= a || piece.s0 >= b) continue;
      if (piece.radius <= options_.lane_block_max_radius) return true;
    }
    return false;
  }

  /// Lane blocks from the node's last stop (s, b): lanes at b, b +- f, ...
  /// (k of them, toward the other side), alternately forward to s + L and
  /// back to s, each joined to the next by a step across; a block with an
  /// even count ends back at s, and then either stays there (the search
  /// goes on from s, traversals covering what the lanes left) or flies its
  /// last lane forward again to s + L (a transit, cheap when that lane is
  /// the inner one of a tight arc).
  void expand_lane_blocks(const Node& node, std::size_t index, std::vector<Child>& children, double bound) {
    if (options_.lane_block_lengths.empty() || node.block_back) return;
    const double s = node.stops.back().first, d = model_.path().length();
    const std::size_t at = node.stops.back().second;
    const double f = model_.f();
    for (const double factor : options_.lane_block_lengths) {
      const double end = std::min(d, s + factor * f);
      if (end <= s + f / 2) continue;
      if (!tight_arc_between(s, end)) continue;
      for (const int direction : {-1, 1}) {
        std::vector<std::pair<double, std::size_t>> stops;
        std::size_t lane = at;
        double here = s;
        for (int k = 1;; ++k) {
          if (!geometry_.offset_allowed(s, end, offsets_[lane])) break;
          const double there = here == s ? end : s;
          stops.push_back({there, lane});
          here = there;
          if (k >= 2) {
            std::vector<std::pair<double, std::size_t>> block = stops;
            if (here == s) {
              auto closed = block;
              closed.push_back({end, lane});
              push_child(evaluate_stops(node, index, std::move(closed)), children, bound);
            }
            Child back = evaluate_stops(node, index, std::move(block));
            back.block_back = here == s;
            push_child(std::move(back), children, bound);
          }
          const long next_lane = static_cast<long>(lane) + direction;
          if (next_lane < 0 || next_lane >= static_cast<long>(offsets_.size())) break;
          lane = static_cast<std::size_t>(next_lane);
          stops.push_back({here, lane});
        }
      }
    }
  }

  /// Band-then-lanes blocks from the node's last stop (s, b): traversals
  /// across the band of offsets b, b +- f (a zigzag, each next one at outer
  /// chord f on the band's edges) forward until s + L, then lanes over the
  /// rest of the width toward the other side, back to s and forward again:
  /// the band's points ahead are covered on the way out, the lanes' on the
  /// way back (on a tight arc the outer band costs least as traversals, the
  /// inner as lanes, or the other way round).
  void expand_band_blocks(const Node& node, std::size_t index, std::vector<Child>& children, double bound) {
    if (options_.lane_block_lengths.empty() || node.block_back) return;
    const double s = node.stops.back().first, d = model_.path().length();
    const std::size_t at = node.stops.back().second;
    const double f = model_.f();
    const long n = static_cast<long>(offsets_.size());
    for (const int direction : {-1, 1}) {
      const long far = static_cast<long>(at) + direction;  // the band's other edge
      const long first_lane = far + direction;
      if (far < 0 || far >= n || first_lane < 0 || first_lane >= n) continue;
      const double b0 = offsets_[at], b1 = offsets_[far];
      const double lo_edge = std::min(b0, b1) - f / 2, hi_edge = std::max(b0, b1) + f / 2;
      for (const double factor : options_.lane_block_lengths) {
        const double target = std::min(d, s + factor * f);
        if (target <= s + f / 2 || !tight_arc_between(s, target)) continue;
        std::vector<std::pair<double, std::size_t>> stops;
        double here = s;
        std::size_t side = at;
        bool ok = true;
        while (here < target - 1e-6) {
          const double next = std::min(target, geometry_.band_chord_position(here, f * (1 - kChordMargin), lo_edge, hi_edge));
          if (next <= here + 1e-6 || !geometry_.offset_allowed(here, next, offsets_[side])) {
            ok = false;
            break;
          }
          stops.push_back({next, side});
          side = side == at ? static_cast<std::size_t>(far) : at;
          stops.push_back({next, side});
          here = next;
        }
        if (!ok) continue;
        // Lanes over the rest, back to s first.
        double lane_at = here;
        for (long lane = first_lane; lane >= 0 && lane < n; lane += direction) {
          if (!geometry_.offset_allowed(s, here, offsets_[lane])) {
            ok = false;
            break;
          }
          stops.push_back({lane_at, static_cast<std::size_t>(lane)});
          lane_at = lane_at == here ? s : here;
          stops.push_back({lane_at, static_cast<std::size_t>(lane)});
        }
        if (!ok) continue;
        if (lane_at != here) stops.push_back({here, stops.back().second});  // back at s: fly on to the block's end
        push_child(evaluate_stops(node, index, std::move(stops)), children, bound);
      }
    }
  }

  void push_child(Child child, std::vector<Child>& children, double bound) {
    if (options_.objective == SearchObjective::least_speed && child.score >= bound) return;
    children.push_back(std::move(child));
  }

  /// The child that flies along to `next` and across to offset `to`.
  Child evaluate(const Node& node, std::size_t index, double next, std::size_t to, bool across_only) {
    const std::size_t at = node.stops.back().second;
    std::vector<std::pair<double, std::size_t>> stops;
    if (!across_only) stops.push_back({next, at});
    stops.push_back({next, to});
    return evaluate_stops(node, index, std::move(stops));
  }

  /// The child that flies through `stops` (each sharing its position or
  /// its offset with the one before).
  Child evaluate_stops(const Node& node, std::size_t index, std::vector<std::pair<double, std::size_t>> stops) {
    std::vector<FloatLeg> legs;
    const FloatPath& path = model_.path();
    auto [s, at] = node.stops.back();
    for (const auto& [t, to] : stops) {
      if (t != s) {
        for (const auto& leg : float_along(path, s, t, offsets_[at])) legs.push_back(leg);
      }
      if (to != at) {
        // As with_outer_edge_extensions flies them: out beyond an extreme
        // end and back.
        const double a0 = offsets_[at], a1 = offsets_[to];
        const double e0 = outer_extension(t, a0), e1 = outer_extension(t, a1);
        if (e0 != 0) legs.push_back(line_leg(path.point(t, a0), path.point(t, a0 + e0)));
        legs.push_back(line_leg(path.point(t, a0 + e0), path.point(t, a1 + e1)));
        if (e1 != 0) legs.push_back(line_leg(path.point(t, a1 + e1), path.point(t, a1)));
      }
      s = t;
      at = to;
    }
    const double next = s;
    const std::size_t to = at;
    Child child{index, std::move(stops), next, to, model_.newly_covered(node.state, legs), node.state.flown, node.max_ratio,
                node.timely, node.lost, node.covered_area, node.cursor, node.lost_cursor, 0, false};
    for (const auto& leg : legs) child.flown += leg.length;
    const auto& samples = model_.samples();
    const double v = options_.v_uav;
    for (const auto& [k, d] : child.covered) {
      marks_[k] = 1;
      child.max_ratio = std::max(child.max_ratio, d / samples[k].expiry);
      child.covered_area += samples[k].weight;
      if (options_.objective == SearchObjective::timely_area) {
        if (d <= v * samples[k].expiry) {
          child.timely += samples[k].weight;
        } else if (v * samples[k].expiry >= node.state.flown) {
          child.lost += samples[k].weight;  // mapped late, not yet counted as lost
        }
      }
    }
    const auto& order = model_.by_expiry();
    const auto covered = [&](std::size_t k) { return node.state.distance[k] != CoverModel::kNever || marks_[k]; };
    while (child.cursor < order.size() && covered(order[child.cursor])) ++child.cursor;
    const double least_uncovered = child.cursor < order.size() ? samples[order[child.cursor]].expiry : kInfinity;
    // An uncovered sample behind the new traversal line by more than half a
    // footprint can only be mapped by flying back: the search never does.
    const BehindTest behind(path, next, model_.f());
    bool hopeless = false;
    const double limit = model_.t0() + next / model_.v_gv();
    for (std::size_t j = child.cursor; j < order.size() && samples[order[j]].expiry <= limit; ++j) {
      const std::size_t k = order[j];
      if (!covered(k) && behind(samples[k].point)) {
        hopeless = true;
        break;
      }
    }
    double given_up = 0;
    if (options_.objective == SearchObjective::timely_area) {
      // Uncovered samples expiring before flown / v can only be mapped late.
      while (child.lost_cursor < order.size() && v * samples[order[child.lost_cursor]].expiry < child.flown) {
        const std::size_t k = order[child.lost_cursor];
        if (!covered(k)) child.lost += samples[k].weight;
        ++child.lost_cursor;
      }
      if (hopeless) given_up = given_up_area(node.state, child, next, behind);
    }
    for (const auto& [k, d] : child.covered) marks_[k] = 0;
    child.terminal = next >= end_cover_ - tolerance::kSearchPositionMeters;
    if (options_.objective == SearchObjective::least_speed) {
      // The lower bound decides once the UAV runs late; before that, the
      // work still to do at full efficiency (f per metre) ranks prefixes.
      const double projected = projected_speed(child.flown, child.covered_area);
      child.score = hopeless ? kInfinity : std::max({child.max_ratio, child.flown / least_uncovered, projected});
      if (child.terminal && child.cursor < order.size()) child.score = kInfinity;
    } else {
      // An upper bound on the area the route can still map in time (lower
      // scores are better).
      const double counted = child.timely + child.lost + given_up;
      const double future = sweep_bound_loss(child.flown, next, counted);
      child.score = -(total_area_ - child.lost - given_up - future) - 1e-6 * child.timely;
      if (child.terminal) child.score = -child.timely;
    }
    return child;
  }

  /// timely_area: the area of the samples not yet expired at the child's
  /// time, not covered, and behind its last traversal (the search never
  /// flies back, so they are lost too, though `lost` counts them only once
  /// they expire). Not accumulated: recounted per child over the stations
  /// from the deadline's position at that time to the traversal. Without it
  /// a prefix that skips a strip looks free until the strip expires; without
  /// sweep_bound_loss one that falls behind looks free until what it cannot
  /// reach expires. Neither alone helps: on a quarter circle of radius 1000
  /// at 15 m/s each alone certifies 72.1 %, both 75.5 % (beam width 64) (r1000: 70.7 %, both
  /// 73.3 %). Call with marks_ still set for the child's newly covered
  /// samples.
  double given_up_area(const CoverState& parent_state, const Child& child, double next, const BehindTest& behind) const {
    const auto& samples = model_.samples();
    const std::size_t per = model_.per_station();
    const double v = options_.v_uav, hs = model_.station_spacing();
    // A sample's expiry is at most t0 + (its station's arc length) / v_gv.
    const double deadline_at = (child.flown / v - model_.t0()) * model_.v_gv();
    const std::size_t last = std::min(samples.size() / per, static_cast<std::size_t>(next / hs) + 1);
    // (Compared as doubles first: at a tiny v_uav the deadline is far beyond
    // the path, and no size_t holds its station.)
    if (!(deadline_at / hs < static_cast<double>(last))) return 0;
    const std::size_t first = deadline_at <= hs ? 0 : static_cast<std::size_t>(deadline_at / hs) - 1;
    const auto& parent = parent_state.distance;
    double out = 0;
    for (std::size_t i = first; i < last; ++i) {
      for (std::size_t k = i * per; k < (i + 1) * per; ++k) {
        if (parent[k] != CoverModel::kNever || marks_[k] || v * samples[k].expiry < child.flown) continue;
        if (behind(samples[k].point)) out += samples[k].weight;
      }
    }
    return out;
  }

  /// The signed outer-edge extension of a traversal end at offset a and
  /// arc length s (0 unless a is an extreme offset), memoised per cm.
  double outer_extension(double s, double a) {
    if (!options_.junction_skips || (a != extreme_ && a != -extreme_)) return 0;
    const int side = a > 0 ? 1 : -1;
    const long long key = std::llround(s * 100) * 2 + (side > 0);
    const auto it = overhangs_.find(key);
    if (it != overhangs_.end()) return side * it->second;
    const double e = outer_overhang(model_.path(), s, side, w_, model_.f());
    overhangs_.emplace(key, e);
    return side * e;
  }

  Node materialise(const Node& parent, const Child& child) {
    Node out;
    out.stops = parent.stops;
    for (const auto& stop : child.stops) {
      if (out.stops.back() != stop) out.stops.push_back(stop);
    }
    out.state = parent.state;
    for (const auto& [k, d] : child.covered) out.state.distance[k] = d;
    out.state.flown = child.flown;
    out.state.started = true;
    out.max_ratio = child.max_ratio;
    out.cursor = child.cursor;
    out.lost_cursor = child.lost_cursor;
    out.timely = child.timely;
    out.lost = child.lost;
    out.covered_area = child.covered_area;
    out.score = child.score;
    out.terminal = child.terminal;
    out.block_back = child.block_back;
    return out;
  }

  SearchedRoute to_route(const Node& node) const {
    SearchedRoute out;
    for (const auto& [s, offset] : node.stops) {
      out.route.stops.push_back(route_stop(scenario_.path, model_.path(), s, options_.offsets[offset]));
    }
    out.least_speed = node.cursor < model_.by_expiry().size() ? kInfinity : node.max_ratio;
    out.timely_area = node.timely;
    out.length = node.state.flown;
    return out;
  }

  const CoverModel& model_;
  const Scenario& scenario_;
  RouteSearchOptions options_;
  SearchGeometry geometry_;
  std::vector<double> offsets_;
  std::vector<double> junctions_;
  std::vector<char> marks_;
  double end_cover_ = 0;
  double t_end_ = 0;
  std::vector<std::pair<double, double>> reference_;    // (area covered, length flown)
  std::vector<std::pair<double, double>> checkpoints_;  // (area of A(s), expiry)
  std::vector<double> sweep_suffix_max_;                 // timely_area: see build_sweep_bound
  double total_area_ = 0;
  double w_ = 0, extreme_ = 0;                      // the corridor's width, +-(w - f)/2
  std::unordered_map<long long, double> overhangs_;  // outer_overhang per (cm, side)
};

}  // namespace

std::vector<Rational> default_offsets(const Scenario& scenario, bool half_steps) {
  const Rational a = (scenario.w - scenario.f) / 2;
  const Rational step = half_steps ? scenario.f / 2 : scenario.f;
  std::vector<Rational> out;
  for (Rational x = -a; x < a; x += step) out.push_back(x);
  out.push_back(a);
  return out;
}

std::vector<SearchedRoute> search_routes(const CoverModel& model, const Scenario& scenario,
                                         const RouteSearchOptions& options) {
  return Search(model, scenario, options).run();
}

namespace {

std::vector<double> conformal_positions(const CoverModel& model, bool junctions) {
  const SearchGeometry geometry(model);
  const double f = model.f(), end_cover = geometry.end_cover_position();
  std::vector<double> breaks;
  const auto& pieces = model.path().pieces();
  for (std::size_t i = 1; i < pieces.size(); ++i) {
    if (junctions && (pieces[i - 1].arc || pieces[i].arc)) breaks.push_back(pieces[i].s0);
  }
  std::vector<double> positions = {geometry.chord_position(0, f / 2 * (1 - kChordMargin))};
  while (positions.back() < end_cover - tolerance::kSearchPositionMeters) {
    double next = geometry.chord_position(positions.back(), f * (1 - kChordMargin));
    for (const double b : breaks) {
      if (b > positions.back() + tolerance::kSearchPositionMeters && b < next) next = b;
    }
    positions.push_back(std::min(next, std::max(end_cover, positions.back() + 1e-3)));
  }
  return positions;
}

}  // namespace

Route conformal_route(const CoverModel& model, const Scenario& scenario, bool junctions) {
  const std::vector<double> positions = conformal_positions(model, junctions);
  const Rational a = (scenario.w - scenario.f) / 2;
  Route out;
  Rational side = scenario.start_side == Side::right ? -a : a;
  for (std::size_t k = 0; k < positions.size(); ++k) {
    out.stops.push_back(route_stop(scenario.path, model.path(), positions[k], side));
    side = -side;
    out.stops.push_back(route_stop(scenario.path, model.path(), positions[k], side));
  }
  return out;
}

Route comb_route(const CoverModel& model, const Scenario& scenario, bool junctions, const std::vector<CombPiece>& pieces) {
  const std::vector<double> positions = conformal_positions(model, junctions);
  const Path& path = scenario.path;
  Route out;
  std::vector<std::size_t> inward_count(path.piece_count(), 0);
  Rational at = 0;
  for (std::size_t k = 0; k < positions.size(); ++k) {
    const RouteStop here = route_stop(path, model.path(), positions[k], at);
    const std::size_t i = here.at.piece;
    const CombPiece& piece = pieces.at(i);
    // On an arc, +1 when its inner side is to the left.
    const int inner_sign = !path.is_arc(i) ? 0 : (path.arc(i).turn == Turn::left ? 1 : -1);
    if (k == 0) {
      if (inner_sign != 0) {
        at = -inner_sign * piece.outer_reach;
      } else {
        at = scenario.start_side == Side::right ? Rational(-piece.outer_reach) : piece.outer_reach;
      }
    }
    Rational to;
    if (inner_sign == 0) {
      to = at <= 0 ? piece.outer_reach : Rational(-piece.outer_reach);
    } else if (inner_sign * at < 0) {
      const bool deep = inward_count[i]++ % piece.period == 0;
      to = inner_sign * (deep ? piece.inner_reach : piece.partial_reach);
    } else {
      to = -inner_sign * piece.outer_reach;
    }
    if (to == at) continue;  // nothing to fly across here
    RouteStop from = here;
    from.offset = at;
    if (out.stops.empty() || !(out.stops.back().at == from.at && out.stops.back().offset == from.offset)) out.stops.push_back(from);
    RouteStop end = from;
    end.offset = to;
    out.stops.push_back(end);
    at = to;
  }
  return out;
}

SearchedRoute evaluate_route(const CoverModel& model, const Route& route, double v_uav) {
  CoverState state = model.empty_state();
  model.append(state, float_legs(model.path(), route));
  SearchedRoute out;
  out.route = route;
  out.least_speed = model.least_speed(state);
  out.timely_area = model.timely_area(state, v_uav);
  out.length = state.flown;
  return out;
}

}  // namespace clm::approx
