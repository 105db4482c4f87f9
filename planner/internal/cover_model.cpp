#include "planner/internal/cover_model.h"

#include <algorithm>
#include <cmath>

namespace clm::approx {

namespace {

double to_double(const Rational& q) { return q.convert_to<double>(); }

/// Cell size of the bucket grid, metres: about a fifth of a footprint side.
constexpr double kCellsPerFootprint = 5;

}  // namespace

CoverModel::CoverModel(const Scenario& scenario, double spacing)
    : CoverModel(scenario, spacing, -to_double(scenario.w) / 2, to_double(scenario.w) / 2) {}

CoverModel::CoverModel(const Scenario& scenario, double spacing, double lo, double hi)
    : path_(scenario.path, to_double(scenario.w)),
      w_(to_double(scenario.w)),
      f_(to_double(scenario.f)),
      v_gv_(to_double(scenario.v_gv)),
      t0_(to_double(scenario.f / scenario.v_gv)),
      lo_(lo),
      hi_(hi) {
  const double d = path_.length();
  const std::size_t ns = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(d / spacing)));
  const std::size_t na = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil((hi - lo) / spacing)));
  const double hs = d / ns, ha = (hi - lo) / na;
  per_station_ = na;
  station_spacing_ = hs;
  double lx = 1e300, ly = 1e300, hx = -1e300, hy = -1e300;
  for (std::size_t i = 0; i < ns; ++i) {
    const double s = (i + 0.5) * hs;
    const double kappa = path_.curvature(s);
    for (std::size_t j = 0; j < na; ++j) {
      const double a = lo + (j + 0.5) * ha;
      Sample sample;
      sample.point = path_.point(s, a);
      // On overlapping corridors s*(x) may lie before s.
      sample.expiry = t0_ + path_.first_arc_length(sample.point).value_or(s) / v_gv_;
      sample.weight = hs * ha * std::max(0.0, 1 - kappa * a);
      area_ += sample.weight;
      samples_.push_back(sample);
      lx = std::min(lx, sample.point.x), ly = std::min(ly, sample.point.y);
      hx = std::max(hx, sample.point.x), hy = std::max(hy, sample.point.y);
    }
  }
  by_expiry_.resize(samples_.size());
  for (std::size_t k = 0; k < samples_.size(); ++k) by_expiry_[k] = k;
  std::stable_sort(by_expiry_.begin(), by_expiry_.end(),
                   [this](std::size_t a, std::size_t b) { return samples_[a].expiry < samples_[b].expiry; });
  scratch_.assign(samples_.size(), 0);
  cell_ = f_ / kCellsPerFootprint;
  lx_ = lx, ly_ = ly;
  nx_ = static_cast<std::size_t>((hx - lx) / cell_) + 1;
  ny_ = static_cast<std::size_t>((hy - ly) / cell_) + 1;
  buckets_.resize(nx_ * ny_);
  for (std::size_t k = 0; k < samples_.size(); ++k) {
    const auto ix = static_cast<std::size_t>((samples_[k].point.x - lx_) / cell_);
    const auto iy = static_cast<std::size_t>((samples_[k].point.y - ly_) / cell_);
    buckets_[iy * nx_ + ix].push_back(k);
  }
}

std::vector<std::size_t> CoverModel::cells_near(const std::array<double, 4>& box) const {
  std::vector<std::size_t> out;
  const auto clamp_index = [](double v, std::size_t n) {
    return static_cast<std::size_t>(std::clamp(v, 0.0, static_cast<double>(n - 1)));
  };
  if (box[2] < lx_ || box[3] < ly_) return out;
  const std::size_t x0 = clamp_index((box[0] - lx_) / cell_, nx_), x1 = clamp_index((box[2] - lx_) / cell_, nx_);
  const std::size_t y0 = clamp_index((box[1] - ly_) / cell_, ny_), y1 = clamp_index((box[3] - ly_) / cell_, ny_);
  for (std::size_t y = y0; y <= y1; ++y) {
    for (std::size_t x = x0; x <= x1; ++x) out.push_back(y * nx_ + x);
  }
  return out;
}

CoverState CoverModel::empty_state() const {
  CoverState out;
  out.distance.assign(samples_.size(), kNever);
  return out;
}

void CoverModel::append(CoverState& state, const FloatLeg& leg) const {
  if (leg.length <= 0) return;
  const auto box = swath_bounds(leg, f_, 0);
  const LegCoverTest cover(leg, f_);
  const bool first = !state.started;
  state.started = true;
  for (const std::size_t cell : cells_near(box)) {
    for (const std::size_t k : buckets_[cell]) {
      if (state.distance[k] != kNever) continue;
      const XY& p = samples_[k].point;
      if (p.x < box[0] || p.x > box[2] || p.y < box[1] || p.y > box[3]) continue;
      if (first && start_square_contains(leg, f_, p)) {
        state.distance[k] = 0;
        continue;
      }
      if (const auto q = cover(p)) state.distance[k] = state.flown + *q;
    }
  }
  state.flown += leg.length;
}

