#pragma once
/// \file Temporal coverage (paper, Problem 1; SPEC 5): is A(s_dl(t)) inside
/// M(t) for every t, and how much of the corridor is mapped in time?

#include "proofs/spatial_verifier.h"

#include <cstddef>
#include <optional>
#include <string>

namespace clm {

enum class TemporalStatus { complete, failed, undecided };

struct TemporalOptions {
  /// Largest width of the coverage-percent enclosure, percentage points.
  Rational tolerance_percent{1, 1000};
  /// Most corridor chunks evaluated before giving up ("undecided").
  std::size_t max_chunk_evaluations = 1500;
  /// Stop as soon as the status is certain, without narrowing the coverage
  /// enclosure (for speed searches).
  bool status_only = false;
};

/// A point of the corridor on the deadline at `time` and not mapped then.
struct FailureWitness {
  Interval time;
  Point2 witness;
};

struct TemporalResult {
  TemporalStatus status = TemporalStatus::undecided;
  Certainty timely = Certainty::undecided;  ///< no point is mapped late
  Interval coverage_percent;
  Interval late_area;   ///< mapped, but after the point expired
  Interval never_area;  ///< never mapped: the spatial gaps
  std::optional<FailureWitness> first_failure;
  std::string reason;  ///< why undecided, or why the enclosure is wider than asked
  std::size_t chunk_evaluations = 0;
};

/// Decides completeness by chunks of the corridor: the chunk between path
/// positions p1 < p2 expires from t_a = t0 + s(p1)/v_gv to t_b = t0 + s(p2)/v_gv.
/// It is safe when its eventually-mapped part lies in M(t_a) (bracketed from
/// inside), and it certainly fails when some of that part is outside M(t_b)
/// (bracketed from outside); otherwise it is split. The same chunks bound the
/// late area from below and above. Points never mapped are the spatial gaps.
TemporalResult verify_temporal(const Corridor& corridor, const Plan& plan, const Scenario& scenario,
                               const SpatialResult& spatial, const TemporalOptions& options = {});

}  // namespace clm
