#pragma once
/// \file A subcommand's command line (Boost.Program_options): named options
/// as exact text, flags, positional arguments, scenario-field overrides.

#include "app/io/scenario_reader.h"
#include "planner/team_plan.h"

#include <boost/program_options.hpp>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace clm::app {

/// `clm COMMAND --help` (or `-h`): the command's usage and options, for
/// stdout and exit status 0 (main catches it before running anything).
/// Not a std::exception, so that no handler of errors mistakes it for one.
class HelpRequested {
 public:
  explicit HelpRequested(std::string text) : text_(std::move(text)) {}
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

class CommandLine {
 public:
  CommandLine(std::string usage, std::vector<std::string> args);
  /// An option taking one value, kept as text (numbers are parsed exactly later).
  void add_option(const std::string& name, const std::string& help);
  void add_flag(const std::string& name, const std::string& help);
  /// An option that may be given several times, its values in order.
  void add_list_option(const std::string& name, const std::string& help);
  /// One flag per scenario field (`--v-uav`, `--horizon`, ...), but those
  /// in `except` (field names, "v_uav").
  void add_scenario_overrides(const std::vector<std::string>& except = {});
  /// Parses; InputError unless between `min_positional` and `max_positional`
  /// positional arguments are given. Every command takes the limit flags
  /// (limit_flags()); parsing sets the process's input_limits() from them
  /// and its memory limit. HelpRequested when `--help` or `-h` is among
  /// the options (an unknown option is still an error first).
  void parse(std::size_t min_positional, std::size_t max_positional = 1);

  const std::vector<std::string>& positionals() const { return positionals_; }
  const std::string& positional(std::size_t i) const { return positionals_.at(i); }
  std::optional<std::string> option(const std::string& name) const;
  bool flag(const std::string& name) const;
  /// The values of a list option, in the order given (none: empty).
  std::vector<std::string> option_list(const std::string& name) const;
  ScenarioOverrides overrides() const;

 private:
  void apply_limit_flags() const;

  std::string usage_;
  std::vector<std::string> args_;
  boost::program_options::options_description options_;
  boost::program_options::variables_map values_;
  std::vector<std::string> positionals_;
  std::vector<std::string> override_fields_;
};

/// The flags every command takes for the hard limits (app/io/input_limits.h),
/// without their dashes, with their help text.
std::vector<std::pair<std::string, std::string>> limit_flags();

/// The inputs `clm plan` and `clm verify` share: the scenario (positional),
/// `--plan FILE`, `--json` (unless `json` is false: a command that prints
/// no report) and the scenario-field overrides.
void add_scenario_inputs(CommandLine& cl, const std::string& plan_help, bool json = true);

/// Worker processes for the certifying planners, where the command offers
/// --jobs (1 when it is not given).
std::size_t jobs_option(const CommandLine& cl);

struct ScenarioInputs {
  Scenario scenario;
  TeamPlan plan;  ///< from --plan, else the scenario's planner's (scenario.uavs UAVs)
};
ScenarioInputs read_scenario_inputs(const CommandLine& cl);

}  // namespace clm::app
