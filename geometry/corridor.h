#pragma once
/// \file The corridor C of width w around a path and its prefixes
/// A(s), as exact regions.

#include "geometry/box.h"
#include "geometry/path.h"
#include "geometry/region.h"

#include <utility>
#include <vector>

namespace clm {

/// The region swept by the traversal lines D(u) for u from `from_at` to
/// `to_at` (from_at < to_at) on one piece: a rectangle on a line, an annular
/// sector between radii R - w/2 and R + w/2 on an arc (a pie slice when
/// R = w/2). Every vertex, centre and squared radius is rational.
Region sweep_of_piece(const Path& path, const Rational& w, std::size_t piece, const Rational& from_at,
                      const Rational& to_at);

/// Exact bounding box of sweep_of_piece.
Box sweep_box(const Path& path, const Rational& w, std::size_t piece, const Rational& from_at, const Rational& to_at);

/// Signed offsets lo < hi from the path (positive on the left), within
/// [-w/2, w/2].
struct OffsetBand {
  Rational lo;
  Rational hi;
};

/// The part of sweep_of_piece between two offsets: a rectangle, or an
/// annular sector between two rational radii.
Region sweep_of_band(const Path& path, std::size_t piece, const Rational& from_at, const Rational& to_at,
                     const OffsetBand& band);
/// Exact bounding box of sweep_of_band.
Box band_box(const Path& path, std::size_t piece, const Rational& from_at, const Rational& to_at, const OffsetBand& band);

/// C = union of D(s), s in [0, d], and its prefixes A(s) = union of D(u), u <= s.
class Corridor {
 public:
  /// Checks the curvature bound R >= w/2 and w > 0 (InputError otherwise).
  Corridor(Path path, Rational w);

  const Path& path() const { return path_; }
  const Rational& w() const { return w_; }
  /// The whole corridor C (exact union of the piece regions).
  const Region& region() const { return region_; }
  /// One piece's part of C.
  const Region& piece_region(std::size_t i) const { return pieces_.at(i); }
  /// A box around it.
  const Box& piece_box(std::size_t i) const { return boxes_.at(i); }
  /// A box around the whole corridor: nothing outside it can map any of C.
  Box bounding_box() const;
  /// A(s): the union of D(u) for u from the path start to s.
  Region prefix(const PathPosition& s) const;
  /// The union of D(u) for u in [a, b].
  Region span(const PathPosition& a, const PathPosition& b) const;
  /// Pairs (i, j), i < j, of pieces whose regions share interior points.
  std::vector<std::pair<std::size_t, std::size_t>> overlapping_pieces() const;

 private:
  Path path_;
  Rational w_;
  std::vector<Region> pieces_;
  std::vector<Box> boxes_;
  Region region_;
};

}  // namespace clm
