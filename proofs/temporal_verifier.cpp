#include "proofs/temporal_verifier.h"

#include "geometry/half_plane.h"
#include "geometry/swath.h"
#include "proofs/internal/timely_bounds.h"
#include "proofs/mapped_at_time.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <memory>

namespace clm {

namespace {

/// One cell of the corridor: a cell of a single piece between two path
/// parameters and two offsets, and what it showed.
struct Cell {
  std::size_t piece;
  Rational from_at;
  Rational to_at;
  OffsetBand band;
  Interval late_lo;  ///< area certainly late
  Interval late_hi;  ///< area possibly late
  std::optional<Point2> late_witness;
  /// The cell's eventually-mapped part (kept so that halves start from it).
  std::shared_ptr<const Region> eventually;
  double width() const { return late_hi.approx() - late_lo.approx(); }
};

class CellEvaluator {
 public:
  CellEvaluator(const Corridor& corridor, const Scenario& scenario, const MappedAtTime& mapped)
      : corridor_(corridor), scenario_(scenario), mapped_(mapped), t0_(scenario.f / scenario.v_gv) {}

  /// Expiry time of arc length s: t0 + s / v_gv.
  Interval expiry(const Interval& s) const { return Interval(t0_) + s / Interval(scenario_.v_gv); }

  void evaluate(Cell& c) const {
    const Path& path = corridor_.path();
    const Box box = band_box(path, c.piece, c.from_at, c.to_at, c.band);
    const Region span = sweep_of_band(path, c.piece, c.from_at, c.to_at, c.band);
    if (c.eventually) {
      // A part of a cell already evaluated: its part of the parent's.
      c.eventually = std::make_shared<const Region>(span.intersected(*c.eventually));
    } else {
      // Points of earlier pieces expire earlier: they belong to those cells.
      Region cell = span;
      std::vector<Region> earlier;
      for (std::size_t j = 0; j + 1 < c.piece; ++j) {
        if (sweep_box(path, corridor_.w(), j, 0, path.at_limit(j)).overlaps(box)) earlier.push_back(corridor_.piece_region(j));
      }
      if (!earlier.empty()) cell = cell.minus(Region::join_all(earlier));
      // Only points mapped at some time can be late; the others are gaps.
      c.eventually = std::make_shared<const Region>(cell.intersected(mapped_.eventually(box)));
    }
    const Region& eventually = *c.eventually;
    c.late_lo = c.late_hi = Interval();
    c.late_witness.reset();
    if (eventually.is_empty()) return;
    const Rational t_a = expiry(path.arc_length_at({c.piece, c.from_at})).lo_rational();
    const Rational t_b = expiry(path.arc_length_at({c.piece, c.to_at})).hi_rational();
    const auto [timely_inside, timely_outside] = timely_brackets(c.piece, box, t_a, t_b);
    const Region possibly_late = eventually.minus(timely_inside);
    c.late_hi = possibly_late.area().value();
    if (possibly_late.is_empty()) return;
    const Region certainly_late = possibly_late.minus(timely_outside);
    if (certainly_late.is_empty()) return;
    c.late_lo = certainly_late.area().value();
    c.late_witness = certainly_late.faces().front().witness;
  }

 private:
  /// e(x) near the box, for points whose first traversal line is on `piece`:
  /// t0 + (s_i + (x - P_i).T_i) / v_gv on a line, t0 + (s_i + R theta(x)) / v_gv
  /// on an arc.
  std::optional<LocalJet> expiry_jet(std::size_t piece, const Box& box) const {
    const Path& path = corridor_.path();
    const Frame& start = path.junction(piece);
    const LocalJet base = constant_jet(expiry(path.arc_length_at({piece, 0})));
    if (!path.is_arc(piece)) return base + linear_jet(box, (1 / scenario_.v_gv) * start.tangent, start.point);
    const Point2 center = path.arc_center(piece);
    const auto theta = angle_jet(box, center, start.point - center, path.arc(piece).turn == Turn::left);
    if (!theta) return std::nullopt;
    return base + Interval(path.arc(piece).radius / scenario_.v_gv) * *theta;
  }

