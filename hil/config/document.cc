#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "hil/config/reader.h"
#include "hil/config/reader_context.h"

namespace moth::hil::config {

using detail::describe;
using detail::position;
using detail::record;

namespace {

// yaml-cpp keeps every pair of a mapping but looks a key up by its first occurrence, so a
// repeated key would be ignored without a word. Walks the whole tree, every mapping at every
// depth, and records each repetition with the line of the first.
void find_duplicate_keys(Context& context, const YAML::Node& node, const std::string& path) {
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      find_duplicate_keys(context, node[i], path + "[" + std::to_string(i) + "]");
    }
    return;
  }
  if (!node.IsMap()) return;
  std::vector<std::pair<std::string, YAML::Mark>> seen;
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = it->first.IsScalar() ? it->first.Scalar() : std::string();
    const std::string key_path = path.empty() ? key : path + "." + key;
    if (it->first.IsScalar()) {
      const auto first = std::find_if(seen.begin(), seen.end(),
                                      [&](const auto& entry) { return entry.first == key; });
      if (first != seen.end()) {
        record(context, it->first.Mark(), key_path,
               "duplicate key '" + key + "' (first given at line " +
                   std::to_string(first->second.line + 1) + "; YAML keys must be unique)");
      } else {
        seen.emplace_back(key, it->first.Mark());
      }
    }
    find_duplicate_keys(context, it->second, key_path);
  }
}

}  // namespace

Document::Document(std::shared_ptr<Context> context, YAML::Node node)
    : context_(std::move(context)), node_(std::move(node)) {}

// Parses `text` into a document that records its errors in `context` (syntax errors throw).
Document Document::parse_with(std::shared_ptr<Context> context, const std::string& text) {
  YAML::Node node;
  try {
    node = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError({position(*context, e.mark) + ": YAML syntax error: " + e.msg});
  }
  if (!node.IsMap()) {
    throw ConfigError({position(*context, node.Mark()) +
                       ": (top level): expected a mapping of keys, got " + describe(node)});
  }
  find_duplicate_keys(*context, node, "");
  return Document(std::move(context), node);
}

Document Document::parse(const std::string& text, const std::string& name) {
  auto context = std::make_shared<Context>();
  context->file = name;
  return parse_with(std::move(context), text);
}

namespace {
// The file's text, or nullopt with why it cannot be read.
std::optional<std::string> read_text(const std::string& path, std::string& why) {
  std::ifstream in(path);
  if (!in) {
    why = std::filesystem::exists(path) ? "not readable" : "no such file";
    return std::nullopt;
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}
}  // namespace

Document Document::load(const std::string& path) {
  std::string why;
  const std::optional<std::string> text = read_text(path, why);
  if (!text) throw ConfigError({path + ": cannot open the file (" + why + ")"});
  return parse(*text, path);
}

std::optional<Document> Document::include(const std::string& written, const Where& at) const {
  const std::string path = resolve(written);
  std::string why;
  const std::optional<std::string> text = read_text(path, why);
  if (!text) {
    at.error("cannot open '" + path + "' (" + why + ")");
    return std::nullopt;
  }
  auto context = std::make_shared<Context>();
  context->file = path;
  context->errors = context_->errors;
  try {
    return parse_with(std::move(context), *text);
  } catch (const ConfigError& e) {
    for (const std::string& message : e.messages()) context_->errors->push_back(message);
    return std::nullopt;
  }
}

Map Document::root() { return Map(context_, node_, ""); }
bool Document::has_errors() const { return !context_->errors->empty(); }
const std::vector<std::string>& Document::errors() const { return *context_->errors; }
void Document::throw_if_errors() const {
  if (has_errors()) throw ConfigError(*context_->errors);
}
const std::string& Document::file() const { return context_->file; }

std::string Document::resolve(const std::string& relative) const {
  std::filesystem::path p(relative);
  if (p.is_absolute()) return p.string();
  return (std::filesystem::path(context_->file).parent_path() / p).lexically_normal().string();
}

}  // namespace moth::hil::config
