#pragma once
/// \file The words reports use for certified outcomes, in one place: the
/// text output, the JSON reports and the sweep rows must say the same thing
/// for the same result.

#include "proofs/plan_bounds.h"
#include "proofs/temporal_verifier.h"

namespace clm {

/// What every report says when a check could not decide either way.
inline constexpr const char* kUndecided = "undecided";

/// "complete", "failed" or "undecided".
const char* status_name(TemporalStatus s);
/// A certified answer to a yes/no question: "yes", "no" or "undecided".
const char* certainty_name(Certainty c);
/// A certified claim (a theorem's bound): "holds", "fails" or "undecided".
const char* verdict_name(Certainty c);

}  // namespace clm
