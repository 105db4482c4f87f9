#include "planner/clm_planner.h"
#include "planner/planner.h"
#include "planner/timeline.h"
#include "proofs/min_speed.h"
#include "proofs/temporal_verifier.h"
#include "test_data.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace clm {
namespace {

Scenario straight_scenario(const Rational& w, const Rational& f, const Rational& v_uav, int periods) {
  return Scenario{"straight", Path({0, 0}, {1, 0}, {LinePiece{f * periods}}), w, f, 5, v_uav, 0, std::nullopt, "clm",
                  Side::right};
}

TemporalResult verify_at(const Scenario& sc, const Plan& plan, TemporalOptions options = {}) {
  const Corridor corridor(sc.path, sc.w);
  return verify_temporal(corridor, plan, sc, verify_spatial(corridor, plan, sc.f), options);
}

/// First time the footprint covers x, straight from the plan (line and hover
/// legs, exact times): nullopt if never. Independent of the region code.
std::optional<Rational> first_cover_time(const Plan& plan, const Scenario& sc, const Point2& x) {
  const UavTimeline timeline = uav_timeline(plan, sc);
  const Rational h = sc.f / 2;
  std::optional<Rational> best;
  for (std::size_t i = 0; i < plan.legs.size(); ++i) {
    const auto* line = std::get_if<LineLeg>(&plan.legs[i]);
    if (line == nullptr) continue;
    const Rational length = boost::multiprecision::sqrt(boost::multiprecision::numerator(squared_length(line->to - line->from)));
    const Vec2 t = (1 / length) * (line->to - line->from), n = left_normal(t);
    if (abs(dot(n, x - line->from)) > h) continue;
    const Rational along = dot(t, x - line->from);
    const Rational start = timeline.legs[i].start.lo_rational();
    const Rational enter = start + std::max(Rational(0), Rational(along - h)) / sc.v_uav;
    const Rational leave = start + std::min(length, Rational(along + h)) / sc.v_uav;
    if (enter <= leave && (!best || enter < *best)) best = enter;
  }
  return best;
}

/// Straight path, w/f > 2: strip k is last mapped at its end-side edge next
/// to s = k f - f/2, when traversal k ends at (k w + w - f)/v_uav, and it
/// expires at t0 + (k f - f/2)/v_gv = (k f + f/2)/v_gv. The ratio is largest at
/// k = 1, so the least speed is v_gv * max(2 (2w - f)/(3f), (w - f)/f).
/// Derivation: proofs/straight_min_speed.md.
Rational straight_least_speed(const Rational& w, const Rational& f, const Rational& v_gv) {
  return v_gv * std::max(Rational(2 * (2 * w - f) / (3 * f)), Rational((w - f) / f));
}

TEST(TemporalVerifier, StraightLeastSpeedMatchesTheClosedForm) {
  for (const auto& [w, f] : {std::pair<Rational, Rational>{400, 100}, {300, 100}, {500, 80}}) {
    const Scenario sc = straight_scenario(w, f, 25, 12);
    const Plan plan = ClmPlanner().plan(sc);
    const Corridor corridor(sc.path, sc.w);
    const SpatialResult spatial = verify_spatial(corridor, plan, sc.f);
    const Rational expected = straight_least_speed(w, f, 5);
    const MinSpeedResult r = min_speed(corridor, plan, sc, spatial, SpeedCriterion::complete, Rational(1, 50));
    ASSERT_TRUE(r.bracket.has_value()) << r.reason;
    EXPECT_LT(r.bracket->lo, expected) << to_exact_string(w) << "/" << to_exact_string(f);
    EXPECT_GE(r.bracket->hi, expected) << to_exact_string(w) << "/" << to_exact_string(f);
    EXPECT_LE(r.bracket->hi - r.bracket->lo, Rational(1, 50));
  }
}

TEST(TemporalVerifier, BruteForceSamplesAgreeWithTheLateArea) {
  const Scenario sc = straight_scenario(400, 100, 20, 12);  // 20 < 70/3: late points
  const Plan plan = ClmPlanner().plan(sc);
  const std::uint64_t seed = 7;
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> along(0, 1200 * 64), across(-200 * 64, 200 * 64);
  const int samples = 3000;
  int late = 0;
  for (int i = 0; i < samples; ++i) {
    const Point2 x{Rational(along(rng), 64), Rational(across(rng), 64)};
    const Rational expiry = sc.f / sc.v_gv + x.x / sc.v_gv;
    const auto cover = first_cover_time(plan, sc, x);
    ASSERT_TRUE(cover.has_value()) << "straight CLM maps every point";
    if (*cover > expiry) ++late;
  }
  const double p = static_cast<double>(late) / samples;
  const double sigma = std::sqrt(std::max(p * (1 - p), 1e-4) / samples);
  const double area = 1200.0 * 400.0;
  EXPECT_GT(late, 0);
  // In this process and narrowed by worker processes alike.
  for (const std::size_t workers : {1, 2}) {
    TemporalOptions options;
    options.tolerance_percent = Rational(1, 10);
    options.workers = workers;
    const TemporalResult r = verify_at(sc, plan, options);
    ASSERT_EQ(r.status, TemporalStatus::failed) << workers << " workers";
    EXPECT_LE(r.coverage_percent.width(), 0.1) << workers << " workers";
    EXPECT_GE(p + 4 * sigma, r.late_area.lo_rational().convert_to<double>() / area) << "seed " << seed << ", " << workers << " workers";
    EXPECT_LE(p - 4 * sigma, r.late_area.hi_rational().convert_to<double>() / area) << "seed " << seed << ", " << workers << " workers";
  }
}

TEST(TemporalVerifier, WorkersAndOneProcessGiveEnclosuresOfTheSameValue) {
  // Both are certified, so they must overlap; both must be as narrow as asked.
  const Scenario sc = test::load_scenario(std::string(CLM_DATA_DIR) + "/r400.json");
  const Plan plan = ClmPlanner().plan(sc);
  TemporalOptions one, three;
  one.tolerance_percent = three.tolerance_percent = Rational(1, 50);
  three.workers = 3;
  const TemporalResult a = verify_at(sc, plan, one), b = verify_at(sc, plan, three);
  ASSERT_EQ(a.status, TemporalStatus::failed);
  ASSERT_EQ(b.status, TemporalStatus::failed);
  EXPECT_LE(a.coverage_percent.width(), 0.02);
  EXPECT_LE(b.coverage_percent.width(), 0.02);
  EXPECT_LE(a.coverage_percent.lo_rational(), b.coverage_percent.hi_rational());
  EXPECT_LE(b.coverage_percent.lo_rational(), a.coverage_percent.hi_rational());
  ASSERT_TRUE(b.first_failure.has_value());
  EXPECT_TRUE(b.reason.empty()) << b.reason;
}

/// First time the footprint covers x on an arc leg, by scanning the UAV's
/// angle in small steps and asking only "is x in the square there" (doubles:
/// a statistical oracle, independent of the verifier's cover-time formula).
std::optional<double> scanned_arc_cover(const ArcLeg& arc, double start, double v, double f, double px, double py) {
  const double cx = arc.center.x.convert_to<double>(), cy = arc.center.y.convert_to<double>();
  const double fx = arc.from.x.convert_to<double>() - cx, fy = arc.from.y.convert_to<double>() - cy;
  const double rho = std::hypot(fx, fy), psi0 = std::atan2(fy, fx), total = arc_angle(arc).approx();
  const double qx = px - cx, qy = py - cy;
  if (std::abs(std::hypot(qx, qy) - rho) > f) return std::nullopt;
  const int steps = 4000;
  for (int i = 0; i <= steps; ++i) {
    const double psi = psi0 + (arc.ccw ? 1 : -1) * total * i / steps;
    const double radial = qx * std::cos(psi) + qy * std::sin(psi) - rho, tangential = -qx * std::sin(psi) + qy * std::cos(psi);
    if (std::abs(radial) <= f / 2 && std::abs(tangential) <= f / 2) return start + rho * total * i / steps / v;
  }
  return std::nullopt;
}

TEST(TemporalVerifier, BruteForceOnACurvedPathAgreesWithTheLateArea) {
  // r400: 200 m east from (0, 0), a left half-turn of radius 400 about
  // (200, 400), 200 m west. s*(x) by hand: x on the first line, the angle on
  // the arc, the distance back on the last line.
  const Scenario sc = test::load_scenario(std::string(CLM_DATA_DIR) + "/r400.json");
  const Plan plan = ClmPlanner().plan(sc);
  TemporalOptions options;
  options.tolerance_percent = Rational(1, 10);
  const TemporalResult r = verify_at(sc, plan, options);
  ASSERT_EQ(r.status, TemporalStatus::failed);
  const UavTimeline timeline = uav_timeline(plan, sc);
  const double pi = std::acos(-1.0);
  const auto first_arc_length = [&](double x, double y) -> std::optional<double> {
    if (x >= 0 && x <= 200 && std::abs(y) <= 200) return x;
    const double r2 = std::hypot(x - 200, y - 400);
    const double phi = std::atan2(y - 400, x - 200) + pi / 2;  // 0 at the arc's start, below the centre
    if (x > 200 && std::abs(r2 - 400) <= 200 && phi >= 0 && phi <= pi) return 200 + 400 * phi;
    if (x >= 0 && x <= 200 && std::abs(y - 800) <= 200) return 200 + 400 * pi + (200 - x);
    return std::nullopt;
  };
  const std::uint64_t seed = 8;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(-10, 810), uy(-210, 1010);
  int inside = 0, late = 0;
  while (inside < 1500) {
    const double x = ux(rng), y = uy(rng);
    const auto s = first_arc_length(x, y);
    if (!s) continue;
    ++inside;
    const double expiry = (sc.f / sc.v_gv).convert_to<double>() + *s / sc.v_gv.convert_to<double>();
    std::optional<double> cover;
    for (std::size_t i = 0; i < plan.legs.size(); ++i) {
      std::optional<double> t;
      if (const auto* arc = std::get_if<ArcLeg>(&plan.legs[i])) {
        t = scanned_arc_cover(*arc, timeline.legs[i].start.approx(), 25, 100, x, y);
      } else if (const auto* line = std::get_if<LineLeg>(&plan.legs[i])) {
        const double ax = line->from.x.convert_to<double>(), ay = line->from.y.convert_to<double>();
        const double bx = line->to.x.convert_to<double>(), by = line->to.y.convert_to<double>();
        const double length = std::hypot(bx - ax, by - ay), tx = (bx - ax) / length, ty = (by - ay) / length;
        const double along = (x - ax) * tx + (y - ay) * ty, across = -(x - ax) * ty + (y - ay) * tx;
        if (std::abs(across) <= 50 && along >= -50 && along <= length + 50) {
          t = timeline.legs[i].start.approx() + std::max(0.0, along - 50) / 25;
        }
      }
      if (t && (!cover || *t < *cover)) cover = t;
    }
    if (cover && *cover > expiry) ++late;
  }
  const double p = static_cast<double>(late) / inside;
  const double sigma = std::sqrt(std::max(p * (1 - p), 1e-4) / inside);
  const double corridor_area = (200 + 400 * pi + 200) * 400;
  EXPECT_GT(late, 0);
  EXPECT_GE(p + 4 * sigma, r.late_area.lo_rational().convert_to<double>() / corridor_area) << "seed " << seed;
  EXPECT_LE(p - 4 * sigma, r.late_area.hi_rational().convert_to<double>() / corridor_area) << "seed " << seed;
}

TEST(TemporalVerifier, FailureWitnessIsOnTheDeadlineAndUnmappedThen) {
  const Scenario sc = straight_scenario(400, 100, 20, 12);
  const Plan plan = ClmPlanner().plan(sc);
  TemporalOptions options;
  options.status_only = true;
  const TemporalResult r = verify_at(sc, plan, options);
  ASSERT_TRUE(r.first_failure.has_value());
  const Point2& x = r.first_failure->witness;
  // On a straight path along x from 0, the deadline at time t is the line
  // x = v_gv (t - t0): the witness lies on it at the reported time ...
  EXPECT_TRUE(r.first_failure->time.contains(sc.f / sc.v_gv + x.x / sc.v_gv));
  EXPECT_TRUE(x.y >= -200 && x.y <= 200);
  // ... and the footprint first reaches it later.
  const auto cover = first_cover_time(plan, sc, x);
  ASSERT_TRUE(cover.has_value());
  EXPECT_GT(*cover, r.first_failure->time.hi_rational());
}

TEST(TemporalVerifier, CoverageDoesNotDecreaseWithSpeed) {
  Scenario sc = straight_scenario(400, 100, 18, 12);
  const Plan plan = ClmPlanner().plan(sc);
  TemporalOptions options;
  options.tolerance_percent = Rational(1, 2);
  std::optional<Interval> previous;
  for (int v : {16, 19, 22, 25, 28}) {
    sc.v_uav = v;
    const Interval c = verify_at(sc, plan, options).coverage_percent;
    if (previous) {
      EXPECT_FALSE(c.is_certainly_less_than(*previous)) << v << " m/s: " << c.text();
    }
    previous = c;
  }
  EXPECT_TRUE(previous->contains(100));
}

TEST(TemporalVerifier, FarAheadIsCompleteAndGapsAreNeverComplete) {
  for (const char* name : {"r400", "spiral"}) {
    Scenario sc = test::load_scenario(std::string(CLM_DATA_DIR) + "/" + name + ".json");
    sc.v_uav = 60;
    const TemporalResult plain = verify_at(sc, ClmPlanner().plan(sc));
    EXPECT_EQ(plain.status, TemporalStatus::failed) << name;  // its gaps are never mapped
    EXPECT_EQ(plain.timely, Certainty::yes) << name;
    EXPECT_TRUE(plain.late_area.contains(0));
    EXPECT_EQ(verify_at(sc, make_planner("clm-certified")->plan(sc)).status, TemporalStatus::complete) << name;
  }
}

TEST(TemporalVerifier, UndecidedClaimsNothing) {
  // A leg of irrational length: neither part can be exact, and the temporal
  // result must say so without a coverage figure that could be wrong.
  const Scenario sc = straight_scenario(400, 100, 20, 4);
  Plan plan;
  plan.start = {0, 0};
  plan.legs = {LineLeg{{0, 0}, {1, 1}}};
  const TemporalResult r = verify_at(sc, plan);
  EXPECT_EQ(r.status, TemporalStatus::undecided);
  EXPECT_EQ(r.timely, Certainty::undecided);
  EXPECT_FALSE(r.reason.empty());
  EXPECT_FALSE(r.first_failure.has_value());
  const Rational area = 400 * 400;
  for (const Rational& x : {Rational(0), Rational(50), Rational(100)}) EXPECT_TRUE(r.coverage_percent.contains(x)) << x;
  for (const Rational& x : {Rational(0), area}) {
    EXPECT_TRUE(r.late_area.contains(x)) << x;
    EXPECT_TRUE(r.never_area.contains(x)) << x;
  }
}

TEST(TemporalVerifier, HorizonAtMostHalfAFootprintDefeatsEverySpeed) {
  // The UAV may leave traversal k only when s_dl + H >= s_{k+1} = (k+1) f; with
  // H <= f/2 that is when the deadline already reaches strip k+1 (which starts
  // at (k+1) f - f/2), so strip k+1 is mapped late at any speed. With H = 3f/2
  // the plan never waits at the binding speed and the closed form stands.
  for (const auto& [horizon, expect_bracket] : {std::pair<Rational, bool>{50, false}, {150, true}}) {
    Scenario sc = straight_scenario(400, 100, 25, 12);
    sc.horizon = horizon;
    const Plan plan = ClmPlanner().plan(sc);
    const Corridor corridor(sc.path, sc.w);
    const MinSpeedResult r =
        min_speed(corridor, plan, sc, verify_spatial(corridor, plan, sc.f), SpeedCriterion::timely, Rational(1, 20));
    EXPECT_EQ(r.bracket.has_value(), expect_bracket) << to_exact_string(horizon) << ": " << r.reason;
    if (r.bracket) {
      EXPECT_LT(r.bracket->lo, straight_least_speed(400, 100, 5));
      EXPECT_GE(r.bracket->hi, straight_least_speed(400, 100, 5));
    }
  }
}

/// Theorem 3 in the exact model, for the gap-free planner: complete at
/// 2 (w/f) v_gv, failing below (w/f) v_gv, on every data/ scenario.
TEST(Theorem3, ClmCertifiedOnEveryScenario) {
  for (const auto& file : test::scenario_files()) {
    Scenario sc = test::load_scenario(file);
    const Plan plan = make_planner("clm-certified")->plan(sc);
    TemporalOptions options;
    options.status_only = true;
    sc.v_uav = 2 * sc.w / sc.f * sc.v_gv;
    EXPECT_EQ(verify_at(sc, plan, options).status, TemporalStatus::complete) << sc.name;
    sc.v_uav = sc.w / sc.f * sc.v_gv * Rational(9, 10);
    EXPECT_EQ(verify_at(sc, plan, options).status, TemporalStatus::failed) << sc.name;
  }
}

}  // namespace
}  // namespace clm