  /// Regions inside and containing the points of the box mapped no later
  /// than they expire, for points expiring in [t_a, t_b]: legs done by t_a
  /// count whole, legs started after t_b not at all, and the others by
  /// half-plane bounds of {tau <= e} (SPEC 5: conservative brackets), or, where
  /// their cover time is not smooth on the box, by what they flew by t_a and
  /// t_b.
  std::pair<Region, Region> timely_brackets(std::size_t piece, const Box& box, const Rational& t_a,
                                            const Rational& t_b) const {
    const auto expiry_near = expiry_jet(piece, box);
    // Everything is cut to the box first: the cell lies in it, and small
    // pieces join much faster than whole swaths.
    const Region near = box_region(box);
    const Region start = mapped_.start_square().intersected(near);
    std::vector<Region> inside = {start}, outside = {start};
    for (const auto& m : mapped_.moving_legs()) {
      if (!m.box.overlaps(box) || m.start.lo_rational() >= t_b) continue;
      if (m.end.hi_rational() <= t_a) {
        inside.push_back(m.full.intersected(near));
        outside.push_back(inside.back());
        continue;
      }
      const auto bounds =
          expiry_near ? timely_bounds(m.leg, m.start, scenario_.v_uav, scenario_.f, *expiry_near, box) : std::nullopt;
      if (bounds) {
        std::vector<HalfPlane> inner, outer;
        for (const auto& b : *bounds) {
          inner.push_back(b.inner);
          outer.push_back(b.outer);
        }
        inside.push_back(m.full.intersected(clip_box(box, inner)));
        outside.push_back(m.full.intersected(clip_box(box, outer)));
      } else {
        if (auto flown = mapped_.flown_by(m, t_a, true)) inside.push_back(std::move(*flown));
        if (auto flown = mapped_.flown_by(m, t_b, false)) outside.push_back(std::move(*flown));
      }
    }
    return {Region::join_all(inside), Region::join_all(outside)};
  }

