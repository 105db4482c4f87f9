#include "app/command_line.h"

#include "app/io/input_limits.h"
#include "app/io/number_text.h"
#include "app/io/plan_io.h"
#include "app/memory_limit.h"
#include "geometry/input_error.h"

#include <algorithm>
#include <sstream>

namespace po = boost::program_options;

namespace clm::app {

CommandLine::CommandLine(std::string usage, std::vector<std::string> args)
    : usage_(std::move(usage)), args_(std::move(args)), options_("options") {}

void CommandLine::add_option(const std::string& name, const std::string& help) {
  options_.add_options()(name.c_str(), po::value<std::string>(), help.c_str());
}

void CommandLine::add_list_option(const std::string& name, const std::string& help) {
  options_.add_options()(name.c_str(), po::value<std::vector<std::string>>(), help.c_str());
}

void CommandLine::add_flag(const std::string& name, const std::string& help) {
  options_.add_options()(name.c_str(), po::bool_switch(), help.c_str());
}

void CommandLine::add_scenario_overrides(const std::vector<std::string>& except) {
  for (const std::string& field : scenario_override_fields()) {
    if (std::find(except.begin(), except.end(), field) != except.end()) continue;
    add_option(override_flag(field).substr(2), "override the scenario's " + field);
    override_fields_.push_back(field);
  }
}

void CommandLine::parse(std::size_t min_positional, std::size_t max_positional) {
  for (const auto& [flag, help] : limit_flags()) add_option(flag, help);
  add_flag("help,h", "print this usage and the options, and do nothing else");
  std::ostringstream help;
  help << "usage: " << usage_ << "\n" << options_;  // before the hidden positional entry
  options_.add_options()("positional", po::value<std::vector<std::string>>(), "inputs");
  po::positional_options_description positional;
  positional.add("positional", -1);
  po::store(po::command_line_parser(args_).options(options_).positional(positional).run(), values_);
  // Parsed as an option, so that `--plan -h` names a file and `-- -h` is a
  // positional; checked before anything else, so that `clm verify --help`
  // needs no scenario.
  if (flag("help")) throw HelpRequested(help.str());
  po::notify(values_);
  apply_limit_flags();
  if (values_.count("positional")) positionals_ = values_["positional"].as<std::vector<std::string>>();
  if (positionals_.size() < min_positional || positionals_.size() > max_positional) {
    throw InputError("command line", "usage: " + usage_);
  }
}

void CommandLine::apply_limit_flags() const {
  InputLimits& limits = input_limits();
  if (const auto v = option("max-input-bytes")) limits.max_input_bytes = parse_whole_number(*v, "--max-input-bytes", 1, UINT64_MAX);
  if (const auto v = option("max-json-depth")) {
    limits.max_json_depth = parse_whole_number(*v, "--max-json-depth", 1, kMaxJsonDepthCeiling);
  }
  if (const auto v = option("max-pieces")) limits.max_pieces = parse_whole_number(*v, "--max-pieces", 1, UINT32_MAX);
  if (const auto v = option("max-legs")) limits.max_legs = parse_whole_number(*v, "--max-legs", 1, UINT32_MAX);
  if (const auto v = option("max-memory")) limits.max_memory_mib = parse_whole_number(*v, "--max-memory", 16, UINT32_MAX);
  limit_memory(limits.max_memory_mib);
}

std::vector<std::pair<std::string, std::string>> limit_flags() {
  const InputLimits defaults;
  return {
      {"max-input-bytes", "largest input file read, bytes (default " + std::to_string(defaults.max_input_bytes) + ")"},
      {"max-json-depth", "deepest JSON nesting read (default " + std::to_string(defaults.max_json_depth) + ", at most " +
                             std::to_string(kMaxJsonDepthCeiling) + ")"},
      {"max-pieces", "most path pieces (default " + std::to_string(defaults.max_pieces) + ")"},
      {"max-legs", "most legs a plan may have or need (default " + std::to_string(defaults.max_legs) + ")"},
      {"max-memory", "most memory the process may hold allocated, MiB (default " + std::to_string(defaults.max_memory_mib) + ")"},
  };
}

std::optional<std::string> CommandLine::option(const std::string& name) const {
  if (!values_.count(name)) return std::nullopt;
  return values_[name].as<std::string>();
}

std::vector<std::string> CommandLine::option_list(const std::string& name) const {
  if (!values_.count(name)) return {};
  return values_[name].as<std::vector<std::string>>();
}

bool CommandLine::flag(const std::string& name) const { return values_.count(name) && values_[name].as<bool>(); }

ScenarioOverrides CommandLine::overrides() const {
  ScenarioOverrides out;
  for (const auto& field : override_fields_) {
    if (auto v = option(override_flag(field).substr(2))) out[field] = *v;
  }
  return out;
}

void add_scenario_inputs(CommandLine& cl, const std::string& plan_help, bool json) {
  cl.add_option("plan", plan_help);
  if (json) cl.add_flag("json", "print the report as JSON");
  cl.add_scenario_overrides();
}

std::size_t jobs_option(const CommandLine& cl) {
  const auto jobs = cl.option("jobs");
  return jobs ? parse_whole_number(*jobs, "--jobs", 1, 64) : 1;
}

ScenarioInputs read_scenario_inputs(const CommandLine& cl) {
  Scenario scenario = read_scenario_file(cl.positional(0), cl.overrides());
  TeamPlan plan = plan_from_file_or_planner(scenario, cl.option("plan"), jobs_option(cl));
  return {std::move(scenario), std::move(plan)};
}

}  // namespace clm::app
