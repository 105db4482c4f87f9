#include "planner/internal/route_polish.h"

#include "geometry/tolerances.h"

#include <algorithm>
#include <cmath>

namespace clm::approx {

namespace {

/// The least relative drop of the excess a flattening move must bring.
constexpr double kFlatterBy = 1e-6;

/// The distinct arc lengths of a route's stops, increasing.
std::vector<double> columns_of(const Route& route) {
  std::vector<double> out;
  for (const auto& stop : route.stops) out.push_back(stop.s);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

/// The model's figures of finish(route) for trial routes that differ from
/// the current one in one column: its least speed, and how much of the
/// corridor is nearly as late as the binding sample (the area-weighted
/// excess of D / e over (1 - band) times the least speed). The cover state
/// after every kEvery legs of the current route is kept, and a trial is
/// flown on from the last kept state before its first changed leg. A trial
/// whose first change comes after every sample it could improve was first
/// covered is priced at the current figures without flying it: after the
/// binding sample (the one with the largest D / e) for the least speed,
/// after the last sample of the excess for both.
class IncrementalScore {
 public:
  IncrementalScore(const CoverModel& model, const std::function<Route(const Route&)>& finish, double band)
      : model_(model), finish_(finish), band_(band) {}

  struct Figures {
    double least_speed = 0;
    double excess = 0;
  };

  /// Makes `route` the current route; returns its figures.
  Figures reset(const Route& route) {
    legs_ = float_legs(model_.path(), finish_(route));
    states_.clear();
    before_.assign(1, 0.0);
    CoverState state = model_.empty_state();
    for (std::size_t i = 0; i < legs_.size(); ++i) {
      if (i % kEvery == 0) states_.push_back(state);
      model_.append(state, legs_[i]);
      before_.push_back(state.flown);
    }
    current_.least_speed = model_.least_speed(state);
    current_.excess = 0;
    binding_ = 0;
    last_late_ = 0;
    double worst = -1;
    const double floor = current_.least_speed * (1 - band_);
    for (std::size_t k = 0; k < state.distance.size(); ++k) {
      const double ratio = state.distance[k] / model_.samples()[k].expiry;
      if (ratio > worst) worst = ratio, binding_ = state.distance[k];
      if (ratio <= floor) continue;
      current_.excess += (ratio - floor) * model_.samples()[k].weight;
      last_late_ = std::max(last_late_, static_cast<double>(state.distance[k]));
    }
    return current_;
  }

  /// The figures of `trial`; the current ones where neither can be lower
  /// (only the least speed's, with `excess_too` false).
  Figures price(const Route& trial, bool excess_too) const {
    const std::vector<FloatLeg> legs = float_legs(model_.path(), finish_(trial));
    std::size_t i = 0;
    while (i < legs.size() && i < legs_.size() && same(legs[i], legs_[i])) ++i;
    if (i == legs.size() && i == legs_.size()) return current_;
    if (i < before_.size() && (excess_too ? last_late_ : binding_) <= before_[i]) return current_;
    const std::size_t from = i / kEvery * kEvery;
    CoverState state = states_[from / kEvery];
    for (std::size_t j = from; j < legs.size(); ++j) model_.append(state, legs[j]);
    const double least = model_.least_speed(state);
    return {least, excess_too ? excess(state, current_.least_speed) : current_.excess};
  }

 private:
  static constexpr std::size_t kEvery = 8;
  static bool same(const FloatLeg& a, const FloatLeg& b) {
    return a.arc == b.arc && a.from.x == b.from.x && a.from.y == b.from.y && a.to.x == b.to.x && a.to.y == b.to.y &&
           a.center.x == b.center.x && a.center.y == b.center.y && a.rho == b.rho && a.psi0 == b.psi0 &&
           a.angle == b.angle && a.sign == b.sign && a.length == b.length;
  }
  /// The area-weighted excess of D / e over (1 - band) times `least`.
  double excess(const CoverState& state, double least) const {
    const double floor = least * (1 - band_);
    double out = 0;
    for (std::size_t k = 0; k < state.distance.size(); ++k) {
      const double ratio = state.distance[k] / model_.samples()[k].expiry;
      if (ratio > floor) out += (ratio - floor) * model_.samples()[k].weight;
    }
    return out;
  }

  const CoverModel& model_;
  const std::function<Route(const Route&)>& finish_;
  double band_;
  std::vector<FloatLeg> legs_;
  std::vector<CoverState> states_;  // before legs 0, kEvery, 2 kEvery, ...
  std::vector<double> before_;      // length flown before each leg
  Figures current_;
  double binding_ = 0;    // D of the binding sample
  double last_late_ = 0;  // largest D among the samples of the excess
};

/// The rows of a route: runs of consecutive stops at one offset strictly
/// inside the extreme offsets +-(w - f)/2 (a lane, the transfer between two
/// partial traversals, a turnaround's end), as [first, last] stop indices.
/// Shifting a row's offset changes how far the across moves beside it
/// reach; the extreme rows stay (the edge extensions are built on them).
std::vector<std::pair<std::size_t, std::size_t>> rows_of(const Route& route, const Rational& extreme) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  const auto& stops = route.stops;
  for (std::size_t i = 0; i < stops.size();) {
    std::size_t j = i;
    while (j + 1 < stops.size() && stops[j + 1].offset == stops[i].offset) ++j;
    if (stops[i].offset != extreme && stops[i].offset != -extreme) out.emplace_back(i, j);
    i = j + 1;
  }
  return out;
}

}  // namespace

std::optional<Route> polish_route(const CoverModel& model, const CoverModel* checker, const Scenario& scenario,
                                  const Route& route, const std::function<Route(const Route&)>& finish,
                                  const PolishOptions& options) {
  IncrementalScore score(model, finish, options.flatten_band);
  const double f = model.f(), d = model.path().length();
  const IncrementalScore::Figures original = score.reset(route);
  if (!std::isfinite(original.least_speed)) return std::nullopt;
  // The gap check between arc lengths a and b: a move changes coverage
  // within f of the column's old and new positions only (its traversal, the
  // ends of the moves along the path that meet it, the edge extensions).
  const auto stations = [&](double a, double b) {
    const double hs = checker->station_spacing();
    return std::pair{static_cast<std::size_t>(std::max(0.0, a) / hs), static_cast<std::size_t>(std::max(0.0, b) / hs) + 1};
  };
  const auto checker_legs = [&](const Route& r) { return float_legs(checker->path(), finish(r)); };
  const auto gap_free = [&](const std::vector<FloatLeg>& legs, double a, double b) {
    const auto [first, last] = stations(a, b);
    return checker->covers_stations(legs, first, last);
  };
  // A row's shift moves the edge of the band its move along maps; where that
  // edge met other footprints, a sliver narrower than the gap check's grid
  // can open (on a half turn of radius w/2 a transfer shifted from -50 to
  // -52 m left 0.009 m^2 between it and two traversals' corners, 4 cm
  // wide). So a row move must also thin the coverage nowhere: no sample
  // that footprints shrunk by the grid's spacing on each side covered
  // before may be left uncovered by them after.
  const auto thinly_covered = [&](const std::vector<FloatLeg>& legs, double a, double b) {
    const auto [first, last] = stations(a, b);
    return checker->thinly_covered(legs, first, last, checker->station_spacing());
  };
  Route polished = route;
  IncrementalScore::Figures best = original;
  bool changed = false;
  // The columns c, ..., c + width - 1 shifted together by the first step
  // (either way) that `better` accepts and the gap check passes, staying
  // between the columns beside them: polished, best and score follow. Their
  // new arc lengths, or nothing.
  const auto move_block = [&](const std::vector<double>& columns, std::size_t c, std::size_t width, const auto& better,
                              bool flatten, bool forward_only = false) -> std::optional<std::vector<double>> {
    const std::size_t e = c + width - 1;
    const double lo = c > 0 ? columns[c - 1] : 0.0, hi = e + 1 < columns.size() ? columns[e + 1] : d;
    for (std::size_t k = 0; k < 2 * options.steps.size(); ++k) {
      if (forward_only && k > 0) break;
      const double delta = (k % 2 == 0 ? 1 : -1) * options.steps[k / 2] * f;
      if (columns[c] + delta <= lo + tolerance::kSearchPositionMeters || columns[e] + delta >= hi - tolerance::kSearchPositionMeters) {
        continue;
      }
      Route trial = polished;
      // Where each column's stops land (route_stop snaps the arc length:
      // every stop of a column is placed from the same target).
      std::vector<double> placed(width);
      for (std::size_t j = 0; j < width; ++j) placed[j] = columns[c + j] + delta;
      const auto first = columns.begin() + static_cast<std::ptrdiff_t>(c);
      for (auto& stop : trial.stops) {
        const auto j = static_cast<std::size_t>(std::find(first, first + static_cast<std::ptrdiff_t>(width), stop.s) - first);
        if (j == width) continue;
        stop = route_stop(scenario.path, model.path(), columns[c + j] + delta, stop.offset);
        placed[j] = stop.s;
      }
      const double a = std::min(columns[c], placed.front()) - f, b = std::max(columns[e], placed.back()) + f;
      if (!better(score.price(trial, flatten))) continue;
      if (checker != nullptr && !gap_free(checker_legs(trial), a, b)) continue;
      polished = std::move(trial);
      best = score.reset(polished);
      return placed;
    }
    return std::nullopt;
  };
  // A row shifted across the path by the first step (either way) that
  // `better` accepts and the gap check passes, staying strictly inside the
  // extreme offsets and off its neighbours' offsets (no move of length 0).
  const Rational extreme = (scenario.w - scenario.f) / 2;
  const auto move_row = [&](std::size_t first, std::size_t last, const auto& better, bool flatten) {
    const auto& stops = polished.stops;
    const Rational& offset = stops[first].offset;
    std::optional<std::vector<std::size_t>> was_thin;
    for (std::size_t k = 0; k < 2 * options.steps.size(); ++k) {
      const Rational step = scenario.f / Rational(static_cast<long>(std::lround(1 / options.steps[k / 2])));
      const Rational shifted = k % 2 == 0 ? Rational(offset + step) : Rational(offset - step);
      if (shifted >= extreme || shifted <= -extreme) continue;
      if ((first > 0 && stops[first - 1].offset == shifted) || (last + 1 < stops.size() && stops[last + 1].offset == shifted)) {
        continue;
      }
      Route trial = polished;
      double a = stops[first].s, b = stops[first].s;
      for (std::size_t i = first; i <= last; ++i) {
        trial.stops[i].offset = shifted;
        a = std::min(a, stops[i].s), b = std::max(b, stops[i].s);
      }
      a -= f, b += f;
      if (!better(score.price(trial, flatten))) continue;
      if (checker != nullptr) {
        const std::vector<FloatLeg> legs = checker_legs(trial);
        if (!gap_free(legs, a, b)) continue;
        // The thin samples before the move, once per row (a window of f
        // either side of the row's stops, whichever the step).
        if (!was_thin) was_thin = thinly_covered(checker_legs(polished), a, b);
        const auto now_thin = thinly_covered(legs, a, b);
        if (!std::includes(was_thin->begin(), was_thin->end(), now_thin.begin(), now_thin.end())) continue;
      }
      polished = std::move(trial);
      best = score.reset(polished);
      return true;
    }
    return false;
  };
  // Coordinate descent: each column in turn, then (but when flattening)
  // each block of two, ..., takes the first step (either way) that `better`
  // accepts, for up to `passes` passes.
  const auto descend = [&](int passes, bool flatten) {
    const auto better = [&](const IncrementalScore::Figures& x) {
      if (x.least_speed < best.least_speed - tolerance::kSearchScoreSlack) return true;
      return flatten && x.least_speed <= best.least_speed + tolerance::kSearchScoreSlack && x.excess < best.excess * (1 - kFlatterBy);
    };
    for (int pass = 0; pass < passes; ++pass) {
      bool improved = false;
      std::vector<double> columns = columns_of(polished);
      const std::size_t widths = flatten ? 1 : options.block_columns;
      for (std::size_t width = 1; width <= widths; ++width) {
        for (std::size_t c = 0; c + width <= columns.size(); ++c) {
          const auto placed = move_block(columns, c, width, better, flatten);
          if (!placed) continue;
          std::copy(placed->begin(), placed->end(), columns.begin() + static_cast<std::ptrdiff_t>(c));
          improved = changed = true;
        }
      }
      if (options.move_suffixes) {
        for (std::size_t c = 1; c + options.block_columns + 1 < columns.size(); ++c) {
          const auto placed = move_block(columns, c, columns.size() - 1 - c, better, flatten, true);
          if (!placed) continue;
          std::copy(placed->begin(), placed->end(), columns.begin() + static_cast<std::ptrdiff_t>(c));
          improved = changed = true;
        }
      }
      if (options.move_rows) {
        for (const auto& [first, last] : rows_of(polished, extreme)) {
          if (move_row(first, last, better, flatten)) improved = changed = true;
        }
      }
      if (!improved) break;
    }
  };
  descend(options.passes, false);
  if (options.flatten_band > 0) {
    descend(options.flatten_passes, true);
    descend(options.passes_after_flattening, false);
  }
  if (!changed) return std::nullopt;
  return polished;
}

}  // namespace clm::approx
