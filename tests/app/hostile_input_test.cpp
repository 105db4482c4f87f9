/// \file Hostile input (issue 15): every input found to crash, hang, exhaust
/// memory or end in an internal error now exits 2 with one stderr line
/// naming the field or flag and the rule, or the limit and the flag that
/// raises it; or, where the input is valid, is computed correctly.

#include "test_data.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>

namespace clm {
namespace {

const std::string kSpeeds = R"("w": 400, "f": 100, "v_gv": 5, "v_uav": 25)";

std::string scenario_with_pieces(const std::string& pieces, const std::string& fields = kSpeeds,
                                 const std::string& start = "[0, 0]") {
  return R"({"path": {"start": )" + start + R"(, "pieces": [)" + pieces + "]}, " + fields + "}";
}

/// Exit status 2, nothing on stdout, exactly one stderr line holding every
/// one of `parts` (the field or flag, and the rule or limit).
::testing::AssertionResult is_refused(const test::RunResult& r, const std::vector<std::string>& parts) {
  if (r.status != 2) return ::testing::AssertionFailure() << "exit status " << r.status << ", stderr: " << r.err.substr(0, 500);
  if (!r.out.empty()) return ::testing::AssertionFailure() << "stdout not empty: " << r.out.substr(0, 500);
  if (std::count(r.err.begin(), r.err.end(), '\n') != 1 || r.err.back() != '\n') {
    return ::testing::AssertionFailure() << "stderr is not one line: " << r.err.substr(0, 500);
  }
  if (r.err.size() > 400) return ::testing::AssertionFailure() << "stderr line of " << r.err.size() << " bytes";
  for (const auto& part : parts) {
    if (r.err.find(part) == std::string::npos) return ::testing::AssertionFailure() << "'" << part << "' not in: " << r.err;
  }
  return ::testing::AssertionSuccess();
}

test::RunResult verify_text(const std::string& name, const std::string& text, std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {"verify", test::write_temp_file(name, text).string()};
  args.insert(args.end(), extra.begin(), extra.end());
  return test::run_clm(args);
}

const std::string kNumberRule = "outside the number rule";

TEST(Issue15, DeepNestingIsRefusedByTheDepthLimit) {
  const std::string deep = std::string(100000, '[') + "1" + std::string(100000, ']');
  EXPECT_TRUE(is_refused(verify_text("deep.json", scenario_with_pieces(R"({"line": 100})", R"("w": 400, "f": )" + deep +
                                                                                              R"(, "v_gv": 5, "v_uav": 25)")),
                         {"f[0][0]", "--max-json-depth", "beyond the limit of 64"}));
  // A top-level array in a path file, deeper still.
  const auto file = test::write_temp_file("deep_path.json", std::string(400000, '[') + std::string(400000, ']'));
  EXPECT_TRUE(is_refused(test::run_clm({"lemma", file.string(), "--w", "400"}), {"--max-json-depth"}));
  // Raised, the limit lets the same depth through to the next rule.
  const std::string seventy = std::string(70, '[') + "1" + std::string(70, ']');
  const std::string text = scenario_with_pieces(R"({"line": 100})", R"("w": 400, "f": )" + seventy + R"(, "v_gv": 5, "v_uav": 25)");
  EXPECT_TRUE(is_refused(verify_text("deep70.json", text), {"--max-json-depth"}));
  EXPECT_TRUE(is_refused(verify_text("deep70.json", text, {"--max-json-depth", "100"}), {"f", "must be a number"}));
  EXPECT_TRUE(is_refused(verify_text("deep70.json", text, {"--max-json-depth", "100000"}), {"--max-json-depth", "10000"}));
}

TEST(Issue15, StartFarFromTheOriginVerifiesAsAtTheOrigin) {
  // Was "internal error: Region: loop is not counter-clockwise": enclosures
  // of absolute coordinates 1e100 were 1e23 wide.
  const std::string arc = R"({"arc": {"radius": 1000, "turn": "left", "tan_half": 1}})";
  const auto far = verify_text("far.json", scenario_with_pieces(arc, kSpeeds, "[0, 1e100]"), {"--tol", "0.1"});
  const auto near = verify_text("near.json", scenario_with_pieces(arc, kSpeeds, "[0, 0]"), {"--tol", "0.1"});
  ASSERT_EQ(far.status, 0) << far.err;
  ASSERT_EQ(near.status, 0) << near.err;
  // The reports differ only in the witnesses' y, moved by exactly 1e100.
  const auto without_witnesses = [](const std::string& text) {
    std::string out;
    for (std::size_t start = 0; start < text.size();) {
      const std::size_t end = std::min(text.find('\n', start), text.size());
      std::string line = text.substr(start, end - start);
      if (const auto w = line.find("witness ("); w != std::string::npos) line = line.substr(0, w) + line.substr(line.find(')', w));
      if (const auto p = line.find("point ("); p != std::string::npos) line = line.substr(0, p);
      if (line.rfind("scenario:", 0) != 0) out += line + "\n";
      start = end + 1;
    }
    return out;
  };
  EXPECT_EQ(without_witnesses(far.out), without_witnesses(near.out));
  EXPECT_NE(far.out.find("GAPS"), std::string::npos) << far.out;
}

TEST(Issue15, NearlyHalfTurnArcVerifiesWithoutNaN) {
  // tan_half 1e100: a turn of 180 deg - 2e-100 rad. Was "internal error:
  // Region: no witness point found for a face" (a face thinner than the
  // enclosures), then a coverage of [nan, nan] (a * a below 0 under sqrt).
  const std::string pieces = R"({"line": 100}, {"arc": {"radius": 200, "turn": "left", "tan_half": 1e100}})";
  const auto r = verify_text("half_turn.json", scenario_with_pieces(pieces), {"--json", "--max-cells", "200"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.find("NaN"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("null"), std::string::npos) << r.out;
  // 1e300 is beyond the number rule: alone, and as the issue's input had it (after a line).
  EXPECT_TRUE(is_refused(verify_text("tan300.json", scenario_with_pieces(R"({"arc": {"radius": 200, "turn": "left", "tan_half": 1e300}})")),
                         {"path.pieces[0].arc.tan_half", kNumberRule}));
  EXPECT_TRUE(is_refused(verify_text("line_tan300.json",
                                     scenario_with_pieces(R"({"line": 100}, {"arc": {"radius": 200, "turn": "left", "tan_half": 1e300}})")),
                         {"path.pieces[1].arc.tan_half", kNumberRule}));
}

TEST(Issue15, WorkThatWouldNeverEndIsRefusedBeforeItStarts) {
  const auto started = std::chrono::steady_clock::now();
  for (const char* command : {"plan", "verify", "render", "min-speed"}) {
    const auto file = test::write_temp_file("long_line.json", scenario_with_pieces(R"({"line": 1e30})"));
    std::vector<std::string> args = {command, file.string()};
    if (std::string(command) == "render") args.insert(args.end(), {"-o", (file.parent_path() / "never.svg").string()});
    EXPECT_TRUE(is_refused(test::run_clm(args), {"path", "--max-legs", "beyond the limit of 200000"})) << command;
  }
  const auto big_radius = test::write_temp_file("big_radius.json", scenario_with_pieces(R"({"arc": {"radius": 1e30, "turn": "left", "tan_half": 1}})"));
  for (const char* command : {"plan", "verify", "render", "min-speed"}) {
    std::vector<std::string> args = {command, big_radius.string()};
    if (std::string(command) == "render") args.insert(args.end(), {"-o", (big_radius.parent_path() / "never.svg").string()});
    EXPECT_TRUE(is_refused(test::run_clm(args), {"--max-legs"})) << command;
  }
  EXPECT_LT(std::chrono::steady_clock::now() - started, std::chrono::seconds(20));
  EXPECT_TRUE(is_refused(test::run_clm({"min-speed", std::string(CLM_DATA_DIR) + "/straight.json", "--tol", "1e-300"}),
                         {"--tol", kNumberRule}));
  // The limit is a flag: a straight path of 31 traversals needs more than 100 legs.
  const std::string straight = std::string(CLM_DATA_DIR) + "/straight.json";
  EXPECT_TRUE(is_refused(test::run_clm({"plan", straight, "--max-legs", "100"}), {"--max-legs", "beyond the limit of 100"}));
  EXPECT_EQ(test::run_clm({"plan", straight, "--max-legs", "1000"}).status, 0);
  EXPECT_TRUE(is_refused(test::run_clm({"min-speed", straight, "--tol", "1e-50"}), {"--tol", "at least"}));
}

TEST(Issue15, TeamsObeyTheSameLimits) {
  // Each lane of a team is a plan of its own: the bound is checked for
  // all UAVs together, by every team planner and by min-uavs.
  const auto file = test::write_temp_file("long_line_team.json", scenario_with_pieces(R"({"line": 1e30})"));
  for (const char* planner : {"clm", "clm-certified", "clm-balanced", "clm-interleaved", "least-speed", "max-coverage"}) {
    EXPECT_TRUE(is_refused(test::run_clm({"plan", file.string(), "--uavs", "4", "--planner", planner}),
                           {"path", "team of 4", "--max-legs"}))
        << planner;
  }
  EXPECT_TRUE(is_refused(test::run_clm({"min-uavs", file.string(), "--v-uav", "25", "--max", "2"}), {"--max-legs"}));
  EXPECT_TRUE(is_refused(test::run_clm({"plan", std::string(CLM_DATA_DIR) + "/straight.json", "--uavs", "2", "--max-legs", "60"}),
                         {"team of 2", "--max-legs", "beyond the limit of 60"}));
  EXPECT_EQ(test::run_clm({"plan", std::string(CLM_DATA_DIR) + "/straight.json", "--uavs", "2", "--max-legs", "1000"}).status, 0);
  // The uavs field follows the number rule; a team file's UAVs are counted
  // and its legs summed against the limit.
  EXPECT_TRUE(is_refused(verify_text("uavs.json", scenario_with_pieces(R"({"line": 100})", kSpeeds + R"(, "uavs": 1e400)")),
                         {"uavs", kNumberRule}));
  const std::string straight = std::string(CLM_DATA_DIR) + "/straight.json";
  const auto team_file = test::write_temp_file("team_plan.json", "");
  ASSERT_EQ(test::run_clm({"plan", straight, "--uavs", "2", "-o", team_file.string()}).status, 0);
  EXPECT_TRUE(is_refused(test::run_clm({"verify", straight, "--uavs", "2", "--plan", team_file.string(), "--max-legs", "40"}),
                         {"uavs", "--max-legs", "beyond the limit of 40"}));
  std::string many = R"({"uavs": [)";
  for (int j = 0; j < 65; ++j) many += std::string(j ? ", " : "") + R"({"legs": [{"line": {"from": [0, 0], "to": [1, 0]}}]})";
  EXPECT_TRUE(is_refused(test::run_clm({"verify", straight, "--plan", test::write_temp_file("many.json", many + "]}").string()}),
                         {"uavs", "at most 64 UAVs"}));
}

TEST(Issue15, NearlyHalfTurnOnTheChordWorstCaseRuns) {
  // Was a hang at tan_half 1e300 (now beyond the number rule); 1e100 runs.
  const std::string pieces = R"({"arc": {"radius": "399/2", "turn": "left", "tan_half": 1e100}})";
  const auto r = verify_text("chord_half_turn.json",
                             scenario_with_pieces(pieces, R"("w": "145/2", "f": 17, "v_gv": 5, "v_uav": 25)"), {"--max-cells", "300"});
  EXPECT_EQ(r.status, 0) << r.err;
  // The issue's input itself, for every command it hung.
  const std::string issue = R"({"arc": {"radius": "399/2", "turn": "left", "tan_half": 1e300}})";
  const auto file = test::write_temp_file("chord_1e300.json", scenario_with_pieces(issue, R"("w": "145/2", "f": 17, "v_gv": 5, "v_uav": 25)"));
  for (const char* command : {"plan", "verify", "render", "min-speed"}) {
    std::vector<std::string> args = {command, file.string()};
    if (std::string(command) == "render") args.insert(args.end(), {"-o", (file.parent_path() / "never.svg").string()});
    EXPECT_TRUE(is_refused(test::run_clm(args), {"path.pieces[0].arc.tan_half", kNumberRule})) << command;
  }
}

TEST(Issue15, InputFilesAreReadUpToTheSizeLimit) {
  EXPECT_TRUE(is_refused(test::run_clm({"verify", "/dev/zero"}), {"/dev/zero", "--max-input-bytes", "67108864"}));
  const std::string straight = std::string(CLM_DATA_DIR) + "/straight.json";
  EXPECT_TRUE(is_refused(test::run_clm({"verify", straight, "--plan", "/dev/zero"}), {"/dev/zero", "--max-input-bytes"}));
  EXPECT_TRUE(is_refused(test::run_clm({"verify", straight, "--max-input-bytes", "100"}), {"straight.json", "--max-input-bytes", "100"}));
}

TEST(Issue15, EchoedValuesAreEscapedAndCut) {
  const std::string pieces = R"({"line": 100})";
  const std::string speeds = R"("f": 100, "v_gv": 5, "v_uav": 25)";
  EXPECT_TRUE(is_refused(verify_text("newline.json", scenario_with_pieces(pieces, R"("w": "1\n2", )" + speeds)), {"w", "'1\\n2'"}));
  EXPECT_TRUE(is_refused(verify_text("nul.json", scenario_with_pieces(pieces, R"("w": "1\u00002", )" + speeds)), {"'1\\x002'"}));
  EXPECT_TRUE(is_refused(verify_text("rlo.json", scenario_with_pieces(pieces, R"("w": "1\u202e2", )" + speeds)), {"'1\\xe2\\x80\\xae2'"}));
  const auto long_value = verify_text("long.json", scenario_with_pieces(pieces, R"("w": ")" + std::string(5000, 'x') + "\", " + speeds));
  EXPECT_TRUE(is_refused(long_value, {"w", "xxx...'"}));
  EXPECT_TRUE(is_refused(verify_text("key.json", scenario_with_pieces(pieces, kSpeeds + R"(, "a\nb\u202e": 1)")), {"a\\nb\\xe2\\x80\\xae", "unknown field"}));
  EXPECT_TRUE(is_refused(test::run_clm({"frob\nnicate"}), {"'frob\\nnicate'"}));
  EXPECT_TRUE(is_refused(test::run_clm({"verify", std::string(CLM_DATA_DIR) + "/straight.json", "--x\ny"}), {"--x\\ny"}));
}

TEST(Issue15, ANulByteEndsNothing) {
  // nlohmann's lexer took NUL for the end of the input and accepted the rest.
  const std::string text = scenario_with_pieces(R"({"line": 100})") + std::string(1, '\0') + "garbage";
  EXPECT_TRUE(is_refused(verify_text("nul_garbage.json", text), {"malformed JSON", "NUL byte"}));
}

TEST(Issue15, OneNumberRuleForNumbersStringsAndFlags) {
  const std::string straight = std::string(CLM_DATA_DIR) + "/straight.json";
  const std::vector<std::string> rule = {kNumberRule, "magnitude from 1e-100 to 1e100"};
  const auto line = [](const std::string& value) { return scenario_with_pieces(R"({"line": )" + value + "}"); };
  for (const std::string value : {"1e399", "1e101", "\"1e400\"", "\"1e101\"", "1e-101", "\"1/1e1\""}) {
    auto expected = rule;
    if (value == "\"1/1e1\"") expected = {"is not a number"};
    expected.push_back("path.pieces[0].line");
    EXPECT_TRUE(is_refused(verify_text("number.json", line(value), {"--spatial-only"}), expected)) << value;
  }
  EXPECT_EQ(verify_text("number.json", line("1e2"), {"--spatial-only"}).status, 0);
  EXPECT_EQ(verify_text("number.json", line("\"100000/1000\""), {"--spatial-only"}).status, 0);
  auto flag_rule = rule;
  flag_rule.push_back("--v-uav");
  EXPECT_TRUE(is_refused(test::run_clm({"verify", straight, "--v-uav", "1e400"}), flag_rule));
  flag_rule.back() = "--w";
  EXPECT_TRUE(is_refused(test::run_clm({"verify", straight, "--w", "1" + std::string(300, '0')}), flag_rule));
  EXPECT_TRUE(is_refused(test::run_clm({"verify", straight, "--w", std::string(10001, '1')}), flag_rule));
}

TEST(Issue15, TooManyPiecesOrLegsAreRefusedNamingTheFlag) {
  std::string pieces;
  for (int i = 0; i < 20; ++i) pieces += std::string(i ? ", " : "") + R"({"line": 10})";
  EXPECT_TRUE(is_refused(verify_text("pieces.json", scenario_with_pieces(pieces), {"--max-pieces", "10", "--spatial-only"}),
                         {"path.pieces", "--max-pieces", "beyond the limit of 10"}));
  EXPECT_EQ(verify_text("pieces.json", scenario_with_pieces(pieces), {"--spatial-only"}).status, 0);
  // A plan file with more legs than the limit.
  const std::string straight = std::string(CLM_DATA_DIR) + "/straight.json";
  const auto plan_file = test::write_temp_file("straight_plan.json", "");
  ASSERT_EQ(test::run_clm({"plan", straight, "-o", plan_file.string()}).status, 0);
  EXPECT_TRUE(is_refused(test::run_clm({"verify", straight, "--plan", plan_file.string(), "--max-legs", "20"}),
                         {"legs", "--max-legs", "beyond the limit of 20"}));
  EXPECT_TRUE(is_refused(test::run_clm({"random-path", "--seed", "1", "--pieces", "20", "--w", "400", "--max-pieces", "10"}),
                         {"--pieces", "--max-pieces"}));
}

TEST(Issue15, ManyKeysAreRefusedQuickly) {
  // Duplicate keys were found by comparing each key with all before it.
  std::string members;
  for (int i = 0; i < 300000; ++i) members += ", \"k" + std::to_string(i) + "\": 0";
  const auto started = std::chrono::steady_clock::now();
  EXPECT_TRUE(is_refused(verify_text("keys.json", scenario_with_pieces(R"({"line": 100})", kSpeeds + members)), {"unknown field"}));
  EXPECT_LT(std::chrono::steady_clock::now() - started, std::chrono::seconds(20));
  EXPECT_TRUE(is_refused(verify_text("dup.json", scenario_with_pieces(R"({"line": 100})", kSpeeds + R"(, "w": 3)")), {"duplicate key 'w'"}));
}

TEST(Issue15, MemoryBeyondTheLimitIsACleanError) {
#ifdef CLM_SANITIZE
  GTEST_SKIP() << "the memory limit is not applied under AddressSanitizer (its shadow memory is such a mapping)";
#endif
  const auto r = test::run_clm({"verify", std::string(CLM_DATA_DIR) + "/random.json", "--max-memory", "16"});
  EXPECT_TRUE(is_refused(r, {"--max-memory", "limit of 16 MiB"}));
  EXPECT_EQ(test::run_clm({"verify", std::string(CLM_DATA_DIR) + "/straight.json", "--max-memory", "200"}).status, 0);
}

TEST(Issue15, SweepShardsThatAreNotSweepOutputAreBadInput) {
  const auto shard = test::write_temp_file("shard.json", R"({"rows": [{"v_uav": 5}]})");
  EXPECT_TRUE(is_refused(test::run_clm({"sweep-merge", shard.string()}), {"shard.json", "rows[0]"}));
}

TEST(Issue15, UsageHintAndHelp) {
  const auto bare = test::run_clm({});
  EXPECT_EQ(bare.status, 2);
  EXPECT_TRUE(bare.out.empty());
  EXPECT_EQ(std::count(bare.err.begin(), bare.err.end(), '\n'), 1) << bare.err;
  EXPECT_NE(bare.err.find("clm --help"), std::string::npos) << bare.err;
  const auto help = test::run_clm({"--help"});
  EXPECT_EQ(help.status, 0);
  EXPECT_TRUE(help.err.empty());
  for (const char* part : {"verify SCENARIO", "min-speed", "--max-legs", "--max-memory", "--max-input-bytes", "--max-json-depth",
                           "--max-pieces", "--max-cells"}) {
    EXPECT_NE(help.out.find(part), std::string::npos) << part;
  }
}

}  // namespace
}  // namespace clm
