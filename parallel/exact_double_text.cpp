#include "parallel/exact_double_text.h"

#include <cstdlib>
#include <sstream>

namespace clm {

std::string exact_double_text(double x) {
  std::ostringstream out;
  out.precision(17);
  out << x;
  return out.str();
}

std::optional<double> double_from_text(const std::string& token) {
  if (token.empty()) return std::nullopt;
  char* end = nullptr;
  const double x = std::strtod(token.c_str(), &end);
  if (end != token.c_str() + token.size()) return std::nullopt;
  return x;
}

}  // namespace clm
