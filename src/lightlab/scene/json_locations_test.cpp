#include "lightlab/scene/json_locations.h"

#include <chrono>
#include <string>

#include <gtest/gtest.h>

namespace lightlab {
namespace {

using Pointer = nlohmann::json::json_pointer;

SourceLocation at(int line, int column) {
  return {line, column};
}

TEST(JsonLocations, ValuesAndKeysOfNestedObjectsAndArrays) {
  const char* text =
      "{\n"
      "  \"a\": 1,\n"
      "  \"list\": [10, {\"x\": true}],\n"
      "  \"o\": {\"s\": \"{[,]}\\\"\", \"n\": null}\n"
      "}\n";
  const JsonLocations loc(text);
  EXPECT_EQ(loc.value(Pointer("")), at(1, 1));
  EXPECT_EQ(loc.value(Pointer("/a")), at(2, 8));
  EXPECT_EQ(loc.key(Pointer("/a")), at(2, 3));
  EXPECT_EQ(loc.value(Pointer("/list")), at(3, 11));
  EXPECT_EQ(loc.value(Pointer("/list/0")), at(3, 12));
  EXPECT_EQ(loc.value(Pointer("/list/1")), at(3, 16));
  EXPECT_EQ(loc.key(Pointer("/list/1/x")), at(3, 17));
  EXPECT_EQ(loc.value(Pointer("/list/1/x")), at(3, 22));
  // A string holding brackets, commas and an escaped quote does not end anything early.
  EXPECT_EQ(loc.value(Pointer("/o/s")), at(4, 14));
  EXPECT_EQ(loc.value(Pointer("/o/n")), at(4, 30));
  EXPECT_EQ(loc.value(Pointer("/missing")), std::nullopt);
  EXPECT_EQ(loc.key(Pointer("/list/0")), std::nullopt);
  EXPECT_FALSE(loc.duplicateKey());
}

TEST(JsonLocations, EscapedKeysMapToTheirDecodedPointer) {
  const JsonLocations loc(R"({"a/b": 1, "t~": 2, "\u0041": 3})");
  EXPECT_EQ(loc.value(Pointer("/a~1b")), at(1, 9));
  EXPECT_EQ(loc.value(Pointer("/t~0")), at(1, 18));
  EXPECT_EQ(loc.key(Pointer("/A")), at(1, 21));
}

TEST(JsonLocations, EmptyContainersAndScalarRoot) {
  const JsonLocations loc("[[], {}, 3]");
  EXPECT_EQ(loc.value(Pointer("/0")), at(1, 2));
  EXPECT_EQ(loc.value(Pointer("/1")), at(1, 6));
  EXPECT_EQ(loc.value(Pointer("/2")), at(1, 10));
  EXPECT_EQ(JsonLocations("  42").value(Pointer("")), at(1, 3));
}

TEST(JsonLocations, ByteOrderMarkCountsInColumnsAsNlohmannCountsIt) {
  const JsonLocations loc("\xEF\xBB\xBF{\"k\": 0}");
  EXPECT_EQ(loc.value(Pointer("")), at(1, 4));
  EXPECT_EQ(loc.value(Pointer("/k")), at(1, 10));
}

TEST(JsonLocations, FirstDuplicateKeyIsReported) {
  const JsonLocations loc("{\"m\": {\"d\": 1,\n \"d\": 2}, \"m2\": 0, \"m2\": 1}");
  ASSERT_TRUE(loc.duplicateKey());
  EXPECT_EQ(loc.duplicateKey()->pointer, Pointer("/m/d"));
  EXPECT_EQ(loc.duplicateKey()->first, at(1, 8));
  EXPECT_EQ(loc.duplicateKey()->second, at(2, 2));
  // nlohmann keeps the last value; so does the index.
  EXPECT_EQ(loc.value(Pointer("/m/d")), at(2, 7));
}

TEST(JsonLocations, InvalidTextNeverReadsOutOfBounds) {
  for (const char* text :
       {"", "{", "[", "{\"a\"", "{\"a\":", "\"unterminated", "[1,", "{,}", "}"}) {
    const JsonLocations loc(text);
    (void)loc.value(Pointer(""));
  }
}

// The index held a full JSON Pointer string per value: 20,000 nested arrays took ~2 s and ~800 MB.
TEST(JsonLocations, DeepNestingIsIndexedInLinearTimeAndMemory) {
  const std::size_t levels = 20000;
  const std::string text = std::string(levels, '[') + std::string(levels, ']');
  const auto start = std::chrono::steady_clock::now();
  const JsonLocations loc(text);
  std::string deepest;
  for (std::size_t i = 1; i < levels; ++i) deepest += "/0";
  EXPECT_EQ(loc.value(Pointer(deepest)), at(1, static_cast<int>(levels)));
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 0.5);
}

TEST(JsonLocations, LocateNestingFindsTheFirstBracketThatDeep) {
  const std::string text = "{\"s\": \"[[[\", \"a\": [1, [2]],\n \"b\": [[[]]]}";
  EXPECT_EQ(locateNesting(text, 1), at(1, 1));
  EXPECT_EQ(locateNesting(text, 3), at(1, 23)) << "brackets in strings do not count";
  EXPECT_EQ(locateNesting(text, 4), at(2, 9));
  EXPECT_EQ(locateNesting(text, 5), std::nullopt);
}

}  // namespace
}  // namespace lightlab
