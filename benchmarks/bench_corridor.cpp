/// \file Corridor construction plus certified area (issue 2): exact union of
/// the piece regions of a random path in P and Green's-theorem area.

#include "geometry/corridor.h"
#include "geometry/random_path.h"
#include "peak_memory.h"

#include <benchmark/benchmark.h>

namespace {

void BM_CorridorAndArea(benchmark::State& state) {
  const auto pieces = static_cast<std::size_t>(state.range(0));
  const clm::Path path = clm::random_path_in_p(2019, pieces, 400);
  for (auto _ : state) {
    const clm::Corridor corridor(path, 400);
    const clm::Interval area = corridor.region().area().value();
    benchmark::DoNotOptimize(area.approx());
  }
  state.counters["pieces"] = static_cast<double>(pieces);
  state.counters["path_m"] = path.length().approx();
  state.counters["peak_MiB"] = clm::bench::peak_memory_mib();
}
BENCHMARK(BM_CorridorAndArea)->Arg(50)->Arg(100)->Arg(200)->Unit(benchmark::kMillisecond);

void BM_OverlapCheck(benchmark::State& state) {
  const auto pieces = static_cast<std::size_t>(state.range(0));
  const clm::Corridor corridor(clm::random_path_in_p(2019, pieces, 400), 400);
  for (auto _ : state) benchmark::DoNotOptimize(corridor.overlapping_pieces().size());
  state.counters["peak_MiB"] = clm::bench::peak_memory_mib();
}
BENCHMARK(BM_OverlapCheck)->Arg(200)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
