// `clm COMMAND --help` and `clm --help` tell the truth about the options:
// every option a command accepts is in its usage line, and `clm --help`
// shows each command with that same line (the two drifted apart before:
// `clm --help` said min-uavs needs --v-uav and left out plan's --jobs).

#include "test_data.h"

#include <gtest/gtest.h>

#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace clm {
namespace {

const std::vector<std::string> kCommands = {"lemma", "plan",     "verify",      "min-speed",    "sweep",  "sweep-merge",
                                            "render", "min-uavs", "random-path", "import-route", "export", "timeline"};

/// The long names ("--plan", "-o") of the options `clm COMMAND --help`
/// lists, without the scenario-field overrides and the limit flags that
/// `clm --help` lists once for every command.
std::set<std::string> listed_options(const std::string& help) {
  static const std::set<std::string> shared = {"--name",      "--w",         "--f",         "--v-gv",
                                               "--v-uav",     "--d-map",     "--horizon",   "--planner",
                                               "--start-side", "--uavs",     "--max-input-bytes", "--max-json-depth",
                                               "--max-pieces", "--max-legs", "--max-memory"};
  std::set<std::string> out;
  std::istringstream lines(help);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::string first;
    words >> first;
    if (first.rfind("-", 0) != 0) continue;
    if (first.rfind("--", 0) != 0) {  // "-o [ --output ] arg": the short name is the one usage lines show
      out.insert(first);
      continue;
    }
    if (!shared.count(first)) out.insert(first);
  }
  return out;
}

TEST(CommandHelp, EveryCommandListsItsOptionsAndClmHelpShowsTheSameUsage) {
  const auto all = test::run_clm({"--help"});
  ASSERT_EQ(all.status, 0);
  for (const std::string& command : kCommands) {
    const auto help = test::run_clm({command, "--help"});
    EXPECT_EQ(help.status, 0) << command << ": " << help.err;
    EXPECT_TRUE(help.err.empty()) << command << ": " << help.err;
    const std::string prefix = "usage: clm " + command + " ";
    ASSERT_EQ(help.out.rfind(prefix, 0), 0u) << help.out;
    const std::string usage = help.out.substr(0, help.out.find('\n'));
    for (const std::string& option : listed_options(help.out)) {
      EXPECT_NE(usage.find(option), std::string::npos) << command << " accepts " << option << " but its usage omits it: " << usage;
    }
    // `clm --help` shows the command with the same line.
    EXPECT_NE(all.out.find("  " + usage.substr(std::string("usage: clm ").size()) + "\n"), std::string::npos)
        << command << ": clm --help differs from " << usage;
  }
}

TEST(CommandHelp, HelpNeedsNothingElseAndShortFormWorks) {
  // No scenario, no required option, other arguments ignored.
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"verify", "--help"}, {"verify", "no-such-file.json", "-h"}, {"random-path", "--seed", "x", "--help"}}) {
    const auto help = test::run_clm(args);
    EXPECT_EQ(help.status, 0) << args[0];
    EXPECT_NE(help.out.find("usage: clm " + args[0]), std::string::npos) << help.out;
    EXPECT_NE(help.out.find("--max-memory"), std::string::npos) << help.out;
  }
  // An unknown option is still refused.
  const auto bad = test::run_clm({"plan", "--no-such-option"});
  EXPECT_EQ(bad.status, 2);
  EXPECT_TRUE(bad.out.empty());
}

}  // namespace
}  // namespace clm
