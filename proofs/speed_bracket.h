#pragma once
/// \file Bracketing the least speed at which a monotone criterion holds
/// (fails below some speed, holds at and above it), from certified verdicts
/// at chosen speeds. A verdict may be undecided (an enclosure too wide to
/// separate a tangency, say); the search then probes beside it instead of
/// giving up, since any speed that fails is a lower end and any that holds
/// an upper end, whatever lies between.

#include "geometry/rational.h"
#include "proofs/plan_bounds.h"

#include <functional>
#include <string>

namespace clm {

struct SpeedBracket {
  Rational lo;  ///< the criterion certainly fails at lo
  Rational hi;  ///< and certainly holds at hi
};

/// Verdicts at chosen speeds, counting the undecided ones: a search steps
/// past at most kMaxUndecided of them, then stops.
class SpeedProbe {
 public:
  static constexpr int kMaxUndecided = 4;
  explicit SpeedProbe(std::function<Certainty(const Rational&)> check) : check_(std::move(check)) {}
  Certainty operator()(const Rational& v);
  /// More undecided verdicts than a search steps past.
  bool exhausted() const { return undecided_ > kMaxUndecided; }
  /// "undecided at V m/s" for the first undecided speed ("" when none).
  const std::string& first_undecided() const { return first_undecided_; }

 private:
  std::function<Certainty(const Rational&)> check_;
  int undecided_ = 0;
  std::string first_undecided_;
};

/// Halves the bracket until it is at most `tolerance` wide. At an
/// undecided midpoint the quarter points on either side are tried, so that
/// an undecided stretch near the threshold costs a few verifications, not
/// the bracket. Returns why the bracket stayed wider than asked ("" when it
/// did not).
std::string narrow_speed_bracket(SpeedBracket& bracket, const Rational& tolerance, SpeedProbe& probe);

}  // namespace clm
