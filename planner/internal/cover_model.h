#pragma once
/// \file Search guidance only: the least-speed and max-coverage searches
/// rank candidate plans with this approximate model, never certify them.
///
/// With horizon "full" a plan has no hovers, so at speed v the UAV reaches
/// distance D along its plan at time D / v. A point x is first covered at
/// D(x) / v, where D(x) is the distance flown until a footprint first holds
/// x (independent of v), and expires at e(x) = t0 + s*(x) / v_gv. A gap-free
/// plan is therefore complete at v exactly when v >= D(x) / e(x) for every x:
/// its least complete speed is sup_x D(x) / e(x). The model evaluates
/// D(x) / e(x) on a grid of sample points (doubles), so it can miss thin
/// slivers and the worst point between samples; the exact verifier decides.

#include "planner/internal/float_geometry.h"

#include <limits>
#include <vector>

namespace clm::approx {

/// One sample point of the corridor.
struct Sample {
  XY point;
  double expiry = 0;  ///< t0 + s*(x) / v_gv
  double weight = 0;  ///< the corridor area it stands for, m^2
};

/// First-cover distances of every sample for a plan prefix.
struct CoverState {
  std::vector<float> distance;  ///< D(x); infinity while not covered
  double flown = 0;              ///< length of the prefix
  bool started = false;          ///< the start square has been counted
};

class CoverModel {
 public:
  static constexpr float kNever = std::numeric_limits<float>::infinity();

  /// Samples on a grid of `spacing` metres in path coordinates (s, offset),
  /// station by station: sample k is at station k / per_station().
  CoverModel(const Scenario& scenario, double spacing);
  /// The same over the band of offsets [lo, hi] only (one UAV's lane of a
  /// team: a lane's search needs only its own points covered).
  CoverModel(const Scenario& scenario, double spacing, double lo, double hi);

  const FloatPath& path() const { return path_; }
  const std::vector<Sample>& samples() const { return samples_; }
  double f() const { return f_; }
  double w() const { return w_; }
  /// The band the samples fill: -w/2 and w/2 unless a lane's.
  double lo() const { return lo_; }
  double hi() const { return hi_; }
  double v_gv() const { return v_gv_; }
  double t0() const { return t0_; }
  double corridor_area() const { return area_; }
  /// Samples per station (one per offset), and the stations' spacing along
  /// the path (station i is at arc length (i + 1/2) station_spacing()).
  std::size_t per_station() const { return per_station_; }
  double station_spacing() const { return station_spacing_; }

  CoverState empty_state() const;
  /// Flies `leg` after the prefix in `state`.
  void append(CoverState& state, const FloatLeg& leg) const;
  void append(CoverState& state, const std::vector<FloatLeg>& legs) const;
  /// The samples that `legs`, flown after the prefix in `state`, cover first,
  /// with their first-cover distances (state unchanged).
  std::vector<std::pair<std::size_t, float>> newly_covered(const CoverState& state, const std::vector<FloatLeg>& legs) const;
  /// Whether `legs` cover every sample of the stations [first, last) (a gap
  /// check over a stretch of the path: only those samples are tested).
  bool covers_stations(const std::vector<FloatLeg>& legs, std::size_t first, std::size_t last) const;
  /// The samples of the stations [first, last) that no footprint of `legs`
  /// covers once shrunk to side f - 2 margin, in increasing index order: the
  /// places where coverage holds by less than `margin`, which a grid check
  /// cannot tell from slivers narrower than its spacing.
  std::vector<std::size_t> thinly_covered(const std::vector<FloatLeg>& legs, std::size_t first, std::size_t last,
                                          double margin) const;
  /// Sample indices in increasing order of expiry.
  const std::vector<std::size_t>& by_expiry() const { return by_expiry_; }
  /// The state of a whole exact plan (hovers ignored: full horizon).
  CoverState evaluate(const Plan& plan) const;

  /// sup D(x) / e(x) over the samples; infinity when one is never covered.
  double least_speed(const CoverState& state) const;
  /// sup D(x) / e(x) over the covered samples only.
  double least_speed_of_covered(const CoverState& state) const;
  /// The same over the samples whose expiry is at most `expiry_limit`.
  double least_speed_until(const CoverState& state, double expiry_limit) const;
  /// Area of the samples not covered.
  double uncovered_area(const CoverState& state) const;
  /// Area mapped no later than it expires at speed v.
  double timely_area(const CoverState& state, double v) const;

 private:
  std::vector<std::size_t> cells_near(const std::array<double, 4>& box) const;
  /// Marks in scratch_ the samples [begin, end) that footprints of side
  /// `side` along `legs` cover; their number (the caller clears the marks).
  std::size_t mark_covered(const std::vector<FloatLeg>& legs, std::size_t begin, std::size_t end, double side) const;

  FloatPath path_;
  double w_, f_, v_gv_, t0_;
  double lo_, hi_;
  double area_ = 0;
  std::size_t per_station_ = 1;
  double station_spacing_ = 0;
  std::vector<Sample> samples_;
  std::vector<std::size_t> by_expiry_;
  mutable std::vector<char> scratch_;  // marks, all zero between calls
  // Bucket grid over the samples' bounding box.
  double cell_ = 0, lx_ = 0, ly_ = 0;
  std::size_t nx_ = 0, ny_ = 0;
  std::vector<std::vector<std::size_t>> buckets_;
};

}  // namespace clm::approx
