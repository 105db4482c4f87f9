#include "proofs/internal/temporal_cell.h"

#include "geometry/half_plane.h"
#include "proofs/internal/timely_bounds.h"

#include <algorithm>
#include <cmath>

namespace clm {

CellEvaluator::CellEvaluator(const Corridor& corridor, const Scenario& scenario, const MappedAtTime& mapped, bool track_never,
                             std::function<bool()> stop)
    : corridor_(corridor),
      scenario_(scenario),
      mapped_(mapped),
      t0_(scenario.f / scenario.v_gv),
      track_never_(track_never),
      stop_(std::move(stop)) {}

Interval CellEvaluator::expiry(const Interval& s) const { return Interval(t0_) + s / Interval(scenario_.v_gv); }

void CellEvaluator::evaluate(Cell& c, CellCertificate* certificate) const {
  if (stop_ && stop_()) throw Cancelled();
  // Every interval here only feeds conservative bounds and one cell's
  // area; 128 bits leave them far tighter than any tolerance and cost less.
  const Interval::PrecisionScope precision(128);
  const Path& path = corridor_.path();
  const Box box = band_box(path, c.piece, c.from_at, c.to_at, c.band);
  const Region span = sweep_of_band(path, c.piece, c.from_at, c.to_at, c.band);
  if (c.eventually) {
    // A part of a cell already evaluated: its part of the parent's.
    c.eventually = std::make_shared<const Region>(span.intersected(*c.eventually));
    if (c.never) c.never = std::make_shared<const Region>(span.intersected(*c.never));
  } else {
    // Points of earlier pieces expire earlier: they belong to those cells.
    Region cell = span;
    std::vector<Region> earlier;
    for (std::size_t j = 0; j + 1 < c.piece; ++j) {
      if (corridor_.piece_box(j).overlaps(box)) earlier.push_back(corridor_.piece_region(j));
    }
    if (!earlier.empty()) cell = cell.minus(Region::join_all(earlier));
    // Only points mapped at some time can be late; the others are gaps.
    const Region mapped = mapped_.eventually(box);
    c.eventually = std::make_shared<const Region>(cell.intersected(mapped));
    if (track_never_) c.never = std::make_shared<const Region>(cell.minus(mapped));
  }
  if (c.never && c.never->is_empty()) c.never.reset();
  c.never_witness = c.never ? c.never->witness() : std::nullopt;
  c.t_a = expiry(path.arc_length_at({c.piece, c.from_at})).lo_rational();
  c.t_b = expiry(path.arc_length_at({c.piece, c.to_at})).hi_rational();
  const Region& eventually = *c.eventually;
  c.late_lo = c.late_hi = Interval();
  c.late_witness.reset();
  if (certificate) certificate->box = box;
  if (eventually.is_empty()) return;
  const auto [timely_inside, timely_outside] = timely_brackets(c.piece, box, c.t_a, c.t_b);
  const Region possibly_late = eventually.minus(timely_inside);
  if (certificate) {
    certificate->certainly_timely = eventually.intersected(timely_inside);
    certificate->certainly_late = possibly_late.minus(timely_outside);
  }
  c.late_hi = possibly_late.area().value();
  if (possibly_late.is_empty()) return;
  const Region certainly_late = possibly_late.minus(timely_outside);
  if (certainly_late.is_empty()) return;
  c.late_lo = certainly_late.area().value();
  c.late_witness = certainly_late.witness();
}

/// e(x) near the box, for points whose first traversal line is on `piece`:
/// t0 + (s_i + (x - P_i).T_i) / v_gv on a line, t0 + (s_i + R theta(x)) / v_gv
/// on an arc.
std::optional<LocalJet> CellEvaluator::expiry_jet(std::size_t piece, const Box& box) const {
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
/// half-plane bounds of {tau <= e} (conservative brackets), or, where
/// their cover time is not smooth on the box, by what they flew by t_a and
/// t_b.
std::pair<Region, Region> CellEvaluator::timely_brackets(std::size_t piece, const Box& box, const Rational& t_a,
                                                         const Rational& t_b) const {
  const auto expiry_near = expiry_jet(piece, box);
  // Everything is cut to (nearly) the box first: the cell lies in it, and
  // small pieces join much faster than whole swaths. Each part to its own
  // box (DistinctBoxes); the union is only ever read inside the cell.
  DistinctBoxes near(box);
  const Region start = mapped_.start_square_within(box);
  std::vector<Region> inside = {start}, outside = {start};
  for (const auto* near_leg : mapped_.legs_near(box)) {
    const auto& m = *near_leg;
    if (!m.box.overlaps(box) || m.start.lo_rational() >= t_b || arc_swath_misses(m.leg, scenario_.f, box)) continue;
    if (m.end.hi_rational() <= t_a) {
      inside.push_back(m.full->intersected(box_region(near.next())));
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
      inside.push_back(m.full->intersected(clip_box(near.next(), inner)));
      outside.push_back(m.full->intersected(clip_box(near.next(), outer)));
    } else {
      if (auto flown = mapped_.flown_by(m, t_a, MappedAtTime::Bracket::inside)) inside.push_back(std::move(*flown));
      if (auto flown = mapped_.flown_by(m, t_b, MappedAtTime::Bracket::containing)) outside.push_back(std::move(*flown));
    }
  }
  return {Region::join_all(inside), Region::join_all(outside)};
}

namespace {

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

}  // namespace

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
        Cell c{.piece = i, .from_at = limit * Rational(k, parts), .to_at = limit * Rational(k + 1, parts),
               .band = {-w / 2 + w * Rational(j, bands), -w / 2 + w * Rational(j + 1, bands)}};
        out.push_back(std::move(c));
      }
    }
  }
  return out;
}

Cell split(const Path& path, Cell& c, std::optional<bool> along) {
  Cell second = c;
  if (!along) {
    const auto [length, width] = cell_extent(path, c);
    along = length >= width;
  }
  if (*along) {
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

}  // namespace clm
