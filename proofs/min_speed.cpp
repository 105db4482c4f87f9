#include "proofs/min_speed.h"

#include <algorithm>

namespace clm {

namespace {

/// The verdict at speed v: yes (holds), no (fails) or undecided.
Certainty verdict(const Corridor& corridor, const TeamPlan& plan, Scenario scenario, const SpatialResult& spatial,
                  SpeedCriterion criterion, const Rational& v, const std::function<bool()>& stop) {
  scenario.v_uav = v;
  TemporalOptions options;
  options.status_only = true;
  options.stop_requested = stop;
  const TemporalResult r = verify_temporal(corridor, plan, scenario, spatial, options);
  if (criterion == SpeedCriterion::timely) return r.timely;
  if (r.status == TemporalStatus::complete) return Certainty::yes;
  return r.status == TemporalStatus::failed ? Certainty::no : Certainty::undecided;
}

/// Why no speed can make the plan complete ("" when some may): a gap
/// stays a gap at every speed.
std::string no_complete_speed(const SpatialResult& spatial, SpeedCriterion criterion) {
  if (criterion != SpeedCriterion::complete || spatial.gap_free == Certainty::yes) return {};
  return spatial.gap_free == Certainty::no ? "the plan has spatial gaps: no speed makes it complete"
                                           : "spatial part undecided: " + spatial.reason;
}

/// Does q have a finite decimal expansion (denominator 2^a 5^b)?
bool is_decimal(const Rational& q) {
  Integer d = boost::multiprecision::denominator(q);
  while (d % 2 == 0) d /= 2;
  while (d % 5 == 0) d /= 5;
  return d == 1;
}

/// The decimal with the fewest digits in [a, b] (a < b): the bracket's ends
/// are then exact short decimals, printed as they are.
Rational shortest_decimal_in(const Rational& a, const Rational& b) {
  for (Integer scale = 1;; scale *= 10) {
    const Rational scaled = a * Rational(scale);
    Integer up = boost::multiprecision::numerator(scaled);
    const Integer den = boost::multiprecision::denominator(scaled);
    up = up / den + (up % den > 0 ? 1 : 0);  // ceil, a > 0
    const Rational candidate = Rational(up) / Rational(scale);
    if (candidate <= b) return candidate;
  }
}

}  // namespace

MinSpeedResult min_speed(const Corridor& corridor, const TeamPlan& plan, const Scenario& scenario,
                         const SpatialResult& spatial, SpeedCriterion criterion, const Rational& tolerance,
                         const std::function<bool()>& stop) {
  MinSpeedResult out;
  out.reason = no_complete_speed(spatial, criterion);
  if (!out.reason.empty()) return out;
  SpeedProbe check([&](const Rational& v) {
    ++out.verifications;
    return verdict(corridor, plan, scenario, spatial, criterion, v, stop);
  });
  // Start from the paper's bounds (w/f) v_gv and 2 (w/f) v_gv, shared by
  // the team's K UAVs, and widen (past undecided verdicts: only a failure
  // is a lower end, only a success an upper one).
  const Rational k(static_cast<long>(std::max<std::size_t>(plan.size(), 1)));
  Rational lo = scenario.w / scenario.f * scenario.v_gv / (2 * k), hi = 2 * scenario.w / scenario.f * scenario.v_gv / k;
  // Decimal starts keep every midpoint a decimal (a third of 40 m/s is not).
  if (!is_decimal(lo)) lo = shortest_decimal_in(lo * 9 / 10, lo);
  if (!is_decimal(hi)) hi = shortest_decimal_in(hi, hi * 11 / 10);
  const Rational ceiling = 64 * scenario.w / scenario.f * scenario.v_gv;
  Certainty at_hi = check(hi);
  std::optional<Rational> failed;  // the greatest speed seen to fail
  while (at_hi != Certainty::yes && hi < ceiling && !check.exhausted()) {
    if (at_hi == Certainty::no) failed = hi;
    hi *= 2;
    at_hi = check(hi);
  }
  if (at_hi != Certainty::yes) {
    out.reason = at_hi == Certainty::no ? "fails at every speed up to 64 (w/f) v_gv" : check.first_undecided();
    return out;
  }
  if (failed) lo = *failed;
  Certainty at_lo = failed ? Certainty::no : check(lo);
  while (at_lo != Certainty::no && lo > scenario.v_gv / 64 && !check.exhausted()) {
    if (at_lo == Certainty::yes) hi = lo;
    lo /= 2;
    at_lo = check(lo);
  }
  if (at_lo != Certainty::no) {
    out.reason = at_lo == Certainty::yes ? "holds even at v_gv / 64" : check.first_undecided();
    return out;
  }
  SpeedBracket bracket{lo, hi};
  out.reason = narrow_speed_bracket(bracket, tolerance, check);
  out.bracket = bracket;
  return out;
}

MinSpeedResult min_speed_near(const Corridor& corridor, const TeamPlan& plan, const Scenario& scenario,
                              const SpatialResult& spatial, SpeedCriterion criterion, const Rational& tolerance,
                              const Rational& guess, const Rational& step) {
  MinSpeedResult out;
  out.reason = no_complete_speed(spatial, criterion);
  if (!out.reason.empty()) return out;
  SpeedProbe check([&](const Rational& v) {
    ++out.verifications;
    return verdict(corridor, plan, scenario, spatial, criterion, v, {});
  });
  const Rational ceiling = 64 * scenario.w / scenario.f * scenario.v_gv, floor = scenario.v_gv / 64;
  Rational hi = guess, widen = step;
  Certainty at_hi = check(hi);
  std::optional<Rational> failed;  // the greatest speed seen to fail
  // Up until it holds (every failure is a lower end, an undecided verdict
  // neither).
  while (at_hi != Certainty::yes && hi < ceiling && !check.exhausted()) {
    if (at_hi == Certainty::no) failed = hi;
    hi += widen;
    widen *= 2;
    at_hi = check(hi);
  }
  if (at_hi != Certainty::yes) {
    out.reason = at_hi == Certainty::no ? "fails at every speed up to 64 (w/f) v_gv" : check.first_undecided();
    return out;
  }
  // Down until it fails, when the guess did not.
  Rational lo = failed ? *failed : hi;
  Certainty at_lo = failed ? Certainty::no : at_hi;
  widen = step;
  while (at_lo != Certainty::no) {
    if (lo <= floor) {
      out.reason = at_lo == Certainty::yes ? "holds even at v_gv / 64" : check.first_undecided();
      return out;
    }
    if (check.exhausted()) {
      out.reason = check.first_undecided();
      return out;
    }
    if (at_lo == Certainty::yes) hi = lo;
    lo = std::max(Rational(lo - widen), floor);
    widen *= 2;
    at_lo = check(lo);
  }
  SpeedBracket bracket{lo, hi};
  out.reason = narrow_speed_bracket(bracket, tolerance, check);
  out.bracket = bracket;
  return out;
}

}  // namespace clm
