#pragma once
// Inside hil/config's reader (reader.cc, document.cc): the state one document shares with its
// nodes and the files it includes, and the message helpers. Not for callers.
#include <yaml-cpp/yaml.h>

#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace moth::hil::config {

struct Context {
  std::string file;
  // Shared with the documents this one includes (and the one that included it): one list.
  std::shared_ptr<std::vector<std::string>> errors = std::make_shared<std::vector<std::string>>();
};

namespace detail {

inline std::string position(const Context& context, const YAML::Mark& mark) {
  std::ostringstream out;
  out << context.file;
  // yaml-cpp marks are 0-based; a node built without a parse has line -1.
  if (mark.line >= 0) out << ':' << mark.line + 1 << ':' << mark.column + 1;
  return out.str();
}

inline void record(Context& context, const YAML::Mark& mark, const std::string& path,
                   const std::string& message) {
  context.errors->push_back(position(context, mark) + ": " + (path.empty() ? "(top level)" : path) +
                            ": " + message);
}

// What a node looks like, for "got ..." in messages.
inline std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "nothing";
    case YAML::NodeType::Scalar:
      return "'" + node.Scalar() + "'";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a mapping";
    default:
      return "an undefined value";
  }
}

}  // namespace detail

}  // namespace moth::hil::config
