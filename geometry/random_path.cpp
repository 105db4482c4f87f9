#include "geometry/random_path.h"

#include <random>

namespace clm {

Path random_path_in_p(std::uint64_t seed, std::size_t pieces, const Rational& w) {
  std::mt19937_64 rng(seed);
  const auto uniform = [&rng](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  std::vector<Piece> out;
  // Heading angle, tracked only to steer the generator (never a decision of
  // the verifier): a certified sum of the arcs' turns.
  Interval heading;
  for (std::size_t i = 0; i < pieces; ++i) {
    if (uniform(0, 1) == 0) {
      out.push_back(LinePiece{w * Rational(uniform(1, 12), 4)});
      continue;
    }
    const Rational radius = w / 2 + w * Rational(uniform(0, 8), 4);
    const int q = uniform(2, 12);
    const Rational t(uniform(1, q - 1), q);
    const Interval turn = Interval(Rational(2)) * atan(Interval(t));
    const double limit = 80.0 * 3.14159265358979 / 180.0;
    Turn side = uniform(0, 1) == 0 ? Turn::left : Turn::right;
    const double after = heading.approx() + (side == Turn::left ? turn.approx() : -turn.approx());
    if (after > limit || after < -limit) side = side == Turn::left ? Turn::right : Turn::left;
    heading = side == Turn::left ? heading + turn : heading - turn;
    out.push_back(ArcPiece{radius, side, t, std::nullopt});
  }
  return Path({0, 0}, {1, 0}, std::move(out));
}

}  // namespace clm
