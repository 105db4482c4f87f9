/// \file Temporal verification (issue 5): cell-by-cell check of A(s_dl(t)) in M(t)
/// with the coverage enclosure, on data scenarios at a few speeds.

#include "app/io/scenario_reader.h"
#include "peak_memory.h"
#include "planner/planner.h"
#include "proofs/temporal_verifier.h"

#include <benchmark/benchmark.h>

namespace {

void BM_Temporal(benchmark::State& state, const char* name, const char* planner, int v_uav, bool status_only,
                 std::size_t threads = 0) {
  clm::Scenario scenario = clm::read_scenario_file(std::string(CLM_DATA_DIR) + "/" + name + ".json", {});
  scenario.planner = planner;
  scenario.v_uav = v_uav;
  const clm::Plan plan = clm::make_planner(planner)->plan(scenario);
  const clm::Corridor corridor(scenario.path, scenario.w);
  const clm::SpatialResult spatial = clm::verify_spatial(corridor, plan, scenario.f);
  clm::TemporalOptions options;
  options.status_only = status_only;
  options.threads = threads;
  clm::TemporalResult result;
  for (auto _ : state) {
    result = clm::verify_temporal(corridor, plan, scenario, spatial, options);
    benchmark::DoNotOptimize(result.coverage_percent.approx());
  }
  state.counters["chunks"] = static_cast<double>(result.chunk_evaluations);
  state.counters["coverage_width_pp"] = result.coverage_percent.width();
  state.counters["peak_MiB"] = clm::bench::peak_memory_mib();
}
BENCHMARK_CAPTURE(BM_Temporal, r200_certified_25, "r200", "clm-certified", 25, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Temporal, r200_certified_25_one_thread, "r200", "clm-certified", 25, false, 1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Temporal, r200_certified_25_status, "r200", "clm-certified", 25, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Temporal, r200_certified_40, "r200", "clm-certified", 40, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Temporal, random_certified_40, "random", "clm-certified", 40, false)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
