#include "proofs/speed_bracket.h"

namespace clm {

Certainty SpeedProbe::operator()(const Rational& v) {
  const Certainty c = check_(v);
  if (c == Certainty::undecided) {
    if (first_undecided_.empty()) first_undecided_ = "undecided at " + to_exact_string(v) + " m/s";
    ++undecided_;
  }
  return c;
}

std::string narrow_speed_bracket(SpeedBracket& bracket, const Rational& tolerance, SpeedProbe& probe) {
  Rational& lo = bracket.lo;
  Rational& hi = bracket.hi;
  // A verdict moves an end: a failure is a lower end, a success an upper one.
  const auto settle = [&](const Rational& v, Certainty c) {
    if (c == Certainty::yes) hi = v;
    if (c == Certainty::no) lo = v;
    return c != Certainty::undecided;
  };
  while (hi - lo > tolerance) {
    const Rational mid = (lo + hi) / 2;
    if (settle(mid, probe(mid))) continue;
    if (probe.exhausted()) break;
    // Undecided at mid: beside it, above first (an upper end is what a
    // certified plan records).
    const Rational above = (mid + hi) / 2, below = (lo + mid) / 2;
    if (settle(above, probe(above))) continue;
    if (probe.exhausted()) break;
    if (settle(below, probe(below))) continue;
    break;  // undecided from below to above the midpoint
  }
  if (hi - lo <= tolerance) return "";
  return probe.first_undecided() + "; bracket left wider than asked";
}

}  // namespace clm
