#pragma once
/// \file Closed forms for the paper's section IV worst cases (Theorem 2), for
/// the chord spacing of Algorithm 1 and the paper's outer-arc spacing.
/// Derivations: proofs/worst_case_ratios.md. "Ratio" here is plan length per
/// unit of path length; Theorem 2's ratio is this divided by w/f.

#include "geometry/interval.h"

namespace clm {

/// Straight path of length K f: K + 1 traversals of w - f and K transits of
/// f, so the plan is (K+1)(w-f) + K f long (exact), and a period (one
/// traversal and one transit per f of path) is w long: ratio w/f.
Rational straight_plan_length(const Rational& w, const Rational& f, const Rational& periods);

/// Angle between traversals on an arc of radius w/2 under the chord rule:
/// the outer end is at radius w, so its chord f gives sin(delta/2) = f/(2w).
Interval chord_spacing_angle(const Rational& w, const Rational& f);

/// Alternating arcs of radius w/2, each turning `delta` and holding one
/// period, turning so every transit runs on the outer side (radius w - f/2):
/// per period (w - f) + (w - f/2) delta of flight over (w/2) delta of path.
/// With the paper's spacing delta = f/w this is 2w/f - f/w, which tends to
/// 2 w/f: Theorem 2's factor 2.
Interval alternating_arcs_period_ratio(const Rational& w, const Rational& f, const Interval& delta);
/// Plan length on n such arcs: (n+1)(w-f) + n (w - f/2) delta.
Interval alternating_arcs_plan_length(const Rational& w, const Rational& f, const Rational& n, const Interval& delta);

/// One curve of radius w/2: transits alternate between the inner offset
/// (radius f/2) and the outer one (radius w - f/2), so two periods fly
/// 2(w - f) + w delta over w delta of path: ratio 1 + 2(w - f)/(w delta);
/// 2w/f - 1 with the paper's delta = f/w.
Interval single_arc_period_ratio(const Rational& w, const Rational& f, const Interval& delta);
/// Plan length over n periods (n even), first transit on either side:
/// (n+1)(w-f) + (n/2) w delta.
Interval single_arc_plan_length(const Rational& w, const Rational& f, const Rational& n, const Interval& delta);

}  // namespace clm
