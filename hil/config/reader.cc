#include "hil/config/reader.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hil/config/reader_context.h"

namespace moth::hil::config {

using detail::describe;
using detail::position;
using detail::record;

namespace {

std::string format_number(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

bool parse_double(const YAML::Node& node, double& out) {
  if (!node.IsScalar()) return false;
  const std::string& s = node.Scalar();
  if (s == ".inf" || s == "+.inf") {
    out = std::numeric_limits<double>::infinity();
    return true;
  }
  if (s == "-.inf") {
    out = -std::numeric_limits<double>::infinity();
    return true;
  }
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return !s.empty() && end != nullptr && *end == '\0' && std::isfinite(out);
}

bool parse_long(const YAML::Node& node, long& out) {
  if (!node.IsScalar()) return false;
  const std::string& s = node.Scalar();
  char* end = nullptr;
  errno = 0;
  // Decimal, or hexadecimal with 0x as YAML 1.2's core schema has it (CAN identifiers); a
  // leading 0 is not octal.
  const bool hex = s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X');
  out = std::strtol(s.c_str(), &end, hex ? 16 : 10);
  return !s.empty() && end != nullptr && *end == '\0' && errno == 0;
}

bool parse_bool(const YAML::Node& node, bool& out) {
  if (!node.IsScalar()) return false;
  const std::string& s = node.Scalar();
  if (s == "true" || s == "True" || s == "yes" || s == "on") {
    out = true;
    return true;
  }
  if (s == "false" || s == "False" || s == "no" || s == "off") {
    out = false;
    return true;
  }
  return false;
}

std::string join(const std::vector<std::string>& words) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i > 0) out += (i + 1 == words.size()) ? " or " : ", ";
    out += "'" + words[i] + "'";
  }
  return out;
}

}  // namespace

ConfigError::ConfigError(std::vector<std::string> messages)
    : std::runtime_error([&] {
        std::string text;
        for (const auto& m : messages) text += (text.empty() ? "" : "\n") + m;
        return text;
      }()),
      messages_(std::move(messages)) {}

bool Range::contains(double x) const {
  if (min_exclusive ? !(x > min) : !(x >= min)) return false;
  if (max_exclusive ? !(x < max) : !(x <= max)) return false;
  return true;
}

std::string Range::describe() const {
  const bool lo = std::isfinite(min);
  const bool hi = std::isfinite(max);
  if (!lo && !hi) return "a number";
  if (lo && !hi && min == 0.0) return min_exclusive ? "a positive number" : "a non-negative number";
  if (lo && !hi)
    return std::string("a number ") + (min_exclusive ? "> " : ">= ") + format_number(min);
  if (!lo && hi)
    return std::string("a number ") + (max_exclusive ? "< " : "<= ") + format_number(max);
  return std::string("a number in ") + (min_exclusive ? "(" : "[") + format_number(min) + ", " +
         format_number(max) + (max_exclusive ? ")" : "]");
}

void Where::error(const std::string& message) const { record(*context, mark, path, message); }
std::size_t Where::error_count() const { return context->errors->size(); }

// ---- Map -------------------------------------------------------------------------------------

Map::Map(std::shared_ptr<Context> context, YAML::Node node, std::string path, bool present)
    : context_(std::move(context)),
      node_(std::move(node)),
      path_(std::move(path)),
      present_(present) {}

void Map::record(const YAML::Node& at, const std::string& key, const std::string& message) const {
  config::record(*context_, at.Mark(), key_path(key), message);
}

void Map::missing(const std::string& key, const std::string& expected) const {
  if (present_) where().error("missing required key '" + key + "' (" + expected + ")");
}

std::size_t Map::error_count() const { return context_->errors->size(); }

const std::string& Map::file() const { return context_->file; }

std::string Map::key_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

bool Map::has(const std::string& key) const { return node_.IsMap() && node_[key].IsDefined(); }

