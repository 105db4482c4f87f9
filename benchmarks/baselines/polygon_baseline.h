#pragma once
/// \file Coverage the way a floating-point GIS user would measure it, with
/// Boost.Geometry: arcs linearised to `chord` (sagitta), the footprint's
/// sweep as convex hulls of consecutive footprints, and time stepped so the
/// deadline moves `step` metres at a time; each expired band minus what was
/// flown by its end time is counted as failed. Doubles; nothing certified.

#include "baselines/float_scene.h"

namespace clm::baseline {

struct PolygonResult {
  double coverage_percent = 0;
  double failed_area = 0;  ///< late or never mapped
  double corridor_area = 0;
  std::size_t sweep_pieces = 0;
  std::size_t bands = 0;
};

PolygonResult polygon_coverage(const FloatScene& scene, double chord = 0.01, double step = 1.0);

}  // namespace clm::baseline
