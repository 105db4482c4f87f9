#pragma once
/// \file Doubles in the lines workers and their parent exchange: text that
/// reads back as the same double (std::to_string keeps six decimals).

#include <optional>
#include <string>

namespace clm {

/// x to 17 significant digits ("inf", "-inf" and "nan" as such).
std::string exact_double_text(double x);

/// The double a token of exact_double_text's reads back as (strtod, so
/// "inf" too, which a stream refuses); nothing when the token is not one
/// whole number.
std::optional<double> double_from_text(const std::string& token);

}  // namespace clm
