#pragma once
/// \file The paper's way of measuring coverage: a grid of square cells over
/// the corridor, each with the expiry time of its centre, and the footprint
/// stamped along the plan one cell of flight at a time; a cell is mapped in
/// time when a stamp reaches its centre before it expires. Doubles
/// throughout; its error is the cell size, and it certifies nothing.

#include "baselines/float_scene.h"

namespace clm::baseline {

struct RasterResult {
  double coverage_percent = 0;
  double late_area = 0;
  double never_area = 0;
  double corridor_area = 0;  ///< cells in C times the cell area
  std::size_t cells = 0;
  std::size_t stamps = 0;
};

RasterResult raster_coverage(const FloatScene& scene, double cell);

}  // namespace clm::baseline
