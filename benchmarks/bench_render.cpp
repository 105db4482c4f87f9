/// \file Rendering (issue 6): the SVG of a plan at the end time, on a data
/// scenario and on a 20 km random path.

#include "app/io/render.h"
#include "app/io/scenario_reader.h"
#include "geometry/random_path.h"
#include "peak_memory.h"
#include "planner/planner.h"

#include <benchmark/benchmark.h>

namespace {

void run(benchmark::State& state, const clm::Scenario& scenario) {
  const clm::Plan plan = clm::make_planner(scenario.planner)->plan(scenario);
  const clm::Rational t = scenario.f / scenario.v_gv + clm::Rational(scenario.path.length().hi_rational() / scenario.v_gv);
  std::size_t bytes = 0;
  for (auto _ : state) bytes = clm::render_svg(scenario, plan, t).size();
  state.counters["svg_KiB"] = static_cast<double>(bytes) / 1024;
  state.counters["peak_MiB"] = clm::bench::peak_memory_mib();
}

void BM_RenderR400(benchmark::State& state) {
  run(state, clm::read_scenario_file(std::string(CLM_DATA_DIR) + "/r400.json", {}));
}
BENCHMARK(BM_RenderR400)->Unit(benchmark::kMillisecond);

void BM_RenderRandom20km(benchmark::State& state) {
  run(state, clm::Scenario{"random", clm::random_path_in_p_of_length(2019, 20000, 400), 400, 100, 5, 25, 0, std::nullopt,
                           "clm-certified", clm::Side::right});
}
BENCHMARK(BM_RenderRandom20km)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
