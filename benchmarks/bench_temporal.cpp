/// \file Temporal verification (issue 5): cell-by-cell check of A(s_dl(t)) in M(t)
/// with the coverage enclosure, on data scenarios at a few speeds.

#include "app/io/scenario_reader.h"
#include "geometry/random_path.h"
#include "peak_memory.h"
#include "planner/planner.h"
#include "proofs/temporal_verifier.h"

#include <benchmark/benchmark.h>

namespace {

void BM_Temporal(benchmark::State& state, const char* name, const char* planner, int v_uav, bool status_only) {
  clm::Scenario scenario = clm::read_scenario_file(std::string(CLM_DATA_DIR) + "/" + name + ".json", {});
  scenario.planner = planner;
  scenario.v_uav = v_uav;
  const clm::Plan plan = clm::make_planner(planner)->plan(scenario);
  const clm::Corridor corridor(scenario.path, scenario.w);
  const clm::SpatialResult spatial = clm::verify_spatial(corridor, plan, scenario.f);
  clm::TemporalOptions options;
  options.status_only = status_only;
  clm::TemporalResult result;
  for (auto _ : state) {
    result = clm::verify_temporal(corridor, plan, scenario, spatial, options);
    benchmark::DoNotOptimize(result.coverage_percent.approx());
  }
  state.counters["cells"] = static_cast<double>(result.cell_evaluations);
  state.counters["coverage_width_pp"] = result.coverage_percent.width();
  state.counters["peak_MiB"] = clm::bench::peak_memory_mib();
}
BENCHMARK_CAPTURE(BM_Temporal, r200_certified_25, "r200", "clm-certified", 25, false)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_Temporal, r200_certified_25_status, "r200", "clm-certified", 25, true)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_Temporal, r200_certified_40, "r200", "clm-certified", 40, false)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_Temporal, random_certified_40, "random", "clm-certified", 40, false)->Unit(benchmark::kMillisecond)->UseRealTime();

/// Scaling: complete plans (clm-certified at 40 m/s) on random paths of
/// 2 to 20 km; the counter s_per_traversal should stay flat.
void BM_TemporalScaling(benchmark::State& state) {
  const clm::Scenario scenario{"random", clm::random_path_in_p_of_length(2019, state.range(0), 400), 400, 100, 5, 40, 0,
                               std::nullopt, "clm-certified", clm::Side::right};
  const clm::Plan plan = clm::make_planner(scenario.planner)->plan(scenario);
  const clm::Corridor corridor(scenario.path, scenario.w);
  const clm::SpatialResult spatial = clm::verify_spatial(corridor, plan, scenario.f);
  clm::TemporalResult result;
  for (auto _ : state) {
    result = clm::verify_temporal(corridor, plan, scenario, spatial);
    benchmark::DoNotOptimize(result.coverage_percent.approx());
  }
  state.counters["cells"] = static_cast<double>(result.cell_evaluations);
  state.counters["complete"] = result.status == clm::TemporalStatus::complete ? 1 : 0;
  state.counters["s_per_traversal"] =  // seconds: (time per iteration) / traversals
      benchmark::Counter(static_cast<double>(plan.traversals.size()), benchmark::Counter::kIsIterationInvariantRate |
                                                                          benchmark::Counter::kInvert);
  state.counters["peak_MiB"] = clm::bench::peak_memory_mib();
}
BENCHMARK(BM_TemporalScaling)->Arg(2000)->Arg(5000)->Arg(10000)->Arg(20000)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
