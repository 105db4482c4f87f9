#include "planner/internal/route_polish.h"

#include "geometry/tolerances.h"

#include <algorithm>
#include <cmath>

namespace clm::approx {

namespace {

/// The distinct arc lengths of a route's stops, increasing.
std::vector<double> columns_of(const Route& route) {
  std::vector<double> out;
  for (const auto& stop : route.stops) out.push_back(stop.s);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

/// The model's least speed of finish(route) for trial routes that differ
/// from the current one in one column. The cover state after every kEvery
/// legs of the current route is kept, and a trial is flown on from the last
/// kept state before its first changed leg. A trial whose first change
/// comes after the current route's binding sample (the one with the
/// largest D / e) was first covered cannot need less speed: that sample's
/// D / e stays. It is priced at the current figure without flying it.
class IncrementalScore {
 public:
  IncrementalScore(const CoverModel& model, const std::function<Route(const Route&)>& finish)
      : model_(model), finish_(finish) {}

  /// Makes `route` the current route; returns its least speed.
  double reset(const Route& route) {
    legs_ = float_legs(model_.path(), finish_(route));
    states_.clear();
    before_.assign(1, 0.0);
    CoverState state = model_.empty_state();
    for (std::size_t i = 0; i < legs_.size(); ++i) {
      if (i % kEvery == 0) states_.push_back(state);
      model_.append(state, legs_[i]);
      before_.push_back(state.flown);
    }
    value_ = model_.least_speed(state);
    binding_ = 0;
    double worst = -1;
    for (std::size_t k = 0; k < state.distance.size(); ++k) {
      const double ratio = state.distance[k] / model_.samples()[k].expiry;
      if (ratio > worst) worst = ratio, binding_ = state.distance[k];
    }
    return value_;
  }

  /// The least speed of `trial`, or the current one when it cannot be lower.
  double price(const Route& trial) const {
    const std::vector<FloatLeg> legs = float_legs(model_.path(), finish_(trial));
    std::size_t i = 0;
    while (i < legs.size() && i < legs_.size() && same(legs[i], legs_[i])) ++i;
    if (i == legs.size() && i == legs_.size()) return value_;
    if (i < before_.size() && binding_ <= before_[i]) return value_;
    const std::size_t from = i / kEvery * kEvery;
    CoverState state = states_[from / kEvery];
    for (std::size_t j = from; j < legs.size(); ++j) model_.append(state, legs[j]);
    return model_.least_speed(state);
  }

 private:
  static constexpr std::size_t kEvery = 8;
  static bool same(const FloatLeg& a, const FloatLeg& b) {
    return a.arc == b.arc && a.from.x == b.from.x && a.from.y == b.from.y && a.to.x == b.to.x && a.to.y == b.to.y &&
           a.center.x == b.center.x && a.center.y == b.center.y && a.rho == b.rho && a.psi0 == b.psi0 &&
           a.angle == b.angle && a.sign == b.sign && a.length == b.length;
  }

  const CoverModel& model_;
  const std::function<Route(const Route&)>& finish_;
  std::vector<FloatLeg> legs_;
  std::vector<CoverState> states_;  // before legs 0, kEvery, 2 kEvery, ...
  std::vector<double> before_;      // length flown before each leg
  double value_ = 0;
  double binding_ = 0;  // D of the binding sample
};

}  // namespace

std::optional<Route> polish_route(const CoverModel& model, const CoverModel* checker, const Scenario& scenario,
                                  const Route& route, const std::function<Route(const Route&)>& finish,
                                  const PolishOptions& options) {
  IncrementalScore score(model, finish);
  const double f = model.f(), d = model.path().length();
  const double original = score.reset(route);
  if (!std::isfinite(original)) return std::nullopt;
  // The gap check between arc lengths a and b: a move changes coverage
  // within f of the column's old and new positions only (its traversal, the
  // ends of the moves along the path that meet it, the edge extensions).
  const auto gap_free = [&](const Route& r, double a, double b) {
    if (checker == nullptr) return true;
    const double hs = checker->station_spacing();
    return checker->covers_stations(float_legs(checker->path(), finish(r)), static_cast<std::size_t>(std::max(0.0, a) / hs),
                                    static_cast<std::size_t>(std::max(0.0, b) / hs) + 1);
  };
  Route polished = route;
  double best = original;
  for (int pass = 0; pass < options.passes; ++pass) {
    bool improved = false;
    std::vector<double> columns = columns_of(polished);
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const double lo = c > 0 ? columns[c - 1] : 0.0, hi = c + 1 < columns.size() ? columns[c + 1] : d;
      bool moved = false;
      for (std::size_t k = 0; k < 2 * options.steps.size() && !moved; ++k) {
        const double from = columns[c], to = from + (k % 2 == 0 ? 1 : -1) * options.steps[k / 2] * f;
        if (to <= lo + tolerance::kSearchPositionMeters || to >= hi - tolerance::kSearchPositionMeters) continue;
        Route trial = polished;
        double placed = to;
        for (auto& stop : trial.stops) {
          if (stop.s != from) continue;
          stop = route_stop(scenario.path, model.path(), to, stop.offset);
          placed = stop.s;
        }
        const double value = score.price(trial);
        if (!(value < best - tolerance::kSearchScoreSlack) || !gap_free(trial, std::min(from, placed) - f, std::max(from, placed) + f)) continue;
        polished = std::move(trial);
        best = score.reset(polished);
        columns[c] = placed;
        moved = improved = true;
      }
    }
    if (!improved) break;
  }
  if (!(best < original - tolerance::kSearchScoreSlack)) return std::nullopt;
  return polished;
}

}  // namespace clm::approx