std::vector<std::pair<std::size_t, float>> CoverModel::newly_covered(const CoverState& state,
                                                                     const std::vector<FloatLeg>& legs) const {
  std::vector<std::pair<std::size_t, float>> out;
  double flown = state.flown;
  bool started = state.started;
  for (const auto& leg : legs) {
    if (leg.length <= 0) continue;
    const auto box = swath_bounds(leg, f_, 0);
    const LegCoverTest cover(leg, f_);
    const bool first = !started;
    started = true;
    for (const std::size_t cell : cells_near(box)) {
      for (const std::size_t k : buckets_[cell]) {
        if (state.distance[k] != kNever || scratch_[k]) continue;
        const XY& p = samples_[k].point;
        if (p.x < box[0] || p.x > box[2] || p.y < box[1] || p.y > box[3]) continue;
        std::optional<double> q;
        if (first && start_square_contains(leg, f_, p)) {
          q = -flown;  // distance 0
        } else {
          q = cover(p);
        }
        if (q) {
          scratch_[k] = 1;
          out.emplace_back(k, static_cast<float>(flown + *q));
        }
      }
    }
    flown += leg.length;
  }
  for (const auto& [k, d] : out) scratch_[k] = 0;
  return out;
}

std::size_t CoverModel::mark_covered(const std::vector<FloatLeg>& legs, std::size_t begin, std::size_t end, double side) const {
  std::array<double, 4> window{samples_[begin].point.x, samples_[begin].point.y, samples_[begin].point.x, samples_[begin].point.y};
  for (std::size_t k = begin; k < end; ++k) {
    const XY& p = samples_[k].point;
    window = {std::min(window[0], p.x), std::min(window[1], p.y), std::max(window[2], p.x), std::max(window[3], p.y)};
  }
  std::size_t covered = 0;
  for (const auto& leg : legs) {
    if (leg.length <= 0) continue;
    const auto swath = swath_bounds(leg, side, 0);
    const LegCoverTest cover(leg, side);
    const std::array<double, 4> box{std::max(swath[0], window[0]), std::max(swath[1], window[1]), std::min(swath[2], window[2]),
                                    std::min(swath[3], window[3])};
    if (box[0] > box[2] || box[1] > box[3]) continue;
    for (const std::size_t cell : cells_near(box)) {
      for (const std::size_t k : buckets_[cell]) {
        if (k < begin || k >= end || scratch_[k]) continue;
        const XY& p = samples_[k].point;
        if (p.x < box[0] || p.x > box[2] || p.y < box[1] || p.y > box[3]) continue;
        if (cover(p)) scratch_[k] = 1, ++covered;
      }
    }
  }
  return covered;
}

bool CoverModel::covers_stations(const std::vector<FloatLeg>& legs, std::size_t first, std::size_t last) const {
  last = std::min(last, samples_.size() / per_station_);
  if (first >= last) return true;
  const std::size_t begin = first * per_station_, end = last * per_station_;
  const bool all = mark_covered(legs, begin, end, f_) == end - begin;
  std::fill(scratch_.begin() + static_cast<std::ptrdiff_t>(begin), scratch_.begin() + static_cast<std::ptrdiff_t>(end), 0);
  return all;
}

std::vector<std::size_t> CoverModel::thinly_covered(const std::vector<FloatLeg>& legs, std::size_t first, std::size_t last,
                                                    double margin) const {
  last = std::min(last, samples_.size() / per_station_);
  std::vector<std::size_t> out;
  if (first >= last) return out;
  const std::size_t begin = first * per_station_, end = last * per_station_;
  mark_covered(legs, begin, end, f_ - 2 * margin);
  for (std::size_t k = begin; k < end; ++k) {
    if (!scratch_[k]) out.push_back(k);
    scratch_[k] = 0;
  }
  return out;
}

void CoverModel::append(CoverState& state, const std::vector<FloatLeg>& legs) const {
  for (const auto& leg : legs) append(state, leg);
}

CoverState CoverModel::evaluate(const Plan& plan) const {
  CoverState state = empty_state();
  for (const auto& leg : plan.legs) {
    if (const auto l = float_leg(leg)) append(state, *l);
  }
  return state;
}

double CoverModel::least_speed(const CoverState& state) const {
  return least_speed_until(state, std::numeric_limits<double>::infinity());
}

double CoverModel::least_speed_until(const CoverState& state, double expiry_limit) const {
  double worst = 0;
  for (std::size_t k = 0; k < samples_.size(); ++k) {
    if (samples_[k].expiry > expiry_limit) continue;
    if (state.distance[k] == kNever) return kNever;
    worst = std::max(worst, state.distance[k] / samples_[k].expiry);
  }
  return worst;
}

double CoverModel::least_speed_of_covered(const CoverState& state) const {
  double worst = 0;
  for (std::size_t k = 0; k < samples_.size(); ++k) {
    if (state.distance[k] != kNever) worst = std::max(worst, static_cast<double>(state.distance[k]) / samples_[k].expiry);
  }
  return worst;
}

double CoverModel::uncovered_area(const CoverState& state) const {
  double out = 0;
  for (std::size_t k = 0; k < samples_.size(); ++k) {
    if (state.distance[k] == kNever) out += samples_[k].weight;
  }
  return out;
}

double CoverModel::timely_area(const CoverState& state, double v) const {
  double out = 0;
  for (std::size_t k = 0; k < samples_.size(); ++k) {
    if (state.distance[k] <= v * samples_[k].expiry) out += samples_[k].weight;
  }
  return out;
}

}  // namespace clm::approx
