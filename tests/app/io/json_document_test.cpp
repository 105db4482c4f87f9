// The exact JSON document: number literals kept as written (so 0.1 is
// 1/10, not the double nearest it), members in file order, and the
// object reader's field paths and refusals.

#include "app/io/json_document.h"
#include "geometry/input_error.h"
#include "input_error_text.h"

#include <gtest/gtest.h>

namespace clm {
namespace {

using test::error_of;

TEST(JsonDocument, NumbersKeepTheirLiteralText) {
  const JsonValue v = parse_json(R"([0.1, 1e-3, -7, 123456789012345678901234567890, 2.50])", "t");
  ASSERT_EQ(v.kind, JsonValue::Kind::array);
  ASSERT_EQ(v.items.size(), 5u);
  EXPECT_EQ(v.items[0].text, "0.1");
  EXPECT_EQ(v.items[1].text, "1e-3");
  EXPECT_EQ(v.items[4].text, "2.50");
  // Exact values: 1/10, not 0.1000000000000000055511151231257827.
  EXPECT_EQ(read_rational(v.items[0], "x"), Rational(1, 10));
  EXPECT_EQ(read_rational(v.items[1], "x"), Rational(1, 1000));
  EXPECT_EQ(read_rational(v.items[2], "x"), -7);
  EXPECT_EQ(read_rational(v.items[3], "x"), Rational(Integer("123456789012345678901234567890")));
  EXPECT_EQ(read_rational(v.items[4], "x"), Rational(5, 2));
}

TEST(JsonDocument, KindsAndMemberOrder) {
  const JsonValue v = parse_json(R"({"b": true, "a": null, "s": "p/q", "o": {}, "n": [1]})", "t");
  ASSERT_EQ(v.kind, JsonValue::Kind::object);
  ASSERT_EQ(v.members.size(), 5u);
  const char* keys[] = {"b", "a", "s", "o", "n"};
  const JsonValue::Kind kinds[] = {JsonValue::Kind::boolean, JsonValue::Kind::null, JsonValue::Kind::string, JsonValue::Kind::object,
                                   JsonValue::Kind::array};
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(v.members[i].key, keys[i]);
    EXPECT_EQ(v.members[i].value.kind, kinds[i]);
  }
  EXPECT_TRUE(v.members[0].value.boolean);
  EXPECT_EQ(v.members[2].value.text, "p/q");
}

TEST(JsonDocument, MalformedTextNamesTheSourceAndByte) {
  const std::string truncated = error_of([] { parse_json("{\"a\": }", "file.json"); });
  EXPECT_EQ(truncated.rfind("file.json: malformed JSON at byte 7: ", 0), 0u) << truncated;
  EXPECT_EQ(error_of([] { parse_json(R"({"a": 1, "a": 2})", "f.json"); }), "f.json: malformed JSON: duplicate key 'a'");
  // Text after a NUL byte must not be ignored.
  EXPECT_EQ(error_of([] { parse_json(std::string_view("[1]\0garbage", 11), "f.json"); }), "f.json: malformed JSON at byte 3: NUL byte");
}

TEST(JsonDocument, NestingBeyondTheLimitIsRefused) {
  const std::string deep = std::string(100, '[') + std::string(100, ']');
  EXPECT_NE(error_of([&] { parse_json(deep, "f.json"); }).find("JSON nested more than 64 levels deep"), std::string::npos);
  const std::string allowed = std::string(64, '[') + std::string(64, ']');
  EXPECT_EQ(parse_json(allowed, "f.json").kind, JsonValue::Kind::array);
}

TEST(JsonDocument, ObjectReaderNamesFieldPaths) {
  const JsonValue v = parse_json(R"({"x": 1, "pt": [1, "3/4"], "extra": 0})", "t");
  ObjectReader reader(v, "path.pieces[2]");
  EXPECT_EQ(reader.field_of("x"), "path.pieces[2].x");
  EXPECT_EQ(read_rational(reader.required("x"), reader.field_of("x")), 1);
  EXPECT_EQ(read_point(reader.required("pt"), reader.field_of("pt")), (Point2{1, Rational(3, 4)}));
  EXPECT_EQ(reader.optional("missing"), nullptr);
  EXPECT_EQ(error_of([&] { reader.required("gone"); }), "path.pieces[2].gone: required field is missing");
  // "extra" was never read: the reader refuses it by its full path.
  EXPECT_EQ(error_of([&] { reader.reject_unknown(); }), "path.pieces[2].extra: unknown field");
  reader.optional("extra");
  EXPECT_EQ(error_of([&] { reader.reject_unknown(); }), "(no error)");
  // At the top level the field is the name alone.
  ObjectReader top(v, "");
  EXPECT_EQ(top.field_of("x"), "x");
}

TEST(JsonDocument, WrongKindsAreNamed) {
  const JsonValue v = parse_json(R"([true, "s", [1, 2, 3], {}, null])", "t");
  EXPECT_EQ(error_of([&] { ObjectReader(v, ""); }), "(top level): must be an object, not an array");
  EXPECT_EQ(error_of([&] { ObjectReader(v.items[1], "a.b"); }), "a.b: must be an object, not a string");
  EXPECT_EQ(error_of([&] { read_rational(v.items[0], "w"); }), "w: must be a number or a \"p/q\" string, not a boolean");
  EXPECT_EQ(error_of([&] { read_string(v.items[4], "name"); }), "name: must be a string, not null");
  EXPECT_EQ(error_of([&] { read_array(v.items[3], "legs"); }), "legs: must be an array, not an object");
  EXPECT_EQ(error_of([&] { read_point(v.items[2], "start"); }), "start: must be an [x, y] pair");
  EXPECT_EQ(read_string(v.items[1], "name"), "s");
}

TEST(JsonDocument, FilesAreReadWhole) {
  EXPECT_EQ(error_of([] { read_json_file("/nonexistent/clm.json"); }), "/nonexistent/clm.json: cannot open file for reading");
  const JsonValue v = read_json_file(std::string(CLM_DATA_DIR) + "/straight.json");
  ObjectReader reader(v, "");
  EXPECT_EQ(read_string(reader.required("name"), "name"), "straight");
  EXPECT_EQ(read_rational(reader.required("v_uav"), "v_uav"), 25);
}

}  // namespace
}  // namespace clm
