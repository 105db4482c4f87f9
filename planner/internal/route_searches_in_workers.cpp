#include "planner/internal/route_searches_in_workers.h"

#include "parallel/exact_double_text.h"
#include "parallel/worker_process.h"

#include <memory>
#include <optional>
#include <sstream>

namespace clm::approx {

namespace {

std::string rational_text(const Rational& q) {
  return boost::multiprecision::numerator(q).str() + "/" + boost::multiprecision::denominator(q).str();
}

std::optional<double> read_double(std::istream& in) {
  std::string token;
  if (!(in >> token)) return std::nullopt;
  return double_from_text(token);
}

std::optional<Rational> read_rational(std::istream& in) {
  std::string token;
  if (!(in >> token) || token.find_first_not_of("-0123456789/") != std::string::npos) return std::nullopt;
  try {
    return Rational(token);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace

std::string routes_text(const std::vector<SearchedRoute>& routes) {
  std::string out = std::to_string(routes.size());
  for (const auto& r : routes) {
    out += ' ' + exact_double_text(r.least_speed) + ' ' + exact_double_text(r.timely_area) + ' ' + exact_double_text(r.length) + ' ' +
           std::to_string(r.route.stops.size());
    for (const auto& stop : r.route.stops) {
      out += ' ' + std::to_string(stop.at.piece) + ' ' + rational_text(stop.at.at) + ' ' + exact_double_text(stop.s) + ' ' +
             rational_text(stop.offset);
    }
  }
  return out;
}

std::optional<std::vector<SearchedRoute>> routes_from_text(const std::string& text) {
  std::istringstream in(text);
  std::size_t count = 0;
  if (!(in >> count)) return std::nullopt;
  std::vector<SearchedRoute> out;
  for (std::size_t i = 0; i < count; ++i) {
    SearchedRoute r;
    const auto speed = read_double(in), area = read_double(in), length = read_double(in);
    std::size_t stops = 0;
    if (!speed || !area || !length || !(in >> stops)) return std::nullopt;
    r.least_speed = *speed;
    r.timely_area = *area;
    r.length = *length;
    for (std::size_t k = 0; k < stops; ++k) {
      RouteStop stop;
      if (!(in >> stop.at.piece)) return std::nullopt;
      const auto at = read_rational(in);
      const auto s = read_double(in);
      const auto offset = read_rational(in);
      if (!at || !s || !offset) return std::nullopt;
      stop.at.at = *at;
      stop.s = *s;
      stop.offset = *offset;
      r.route.stops.push_back(std::move(stop));
    }
    out.push_back(std::move(r));
  }
  std::string rest;
  if (in >> rest) return std::nullopt;
  return out;
}

std::vector<std::vector<SearchedRoute>> run_route_searches(const std::vector<RouteSearchTask>& tasks, std::size_t workers) {
  std::vector<std::optional<std::vector<SearchedRoute>>> done(tasks.size());
  if (workers > 1 && tasks.size() > 1) {
    // A worker answers "k" with task k's routes; the child has the parent's
    // memory as it was at the fork, so the tasks' captures are valid there.
    const WorkerProcess::Serve serve = [&tasks](const std::string& request) {
      return routes_text(tasks[std::stoul(request)]());
    };
    std::vector<std::unique_ptr<WorkerProcess>> pool;
    for (std::size_t k = 0; k < std::min(workers, tasks.size()); ++k) pool.push_back(std::make_unique<WorkerProcess>(serve));
    std::vector<WorkerProcess*> waiting(pool.size(), nullptr);
    std::vector<std::size_t> asked(pool.size(), 0);
    std::size_t next = 0;
    const auto ask = [&](std::size_t k) {
      while (next < tasks.size() && pool[k]->alive()) {
        asked[k] = next++;
        if (pool[k]->send(std::to_string(asked[k]))) {
          waiting[k] = pool[k].get();
          return;
        }
      }
      waiting[k] = nullptr;
    };
    for (std::size_t k = 0; k < pool.size(); ++k) ask(k);
    while (const auto k = WorkerProcess::wait_for_any(waiting)) {
      waiting[*k] = nullptr;
      if (const auto reply = pool[*k]->receive()) done[asked[*k]] = routes_from_text(*reply);
      ask(*k);
    }
  }
  std::vector<std::vector<SearchedRoute>> out;
  for (std::size_t i = 0; i < tasks.size(); ++i) out.push_back(done[i] ? std::move(*done[i]) : tasks[i]());
  return out;
}

}  // namespace clm::approx
