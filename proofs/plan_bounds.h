#pragma once
/// \file The plan part of the report (SPEC 9) and the paper's Theorem 2:
/// a CLM plan on a path in P is at most twice the lower bound (w/f) d of
/// Lemma 1 and 2.

#include "planner/plan.h"
#include "planner/scenario.h"

namespace clm {

/// A certified yes/no, or undecided when the enclosure straddles the bound.
enum class Certainty { yes, no, undecided };

struct PlanBounds {
  std::size_t traversals = 0;
  Interval length;       ///< flight length of the plan
  Interval lower_bound;  ///< (w/f) d, paper Lemma 1 and 2
  Interval ratio;        ///< length / lower_bound
  Interval wait_time;    ///< total hover time
  /// Theorem 2: ratio <= 2.
  Certainty ratio_at_most_two = Certainty::undecided;
};

PlanBounds plan_bounds(const Plan& plan, const Scenario& scenario);

}  // namespace clm
