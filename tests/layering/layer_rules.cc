#include "layer_rules.h"

#include <algorithm>
#include <fstream>
#include <regex>
#include <stdexcept>

namespace moth::layering {
namespace {

// Rank of the layer `path` starts with ("plant/rig/x.h" -> 3), or -1.
int layer_of(std::string_view path) {
  const std::string_view first = path.substr(0, path.find('/'));
  if (first.size() == path.size()) return -1;  // no directory: not a layered path
  for (int i = 0; i < static_cast<int>(std::size(kLayers)); ++i) {
    if (kLayers[i] == first) return i;
  }
  return -1;
}

// "control/rbd/model.h" -> "control/rbd"; "" when the path has no subsystem folder.
std::string_view subsystem_of(std::string_view path) {
  const std::size_t first = path.find('/');
  if (first == std::string_view::npos) return {};
  const std::size_t second = path.find('/', first + 1);
  if (second == std::string_view::npos) return {};
  return path.substr(0, second);
}

bool plant_may_use(std::string_view subsystem) {
  return std::find(std::begin(kPlantMayUse), std::end(kPlantMayUse), subsystem) !=
         std::end(kPlantMayUse);
}

std::string layer_order() {
  std::string order;
  for (const std::string_view layer : kLayers) {
    if (!order.empty()) order += " <- ";
    order += layer;
  }
  return order;
}

}  // namespace

std::optional<std::string> check_include(std::string_view file, std::string_view include,
                                         bool angle) {
  const int from = layer_of(file);
  if (from < 0) return std::nullopt;  // not in a layer
  const int to = layer_of(include);
  if (from == 0 && to < 0 && angle) {
    for (const std::string_view prefix : kNotInRt) {
      if (include.substr(0, prefix.size()) == prefix) {
        return "rt uses the standard library and the OS only, not " + std::string(prefix);
      }
    }
  }
  if (to < 0) return std::nullopt;  // a standard, system or local header
  const std::string from_name(kLayers[from]);
  const std::string to_name(kLayers[to]);
  if (to > from) {
    if (from == 0) return "rt includes only rt (layers: " + layer_order() + ")";
    return from_name + " must not include " + to_name +
           ", a layer above it (layers: " + layer_order() + ")";
  }
  if (from_name == "plant" && to_name == "control" && !plant_may_use(subsystem_of(include))) {
    return "plant may use control's math and models (control/math, control/rbd), never its "
           "controllers: " +
           std::string(subsystem_of(include)) + " is not in the allow-list";
  }
  if (from_name == "control" && to_name == "control" && plant_may_use(subsystem_of(file)) &&
      !plant_may_use(subsystem_of(include))) {
    return std::string(subsystem_of(file)) +
           " is used by plant, so it may include within "
           "control only control/math and control/rbd, not " +
           std::string(subsystem_of(include));
  }
  return std::nullopt;
}

std::vector<Violation> check_tree(const std::filesystem::path& root) {
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  for (const std::string_view layer : kLayers) {
    const fs::path dir = root / layer;
    if (!fs::is_directory(dir)) continue;
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir)) {
      const fs::path ext = e.path().extension();
      if (e.is_regular_file() && (ext == ".h" || ext == ".cc")) files.push_back(e.path());
    }
  }
  if (files.empty())
    throw std::runtime_error("no .h or .cc file in a layer folder of " + root.string());
  std::sort(files.begin(), files.end());
  // An include directive at the start of a line: # include "x" or <x>.
  static const std::regex kInclude(R"(^\s*#\s*include\s*([<"])([^>"]+)[>"])");
  std::vector<Violation> out;
  for (const fs::path& path : files) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot read " + path.string());
    const std::string rel = fs::relative(path, root).generic_string();
    std::string text;
    int line = 0;
    while (std::getline(in, text)) {
      ++line;
      std::smatch m;
      if (!std::regex_search(text, m, kInclude)) continue;
      const bool angle = m[1] == "<";
      const std::string include = m[2];
      if (auto rule = check_include(rel, include, angle)) {
        const std::string written = angle ? "<" + include + ">" : "\"" + include + "\"";
        out.push_back({rel, line, written, *rule});
      }
    }
  }
  return out;
}

std::string to_string(const Violation& v) {
  return v.file + ":" + std::to_string(v.line) + ": #include " + v.include + ": " + v.rule;
}

}  // namespace moth::layering
