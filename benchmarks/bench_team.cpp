/// \file Verification of a K-UAV team (issue 17: at most K times the cost of
/// one UAV on the same corridor): spatial and full temporal verification
/// (coverage enclosure) of clm-certified's single plan and of its K-lane
/// teams, at a speed where each is complete (40 / K m/s), on data scenarios.
/// Compare each team's time with the K = 1 row of its scenario.

#include "app/io/scenario_reader.h"
#include "peak_memory.h"
#include "planner/planner.h"
#include "proofs/spatial_verifier.h"
#include "proofs/temporal_verifier.h"

#include <benchmark/benchmark.h>

namespace {

void BM_TeamVerify(benchmark::State& state, const char* name) {
  clm::Scenario scenario = clm::read_scenario_file(std::string(CLM_DATA_DIR) + "/" + name + ".json", {});
  scenario.uavs = static_cast<std::size_t>(state.range(0));
  scenario.v_uav = clm::Rational(40, static_cast<long>(scenario.uavs));
  const clm::TeamPlan team = clm::make_planner("clm-certified")->plan_team(scenario);
  const clm::Corridor corridor(scenario.path, scenario.w);
  clm::TemporalResult result;
  for (auto _ : state) {
    const clm::SpatialResult spatial = clm::verify_spatial(corridor, team, scenario.f);
    result = clm::verify_temporal(corridor, team, scenario, spatial);
    benchmark::DoNotOptimize(result.coverage_percent.approx());
  }
  std::size_t legs = 0;
  for (const auto& uav : team.uavs) legs += uav.legs.size();
  state.counters["legs"] = static_cast<double>(legs);
  state.counters["cells"] = static_cast<double>(result.cell_evaluations);
  state.counters["complete"] = result.status == clm::TemporalStatus::complete ? 1 : 0;
  state.counters["peak_MiB"] = clm::bench::peak_memory_mib();
}
BENCHMARK_CAPTURE(BM_TeamVerify, straight, "straight")->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_TeamVerify, r400, "r400")->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_TeamVerify, random, "random")->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