YAML::Node Map::value(const std::string& key) {
  if (std::find(used_.begin(), used_.end(), key) == used_.end()) used_.push_back(key);
  if (!node_.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  const YAML::Node& const_node = node_;  // const lookup: never inserts
  return const_node[key];
}

Where Map::where() const { return Where{context_, node_.Mark(), path_}; }

Where Map::where(const std::string& key) const {
  if (node_.IsMap()) {
    for (auto it = node_.begin(); it != node_.end(); ++it) {
      if (it->first.Scalar() == key) return Where{context_, it->second.Mark(), key_path(key)};
    }
  }
  return Where{context_, node_.Mark(), key_path(key)};
}

namespace {

bool absent(const YAML::Node& v) { return !v.IsDefined() || v.IsNull(); }

std::string integer_expected(long min, long max) {
  const bool unbounded =
      min == std::numeric_limits<long>::min() && max == std::numeric_limits<long>::max();
  return "an integer" + (unbounded
                             ? std::string()
                             : " in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
}

std::string numbers_expected(std::size_t size, const Range& range) {
  return (size > 0 ? "a list of " + std::to_string(size) + " numbers"
                   : std::string("a list of numbers")) +
         (std::isfinite(range.min) || std::isfinite(range.max) ? " (each " + range.describe() + ")"
                                                               : std::string());
}

// The value of a number node, or nullopt after recording what is wrong with it.
std::optional<double> to_number(Context& context, const YAML::Node& v, const std::string& path,
                                const Range& range) {
  double x = 0.0;
  if (!parse_double(v, x)) {
    record(context, v.Mark(), path, "expected " + range.describe() + ", got " + describe(v));
    return std::nullopt;
  }
  if (!range.contains(x)) {
    record(context, v.Mark(), path, "expected " + range.describe() + ", got " + v.Scalar());
    return std::nullopt;
  }
  return x;
}

std::optional<std::vector<double>> to_numbers(Context& context, const YAML::Node& v,
                                              const std::string& path, std::size_t size,
                                              const Range& range) {
  const std::string expected = numbers_expected(size, range);
  if (!v.IsSequence()) {
    record(context, v.Mark(), path, "expected " + expected + ", got " + describe(v));
    return std::nullopt;
  }
  if (size > 0 && v.size() != size) {
    record(context, v.Mark(), path,
           "expected " + expected + ", got " + std::to_string(v.size()) + " items");
    return std::nullopt;
  }
  std::vector<double> out;
  bool ok = true;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::optional<double> x =
        to_number(context, v[i], path + "[" + std::to_string(i) + "]", range);
    ok = ok && x.has_value();
    out.push_back(x.value_or(0.0));
  }
  if (!ok) return std::nullopt;
  return out;
}

}  // namespace

double Map::number(const std::string& key, Range range) {
  YAML::Node v = value(key);
  if (absent(v)) {
    missing(key, range.describe());
    return 0.0;
  }
  return to_number(*context_, v, key_path(key), range).value_or(0.0);
}

double Map::number_or(const std::string& key, double fallback, Range range) {
  YAML::Node v = value(key);
  if (absent(v)) return fallback;
  return to_number(*context_, v, key_path(key), range).value_or(fallback);
}

namespace {
std::optional<long> to_integer(Context& context, const YAML::Node& v, const std::string& path,
                               long min, long max) {
  long x = 0;
  if (!parse_long(v, x)) {
    record(context, v.Mark(), path,
           "expected " + integer_expected(min, max) + ", got " + describe(v));
    return std::nullopt;
  }
  if (x < min || x > max) {
    record(context, v.Mark(), path,
           "expected " + integer_expected(min, max) + ", got " + v.Scalar());
    return std::nullopt;
  }
  return x;
}
}  // namespace

long Map::integer(const std::string& key, long min, long max) {
  YAML::Node v = value(key);
  if (absent(v)) {
    missing(key, integer_expected(min, max));
    return 0;
  }
  return to_integer(*context_, v, key_path(key), min, max).value_or(0);
}

long Map::integer_or(const std::string& key, long fallback, long min, long max) {
  YAML::Node v = value(key);
  if (absent(v)) return fallback;
  return to_integer(*context_, v, key_path(key), min, max).value_or(fallback);
}

std::string Map::string(const std::string& key) {
  YAML::Node v = value(key);
  if (absent(v)) {
    missing(key, "a string");
    return {};
  }
  return string_or(key, {});
}

std::string Map::string_or(const std::string& key, const std::string& fallback) {
  YAML::Node v = value(key);
  if (absent(v)) return fallback;
  if (!v.IsScalar()) {
    record(v, key, "expected a string, got " + describe(v));
    return fallback;
  }
  return v.Scalar();
}

bool Map::boolean(const std::string& key) {
  YAML::Node v = value(key);
  if (absent(v)) {
    missing(key, "true or false");
    return false;
  }
  return boolean_or(key, false);
}

bool Map::boolean_or(const std::string& key, bool fallback) {
  YAML::Node v = value(key);
  if (absent(v)) return fallback;
  bool b = false;
  if (!parse_bool(v, b)) {
    record(v, key, "expected true or false, got " + describe(v));
    return fallback;
  }
  return b;
}

std::string Map::choice(const std::string& key, const std::vector<std::string>& allowed) {
  YAML::Node v = value(key);
  const std::string fallback = allowed.empty() ? std::string() : allowed.front();
  if (absent(v)) {
    missing(key, "one of " + join(allowed));
    return fallback;
  }
  return choice_or(key, fallback, allowed);
}

std::string Map::choice_or(const std::string& key, const std::string& fallback,
                           const std::vector<std::string>& allowed) {
  YAML::Node v = value(key);
  if (absent(v)) return fallback;
  if (!v.IsScalar() || std::find(allowed.begin(), allowed.end(), v.Scalar()) == allowed.end()) {
    record(v, key, "expected one of " + join(allowed) + ", got " + describe(v));
    return fallback;
  }
  return v.Scalar();
}

std::vector<double> Map::numbers(const std::string& key, std::size_t size, Range range) {
  YAML::Node v = value(key);
  if (absent(v)) {
    missing(key, numbers_expected(size, range));
    return std::vector<double>(size, 0.0);
  }
  return numbers_or(key, std::vector<double>(size, 0.0), size, range);
}

std::vector<double> Map::numbers_or(const std::string& key, const std::vector<double>& fallback,
                                    std::size_t size, Range range) {
  YAML::Node v = value(key);
  if (absent(v)) return fallback;
  return to_numbers(*context_, v, key_path(key), size, range).value_or(fallback);
}

Map Map::map(const std::string& key) {
  YAML::Node v = value(key);
  const YAML::Node empty(YAML::NodeType::Map);
  if (absent(v)) {
    missing(key, "a mapping");
    return Map(context_, empty, key_path(key), false);
  }
  if (!v.IsMap()) {
    record(v, key, "expected a mapping, got " + describe(v));
    return Map(context_, empty, key_path(key), false);
  }
  return Map(context_, v, key_path(key));
}

std::optional<Map> Map::map_if(const std::string& key) {
  YAML::Node v = value(key);
  if (absent(v)) return std::nullopt;
  return map(key);
}

List Map::list(const std::string& key) {
  YAML::Node v = value(key);
  const YAML::Node empty(YAML::NodeType::Sequence);
  if (absent(v)) {
    missing(key, "a list");
    return List(context_, empty, key_path(key), false);
  }
  if (!v.IsSequence()) {
    record(v, key, "expected a list, got " + describe(v));
    return List(context_, empty, key_path(key), false);
  }
  return List(context_, v, key_path(key));
}

std::optional<List> Map::list_if(const std::string& key) {
  YAML::Node v = value(key);
  if (absent(v)) return std::nullopt;
  return list(key);
}

void Map::done() {
  if (!node_.IsMap()) return;
  std::vector<std::string> known = used_;
  std::sort(known.begin(), known.end());
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (std::find(used_.begin(), used_.end(), key) != used_.end()) continue;
    std::string message = "unknown key '" + key + "'";
    message += known.empty() ? std::string(" (this mapping takes no keys)")
                             : " (expected one of " + join(known) + ")";
    record(it->first, key, message);
  }
}

