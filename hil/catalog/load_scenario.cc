#include "hil/catalog/catalog.h"

namespace moth::hil {

Scenario load_scenario(const std::string& path) {
  return load_scenario(config::Document::load(path));
}

Scenario load_scenario(config::Document doc) {
  config::Map root = doc.root();
  Scenario scenario;
  const std::string kind = read_common_keys(root, doc, scenario);
  const ScenarioKind* found = nullptr;
  for (const auto& k : scenario_kinds()) {
    if (kind == k.name) found = &k;
  }
  if (found != nullptr) {
    found->build(root, doc, scenario);
    root.done();
  } else if (!kind.empty()) {
    std::vector<std::string> names;
    std::string list;
    for (const auto& k : scenario_kinds())
      list += (list.empty() ? "'" : ", '") + std::string(k.name) + "'";
    root.where("kind").error("expected one of " + list + ", got '" + kind + "'");
  }
  doc.throw_if_errors();
  return scenario;
}

}  // namespace moth::hil
