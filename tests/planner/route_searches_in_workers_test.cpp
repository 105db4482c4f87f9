// Route searches run in worker processes: their routes come back exactly
// (text that reads back as the same doubles and rationals), a worker that
// dies costs nothing but time (its task runs in the parent), and a real
// search gives the same routes with two workers as in one process.

#include "planner/internal/route_searches_in_workers.h"

#include "planner/internal/cover_model.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <limits>

namespace clm::approx {
namespace {

bool same(const std::vector<SearchedRoute>& a, const std::vector<SearchedRoute>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto same_double = [](double x, double y) { return x == y || (std::isnan(x) && std::isnan(y)); };
    if (!same_double(a[i].least_speed, b[i].least_speed) || !same_double(a[i].timely_area, b[i].timely_area) ||
        !same_double(a[i].length, b[i].length) || a[i].route.stops.size() != b[i].route.stops.size()) {
      return false;
    }
    for (std::size_t k = 0; k < a[i].route.stops.size(); ++k) {
      const RouteStop &p = a[i].route.stops[k], &q = b[i].route.stops[k];
      if (!(p.at == q.at) || p.s != q.s || p.offset != q.offset) return false;
    }
  }
  return true;
}

std::vector<SearchedRoute> awkward_routes() {
  SearchedRoute r;
  r.least_speed = std::numeric_limits<double>::infinity();
  r.timely_area = 1.0 / 3;
  r.length = 4.9406564584124654e-324;  // the least subnormal
  r.route.stops.push_back(RouteStop{PathPosition{0, Rational(-7, 3)}, 0.1, Rational(0)});
  r.route.stops.push_back(RouteStop{PathPosition{12, Rational(1, 3) + Rational(1) / Rational(1000000007)}, 1e300, Rational(-150)});
  SearchedRoute empty;
  return {r, empty};
}

TEST(RouteSearchesInWorkers, RoutesReadBackExactly) {
  const auto routes = awkward_routes();
  const auto back = routes_from_text(routes_text(routes));
  ASSERT_TRUE(back.has_value());
  EXPECT_TRUE(same(routes, *back));
  EXPECT_TRUE(routes_from_text("0").has_value());
  for (const std::string bad : {"", "x", "1 inf 0 0", "1 1 2 3 1 0 1/3 0.5 1.5", "0 extra", "1 1 2 3 1 0 1/0x 0.5 0"}) {
    EXPECT_FALSE(routes_from_text(bad).has_value()) << bad;
  }
}

// A task that ends the process it runs in unless that is the parent: every
// worker that takes it dies, and the parent runs it itself.
TEST(RouteSearchesInWorkers, ATaskWhoseWorkerDiesRunsInTheParent) {
  const pid_t parent = ::getpid();
  const auto routes = awkward_routes();
  std::vector<RouteSearchTask> tasks;
  for (int k = 0; k < 5; ++k) {
    tasks.push_back([&, k] {
      if (k % 2 == 1 && ::getpid() != parent) ::_exit(3);
      auto out = routes;
      out.front().timely_area = k;
      return out;
    });
  }
  const auto found = run_route_searches(tasks, 2);
  ASSERT_EQ(found.size(), tasks.size());
  for (int k = 0; k < 5; ++k) {
    ASSERT_EQ(found[k].size(), 2u) << k;
    EXPECT_EQ(found[k].front().timely_area, k);
  }
}

// Two beams over a short curve, with one process and with two: the same
// routes, in the same order.
TEST(RouteSearchesInWorkers, ASearchGivesTheSameRoutesInWorkers) {
  const Scenario sc{"curve", Path({0, 0}, {1, 0}, {LinePiece{100}, ArcPiece{400, Turn::left, Rational(1, 3), std::nullopt}}),
                    400, 100, 5, 25};
  const CoverModel model(sc, 8);
  std::vector<RouteSearchTask> tasks;
  for (const std::size_t width : {8, 12}) {
    RouteSearchOptions o;
    o.beam_width = width;
    o.offsets = default_offsets(sc, false);
    tasks.push_back([&model, &sc, o] { return search_routes(model, sc, o); });
  }
  const auto here = run_route_searches(tasks, 1), there = run_route_searches(tasks, 2);
  ASSERT_EQ(here.size(), 2u);
  ASSERT_EQ(there.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_FALSE(here[k].empty());
    EXPECT_TRUE(same(here[k], there[k])) << k;
  }
}

}  // namespace
}  // namespace clm::approx
