// `clm COMMAND --help` and `clm --help` tell the truth about the options:
// a command's usage line names exactly the options it takes (besides the
// scenario overrides and the limit flags, which `clm --help` lists once),
// and `clm --help` shows each command with that same line (the two drifted
// apart before: `clm --help` said min-uavs needs --v-uav and left out
// plan's --jobs, min-speed's usage left out --plan).

#include "test_data.h"

#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace clm {
namespace {

const std::set<std::string> kLimitFlags = {"--max-input-bytes", "--max-json-depth", "--max-pieces", "--max-legs",
                                           "--max-memory"};

/// The option names ("--plan", "-o") in a text, each once.
std::set<std::string> option_tokens(const std::string& text) {
  static const std::regex option(R"((^|[\s\[|])(-[a-z]|--[a-z][a-z-]*))");
  std::set<std::string> out;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), option); it != std::sregex_iterator(); ++it) {
    out.insert((*it)[2]);
  }
  return out;
}

struct ListedOptions {
  std::set<std::string> all;  ///< every option `clm COMMAND --help` lists
  std::set<std::string> own;  ///< less overrides, limits and --help itself
};

/// From `clm COMMAND --help`'s option lines ("  --plan arg   read ...",
/// "  -o [ --output ] arg   write ...": the short name is the one usage
/// lines show).
ListedOptions listed_options(const std::string& help) {
  ListedOptions out;
  std::istringstream lines(help);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::string name;
    words >> name;
    if (name.rfind("-", 0) != 0) continue;
    out.all.insert(name);
    const bool override_flag = line.find("override the scenario's") != std::string::npos;
    if (!override_flag && !kLimitFlags.count(name) && name != "-h") out.own.insert(name);
  }
  return out;
}

/// The command names of `clm --help`'s "commands:" block.
std::vector<std::string> commands_of(const std::string& usage) {
  std::vector<std::string> out;
  std::istringstream lines(usage);
  bool in_block = false;
  for (std::string line; std::getline(lines, line);) {
    if (line == "commands:") {
      in_block = true;
      continue;
    }
    if (in_block && line.rfind("  ", 0) != 0) break;
    if (in_block && line.rfind("   ", 0) != 0) out.push_back(line.substr(2, line.find(' ', 2) - 2));
  }
  return out;
}

TEST(CommandHelp, EveryUsageLineNamesExactlyItsCommandsOptionsAndClmHelpShowsIt) {
  const auto all = test::run_clm({"--help"});
  ASSERT_EQ(all.status, 0);
  const std::vector<std::string> commands = commands_of(all.out);
  ASSERT_GE(commands.size(), 12u) << all.out;
  for (const std::string& command : commands) {
    const auto help = test::run_clm({command, "--help"});
    EXPECT_EQ(help.status, 0) << command << ": " << help.err;
    EXPECT_TRUE(help.err.empty()) << command << ": " << help.err;
    const std::string prefix = "usage: clm " + command + " ";
    ASSERT_EQ(help.out.rfind(prefix, 0), 0u) << help.out;
    const std::string usage = help.out.substr(0, help.out.find('\n'));
    const std::set<std::string> named = option_tokens(usage);
    const ListedOptions listed = listed_options(help.out);
    for (const std::string& option : listed.own) {
      EXPECT_TRUE(named.count(option)) << command << " takes " << option << " but its usage omits it: " << usage;
    }
    for (const std::string& option : named) {
      EXPECT_TRUE(listed.all.count(option)) << command << "'s usage names " << option << ", which it does not take";
    }
    EXPECT_NE(all.out.find("  " + usage.substr(std::string("usage: clm ").size()) + "\n"), std::string::npos)
        << command << ": clm --help differs from " << usage;
  }
}

TEST(CommandHelp, HelpNeedsNothingElseAndIsAnOptionNotAValue) {
  // No scenario, no required option.
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"verify", "--help"}, {"verify", "no-such-file.json", "-h"}, {"random-path", "--seed", "x", "--help"}}) {
    const auto help = test::run_clm(args);
    EXPECT_EQ(help.status, 0) << args[0];
    EXPECT_NE(help.out.find("usage: clm " + args[0]), std::string::npos) << help.out;
    EXPECT_NE(help.out.find("--max-memory"), std::string::npos) << help.out;
  }
  // "--plan=-h" and "-h" after "--" are file names, looked for and not
  // found; "--plan -h" is a --plan without its value. None prints help.
  const std::string scenario = std::string(CLM_DATA_DIR) + "/straight.json";
  struct Case {
    std::vector<std::string> args;
    std::string error;
  };
  for (const Case& c : std::vector<Case>{{{"verify", scenario, "--plan=-h"}, "-h: cannot open"},
                                         {{"lemma", "--", "-h"}, "-h: cannot open"},
                                         {{"verify", scenario, "--plan", "-h"}, "'--plan' is missing"}}) {
    const auto run = test::run_clm(c.args);
    EXPECT_EQ(run.status, 2) << c.args.back() << ": " << run.out;
    EXPECT_TRUE(run.out.empty()) << run.out;
    EXPECT_NE(run.err.find(c.error), std::string::npos) << run.err;
  }
  // An unknown option is still refused.
  const auto bad = test::run_clm({"plan", "--no-such-option", "--help"});
  EXPECT_EQ(bad.status, 2);
  EXPECT_TRUE(bad.out.empty());
}

}  // namespace
}  // namespace clm
