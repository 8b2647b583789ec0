// Kind `combined`: several scenario files in one executive (catalog.h).
#include <set>
#include <string>

#include "hil/catalog/catalog.h"

namespace moth::hil {
namespace {

const ScenarioKind* find_kind(const std::string& name) {
  for (const auto& k : scenario_kinds()) {
    if (name == k.name) return &k;
  }
  return nullptr;
}

}  // namespace

void build_combined_scenario(config::Map& root, const config::Document& doc, Scenario& out) {
  config::List parts = root.list("parts");
  if (parts.size() == 0) {
    parts.where().error("expected at least one scenario file");
    return;
  }
  std::set<std::string> task_names;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::size_t errors_before = root.error_count();
    const std::string written = parts.string_at(i);
    if (written.empty()) {
      // string_at has said why when the entry is not text; an empty name is said here.
      if (root.error_count() == errors_before) {
        parts.where_at(i).error("expected a scenario file, got an empty name");
      }
      continue;
    }
    std::optional<config::Document> part = doc.include(written, parts.where_at(i));
    if (!part) continue;
    config::Map part_root = part->root();
    // The part's own common keys are read (and so accepted) but the combined file's rule the run:
    // one executive, one period, one duration.
    Scenario own;
    const std::string kind = read_common_keys(part_root, *part, own);
    if (kind == "combined") {
      part_root.where("kind").error("a part cannot itself be combined");
      continue;
    }
    const ScenarioKind* found = find_kind(kind);
    if (found == nullptr) {
      part_root.where("kind").error("expected a scenario kind this build knows, got '" + kind +
                                    "'");
      continue;
    }
    if (own.executive.period_ns != out.executive.period_ns) {
      part_root.where("executive")
          .error("expected the combined file's period, " +
                 std::to_string(static_cast<double>(out.executive.period_ns) * 1e-6) + " ms, got " +
                 std::to_string(static_cast<double>(own.executive.period_ns) * 1e-6) +
                 " ms (one executive runs every part)");
      continue;
    }
    const std::size_t first_task = out.tasks.size();
    found->build(part_root, *part, out);
    part_root.done();
    // A part with a stand-in that can step concurrently runs differently with and without
    // concurrent_hardware (one cycle of command latency): the combined file must agree with it.
    bool concurrent_capable = false;
    for (std::size_t t = first_task; t < out.tasks.size(); ++t) {
      const rt::Task& task = *out.tasks[t];
      concurrent_capable =
          concurrent_capable || (task.stands_in_for_hardware() && task.steps_concurrently());
    }
    if (concurrent_capable &&
        own.executive.concurrent_hardware != out.executive.concurrent_hardware) {
      part_root.where("executive")
          .error(std::string("expected the combined file's concurrent_hardware, ") +
                 (out.executive.concurrent_hardware ? "true" : "false") + ", got " +
                 (own.executive.concurrent_hardware ? "true" : "false") +
                 " (one executive runs every part, and this part's plant steps differently)");
    }
    for (std::size_t t = first_task; t < out.tasks.size(); ++t) {
      if (!task_names.insert(out.tasks[t]->name()).second) {
        parts.where_at(i).error(std::string("task '") + out.tasks[t]->name() +
                                "' is already in an earlier part (task names must be unique: "
                                "their signals and metrics would collide)");
      }
    }
  }
}

}  // namespace moth::hil
