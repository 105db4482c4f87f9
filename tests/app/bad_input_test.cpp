#include "test_data.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace clm {
namespace {

const char* kGoodPath = R"({"start": [0, 0], "heading": [1, 0], "pieces": [{"line": 100}]})";

std::string scenario_with(const std::string& fields, const std::string& path = kGoodPath) {
  return R"({"name": "t", "path": )" + path + ", " + fields + "}";
}

/// Exit status 2, nothing on stdout, exactly one stderr line naming `field`.
::testing::AssertionResult is_rejected_naming(const test::RunResult& r, const std::string& field) {
  if (r.status != 2) return ::testing::AssertionFailure() << "exit status " << r.status << ", stderr: " << r.err;
  if (!r.out.empty()) return ::testing::AssertionFailure() << "stdout not empty: " << r.out;
  if (std::count(r.err.begin(), r.err.end(), '\n') != 1 || r.err.back() != '\n') {
    return ::testing::AssertionFailure() << "stderr is not one line: " << r.err;
  }
  if (r.err.find(field) == std::string::npos) return ::testing::AssertionFailure() << "'" << field << "' not named in: " << r.err;
  return ::testing::AssertionSuccess();
}

struct BadCase {
  const char* name;
  std::string file;
  std::vector<std::string> extra_args;
  std::string field;
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

class BadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadInput, ExitsTwoWithOneLineNamingTheField) {
  const BadCase& c = GetParam();
  const auto file = test::write_temp_file(std::string(c.name) + ".json", c.file);
  std::vector<std::string> args = {"lemma", file.string()};
  args.insert(args.end(), c.extra_args.begin(), c.extra_args.end());
  EXPECT_TRUE(is_rejected_naming(test::run_clm(args), c.field));
}

const std::string kSpeeds = R"("w": 400, "f": 100, "v_gv": 5, "v_uav": 25)";

INSTANTIATE_TEST_SUITE_P(
    Lemma, BadInput,
    ::testing::Values(
        BadCase{"malformed_json", R"({"pieces": [{"line": 100}])", {"--w", "400"}, "malformed JSON"},
        BadCase{"duplicate_key", R"({"pieces": [], "pieces": []})", {"--w", "400"}, "duplicate key"},
        BadCase{"unknown_field", R"({"pieces": [{"line": 100}], "speed": 3})", {"--w", "400"}, "speed"},
        BadCase{"unknown_piece_field", R"({"pieces": [{"line": 100, "arc": {}}]})", {"--w", "400"}, "pieces[0]"},
        BadCase{"missing_pieces", R"({"start": [0, 0]})", {"--w", "400"}, "pieces"},
        BadCase{"heading_not_unit", R"({"heading": [1, 1], "pieces": [{"line": 100}]})", {"--w", "400"}, "heading"},
        BadCase{"heading_not_rational", R"({"heading": ["0.6", "0.8000001"], "pieces": [{"line": 1}]})", {"--w", "400"},
                "heading"},
        BadCase{"radius_below_half_w",
                R"({"pieces": [{"line": 10}, {"arc": {"radius": 150, "turn": "left", "tan_half": 1}}]})",
                {"--w", "400"}, "pieces[1].arc.radius"},
        BadCase{"zero_length", R"({"pieces": [{"line": 0}]})", {"--w", "400"}, "pieces[0].line"},
        BadCase{"negative_length", R"({"pieces": [{"line": -3}]})", {"--w", "400"}, "pieces[0].line"},
        BadCase{"bad_turn", R"({"pieces": [{"arc": {"radius": 300, "turn": "up", "tan_half": 1}}]})", {"--w", "400"},
                "pieces[0].arc.turn"},
        BadCase{"both_angles",
                R"({"pieces": [{"arc": {"radius": 300, "turn": "left", "tan_half": 1, "angle_deg": 90}}]})",
                {"--w", "400"}, "pieces[0].arc"},
        BadCase{"overlong_number", R"({"pieces": [{"line": 1e999999999}]})", {"--w", "400"}, "pieces[0].line"},
        BadCase{"overlong_digits", R"({"pieces": [{"line": )" + std::string(500, '7') + "}]}", {"--w", "400"},
                "pieces[0].line"},
        BadCase{"missing_w", kGoodPath, {}, "--w"},
        BadCase{"bad_w_flag", kGoodPath, {"--w", "abc"}, "--w"},
        BadCase{"unknown_flag", kGoodPath, {"--w", "400", "--frobnicate"}, "frobnicate"},
        BadCase{"f_not_below_w", scenario_with(R"("w": 400, "f": 400, "v_gv": 5, "v_uav": 25)"), {}, "f"},
        BadCase{"f_not_below_w_by_flag", scenario_with(kSpeeds), {"--w", "100"}, "--w"},
        BadCase{"zero_speed", scenario_with(R"("w": 400, "f": 100, "v_gv": 0, "v_uav": 25)"), {}, "v_gv"},
        BadCase{"negative_uav_speed", scenario_with(R"("w": 400, "f": 100, "v_gv": 5, "v_uav": -1)"), {}, "v_uav"},
        BadCase{"missing_f", scenario_with(R"("w": 400, "v_gv": 5, "v_uav": 25)"), {}, "f"},
        BadCase{"unknown_scenario_field", scenario_with(kSpeeds + R"(, "colour": "red")"), {}, "colour"},
        BadCase{"bad_start_side", scenario_with(kSpeeds + R"(, "start_side": "middle")"), {}, "start_side"},
        BadCase{"bad_horizon", scenario_with(kSpeeds + R"(, "horizon": -5)"), {}, "horizon"},
        BadCase{"scenario_radius", scenario_with(kSpeeds, R"({"pieces": [{"arc": {"radius": 199, "turn": "left", "tan_half": 1}}]})"),
                {}, "path.pieces[0].arc.radius"}),
    [](const ::testing::TestParamInfo<BadCase>& info) { return std::string(info.param.name); });

TEST(BadInputCommands, UnknownCommandAndMissingFile) {
  EXPECT_TRUE(is_rejected_naming(test::run_clm({"frobnicate"}), "command"));
  EXPECT_TRUE(is_rejected_naming(test::run_clm({"lemma", "/nonexistent/p.json", "--w", "400"}), "/nonexistent/p.json"));
  EXPECT_TRUE(is_rejected_naming(test::run_clm({"random-path", "--seed", "-1", "--pieces", "3", "--w", "400"}), "--seed"));
}

TEST(GoodInput, LemmaOnADataScenarioSucceeds) {
  const auto r = test::run_clm({"lemma", std::string(CLM_DATA_DIR) + "/r200.json", "--json"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_NE(r.out.find("\"holds\": true"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace clm
