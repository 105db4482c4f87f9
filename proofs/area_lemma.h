#pragma once
/// \file Paper, Lemma 2: when the pieces of a corridor do not overlap, its
/// area is d * w. Checked on the exact corridor.

#include "geometry/corridor.h"

#include <utility>
#include <vector>

namespace clm {

/// The outcome of the area-lemma check, every real a certified enclosure.
struct AreaLemmaResult {
  Interval length;           ///< d
  Interval area;             ///< area(C), from C's exact boundary
  Interval d_times_w;        ///< d * w
  Interval area_minus_dw;    ///< area(C) - d * w
  std::vector<std::pair<std::size_t, std::size_t>> overlapping_pieces;
  /// True when the enclosure of area(C) - d*w contains 0 and no pieces overlap.
  bool holds = false;
  /// True when some pieces overlap and area(C) < d*w is certified.
  bool overlap_certified_below = false;
};

/// Lemma 2 on `corridor`.
AreaLemmaResult check_area_lemma(const Corridor& corridor);

}  // namespace clm
