#include "proofs/internal/parallel_narrowing.h"

#include "parallel/exact_double_text.h"
#include "parallel/worker_process.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <sstream>

namespace clm {

namespace {

/// Undecided cells per worker before they are dealt out.
constexpr std::size_t kCellsPerWorker = 32;

/// A summary as text, to come back from a worker process: enclosure bounds
/// and the witness as exact rationals, the witness's time recomputed by the
/// parent.
std::string to_text(const Refinement& r) {
  std::ostringstream out;
  out << r.late_lo.lo_rational().str() << ' ' << r.late_lo.hi_rational().str() << ' ' << r.late_hi.lo_rational().str() << ' '
      << r.late_hi.hi_rational().str() << ' ' << r.evaluations << ' ' << r.possibly_late << ' ' << r.certainly_late;
  if (r.first_late) out << ' ' << r.first_late->witness.x.str() << ' ' << r.first_late->witness.y.str();
  return out.str();
}

std::optional<Refinement> refinement_from_text(const std::string& text, const ExpiryOf& expiry_of) {
  std::istringstream in(text);
  std::string a, b, c, d, x, y;
  Refinement r;
  if (!(in >> a >> b >> c >> d >> r.evaluations >> r.possibly_late >> r.certainly_late)) return std::nullopt;
  r.late_lo = Interval(Rational(a), Rational(b));
  r.late_hi = Interval(Rational(c), Rational(d));
  if (in >> x >> y) keep_earliest(r.first_late, {Rational(x), Rational(y)}, expiry_of);
  return r;
}

/// A worker's side of the narrowing: its cells and its share of the budget.
/// "narrow W" splits its cells down to width W and replies "width
/// evaluations"; "summary" replies with the summary as text.
class NarrowingWorker {
 public:
  NarrowingWorker(const CellEvaluator& evaluator, const Path& path, const ExpiryOf& expiry_of, std::vector<Cell> cells,
                  std::size_t share)
      : evaluator_(evaluator), path_(path), expiry_of_(expiry_of), cells_(std::move(cells)), share_(share) {}

  std::string operator()(const std::string& request) {
    std::istringstream in(request);
    std::string verb;
    double max_width = 0;
    if (!(in >> verb >> max_width) || verb != "narrow") return to_text(summary_of(cells_, spent_, expiry_of_));
    spent_ += refine(evaluator_, path_, cells_, Goal{.budget = share_ - std::min(share_, spent_), .failure_known = true, .max_width = max_width});
    return exact_double_text(total_width(cells_)) + ' ' + std::to_string(spent_);
  }

 private:
  const CellEvaluator& evaluator_;
  const Path& path_;
  const ExpiryOf& expiry_of_;
  std::vector<Cell> cells_;
  std::size_t share_;
  std::size_t spent_ = 0;
};

/// Narrows the late area of cells already known to fail in `workers`
/// processes. Each starts with the cells dealt to it (widest first, in
/// turn; inherited through the fork, eventually-mapped parts and all) and a
/// share of the budget, and splits its cells down to a width threshold that
/// it divides by sqrt 2 each time it reaches it, until the widths of all
/// add up to at most `tol_area`: the cells a single widest-first refinement
/// would split, give or take the last step. No worker waits for another (the
/// faster may go a little deeper than needed). Nothing if a worker died.
std::optional<Refinement> narrow_in_workers(const CellEvaluator& evaluator, const Path& path, const std::vector<Cell>& cells,
                                            std::size_t workers, double tol_area, std::size_t budget,
                                            const ExpiryOf& expiry_of) {
  std::vector<std::size_t> order(cells.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cells[a].width() > cells[b].width(); });
  const std::size_t share = budget / workers;
  std::vector<std::unique_ptr<WorkerProcess>> pool;
  for (std::size_t k = 0; k < workers; ++k) {
    std::vector<Cell> mine;
    for (std::size_t i = k; i < order.size(); i += workers) mine.push_back(cells[order[i]]);
    pool.push_back(std::make_unique<WorkerProcess>(NarrowingWorker(evaluator, path, expiry_of, std::move(mine), share)));
  }
  std::vector<double> threshold(workers, cells[order.front()].width());
  std::vector<double> width(workers, total_width(cells));
  std::vector<WorkerProcess*> waiting(workers, nullptr);  // asked, not yet answered
  const auto ask = [&](std::size_t k) {
    threshold[k] /= std::sqrt(2.0);
    waiting[k] = pool[k]->send("narrow " + exact_double_text(threshold[k])) ? pool[k].get() : nullptr;
  };
  for (std::size_t k = 0; k < workers; ++k) ask(k);
  bool narrow_enough = false;
  while (const auto k = WorkerProcess::wait_for_any(waiting)) {
    waiting[*k] = nullptr;
    const auto reply = pool[*k]->receive();
    if (!reply) return std::nullopt;
    std::size_t spent = 0;
    std::istringstream(*reply) >> width[*k] >> spent;
    narrow_enough = narrow_enough || std::accumulate(width.begin(), width.end(), 0.0) <= tol_area;
    const bool worker_done = width[*k] == 0 || spent + 2 > share || !(threshold[*k] > 0);
    if (!narrow_enough && !worker_done) ask(*k);
  }
  Refinement total;
  for (auto& w : pool) w->send("summary");
  for (auto& w : pool) {
    const auto reply = w->receive();
    const auto r = reply ? refinement_from_text(*reply, expiry_of) : std::nullopt;
    if (!r) return std::nullopt;
    total.late_lo += r->late_lo;
    total.late_hi += r->late_hi;
    total.evaluations += r->evaluations;
    total.possibly_late = total.possibly_late || r->possibly_late;
    total.certainly_late = total.certainly_late || r->certainly_late;
    if (r->first_late) keep_earliest(total.first_late, r->first_late->witness, expiry_of);
  }
  return total;
}

}  // namespace

Refinement narrow_in_parallel(const CellEvaluator& evaluator, const Path& path, std::vector<Cell>& cells, std::size_t workers,
                              double tol_area, std::size_t budget, std::size_t evaluations, const ExpiryOf& expiry_of) {
  const auto left = [&] { return budget > evaluations ? budget - evaluations : 0; };
  const auto undecided = [&] {
    return static_cast<std::size_t>(std::count_if(cells.begin(), cells.end(), [](const Cell& c) { return c.width() > 0; }));
  };
  while (left() > 0 && undecided() < kCellsPerWorker * workers) {
    const std::size_t n = refine(evaluator, path, cells, Goal{.tol_area = tol_area, .budget = std::min(left(), 2 * kBatch), .failure_known = true});
    if (n == 0) break;
    evaluations += n;
  }
  if (auto narrowed = narrow_in_workers(evaluator, path, cells, workers, tol_area, left(), expiry_of)) {
    narrowed->evaluations += evaluations;
    return std::move(*narrowed);
  }
  evaluations += refine(evaluator, path, cells, Goal{.tol_area = tol_area, .budget = left(), .failure_known = true});
  return summary_of(cells, evaluations, expiry_of);
}

}  // namespace clm
