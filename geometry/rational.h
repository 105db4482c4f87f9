#pragma once
/// \file Exact rational numbers and points: the number type of every input
/// quantity and of every decision clm makes.

#include <boost/multiprecision/gmp.hpp>

#include <string>

namespace clm {

/// Exact rational (GMP). Epeck wraps the same type, so values pass to CGAL
/// without conversion (docs/cgal.md, pitfall 1).
using Rational = boost::multiprecision::mpq_rational;
/// Exact integer (GMP).
using Integer = boost::multiprecision::mpz_int;

/// An exact point or vector in the plane.
struct Vec2 {
  Rational x;
  Rational y;

  friend bool operator==(const Vec2&, const Vec2&) = default;
  friend Vec2 operator+(const Vec2& a, const Vec2& b) { return {a.x + b.x, a.y + b.y}; }
  friend Vec2 operator-(const Vec2& a, const Vec2& b) { return {a.x - b.x, a.y - b.y}; }
  friend Vec2 operator*(const Rational& k, const Vec2& a) { return {k * a.x, k * a.y}; }
  friend Vec2 operator-(const Vec2& a) { return {-a.x, -a.y}; }
};
using Point2 = Vec2;

/// Dot product.
inline Rational dot(const Vec2& a, const Vec2& b) { return a.x * b.x + a.y * b.y; }
/// z-component of the cross product (positive when b is counter-clockwise of a).
inline Rational cross(const Vec2& a, const Vec2& b) { return a.x * b.y - a.y * b.x; }
/// a rotated by +90 degrees: the left normal of a direction.
inline Vec2 left_normal(const Vec2& a) { return {-a.y, a.x}; }
/// Squared Euclidean length.
inline Rational squared_length(const Vec2& a) { return dot(a, a); }

/// q rounded up to a multiple of 1/100 (repairs round their lengths up to
/// centimetres, so that the plans they edit stay short to write).
Rational ceil_centimetres(const Rational& q);

/// Exact text of a rational: an integer, a terminating decimal, or "p/q".
std::string to_exact_string(const Rational& q);

}  // namespace clm
