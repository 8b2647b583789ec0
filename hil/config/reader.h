#pragma once
// Typed, validated reading of moth's YAML configuration.
//
// Every error names the file, line and column, the key path and what was expected, e.g.
//   config/scenarios/hils2.yaml:14:5: payload.mass_kg: expected a positive number, got -4500
// Errors are collected, not thrown one at a time, so `moth check-config` shows them all; a
// getter that fails returns its fallback (the default of an optional key, 0 / "" / false for a
// required one) and parsing goes on, so one mistake gives one error, not a cascade. Every
// mapping must be closed with done(), which reports unknown keys (a typo never passes silently).
// A key given twice in one mapping is an error (YAML requires unique keys; yaml-cpp would keep
// the first silently), found when the document is parsed, in every mapping at every depth.
// A file referenced from a document (`file:`, `delay_from:`) is opened with include(): its
// errors join the same list, each with its own file:line:col.
//
//   auto doc = config::Document::load("hils2.yaml");          // throws ConfigError on I/O/syntax
//   config::Map root = doc.root();
//   double m = root.number("mass_kg", config::Range::positive());
//   config::Map exec = root.map("executive");                  // required mapping
//   double p = exec.number_or("period_s", 0.001, config::Range::closed(1e-5, 1.0));
//   exec.done();  root.done();
//   doc.throw_if_errors();                                      // ConfigError with all messages
#include <yaml-cpp/yaml.h>

#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace moth::hil::config {

// All the problems found in one or more files; what() is one message per line.
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(std::vector<std::string> messages);
  [[nodiscard]] const std::vector<std::string>& messages() const noexcept { return messages_; }

 private:
  std::vector<std::string> messages_;
};

struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  bool max_exclusive = false;

  static Range any() { return {}; }
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range non_negative() {
    return {0.0, std::numeric_limits<double>::infinity(), false, false};
  }
  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  [[nodiscard]] bool contains(double x) const;
  [[nodiscard]] std::string describe() const;  // "a positive number", "a number in [0, 10]"
};

struct Context;  // shared by every node of one document: file name and the error list

class Map;
class List;

// A position in a document, for messages made by callers (cross-field checks).
struct Where {
  std::shared_ptr<Context> context;
  YAML::Mark mark;
  std::string path;
  // "file:line:col: path: " + message, recorded with the document's errors.
  void error(const std::string& message) const;
  // Errors recorded so far with this document (and the files it includes): a cross-field check
  // runs only when its inputs were read without a new error (no cascade).
  [[nodiscard]] std::size_t error_count() const;
};

class Map {
 public:
  [[nodiscard]] bool has(const std::string& key) const;

  // Required values: a missing key is an error, and the fallback (0, "", false) is returned.
  double number(const std::string& key, Range range = Range::any());
  long integer(const std::string& key, long min = std::numeric_limits<long>::min(),
               long max = std::numeric_limits<long>::max());
  std::string string(const std::string& key);
  bool boolean(const std::string& key);
  // One of the allowed words; the error lists them.
  std::string choice(const std::string& key, const std::vector<std::string>& allowed);
  // A list of numbers; `size` > 0 requires exactly that many.
  std::vector<double> numbers(const std::string& key, std::size_t size = 0,
                              Range range = Range::any());

  // Optional values with a default.
  double number_or(const std::string& key, double fallback, Range range = Range::any());
  long integer_or(const std::string& key, long fallback,
                  long min = std::numeric_limits<long>::min(),
                  long max = std::numeric_limits<long>::max());
  std::string string_or(const std::string& key, const std::string& fallback);
  bool boolean_or(const std::string& key, bool fallback);
  std::string choice_or(const std::string& key, const std::string& fallback,
                        const std::vector<std::string>& allowed);
  std::vector<double> numbers_or(const std::string& key, const std::vector<double>& fallback,
                                 std::size_t size = 0, Range range = Range::any());

  // Nested structures. A missing required one is an error and an empty node is returned, so the
  // caller's reads go on (and report their own missing keys).
  Map map(const std::string& key);
  std::optional<Map> map_if(const std::string& key);
  List list(const std::string& key);
  std::optional<List> list_if(const std::string& key);

  // Reports every key not read by a getter above. Call once, after the last read.
  void done();

  // False for the empty stand-in returned for a missing or mistyped required mapping: that
  // mistake is reported once, so the keys it lacks are not reported again.
  [[nodiscard]] bool present() const noexcept { return present_; }
  // Reports that a required key is missing (for keys a caller checks itself, e.g. after
  // layering a file and inline keys); silent on a stand-in mapping.
  void missing(const std::string& key, const std::string& expected) const;
  [[nodiscard]] std::size_t error_count() const;

  [[nodiscard]] Where where() const;                        // this mapping
  [[nodiscard]] Where where(const std::string& key) const;  // one of its keys (or the map)
  [[nodiscard]] const std::string& path() const noexcept { return path_; }
  [[nodiscard]] const std::string& file() const;

 private:
  friend class Document;
  friend class List;
  Map(std::shared_ptr<Context> context, YAML::Node node, std::string path, bool present = true);
  YAML::Node value(const std::string& key);  // marks the key used; null node if absent
  std::string key_path(const std::string& key) const;
  void record(const YAML::Node& at, const std::string& key, const std::string& message) const;

  std::shared_ptr<Context> context_;
  YAML::Node node_;
  std::string path_;
  std::vector<std::string> used_;
  bool present_ = true;
};

class List {
 public:
  [[nodiscard]] std::size_t size() const;
  Map map_at(std::size_t i);  // element i must be a mapping
  double number_at(std::size_t i, Range range = Range::any());
  std::string string_at(std::size_t i);  // element i must be a scalar
  std::vector<double> numbers_at(std::size_t i, std::size_t size = 0, Range range = Range::any());
  [[nodiscard]] Where where() const;
  [[nodiscard]] Where where_at(std::size_t i) const;
  [[nodiscard]] bool present() const noexcept { return present_; }  // see Map::present()

 private:
  friend class Map;
  List(std::shared_ptr<Context> context, YAML::Node node, std::string path, bool present = true);
  std::shared_ptr<Context> context_;
  YAML::Node node_;
  std::string path_;
  bool present_ = true;
};

class Document {
 public:
  // Missing file and YAML syntax errors throw ConfigError at once (file:line:col). Duplicate
  // keys are recorded as errors (both positions), like every reading error.
  static Document load(const std::string& path);
  static Document parse(const std::string& text, const std::string& name);

  // Opens a file this document refers to: `written` as it appears in this document (resolved
  // against its folder), `at` the key that names it. The included document records its errors
  // in this document's list. A file that cannot be opened is reported at `at`; a syntax error
  // at its own position; either way nullopt is returned and reading goes on.
  [[nodiscard]] std::optional<Document> include(const std::string& written, const Where& at) const;

  Map root();
  [[nodiscard]] bool has_errors() const;
  [[nodiscard]] const std::vector<std::string>& errors() const;
  void throw_if_errors() const;
  [[nodiscard]] const std::string& file() const;
  // Resolves a path written in this document relative to the document's folder.
  [[nodiscard]] std::string resolve(const std::string& relative) const;

 private:
  Document(std::shared_ptr<Context> context, YAML::Node node);
  static Document parse_with(std::shared_ptr<Context> context, const std::string& text);
  std::shared_ptr<Context> context_;
  YAML::Node node_;
};

}  // namespace moth::hil::config
