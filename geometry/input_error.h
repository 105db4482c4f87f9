#pragma once
/// \file The one exception type for misuse and bad input (STYLE: two
/// channels). The app turns it into one stderr line and exit status 2.

#include <stdexcept>
#include <string>

namespace clm {

/// Bad input: names the offending field (a JSON path such as
/// `path.pieces[3].arc.radius`, or a command-line flag) and the rule broken.
class InputError : public std::runtime_error {
 public:
  InputError(std::string field, std::string rule)
      : std::runtime_error(field + ": " + rule), field_(std::move(field)), rule_(std::move(rule)) {}
  const std::string& field() const { return field_; }
  const std::string& rule() const { return rule_; }

 private:
  std::string field_;
  std::string rule_;
};

}  // namespace clm