  const Corridor& corridor_;
  const Scenario& scenario_;
  const MappedAtTime& mapped_;
  Rational t0_;
};

/// Along-path length and width of a cell, for choosing how to split it.
std::pair<double, double> cell_extent(const Path& path, const Cell& c) {
  double along = (path.arc_length_at({c.piece, c.to_at}) - path.arc_length_at({c.piece, c.from_at})).approx();
  if (path.is_arc(c.piece)) {
    const auto& arc = path.arc(c.piece);
    const Rational far_offset = arc.turn == Turn::left ? -c.band.lo : c.band.hi;
    along *= ((arc.radius + far_offset) / arc.radius).convert_to<double>();
  }
  return {along, (c.band.hi - c.band.lo).convert_to<double>()};
}

/// Initial cells: every piece cut into cells of at most about f by f.
std::vector<Cell> initial_cells(const Path& path, const Rational& w, const Rational& f) {
  std::vector<Cell> out;
  const double fd = f.convert_to<double>();
  const auto bands = static_cast<long>(std::max(1.0, std::ceil(w.convert_to<double>() / fd)));
  for (std::size_t i = 0; i < path.piece_count(); ++i) {
    const double length = path.piece_length(i).approx();
    const auto parts = static_cast<long>(std::max(1.0, std::ceil(length / fd)));
    const Rational& limit = path.at_limit(i);
    for (long k = 0; k < parts; ++k) {
      for (long j = 0; j < bands; ++j) {
        const OffsetBand band{-w / 2 + w * Rational(j, bands), -w / 2 + w * Rational(j + 1, bands)};
        out.push_back({i, limit * Rational(k, parts), limit * Rational(k + 1, parts), band, {}, {}, {}, {}});
      }
    }
  }
  return out;
}

/// Splits a cell in two across its longer side; `c` keeps the first half.
Cell split(const Path& path, Cell& c) {
  Cell second = c;
  const auto [along, across] = cell_extent(path, c);
  if (along >= across) {
    const Rational mid = (c.from_at + c.to_at) / 2;
    c.to_at = mid;
    second.from_at = mid;
  } else {
    const Rational mid = (c.band.lo + c.band.hi) / 2;
    c.band.hi = mid;
    second.band.lo = mid;
  }
  return second;
}

/// Cells refined per round.
constexpr std::size_t kBatch = 16;

/// Evaluates cells[i] for every i in `which`. One thread: evaluating cells
/// concurrently (each writing only its own Cell, sharing the swaths and
/// the parent's region read-only) crashed inside CGAL's overlay sweep
/// (`clm min-speed data/r200.json --planner clm`, 3 of 3 runs), so the
/// shared regions are not safe to read from two threads.
void evaluate_all(const CellEvaluator& evaluator, std::vector<Cell>& cells, const std::vector<std::size_t>& which) {
  for (const std::size_t i : which) evaluator.evaluate(cells[i]);
}

Interval sum_of(const std::vector<Cell>& cells, bool upper) {
  Interval total;
  for (const auto& c : cells) total += upper ? c.late_hi : c.late_lo;
  return total;
}

}  // namespace

TemporalResult verify_temporal(const Corridor& corridor, const Plan& plan, const Scenario& scenario,
                               const SpatialResult& spatial, const TemporalOptions& options) {
  TemporalResult out;
  if (spatial.gap_free == Certainty::undecided) {
    out.reason = "spatial part undecided: " + spatial.reason;
    return out;
  }
  std::optional<MappedAtTime> mapped;
  try {
    mapped.emplace(plan, scenario);
  } catch (const UnrepresentableSwath& e) {
    out.reason = std::string("swath not exactly representable: ") + e.what();
    return out;
  }
  const CellEvaluator evaluator(corridor, scenario, *mapped);
  std::vector<Cell> cells = initial_cells(corridor.path(), corridor.w(), scenario.f);
  for (auto& c : cells) evaluator.evaluate(c);
  out.cell_evaluations = cells.size();

  const Interval corridor_area = corridor.region().area().value();
  const double tol_area = options.tolerance_percent.convert_to<double>() / 100 * corridor_area.approx();
  // Refine where the late area is least known, a fixed batch of the widest
  // cells at a time, until every cell is decided and the coverage enclosure
  // is narrow enough.
  while (out.cell_evaluations + 2 <= options.max_cell_evaluations) {
    const bool any_failed = std::any_of(cells.begin(), cells.end(), [](const Cell& c) { return c.late_witness.has_value(); });
    const double width = sum_of(cells, true).approx() - sum_of(cells, false).approx();
    if (any_failed && (width <= tol_area || options.status_only)) break;  // failure certain, percent narrow enough
    const std::size_t batch = std::min(kBatch, (options.max_cell_evaluations - out.cell_evaluations) / 2);
    std::vector<std::size_t> order(cells.size());
    std::iota(order.begin(), order.end(), 0);
    const std::size_t picked = std::min(batch, order.size());
    std::partial_sort(order.begin(), order.begin() + static_cast<long>(picked), order.end(),
                      [&](std::size_t a, std::size_t b) { return cells[a].width() > cells[b].width(); });
    std::vector<std::size_t> targets;
    for (std::size_t k = 0; k < picked && cells[order[k]].width() > 0; ++k) targets.push_back(order[k]);
    if (targets.empty()) break;  // every cell decided exactly
    const std::size_t first_new = cells.size();
    for (const std::size_t i : targets) cells.push_back(split(corridor.path(), cells[i]));
    targets.resize(targets.size() * 2);
    std::iota(targets.begin() + static_cast<long>(targets.size() / 2), targets.end(), first_new);
    evaluate_all(evaluator, cells, targets);
    out.cell_evaluations += targets.size();
  }

  out.never_area = spatial.gap_area;
  out.late_area = hull(sum_of(cells, false), sum_of(cells, true));
  const Interval failed = out.never_area + out.late_area;
  out.coverage_percent = Interval(Rational(100)) * (Interval(Rational(1)) - failed / corridor_area);

  const bool any_possibly_late = std::any_of(cells.begin(), cells.end(), [](const Cell& c) { return c.late_hi.hi_rational() > 0; });
  const auto first_late = std::find_if(cells.begin(), cells.end(), [](const Cell& c) { return c.late_witness.has_value(); });
  out.timely = first_late != cells.end() ? Certainty::no : (any_possibly_late ? Certainty::undecided : Certainty::yes);

  // The earliest failure among the first late cell and the gaps.
  const auto expiry_of = [&](const Point2& x) -> std::optional<Interval> {
    const auto s = first_arc_length(corridor, {Interval(x.x), Interval(x.y), x});
    if (!s) return std::nullopt;
    return evaluator.expiry(*s);
  };
  for (const auto& c : cells) {
    if (!c.late_witness) continue;
    const auto t = expiry_of(*c.late_witness);
    if (t && (!out.first_failure || t->is_certainly_less_than(out.first_failure->time))) {
      out.first_failure = FailureWitness{*t, *c.late_witness};
    }
  }
  for (const auto& gap : spatial.gaps) {
    const auto t = expiry_of(gap.witness);
    if (t && (!out.first_failure || t->is_certainly_less_than(out.first_failure->time))) {
      out.first_failure = FailureWitness{*t, gap.witness};
    }
  }

  if (spatial.gap_free == Certainty::no || out.timely == Certainty::no) {
    out.status = TemporalStatus::failed;
  } else if (out.timely == Certainty::yes) {
    out.status = TemporalStatus::complete;
  } else {
    out.status = TemporalStatus::undecided;
    out.reason = "cell budget of " + std::to_string(options.max_cell_evaluations) + " evaluations spent with " +
                 out.late_area.text() + " m^2 possibly late and none certainly late";
  }
  if (out.reason.empty() && !options.status_only &&
      out.coverage_percent.width() > options.tolerance_percent.convert_to<double>()) {
    out.reason = "coverage enclosure wider than asked after the cell budget";
  }
  return out;
}

}  // namespace clm
