#include "geometry/rational.h"

namespace clm {

namespace {

/// Number of times d is divisible by p, removing those factors from d.
unsigned strip_factor(Integer& d, unsigned p) {
  unsigned count = 0;
  while (d % p == 0) {
    d /= p;
    ++count;
  }
  return count;
}

}  // namespace

Rational ceil_centimetres(const Rational& q) {
  const Rational scaled = q * 100;
  Integer whole = boost::multiprecision::numerator(scaled) / boost::multiprecision::denominator(scaled);
  if (Rational(whole) < scaled) whole += 1;
  return Rational(whole) / 100;
}

std::string to_exact_string(const Rational& q) {
  Integer num = boost::multiprecision::numerator(q);
  Integer den = boost::multiprecision::denominator(q);
  if (den == 1) return num.str();
  Integer rest = den;
  const unsigned twos = strip_factor(rest, 2);
  const unsigned fives = strip_factor(rest, 5);
  if (rest != 1) return num.str() + "/" + den.str();
  // den = 2^a 5^b: scale to 10^max(a, b) and print the digits with a point.
  const unsigned places = std::max(twos, fives);
  Integer scale = 1;
  for (unsigned i = 0; i < places; ++i) scale *= 10;
  Integer scaled = num * (scale / den);
  const bool negative = scaled < 0;
  std::string digits = (negative ? Integer(-scaled) : scaled).str();
  if (digits.size() <= places) digits.insert(0, places + 1 - digits.size(), '0');
  digits.insert(digits.size() - places, ".");
  return negative ? "-" + digits : digits;
}

}  // namespace clm
