#include "app/io/number_text.h"

#include "geometry/input_error.h"

#include <cctype>

namespace clm {

namespace {

bool all_digits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

/// Decimal digits to an integer (Boost would read a leading 0 as octal).
Integer decimal_integer(std::string_view digits) {
  const auto first = digits.find_first_not_of('0');
  return first == std::string_view::npos ? Integer(0) : Integer(std::string(digits.substr(first)));
}

Integer power_of_ten(long n) {
  Integer out = 1;
  for (long i = 0; i < n; ++i) out *= 10;
  return out;
}

Integer parse_integer(std::string_view s, const std::string& field) {
  bool negative = false;
  if (!s.empty() && (s[0] == '-' || s[0] == '+')) {
    negative = s[0] == '-';
    s.remove_prefix(1);
  }
  if (!all_digits(s)) throw InputError(field, "'" + std::string(s) + "' is not an integer");
  Integer out = decimal_integer(s);
  if (negative) out = -out;
  return out;
}

/// Decimal literal [-]digits[.digits][(e|E)[+-]digits], exactly.
Rational parse_decimal(std::string_view s, const std::string& field) {
  const std::string text(s);
  bool negative = false;
  if (!s.empty() && (s[0] == '-' || s[0] == '+')) {
    negative = s[0] == '-';
    s.remove_prefix(1);
  }
  long exponent = 0;
  if (const auto e = s.find_first_of("eE"); e != std::string_view::npos) {
    std::string_view exp_text = s.substr(e + 1);
    bool exp_negative = false;
    if (!exp_text.empty() && (exp_text[0] == '-' || exp_text[0] == '+')) {
      exp_negative = exp_text[0] == '-';
      exp_text.remove_prefix(1);
    }
    if (!all_digits(exp_text)) throw InputError(field, "'" + text + "' is not a number");
    if (exp_text.size() > 6) throw InputError(field, "number '" + text + "' has an exponent beyond +-" + std::to_string(kMaxDecimalExponent));
    exponent = std::stol(std::string(exp_text));
    if (exp_negative) exponent = -exponent;
    s = s.substr(0, e);
  }
  std::string_view whole = s, fraction;
  if (const auto dot = s.find('.'); dot != std::string_view::npos) {
    whole = s.substr(0, dot);
    fraction = s.substr(dot + 1);
    if (!all_digits(fraction)) throw InputError(field, "'" + text + "' is not a number");
  }
  if (!all_digits(whole)) throw InputError(field, "'" + text + "' is not a number");
  exponent -= static_cast<long>(fraction.size());
  if (exponent > kMaxDecimalExponent || exponent < -kMaxDecimalExponent - static_cast<long>(kMaxNumberChars)) {
    throw InputError(field, "number '" + text + "' has an exponent beyond +-" + std::to_string(kMaxDecimalExponent));
  }
  const Integer digits = decimal_integer(std::string(whole) + std::string(fraction));
  Rational out = exponent >= 0 ? Rational(digits * power_of_ten(exponent)) : Rational(digits, power_of_ten(-exponent));
  if (negative) out = -out;
  return out;
}

}  // namespace

Rational parse_rational_text(std::string_view text, const std::string& field) {
  if (text.size() > kMaxNumberChars) {
    throw InputError(field, "number text longer than " + std::to_string(kMaxNumberChars) + " characters");
  }
  if (const auto slash = text.find('/'); slash != std::string_view::npos) {
    const Integer p = parse_integer(text.substr(0, slash), field);
    const Integer q = parse_integer(text.substr(slash + 1), field);
    if (q <= 0) throw InputError(field, "denominator of '" + std::string(text) + "' must be > 0");
    return Rational(p, q);
  }
  return parse_decimal(text, field);
}

std::uint64_t parse_whole_number(std::string_view text, const std::string& field, std::uint64_t min, std::uint64_t max) {
  const Rational q = parse_rational_text(text, field);
  if (boost::multiprecision::denominator(q) != 1 || q < Rational(Integer(min)) || q > Rational(Integer(max))) {
    throw InputError(field, "must be a whole number from " + std::to_string(min) + " to " + std::to_string(max));
  }
  return boost::multiprecision::numerator(q).convert_to<std::uint64_t>();
}

}  // namespace clm
