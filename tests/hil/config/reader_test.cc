#include "hil/config/reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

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
      "payload:\n  mass_kg: 4500\n  name: box\nlist: [1, 2.5, -3]\nflag: true\nclock: stepped\n",
      "t.yaml");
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
  EXPECT_THAT(
      errors,
      ElementsAre(
          "test.yaml:3:3: payload.mas_kg: unknown key 'mas_kg' (expected one of 'mass_kg')"));
}

TEST(ConfigReader, WrongTypeSaysWhatWasExpectedAndWhatCame) {
  const auto errors = errors_of("payload:\n  mass_kg: heavy\n", [](Map& root) {
    Map p = root.map("payload");
    (void)p.number("mass_kg", Range::positive());
    p.done();
  });
  EXPECT_THAT(
      errors,
      ElementsAre("test.yaml:2:12: payload.mass_kg: expected a positive number, got 'heavy'"));
}

TEST(ConfigReader, OutOfRangeGivesTheRangeAndTheValue) {
  const auto errors = errors_of("payload:\n    mass_kg: -4500\n", [](Map& root) {
    Map p = root.map("payload");
    (void)p.number("mass_kg", Range::positive());
    p.done();
  });
  EXPECT_THAT(
      errors,
      ElementsAre("test.yaml:2:14: payload.mass_kg: expected a positive number, got -4500"));
  const auto closed = errors_of(
      "delay_s: 12\n", [](Map& root) { (void)root.number("delay_s", Range::closed(0, 10)); });
  EXPECT_THAT(closed, ElementsAre("test.yaml:1:10: delay_s: expected a number in [0, 10], got 12"));
}

TEST(ConfigReader, MissingRequiredKeyNamesTheMapping) {
  const auto errors = errors_of("payload:\n  name: box\n", [](Map& root) {
    Map p = root.map("payload");
    (void)p.string("name");
    (void)p.number("mass_kg", Range::positive());
    p.done();
  });
  EXPECT_THAT(
      errors,
      ElementsAre("test.yaml:2:3: payload: missing required key 'mass_kg' (a positive number)"));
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
    EXPECT_THAT(e.messages().front(),
                ::testing::MatchesRegex("bad\\.yaml:[0-9]+:[0-9]+: YAML syntax error: .*"));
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
  const auto errors = errors_of("clock: fast\n", [](Map& root) {
    (void)root.choice("clock", {"stepped", "realtime"});
  });
  EXPECT_THAT(
      errors,
      ElementsAre("test.yaml:1:8: clock: expected one of 'stepped' or 'realtime', got 'fast'"));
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

TEST(ConfigReader, ADuplicateKeyIsRefusedNamingBothLines) {
  // yaml-cpp would keep the first value (40 s) and say nothing.
  Document doc =
      Document::parse("kind: demo\nduration_s: 40\nname: x\nduration_s: 0.5\n", "dup.yaml");
  EXPECT_THAT(
      doc.errors(),
      ElementsAre("dup.yaml:4:1: duration_s: duplicate key 'duration_s' (first given at line 2; "
                  "YAML keys must be unique)"));
}

TEST(ConfigReader, DuplicateKeysAreFoundInEveryMappingAtEveryDepth) {
  Document doc = Document::parse(
      "a:\n  b: {x: 1, y: 2, x: 3}\nlist:\n  - {k: 1}\n  - k: 1\n    j: 2\n    k: 2\n",
      "deep.yaml");
  EXPECT_THAT(
      doc.errors(),
      ElementsAre(
          "deep.yaml:2:19: a.b.x: duplicate key 'x' (first given at line 2; YAML keys must be "
          "unique)",
          "deep.yaml:7:5: list[1].k: duplicate key 'k' (first given at line 5; YAML keys must be "
          "unique)"));
  // The same key in different mappings is not a duplicate.
  EXPECT_FALSE(Document::parse("a: {x: 1}\nb: {x: 1}\n", "ok.yaml").has_errors());
}

TEST(ConfigReader, ABadOptionalValueGivesItsFallbackAndOneError) {
  Document doc = Document::parse("period_s: 0\n", "t.yaml");
  Map root = doc.root();
  // The fallback, not the rejected 0: whatever is computed from it raises no second error.
  EXPECT_EQ(root.number_or("period_s", 0.001, Range::closed(1e-5, 1.0)), 0.001);
  root.done();
  EXPECT_THAT(doc.errors(),
              ElementsAre("t.yaml:1:11: period_s: expected a number in [1e-05, 1], got 0"));
}

TEST(ConfigReader, AMissingMappingIsOneErrorNotOnePerKeyItLacks) {
  const auto errors = errors_of("other: 1\n", [](Map& root) {
    (void)root.number("other");
    Map p = root.map("payload");
    EXPECT_FALSE(p.present());
    (void)p.number("mass_kg", Range::positive());
    (void)p.numbers("inertia_kgm2", 3);
    p.done();
  });
  EXPECT_THAT(
      errors,
      ElementsAre("test.yaml:1:1: (top level): missing required key 'payload' (a mapping)"));
}

std::string write_file(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "moth-reader-test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

TEST(ConfigReader, AnIncludedFilesErrorsAreCollectedWithItsOwnPositions) {
  write_file("included.yaml", "mass_kg: -1\nextra: 2\nextra: 3\n");
  const std::string main = write_file("main.yaml", "payload: {file: included.yaml}\nbad: x\n");
  Document doc = Document::load(main);
  Map root = doc.root();
  Map payload = root.map("payload");
  std::optional<Document> sub = doc.include(payload.string("file"), payload.where("file"));
  ASSERT_TRUE(sub.has_value());
  Map sub_root = sub->root();
  (void)sub_root.number("mass_kg", Range::positive());
  (void)sub_root.number("extra");
  sub_root.done();
  payload.done();
  (void)root.number("bad");
  root.done();
  const std::string inc = std::filesystem::path(main).parent_path().string() + "/included.yaml";
  EXPECT_THAT(doc.errors(), ElementsAre(inc + ":3:1: extra: duplicate key 'extra' (first given at "
                                              "line 2; YAML keys must be unique)",
                                        inc + ":1:10: mass_kg: expected a positive number, got -1",
                                        main + ":2:6: bad: expected a number, got 'x'"));
}

TEST(ConfigReader, AMissingIncludedFileIsReportedAtTheKeyThatNamesIt) {
  const std::string main =
      write_file("refers.yaml", "name: r\npayload: {file: ../nowhere/p.yaml}\n");
  Document doc = Document::load(main);
  Map root = doc.root();
  Map payload = root.map("payload");
  EXPECT_FALSE(doc.include(payload.string("file"), payload.where("file")).has_value());
  const std::string missing =
      (std::filesystem::path(main).parent_path() / "../nowhere/p.yaml").lexically_normal().string();
  EXPECT_THAT(doc.errors(), ElementsAre(main + ":2:17: payload.file: cannot open '" + missing +
                                        "' (no such file)"));
}

TEST(ConfigReader, AnIncludedFilesSyntaxErrorIsCollected) {
  write_file("broken.yaml", "a: [1, 2\n");
  const std::string main = write_file("refers-broken.yaml", "f: broken.yaml\n");
  Document doc = Document::load(main);
  Map root = doc.root();
  EXPECT_FALSE(doc.include(root.string("f"), root.where("f")).has_value());
  ASSERT_EQ(doc.errors().size(), 1u);
  EXPECT_THAT(doc.errors()[0],
              ::testing::MatchesRegex(".*/broken\\.yaml:[0-9]+:[0-9]+: YAML syntax error: .*"));
}

}  // namespace
}  // namespace moth::hil::config
