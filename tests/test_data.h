#pragma once
/// \file Shared helpers for the tests: the data/ scenario corpus and running
/// the `clm` program.

#include "planner/scenario.h"

#include <filesystem>
#include <string>
#include <vector>

namespace clm::test {

/// Every scenario file in data/, sorted by name.
std::vector<std::filesystem::path> scenario_files();
Scenario load_scenario(const std::filesystem::path& file);

/// Result of running the clm program.
struct RunResult {
  int status = -1;
  std::string out;
  std::string err;
};
/// Runs `clm ARGS` (arguments are shell-quoted) and captures its output.
RunResult run_clm(const std::vector<std::string>& args);

/// Writes `text` to a fresh file in a temporary folder and returns its path.
std::filesystem::path write_temp_file(const std::string& name, const std::string& text);

}  // namespace clm::test