// ---- List ------------------------------------------------------------------------------------

List::List(std::shared_ptr<Context> context, YAML::Node node, std::string path, bool present)
    : context_(std::move(context)),
      node_(std::move(node)),
      path_(std::move(path)),
      present_(present) {}

std::size_t List::size() const { return node_.IsSequence() ? node_.size() : 0; }

Where List::where() const { return Where{context_, node_.Mark(), path_}; }

Where List::where_at(std::size_t i) const {
  return Where{context_, node_[i].Mark(), path_ + "[" + std::to_string(i) + "]"};
}

Map List::map_at(std::size_t i) {
  const std::string path = path_ + "[" + std::to_string(i) + "]";
  YAML::Node v = node_[i];
  if (!v.IsMap()) {
    record(*context_, v.Mark(), path, "expected a mapping, got " + describe(v));
    return Map(context_, YAML::Node(YAML::NodeType::Map), path, false);
  }
  return Map(context_, v, path);
}

double List::number_at(std::size_t i, Range range) {
  return to_number(*context_, node_[i], path_ + "[" + std::to_string(i) + "]", range).value_or(0.0);
}

std::string List::string_at(std::size_t i) {
  const YAML::Node v = node_[i];
  if (!v.IsScalar()) {
    record(*context_, v.Mark(), path_ + "[" + std::to_string(i) + "]",
           "expected a string, got " + describe(v));
    return {};
  }
  return v.Scalar();
}

std::vector<double> List::numbers_at(std::size_t i, std::size_t size, Range range) {
  return to_numbers(*context_, node_[i], path_ + "[" + std::to_string(i) + "]", size, range)
      .value_or(std::vector<double>(size, 0.0));
}

}  // namespace moth::hil::config
