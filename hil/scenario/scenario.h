#pragma once
// A scenario: what runs (the ordered tasks) and how (the executive settings), built from YAML.
//
// The common keys of every scenario file are read here:
//   name: hils2                    # optional, default: the file's stem
//   kind: space_hil                # which builder reads the rest (see registry.cc)
//   description: "..."             # optional
//   duration_s: 60
//   executive: {period_s: 0.001, clock: stepped|realtime, overrun_policy: skip|late,
//               log_every_n_cycles: 1, safe_stop_timeout_s: 2, concurrent_hardware: false,
//               rt: {lock_memory: true, priority: 80, cpu: -1, hardware_cpu: -1,
//                    stack_prefault_kB: 512, heap_reserve_MB: 64}}
// (hil/config/executive_reader.h; every executive key is optional, its default is the one of
// rt::ExecutiveConfig.) Every other top-level key belongs to the kind's builder, which reads
// the models with hil/config's readers (payload_reader.h, tables_reader.h, ...).
#include <memory>
#include <string>
#include <vector>

#include "hil/config/reader.h"
#include "rt/core/executive_config.h"
#include "rt/core/task.h"

namespace moth::hil {

// Something a builder found that does not stop the run but that the user must see: printed
// before the run and written to summary.json ("warnings"). `key` is stable, for scripts and for
// flags that turn a warning into a refusal (moth run --refuse-rig-mismatch).
struct ScenarioWarning {
  std::string key;
  std::string message;
};

struct Scenario {
  std::string name;
  std::string kind;
  std::string description;
  std::string file;
  rt::ExecutiveConfig executive;
  std::vector<ScenarioWarning> warnings;
  std::vector<std::unique_ptr<rt::Task>> tasks;  // stepped in this order every cycle
  // State the tasks share (wiring structs, models), kept alive as long as the tasks.
  std::vector<std::shared_ptr<void>> shared;
};

// Reads the kind-specific keys from `root` and appends tasks (and shared state) to `out`. It
// must read every key it accepts; the caller calls root.done() afterwards, so an unread key is
// reported as unknown. Errors go through the config reader (Where::error); a builder throws only
// for what the reader cannot express (and then with file and key in the message).
using ScenarioBuilder = void (*)(config::Map& root, const config::Document& doc, Scenario& out);

struct ScenarioKind {
  const char* name;
  ScenarioBuilder build;
  const char* summary;
};

// Reads the common keys (name, kind, description, duration_s, executive) from `root` into `out`.
// Returns the kind's name. Used by hil/catalog's load_scenario().
std::string read_common_keys(config::Map& root, const config::Document& doc, Scenario& out);

// The kinds a build knows, and load_scenario(), live in hil/catalog/ (catalog.h, registry.cc):
// the catalog depends on every kind's builder, so it sits above them.

}  // namespace moth::hil
