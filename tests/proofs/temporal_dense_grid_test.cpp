// The temporal verifier against an independent model, point by point on
// dense grids (issue 13: a certified late area 2.6 % too small went through
// 1500 random samples, the late region being 1 % of the corridor).
//
// For each scenario the verifier reports every final cell's certainly
// timely and certainly late regions. On a grid over the whole corridor the
// model of tests/support/first_cover_oracle.h (its own leg times, corridor
// test and cover times) decides each point, and
//   - no point the model finds late or never mapped may lie inside a region
//     certified timely, no point it finds timely inside one certified late
//     (exact containment of exact grid points);
//   - the certified late and never areas must contain the model's grid
//     estimates within their error: squares at the late boundary (a
//     neighbour disagrees) are resampled ten times finer, and each square
//     still across it counts as half wrong.

#include "geometry/random_path.h"
#include "planner/planner.h"
#include "proofs/temporal_verifier.h"
#include "support/first_cover_oracle.h"
#include "support/grid_estimate.h"
#include "test_data.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <map>

namespace clm {
namespace {

using oracle::FirstCoverOracle;
using oracle::Verdict;

struct GridCase {
  std::string name;
  std::function<Scenario()> scenario;
  /// Grid step for the point-by-point check, metres (a rational, so grid
  /// points are exact).
  Rational step;
  /// Coverage tolerance of the verifier, percentage points.
  Rational tolerance_percent{1, 100};
  /// At least this much is late (m^2): the check must see late points.
  double least_late = 0;
  /// The plan, when not the scenario's planner's.
  std::function<TeamPlan(const Scenario&)> plan;
};

/// The scenario's CLM plan flown by two UAVs: the first half of its legs
/// and the second half, both from t = 0 (their legs differ, so each UAV's
/// own timeline matters).
TeamPlan halves_of_clm(const Scenario& sc) {
  const Plan single = make_planner("clm-certified")->plan(sc);
  const std::size_t half = single.legs.size() / 2;
  Plan first, second;
  first.start = single.start;
  first.legs.assign(single.legs.begin(), single.legs.begin() + static_cast<long>(half));
  Point2 here = single.start;
  for (std::size_t i = 0; i < half; ++i) here = leg_end(single.legs[i], here);
  second.start = here;
  second.legs.assign(single.legs.begin() + static_cast<long>(half), single.legs.end());
  return TeamPlan(std::vector<Plan>{first, second});
}

/// Four (or more) arcs of radius R alternating left, right, ... each with
/// tan(theta/2) = 24/191 (issue 13's path).
Scenario alternating(int arcs, const Rational& radius, const Rational& v_uav, const std::string& planner) {
  std::vector<Piece> pieces;
  for (int i = 0; i < arcs; ++i) pieces.push_back(ArcPiece{radius, i % 2 == 0 ? Turn::left : Turn::right, Rational(24, 191), {}});
  return Scenario{"alternating", Path({0, 0}, {1, 0}, pieces), 400, 100, 5, v_uav, 0, std::nullopt, planner, Side::right};
}

Scenario from_data(const std::string& file, const std::optional<Rational>& v_uav, const std::string& planner,
                   const std::optional<Rational>& horizon = std::nullopt, std::size_t uavs = 1) {
  Scenario sc = test::load_scenario(std::string(CLM_DATA_DIR) + "/" + file);
  if (v_uav) sc.v_uav = *v_uav;
  sc.planner = planner;
  if (horizon) sc.horizon = horizon;
  sc.uavs = uavs;
  return sc;
}

/// The certificates of the final cells, found by the grid square of their box.
class CertificateIndex {
 public:
  explicit CertificateIndex(std::vector<CellCertificate> cells, double side) : cells_(std::move(cells)), side_(side) {
    for (std::size_t i = 0; i < cells_.size(); ++i) {
      const Box& b = cells_[i].box;
      const bool timely = !cells_[i].certainly_timely.is_empty(), late = !cells_[i].certainly_late.is_empty();
      for (long x = key(b.lo.x); x <= key(b.hi.x); ++x) {
        for (long y = key(b.lo.y); y <= key(b.hi.y); ++y) {
          if (timely) timely_[{x, y}].push_back(i);
          if (late) late_[{x, y}].push_back(i);
        }
      }
    }
  }
  /// Is the exact point `exact()`, near (x, y), inside the interior of a
  /// region the cells certify (timely, or late)?
  template <class ExactPoint>
  bool certifies(double x, double y, const ExactPoint& exact, bool timely) const {
    const auto& squares = timely ? timely_ : late_;
    const auto it = squares.find({key(x), key(y)});
    if (it == squares.end()) return false;
    const Point2 p = exact();
    for (const std::size_t i : it->second) {
      const CellCertificate& c = cells_[i];
      if (p.x < c.box.lo.x || p.x > c.box.hi.x || p.y < c.box.lo.y || p.y > c.box.hi.y) continue;
      if ((timely ? c.certainly_timely : c.certainly_late).contains_in_interior(p)) return true;
    }
    return false;
  }

