#include "baselines/raster_baseline.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <vector>

namespace clm::baseline {

namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();
constexpr long kBlock = 128;  // cells per block side: only blocks near C are stored

struct Block {
  std::vector<double> expiry = std::vector<double>(kBlock * kBlock, std::numeric_limits<double>::quiet_NaN());
  std::vector<double> cover = std::vector<double>(kBlock * kBlock, kNever);
};

/// A sparse grid: world cell (i, j) has centre origin + ((i, j) + 1/2) cell.
struct Grid {
  XY origin;
  double cell;
  std::unordered_map<long long, Block> blocks;
  static long long key(long bi, long bj) { return (static_cast<long long>(bi) << 32) ^ static_cast<long long>(bj & 0xffffffff); }
  XY centre(long i, long j) const { return {origin.x + (i + 0.5) * cell, origin.y + (j + 0.5) * cell}; }
  long index(double v, double o) const { return static_cast<long>(std::floor((v - o) / cell)); }
  static long block_of(long i) { return i >= 0 ? i / kBlock : -((-i - 1) / kBlock) - 1; }
};

/// Visits every stored cell (i, j) with i0 <= i <= i1, j0 <= j <= j1.
template <class Visit>
void for_cells(Grid& grid, long i0, long i1, long j0, long j1, bool create, Visit visit) {
  for (long bj = Grid::block_of(j0); bj <= Grid::block_of(j1); ++bj) {
    for (long bi = Grid::block_of(i0); bi <= Grid::block_of(i1); ++bi) {
      auto it = grid.blocks.find(Grid::key(bi, bj));
      if (it == grid.blocks.end()) {
        if (!create) continue;
        it = grid.blocks.emplace(Grid::key(bi, bj), Block{}).first;
      }
      const long ci0 = std::max(i0, bi * kBlock), ci1 = std::min(i1, bi * kBlock + kBlock - 1);
      const long cj0 = std::max(j0, bj * kBlock), cj1 = std::min(j1, bj * kBlock + kBlock - 1);
      for (long j = cj0; j <= cj1; ++j) {
        for (long i = ci0; i <= ci1; ++i) visit(i, j, it->second, (j - bj * kBlock) * kBlock + (i - bi * kBlock));
      }
    }
  }
}

/// Marks the cells whose centres lie in the square of side f at `pose`.
void stamp(Grid& grid, const Pose& pose, double f, double time) {
  const double h = f / 2, reach = h * (std::abs(pose.heading.x) + std::abs(pose.heading.y));
  for_cells(grid, grid.index(pose.at.x - reach, grid.origin.x), grid.index(pose.at.x + reach, grid.origin.x),
            grid.index(pose.at.y - reach, grid.origin.y), grid.index(pose.at.y + reach, grid.origin.y), false,
            [&](long i, long j, Block& block, long k) {
              const XY c = grid.centre(i, j);
              const double dx = c.x - pose.at.x, dy = c.y - pose.at.y;
              const double along = dx * pose.heading.x + dy * pose.heading.y;
              const double across = -dx * pose.heading.y + dy * pose.heading.x;
              if (std::abs(along) > h || std::abs(across) > h) return;
              if (block.cover[k] == kNever) block.cover[k] = time;  // stamps come in time order
            });
}

}  // namespace

RasterResult raster_coverage(const FloatScene& scene, double cell) {
  Grid grid{scene.bounds().first, cell, {}};
  // Expiry of every cell centre in C, visiting each piece's box only.
  for (std::size_t p = 0; p < scene.pieces.size(); ++p) {
    XY lo{1e300, 1e300}, hi{-1e300, -1e300};
    for (int k = 0; k <= 64; ++k) {
      for (const double o : {-scene.w / 2, 0.0, scene.w / 2}) {
        const XY q = scene.at(p, scene.pieces[p].s0 + scene.pieces[p].length * k / 64, o);
        lo = {std::min(lo.x, q.x), std::min(lo.y, q.y)};
        hi = {std::max(hi.x, q.x), std::max(hi.y, q.y)};
      }
    }
    const double margin = scene.w / 8;  // the sampled box misses at most the arcs' sagittas
    for_cells(grid, grid.index(lo.x - margin, grid.origin.x), grid.index(hi.x + margin, grid.origin.x),
              grid.index(lo.y - margin, grid.origin.y), grid.index(hi.y + margin, grid.origin.y), true,
              [&](long i, long j, Block& block, long k) {
                if (!std::isnan(block.expiry[k])) return;
                if (const auto s = scene.first_arc_length(grid.centre(i, j))) block.expiry[k] = scene.t0 + *s / scene.v_gv;
              });
  }
  RasterResult out;
  for (const auto& leg : scene.legs) {
    const long steps = std::max(1L, static_cast<long>(std::ceil(leg.length / cell)));
    for (long k = 0; k <= steps; ++k) {
      const double q = leg.length * k / steps;
      stamp(grid, scene.pose(leg, q), scene.f, leg.start + q / scene.v_uav);
      ++out.stamps;
    }
  }
  const double cell_area = cell * cell;
  for (const auto& [key, block] : grid.blocks) {
    for (long k = 0; k < kBlock * kBlock; ++k) {
      if (std::isnan(block.expiry[k])) continue;
      ++out.cells;
      if (block.cover[k] == kNever) out.never_area += cell_area;
      else if (block.cover[k] > block.expiry[k]) out.late_area += cell_area;
    }
  }
  out.corridor_area = static_cast<double>(out.cells) * cell_area;
  out.coverage_percent = 100 * (1 - (out.late_area + out.never_area) / out.corridor_area);
  return out;
}

}  // namespace clm::baseline
