#include "proofs/temporal_verifier.h"

#include "geometry/swath.h"
#include "proofs/mapped_at_time.h"

#include <algorithm>
#include <memory>

namespace clm {

namespace {

/// One chunk of the corridor within a single piece, and what it showed.
struct Chunk {
  std::size_t piece;
  Rational from_at;
  Rational to_at;
  Interval late_lo;  ///< area certainly late
  Interval late_hi;  ///< area possibly late
  std::optional<Point2> late_witness;
  /// The chunk's eventually-mapped part (kept so that halves start from it).
  std::shared_ptr<const Region> eventually;
  double width() const { return late_hi.approx() - late_lo.approx(); }
};

class ChunkEvaluator {
 public:
  ChunkEvaluator(const Corridor& corridor, const Scenario& scenario, const MappedAtTime& mapped)
      : corridor_(corridor), scenario_(scenario), mapped_(mapped), t0_(scenario.f / scenario.v_gv) {}

  /// Expiry time of arc length s: t0 + s / v_gv.
  Interval expiry(const Interval& s) const { return Interval(t0_) + s / Interval(scenario_.v_gv); }

  void evaluate(Chunk& c) const {
    const Path& path = corridor_.path();
    const Box box = sweep_box(path, corridor_.w(), c.piece, c.from_at, c.to_at);
    const Region span = sweep_of_piece(path, corridor_.w(), c.piece, c.from_at, c.to_at);
    if (c.eventually) {
      // A half of a chunk already evaluated: its part of the parent's.
      c.eventually = std::make_shared<const Region>(span.intersected(*c.eventually));
    } else {
      // Points of earlier pieces expire earlier: they belong to those chunks.
      Region chunk = span;
      std::vector<Region> earlier;
      for (std::size_t j = 0; j + 1 < c.piece; ++j) {
        if (sweep_box(path, corridor_.w(), j, 0, path.at_limit(j)).overlaps(box)) earlier.push_back(corridor_.piece_region(j));
      }
      if (!earlier.empty()) chunk = chunk.minus(Region::join_all(earlier));
      // Only points mapped at some time can be late; the others are gaps.
      c.eventually = std::make_shared<const Region>(chunk.intersected(mapped_.eventually(box)));
    }
    const Region& eventually = *c.eventually;
    const Rational t_a = expiry(path.arc_length_at({c.piece, c.from_at})).lo_rational();
    const Rational t_b = expiry(path.arc_length_at({c.piece, c.to_at})).hi_rational();
    const Region possibly_late = eventually.minus(mapped_.at_most(t_a, box));
    c.late_hi = possibly_late.area().value();
    c.late_lo = Interval();
    c.late_witness.reset();
    if (possibly_late.is_empty()) return;
    const Region certainly_late = eventually.minus(mapped_.at_least(t_b, box));
    if (certainly_late.is_empty()) return;
    c.late_lo = certainly_late.area().value();
    c.late_witness = certainly_late.faces().front().witness;
  }

 private:
  const Corridor& corridor_;
  const Scenario& scenario_;
  const MappedAtTime& mapped_;
  Rational t0_;
};

/// Initial chunks: every piece cut into parts of at most about f/2 of path.
std::vector<Chunk> initial_chunks(const Path& path, const Rational& f) {
  std::vector<Chunk> out;
  for (std::size_t i = 0; i < path.piece_count(); ++i) {
    const double length = path.piece_length(i).approx();
    const auto parts = static_cast<long>(std::max(1.0, std::ceil(length / (f.convert_to<double>() / 2))));
    const Rational& limit = path.at_limit(i);
    for (long k = 0; k < parts; ++k) out.push_back({i, limit * Rational(k, parts), limit * Rational(k + 1, parts), {}, {}, {}, {}});
  }
  return out;
}

Interval sum_of(const std::vector<Chunk>& chunks, bool upper) {
  Interval total;
  for (const auto& c : chunks) total += upper ? c.late_hi : c.late_lo;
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
  const ChunkEvaluator evaluator(corridor, scenario, *mapped);
  std::vector<Chunk> chunks = initial_chunks(corridor.path(), scenario.f);
  for (auto& c : chunks) evaluator.evaluate(c);
  out.chunk_evaluations = chunks.size();

  const Interval corridor_area = corridor.region().area().value();
  const double tol_area = options.tolerance_percent.convert_to<double>() / 100 * corridor_area.approx();
  // Refine where the late area is least known, until every chunk is decided
  // and the coverage enclosure is narrow enough.
  while (out.chunk_evaluations + 2 <= options.max_chunk_evaluations) {
    const bool any_failed = std::any_of(chunks.begin(), chunks.end(), [](const Chunk& c) { return c.late_witness.has_value(); });
    const double width = sum_of(chunks, true).approx() - sum_of(chunks, false).approx();
    const auto widest = std::max_element(chunks.begin(), chunks.end(),
                                         [](const Chunk& a, const Chunk& b) { return a.width() < b.width(); });
    if (widest == chunks.end() || widest->width() <= 0) break;  // every chunk decided exactly
    if (any_failed && (width <= tol_area || options.status_only)) break;  // failure certain, percent narrow enough
    Chunk second = *widest;
    const Rational mid = (widest->from_at + widest->to_at) / 2;
    widest->to_at = mid;
    second.from_at = mid;
    evaluator.evaluate(*widest);
    evaluator.evaluate(second);
    chunks.insert(widest + 1, std::move(second));
    out.chunk_evaluations += 2;
  }

  out.never_area = spatial.gap_area;
  out.late_area = hull(sum_of(chunks, false), sum_of(chunks, true));
  const Interval failed = out.never_area + out.late_area;
  out.coverage_percent = Interval(Rational(100)) * (Interval(Rational(1)) - failed / corridor_area);

  const bool any_possibly_late = std::any_of(chunks.begin(), chunks.end(), [](const Chunk& c) { return c.late_hi.hi_rational() > 0; });
  const auto first_late = std::find_if(chunks.begin(), chunks.end(), [](const Chunk& c) { return c.late_witness.has_value(); });
  out.timely = first_late != chunks.end() ? Certainty::no : (any_possibly_late ? Certainty::undecided : Certainty::yes);

  // The earliest failure among the first late chunk and the gaps.
  const auto expiry_of = [&](const Point2& x) -> std::optional<Interval> {
    const auto s = first_arc_length(corridor, {Interval(x.x), Interval(x.y), x});
    if (!s) return std::nullopt;
    return evaluator.expiry(*s);
  };
  if (first_late != chunks.end()) {
    if (auto t = expiry_of(*first_late->late_witness)) out.first_failure = FailureWitness{*t, *first_late->late_witness};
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
    out.reason = "chunk budget of " + std::to_string(options.max_chunk_evaluations) + " evaluations spent with " +
                 out.late_area.text() + " m^2 possibly late and none certainly late";
  }
  if (out.reason.empty() && !options.status_only &&
      out.coverage_percent.width() > options.tolerance_percent.convert_to<double>()) {
    out.reason = "coverage enclosure wider than asked after the chunk budget";
  }
  return out;
}

}  // namespace clm