 private:
  long key(const Rational& v) const { return key(v.convert_to<double>()); }
  long key(double v) const { return static_cast<long>(std::floor(v / side_)); }
  std::vector<CellCertificate> cells_;
  double side_;
  /// Cells with certainly timely (late) points, by grid square.
  std::map<std::pair<long, long>, std::vector<std::size_t>> timely_, late_;
};

/// 1 late, 2 never mapped, 0 otherwise.
int late_or_never(Verdict v) { return v == Verdict::late ? 1 : (v == Verdict::never ? 2 : 0); }

class TemporalDenseGrid : public ::testing::TestWithParam<GridCase> {};

TEST_P(TemporalDenseGrid, EveryCertifiedPointAgreesWithAnIndependentModel) {
  const GridCase& gc = GetParam();
  const Scenario sc = gc.scenario();
  const TeamPlan plan = gc.plan ? gc.plan(sc) : make_planner(sc.planner)->plan_team(sc);
  const Corridor corridor(sc.path, sc.w);
  const SpatialResult spatial = verify_spatial(corridor, plan, sc.f);
  TemporalOptions options;
  options.tolerance_percent = gc.tolerance_percent;
  std::vector<CellCertificate> cells;
  options.on_final_cell = [&](const CellCertificate& c) { cells.push_back(c); };
  const TemporalResult r = verify_temporal(corridor, plan, sc, spatial, options);
  ASSERT_NE(r.status, TemporalStatus::undecided) << r.reason;
  ASSERT_TRUE(r.reason.empty()) << r.reason;
  const CertificateIndex index(std::move(cells), 2 * sc.f.convert_to<double>());
  const FirstCoverOracle model(sc, plan);

  // Grid points x0 + i h, y0 + j h, offset so that none lands on the
  // rational lines of the plan and corridor.
  const auto bounds = model.bounds();
  const double h = gc.step.convert_to<double>();
  const Rational x0 = Rational(static_cast<long>(std::floor(bounds[0]))) + gc.step * Rational(5317, 10000);
  const Rational y0 = Rational(static_cast<long>(std::floor(bounds[1]))) + gc.step * Rational(2791, 10000);
  // Enough points to pass the box's far sides.
  const long nx = static_cast<long>(std::ceil((bounds[2] - x0.convert_to<double>()) / h)) + 1;
  const long ny = static_cast<long>(std::ceil((bounds[3] - y0.convert_to<double>()) / h)) + 1;
  // The model's verdicts, with a frame of points outside the corridor (in
  // doubles: the exact grid point is built only where a region is tested).
  const double x0d = x0.convert_to<double>(), y0d = y0.convert_to<double>();
  std::vector<Verdict> verdicts(static_cast<std::size_t>((nx + 2) * (ny + 2)), Verdict::outside);
  for (long j = 0; j < ny; ++j) {
    for (long i = 0; i < nx; ++i) {
      verdicts[static_cast<std::size_t>((j + 1) * (nx + 2) + i + 1)] = model.verdict(x0d + i * h, y0d + j * h);
    }
  }
  long late_points = 0, sampled_late = 0, certified_late = 0, wrong_timely = 0, wrong_late = 0;
  double earliest_failed_expiry = std::numeric_limits<double>::infinity();
  std::string first_wrong;
  for (long j = 0; j < ny; ++j) {
    for (long i = 0; i < nx; ++i) {
      const Verdict v = verdicts[static_cast<std::size_t>((j + 1) * (nx + 2) + i + 1)];
      if (v == Verdict::outside || v == Verdict::too_close) continue;
      const double x = x0d + i * h, y = y0d + j * h;
      const auto exact = [&] { return Point2{x0 + gc.step * i, y0 + gc.step * j}; };
      const auto where = [&] { return "(" + std::to_string(x) + ", " + std::to_string(y) + ")"; };
      if ((v == Verdict::late || v == Verdict::never) && index.certifies(x, y, exact, true) && ++wrong_timely == 1) {
        first_wrong = where() + " certified timely";
      }
      if (v == Verdict::timely && index.certifies(x, y, exact, false) && ++wrong_late == 1) first_wrong = where() + " certified late";
      if (v == Verdict::late || v == Verdict::never) earliest_failed_expiry = std::min(earliest_failed_expiry, *model.times(x, y).expiry);
      // That the check sees certified late points at all: every 16th.
      if (v == Verdict::late && ++late_points % 16 == 0) {
        ++sampled_late;
        certified_late += index.certifies(x, y, exact, false);
      }
    }
  }
  const double cell = h * h;
  EXPECT_EQ(wrong_timely, 0) << gc.name << ": " << wrong_timely * cell << " m^2 of late points certified timely, first "
                             << first_wrong;
  EXPECT_EQ(wrong_late, 0) << gc.name << ": " << wrong_late * cell << " m^2 of timely points certified late, first " << first_wrong;
  EXPECT_GE(late_points * cell, gc.least_late) << gc.name;
  if (gc.least_late > 0) {
    EXPECT_GT(certified_late, sampled_late / 2) << gc.name << ": the check saw few certified late points";
  }

  std::vector<int> kinds(verdicts.size());
  std::transform(verdicts.begin(), verdicts.end(), kinds.begin(), late_or_never);
  const oracle::KindOf kind_of = [&](double x, double y) { return late_or_never(model.verdict(x, y)); };
  const oracle::GridAreas areas = oracle::estimate_areas(kind_of, kinds, x0d, y0d, nx, ny, h);
  const struct {
    double late, late_error, never, never_error;
  } e{areas.first, areas.first_error, areas.second, areas.second_error};
  const double late_lo = r.late_area.lo_rational().convert_to<double>(), late_hi = r.late_area.hi_rational().convert_to<double>();
  EXPECT_LE(late_lo, e.late + e.late_error) << gc.name << ": grid late " << e.late << " +- " << e.late_error << ", certified "
                                            << r.late_area.text();
  EXPECT_GE(late_hi, e.late - e.late_error) << gc.name << ": grid late " << e.late << " +- " << e.late_error << ", certified "
                                            << r.late_area.text();
  const double never_lo = r.never_area.lo_rational().convert_to<double>(), never_hi = r.never_area.hi_rational().convert_to<double>();
  EXPECT_LE(never_lo, e.never + e.never_error) << gc.name << ": grid never " << e.never << " +- " << e.never_error;
  EXPECT_GE(never_hi, e.never - e.never_error) << gc.name << ": grid never " << e.never << " +- " << e.never_error;
  // The earliest failure: no failed grid point expires before its
  // enclosure, nor a gap's earliest vertex (from the spatial verifier);
  // the witness fails by the model, at an expiry inside the enclosure.
  if (r.status == TemporalStatus::failed) {
    ASSERT_TRUE(r.first_failure.has_value());
    const Interval& t = r.first_failure->time;
    EXPECT_LE(t.width(), 1e-3) << gc.name << ": " << t.text();
    EXPECT_LE(t.lo_rational().convert_to<double>(), earliest_failed_expiry + oracle::kDecisionMargin)
        << gc.name << ": a grid point fails at " << earliest_failed_expiry << ", before " << t.text();
    for (const Gap& g : spatial.gaps) {
      const Interval gap_start = Interval(sc.f / sc.v_gv) + g.s_range[0] / Interval(sc.v_gv);
      EXPECT_LE(t.lo_rational(), gap_start.hi_rational()) << gc.name << ": a gap expires from " << gap_start.text();
    }
    const double wx = r.first_failure->witness.x.convert_to<double>(), wy = r.first_failure->witness.y.convert_to<double>();
    const oracle::PointTimes w = model.times(wx, wy);
    ASSERT_TRUE(w.expiry.has_value()) << gc.name << ": the witness is outside the corridor";
    EXPECT_TRUE(!w.cover || *w.cover > *w.expiry + oracle::kDecisionMargin) << gc.name << ": the witness is mapped in time";
    EXPECT_GE(*w.expiry, t.lo_rational().convert_to<double>() - oracle::kDecisionMargin) << gc.name;
    EXPECT_LE(*w.expiry, t.hi_rational().convert_to<double>() + oracle::kDecisionMargin) << gc.name;
  } else {
    EXPECT_EQ(earliest_failed_expiry, std::numeric_limits<double>::infinity()) << gc.name << ": complete, yet a grid point fails";
  }
  std::cout << gc.name << ": first failure " << (r.first_failure ? r.first_failure->time.text(9) : "none") << " (grid "
            << earliest_failed_expiry << "); late certified " << r.late_area.text(8) << ", grid " << e.late << " +- " << e.late_error
            << "; never certified " << r.never_area.text(8) << ", grid " << e.never << " +- " << e.never_error << "; "
            << r.cell_evaluations << " cells\n";
}

std::vector<GridCase> grid_cases() {
  const Rational quarter(1, 4), half(1, 2), one(1);
  return {
      // Issue 13's case: radius w/2 alternating, traversals lying over the
      // piece before theirs, transits centred on a later arc's centre.
      {"issue13_alternating_25", [] { return alternating(4, 200, 25, "clm"); }, quarter, Rational(1, 100), 700, nullptr},
      {"issue13_alternating_18", [] { return alternating(4, 200, 18, "clm"); }, quarter, Rational(1, 100), 5000, nullptr},
      {"alternating20_clm_25", [] { return alternating(20, 200, 25, "clm"); }, half, Rational(1, 100), 700, nullptr},
      {"alternating8_radius300_22", [] { return alternating(8, 300, 22, "clm"); }, half, Rational(1, 50), 1000, nullptr},
      // Radius w/2: the inner edge is a point and inner transits have radius f/2.
      {"r200_certified_25", [] { return from_data("r200.json", std::nullopt, "clm-certified"); }, half, Rational(1, 50), 10000, nullptr},
      {"r400_clm_25", [] { return from_data("r400.json", std::nullopt, "clm"); }, half, Rational(1, 10), 10000, nullptr},
      {"r400_horizon150_certified_28", [] { return from_data("r400.json", Rational(28), "clm-certified", Rational(150)); }, half,
       Rational(1, 50), 0, nullptr},
      {"spiral_certified_22", [] { return from_data("spiral.json", Rational(22), "clm-certified"); }, one, Rational(1, 10), 100, nullptr},
      {"worst_single_arc_chord", [] { return from_data("worst_single_arc_chord.json", std::nullopt, "clm"); }, Rational(1, 10),
       Rational(1, 50), 1000, nullptr},
      {"worst_alternating_chord_certified", [] { return from_data("worst_alternating_chord.json", std::nullopt, "clm-certified"); },
       Rational(1, 10), Rational(1, 50), 100, nullptr},
      // Teams: the union of the UAVs' footprints, each UAV on its own clock.
      {"r400_two_lanes_12", [] { return from_data("r400.json", Rational(12), "clm-certified", std::nullopt, 2); }, one,
       Rational(1, 10), 1000, nullptr},
      {"r200_halves_of_a_plan_14",
       [] { return from_data("r200.json", Rational(14), "clm-certified", std::nullopt, 2); }, one, Rational(1, 10), 1000,
       halves_of_clm},
      {"alternating_three_balanced_7", [] {
         Scenario sc = alternating(4, 200, 7, "clm-balanced");
         sc.uavs = 3;
         return sc;
       }, quarter, Rational(1, 20), 100, nullptr},
  };
}

INSTANTIATE_TEST_SUITE_P(Scenarios, TemporalDenseGrid, ::testing::ValuesIn(grid_cases()),
                         [](const ::testing::TestParamInfo<GridCase>& info) { return info.param.name; });

}  // namespace
}  // namespace clm
