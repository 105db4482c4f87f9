#include "proofs/temporal_verifier.h"

#include "geometry/swath.h"
#include "proofs/internal/cell_refinement.h"
#include "proofs/internal/earliest_failure.h"
#include "proofs/internal/parallel_narrowing.h"
#include "proofs/internal/temporal_cell.h"
#include "proofs/mapped_at_time.h"

namespace clm {

namespace {

/// An undecided result that claims nothing: coverage anywhere in [0, 100] %,
/// any part of the corridor possibly late, `never` what the spatial part
/// knows of the gaps.
TemporalResult nothing_known(const Interval& corridor_area, const Interval& never, std::string reason) {
  TemporalResult out;
  out.coverage_percent = Interval(Rational(0), Rational(100));
  out.late_area = hull(Interval(), corridor_area);
  out.never_area = never;
  out.reason = std::move(reason);
  return out;
}

}  // namespace

TemporalResult verify_temporal(const Corridor& corridor, const TeamPlan& team, const Scenario& scenario,
                               const SpatialResult& spatial, const TemporalOptions& options) {
  const Interval corridor_area = corridor.region().area().value();
  if (spatial.gap_free == Certainty::undecided) {
    return nothing_known(corridor_area, hull(Interval(), corridor_area), "spatial part undecided: " + spatial.reason);
  }
  std::optional<MappedAtTime> mapped;
  try {
    // The spatial verifier's swaths when they are this plan's (min-speed
    // verifies one plan at many speeds): built once per plan, not per call.
    if (spatial.swaths && spatial.swaths->built_for(team, scenario.f)) {
      mapped.emplace(team, scenario, *spatial.swaths);
    } else {
      mapped.emplace(team, scenario);
    }
  } catch (const UnrepresentableSwath& e) {
    return nothing_known(corridor_area, spatial.gap_area, std::string("swath not exactly representable: ") + e.what());
  }
  TemporalResult out;
  // Never-mapped parts are kept only where the earliest failure may need them.
  const bool earliest = !options.status_only;
  const CellEvaluator evaluator(corridor, scenario, *mapped, earliest && spatial.gap_free == Certainty::no, options.stop_requested);
  const ExpiryOf expiry_of = [&](const Point2& x) -> std::optional<Interval> {
    const auto s = first_arc_length(corridor, {Interval(x.x), Interval(x.y), x});
    if (!s) return std::nullopt;
    return evaluator.expiry(*s);
  };
  const double tol_area = options.tolerance_percent.convert_to<double>() / 100 * corridor_area.approx();
  std::vector<Cell> cells = initial_cells(corridor.path(), corridor.w(), scenario.f);
  for (auto& c : cells) evaluator.evaluate(c);
  std::size_t evaluations = cells.size();
  // A cross-check of the cells against the spatial verifier: their mapped
  // parts partition the mapped corridor, so their areas add up to the
  // corridor's minus the gaps'. Cheap next to the refinement, and no
  // result is reported from cells that fail it.
  Interval mapped_area;
  for (const auto& c : cells) mapped_area += c.eventually->area().value();
  const Interval expected = corridor_area - spatial.gap_area;
  if (mapped_area.is_certainly_less_than(expected) || expected.is_certainly_less_than(mapped_area)) {
    return nothing_known(corridor_area, spatial.gap_area,
                         "internal cross-check failed: the cells' mapped area " + mapped_area.text() +
                             " m^2 is not the corridor's minus the gaps', " + expected.text() + " m^2");
  }
  // With workers, first decide the status here (cheap when a failure turns
  // up early; the whole job when none does), then narrow the enclosure in
  // parallel knowing that the corridor fails, so that no worker refines its
  // cells to the end for want of a failure of its own.
  const bool parallel = options.workers > 1 && !options.status_only && !options.on_final_cell;
  const std::size_t budget = options.max_cell_evaluations;
  evaluations += refine(evaluator, corridor.path(), cells,
                        Goal{.tol_area = tol_area,
                             .budget = budget > evaluations ? budget - evaluations : 0,
                             .status_only = options.status_only || parallel});
  Refinement r = summary_of(cells, evaluations, expiry_of);
  if (parallel && r.certainly_late && evaluations < budget && total_width(cells) > tol_area) {
    Refinement narrowed = narrow_in_parallel(evaluator, corridor.path(), cells, options.workers, tol_area, budget, evaluations, expiry_of);
    if (r.first_late) keep_earliest(narrowed.first_late, r.first_late->witness, expiry_of);
    r = std::move(narrowed);
  }
  out.cell_evaluations = r.evaluations;
  // The earliest failure, from this process's cells (refined further
  // where the failure front is; the late area stays the summary's).
  std::optional<EarliestFailure> first;
  if (earliest) {
    first = earliest_failure(evaluator, corridor.path(), cells, options.failure_time_tolerance,
                             options.max_failure_evaluations, expiry_of);
    if (first) out.cell_evaluations += first->evaluations;
  }
  if (options.on_final_cell) {
    for (Cell c : cells) {
      CellCertificate certificate;
      evaluator.evaluate(c, &certificate);
      options.on_final_cell(certificate);
    }
  }

  out.never_area = spatial.gap_area;
  out.late_area = hull(r.late_lo, r.late_hi);
  const Interval failed = out.never_area + out.late_area;
  out.coverage_percent = Interval(Rational(100)) * (Interval(Rational(1)) - failed / corridor_area);
  out.timely = r.certainly_late ? Certainty::no : (r.possibly_late ? Certainty::undecided : Certainty::yes);

  if (first) {
    out.first_failure = first->failure;
  } else {
    // Only the status was asked: a failure witness, not the earliest.
    out.first_failure = r.first_late;
    for (const auto& gap : spatial.gaps) keep_earliest(out.first_failure, gap.witness, expiry_of);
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
  if (out.reason.empty() && first && !first->narrow_enough) {
    out.reason = "earliest failure enclosure wider than " + to_exact_string(options.failure_time_tolerance) +
                 " s after its cell budget of " + std::to_string(options.max_failure_evaluations);
  }
  return out;
}

}  // namespace clm
