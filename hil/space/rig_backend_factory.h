#pragma once
// Makes a scenario's rig back-end from its configuration. Scenario builders ask here and never
// name a device: adding a back-end is one entry in rig_backend_factory.cc (or add_rig_backend),
// and no builder changes.
//
//   rig: {backend: simulated, file: ../rig/space-rig.yaml}   # both optional
//
// Back-ends: `simulated` (the default: the rig's drivers over in-process CAN to the emulated
// rig), `can` (the same drivers on SocketCAN, the default when moth run has --can), `direct`
// (plant/rig stepped without frames, for comparison). All read `tables:` (plant/rig's X-Y +
// HEXA servo model, hil/config/tables_reader.h) and, with the slave arm, `slave_rig:`
// (hil/config/slave_rig_reader.h); `file` names the rig file (its CAN layout; default: the
// shipped full rig's). A back-end's own settings go into `rig:` beside `backend`.
// An unknown back-end is the usual configuration error, listing the known ones.
#include <memory>
#include <string>
#include <vector>

#include "hil/config/reader.h"
#include "hil/space/rig_backend.h"

namespace moth::hil {

struct RigBackendRequest {
  RigParts parts;
  // Whether the simulated back-end requires `tables:` (cor, calibration) or falls back to the
  // model's defaults without it (space_hil).
  bool tables_key_required{true};
};

// Reads the back-end's keys from `root` (its own settings from `rig`, null when the scenario has
// no `rig:` key). Reports problems through the reader and returns a back-end anyway (made from
// what could be read; the builder returns on doc.has_errors() before using it), or null when it
// cannot make one at all (after reporting why).
using RigBackendMaker = std::unique_ptr<RigBackend> (*)(config::Map& root, config::Map* rig,
                                                        const config::Document& doc,
                                                        const RigBackendRequest& request);

struct RigBackendKind {
  std::string name;  // the `rig.backend` value
  RigBackendMaker make;
  std::string summary;
};

// The back-ends this process knows, in the order the config error lists them.
[[nodiscard]] const std::vector<RigBackendKind>& rig_backend_kinds();
// Adds a back-end (configure time, before any scenario is loaded; a test's double, a back-end
// outside this folder). Throws std::logic_error on a name already taken.
void add_rig_backend(RigBackendKind kind);

// `moth run --can IF[,IF...]`: the interfaces of the rig's buses, in the rig file's order
// (configure time, before the scenario is loaded). Non-empty: the default back-end is `can`.
void set_rig_can_interfaces(std::vector<std::string> interfaces);

// The back-end a scenario asks for. Null only after an error was reported.
[[nodiscard]] std::unique_ptr<RigBackend> make_rig_backend(config::Map& root,
                                                           const config::Document& doc,
                                                           const RigBackendRequest& request);

// A metric that compares with the simulator's ground truth says so here: on a back-end without
// it (every real one), a configuration error at the scenario's `rig` key naming `metric`, what
// of the truth it needs, and the back-end. Returns the truth, or null after that error.
const RigGroundTruth* require_ground_truth(const RigBackend& backend, const std::string& metric,
                                           const std::string& needs, config::Map& root);

}  // namespace moth::hil
