#include "proofs/area_lemma.h"

namespace clm {

AreaLemmaResult check_area_lemma(const Corridor& corridor) {
  AreaLemmaResult out;
  out.length = corridor.path().length();
  out.area = corridor.region().area().value();
  out.d_times_w = out.length * Interval(corridor.w());
  out.area_minus_dw = out.area - out.d_times_w;
  out.overlapping_pieces = corridor.overlapping_pieces();
  out.holds = out.overlapping_pieces.empty() && out.area_minus_dw.contains(0);
  out.overlap_certified_below = !out.overlapping_pieces.empty() && out.area_minus_dw.is_certainly_negative();
  return out;
}

}  // namespace clm
