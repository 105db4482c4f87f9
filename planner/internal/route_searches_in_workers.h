#pragma once
/// \file Independent route searches at once, one per worker process: the
/// searches of plan_search.cpp take most of a least-speed run's time on
/// tight curves (four beams there), and clm's parallel work goes to forked
/// processes (parallel/worker_process.h), never threads.

#include "planner/internal/route_search.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace clm::approx {

/// A search to run: the routes it finds.
using RouteSearchTask = std::function<std::vector<SearchedRoute>()>;

/// Every task's routes, in task order. With workers > 1 the tasks run in up
/// to that many forked worker processes, each sending its routes back as
/// text that reads back exactly (routes_text); a task whose worker could
/// not start or died runs here. The result is the same for every `workers`.
std::vector<std::vector<SearchedRoute>> run_route_searches(const std::vector<RouteSearchTask>& tasks, std::size_t workers);

/// Routes as one line of text (doubles to 17 significant digits, rationals
/// as numerator/denominator), and back; nothing when the text is not such.
std::string routes_text(const std::vector<SearchedRoute>& routes);
std::optional<std::vector<SearchedRoute>> routes_from_text(const std::string& text);

}  // namespace clm::approx
