/// \file Planning (issue 3): CLM on a random path in P of a given length,
/// traversal root isolation and plan construction, plus the timeline.

#include "geometry/random_path.h"
#include "peak_memory.h"
#include "planner/clm_planner.h"
#include "planner/timeline.h"

#include <benchmark/benchmark.h>

namespace {

clm::Scenario scenario_of_length(long metres) {
  return clm::Scenario{"random", clm::random_path_in_p_of_length(2019, metres, 400), 400, 100, 5, 25, 0, std::nullopt,
                       "clm", clm::Side::right};
}

void BM_PlanClm(benchmark::State& state) {
  const clm::Scenario scenario = scenario_of_length(state.range(0));
  std::size_t traversals = 0;
  for (auto _ : state) {
    const clm::Plan plan = clm::ClmPlanner().plan(scenario);
    traversals = plan.traversals.size();
    benchmark::DoNotOptimize(plan.legs.data());
  }
  state.counters["traversals"] = static_cast<double>(traversals);
  state.counters["pieces"] = static_cast<double>(scenario.path.piece_count());
  state.counters["peak_MiB"] = clm::bench::peak_memory_mib();
}
BENCHMARK(BM_PlanClm)->Arg(2000)->Arg(10000)->Arg(20000)->Unit(benchmark::kMillisecond);

void BM_PlanAndTimeline(benchmark::State& state) {
  clm::Scenario scenario = scenario_of_length(state.range(0));
  scenario.horizon = clm::Rational(150);
  for (auto _ : state) {
    const clm::Plan plan = clm::ClmPlanner().plan(scenario);
    benchmark::DoNotOptimize(clm::uav_timeline(plan, scenario).hover_time.approx());
  }
  state.counters["peak_MiB"] = clm::bench::peak_memory_mib();
}
BENCHMARK(BM_PlanAndTimeline)->Arg(10000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
