#include "hil/config/reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace moth::hil::config {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

// Parses `text` as file "test.yaml", reads it with `read`, returns the error messages.
template <class Read>
std::vector<std::string> errors_of(const std::string& text, Read read) {
  Document doc = Document::parse(text, "test.yaml");
  Map root = doc.root();
  read(root);
  root.done();
  return doc.errors();
}

TEST(ConfigReader, ReadsTypedValues) {
  Document doc = Document::parse(
      "payload:\n  mass_kg: 4500\n  name: box\nlist: [1, 2.5, -3]\nflag: true\nclock: stepped\n", "t.yaml");
  Map root = doc.root();
  Map payload = root.map("payload");
  EXPECT_EQ(payload.number("mass_kg", Range::positive()), 4500.0);
  EXPECT_EQ(payload.string("name"), "box");
  payload.done();
  EXPECT_THAT(root.numbers("list", 3), ElementsAre(1.0, 2.5, -3.0));
  EXPECT_TRUE(root.boolean("flag"));
  EXPECT_EQ(root.choice("clock", {"stepped", "realtime"}), "stepped");
  EXPECT_EQ(root.number_or("absent_s", 7.0), 7.0);
  root.done();
  EXPECT_FALSE(doc.has_errors());
}

TEST(ConfigReader, UnknownKeyIsReportedWithPositionAndTheKnownKeys) {
  const auto errors = errors_of("payload:\n  mass_kg: 10\n  mas_kg: 12\n", [](Map& root) {
    Map p = root.map("payload");
    (void)p.number("mass_kg");
    p.done();
  });
  EXPECT_THAT(errors, ElementsAre("test.yaml:3:3: payload.mas_kg: unknown key 'mas_kg' (expected one of 'mass_kg')"));
}

TEST(ConfigReader, WrongTypeSaysWhatWasExpectedAndWhatCame) {
  const auto errors = errors_of("payload:\n  mass_kg: heavy\n", [](Map& root) {
    Map p = root.map("payload");
    (void)p.number("mass_kg", Range::positive());
    p.done();
  });
  EXPECT_THAT(errors, ElementsAre("test.yaml:2:12: payload.mass_kg: expected a positive number, got 'heavy'"));
}

TEST(ConfigReader, OutOfRangeGivesTheRangeAndTheValue) {
  const auto errors = errors_of("payload:\n    mass_kg: -4500\n", [](Map& root) {
    Map p = root.map("payload");
    (void)p.number("mass_kg", Range::positive());
    p.done();
  });
  EXPECT_THAT(errors, ElementsAre("test.yaml:2:14: payload.mass_kg: expected a positive number, got -4500"));
  const auto closed = errors_of("delay_s: 12\n", [](Map& root) { (void)root.number("delay_s", Range::closed(0, 10)); });
  EXPECT_THAT(closed, ElementsAre("test.yaml:1:10: delay_s: expected a number in [0, 10], got 12"));
}

TEST(ConfigReader, MissingRequiredKeyNamesTheMapping) {
  const auto errors = errors_of("payload:\n  name: box\n", [](Map& root) {
    Map p = root.map("payload");
    (void)p.string("name");
    (void)p.number("mass_kg", Range::positive());
    p.done();
  });
  EXPECT_THAT(errors, ElementsAre("test.yaml:2:3: payload: missing required key 'mass_kg' (a positive number)"));
}

TEST(ConfigReader, MissingFileIsAClearError) {
  try {
    (void)Document::load("/nonexistent/hils2.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/hils2.yaml: cannot open the file (no such file)");
  }
}

TEST(ConfigReader, YamlSyntaxErrorHasLineAndColumn) {
  try {
    (void)Document::parse("a: 1\nb: [1, 2\nc: 3\n", "bad.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("bad.yaml:"));
    EXPECT_THAT(e.what(), HasSubstr("YAML syntax error"));
    EXPECT_THAT(e.messages().front(), ::testing::MatchesRegex("bad\\.yaml:[0-9]+:[0-9]+: YAML syntax error: .*"));
  }
}

TEST(ConfigReader, ListSizeAndElementErrors) {
  const auto errors = errors_of("k: [1, 2]\nm: [1, x, 3]\n", [](Map& root) {
    (void)root.numbers("k", 3);
    (void)root.numbers("m", 3);
  });
  EXPECT_THAT(errors, ElementsAre("test.yaml:1:4: k: expected a list of 3 numbers, got 2 items",
                                  "test.yaml:2:8: m[1]: expected a number, got 'x'"));
}

TEST(ConfigReader, BadChoiceListsTheAllowedWords) {
  const auto errors = errors_of("clock: fast\n", [](Map& root) { (void)root.choice("clock", {"stepped", "realtime"}); });
  EXPECT_THAT(errors, ElementsAre("test.yaml:1:8: clock: expected one of 'stepped' or 'realtime', got 'fast'"));
}

TEST(ConfigReader, AllErrorsAreCollectedNotJustTheFirst) {
  Document doc = Document::parse("a: x\nb: -1\nc: 3\n", "t.yaml");
  Map root = doc.root();
  (void)root.number("a");
  (void)root.number("b", Range::positive());
  root.done();
  ASSERT_EQ(doc.errors().size(), 3u);  // a, b, and the unknown c
  EXPECT_THROW(doc.throw_if_errors(), ConfigError);
}

}  // namespace
}  // namespace moth::hil::config
