#include "hil/space/rig_backend_factory.h"

#include <algorithm>
#include <stdexcept>

#include "hil/config/rig_layout_reader.h"
#include "hil/config/slave_rig_reader.h"
#include "hil/config/tables_reader.h"
#include "hil/space/fault_injection_spec.h"
#include "hil/space/frame_rig_backend.h"
#include "hil/space/simulated_rig_backend.h"

namespace moth::hil {
namespace {

std::vector<std::string>& can_interfaces() {
  static std::vector<std::string> interfaces;
  return interfaces;
}

// The plant/rig models every back-end reads: `tables:` and, with the arm, `slave_rig:`.
SimulatedRigModel read_models(config::Map& root, const config::Document& doc,
                              const RigBackendRequest& request) {
  SimulatedRigModel model;
  if (request.tables_key_required) {
    config::Map tables = root.map("tables");
    model.tables = config::read_tables(tables, doc);
    tables.done();
  } else if (auto tables = root.map_if("tables")) {
    model.tables = config::read_tables(*tables, doc);
    tables->done();
  }
  if (request.parts.slave_arm) {
    if (auto rig = root.map_if("slave_rig")) {
      model.slave_rig = config::read_slave_rig(*rig, doc);
      rig->done();
    }
  }
  return model;
}

// `rig: {file: ../rig/NAME.yaml}`: the rig's CAN layout; without it the shipped full rig's.
FrameRigModel read_frame_model(config::Map& root, config::Map* rig, const config::Document& doc,
                               const RigBackendRequest& request) {
  const SimulatedRigModel models = read_models(root, doc, request);
  FrameRigModel model;
  model.tables = models.tables;
  model.slave_rig = models.slave_rig;
  model.layout = default_space_rig_layout();
  if (rig != nullptr && rig->has("file")) {
    const config::Where at = rig->where("file");
    const std::string written = rig->string("file");
    std::optional<config::Document> sub;
    if (!written.empty()) sub = doc.include(written, at);
    if (sub) {
      config::Map file_root = sub->root();
      config::RigFile rig_file = config::read_rig_file(file_root);
      model.layout = std::move(rig_file.layout);
      model.devices = rig_file.devices;
      file_root.done();
    }
  }
  // Stepped mode over SocketCAN: the longest wait for a SYNC's answers before it is a fault. A
  // run in a slow guest (tools/vcan-run's emulated CPU on a loaded machine) needs more than the
  // default's 0.1 s; lock-step keeps the run's result independent of it.
  if (rig != nullptr) {
    model.answer_timeout_s = rig->number_or("answer_timeout_s", model.answer_timeout_s,
                                            config::Range::closed(1e-3, 60.0));
  }
  return model;
}

std::unique_ptr<RigBackend> make_frame(config::Map& root, config::Map* rig,
                                       const config::Document& doc,
                                       const RigBackendRequest& request,
                                       std::vector<std::string> interfaces) {
  FrameRigModel model = read_frame_model(root, rig, doc, request);
  // `rig: {inject: [{kind: emcy, at_s: 1.5, target: hexa_table.arm3}, ...]}`: faults the
  // emulated rig commits (simulated only; on `can` moth devsim --inject does it).
  std::vector<plant::InjectedFault> injections;
  if (rig != nullptr) {
    if (std::optional<config::List> list = rig->list_if("inject")) {
      if (!interfaces.empty()) {
        rig->where("inject").error(
            "inject: only the simulated back-end injects faults; on `can` give them to moth "
            "devsim --inject KIND@TIME_S[:TARGET]");
      }
      std::vector<std::string> kinds;
      for (int k = 0; k <= static_cast<int>(plant::InjectedFaultKind::kBusOff); ++k) {
        kinds.emplace_back(plant::to_string(static_cast<plant::InjectedFaultKind>(k)));
      }
      for (std::size_t i = 0; i < list->size(); ++i) {
        config::Map entry = list->map_at(i);
        if (!entry.present()) continue;
        const std::string kind = entry.choice("kind", kinds);
        const double at_s = entry.number("at_s", config::Range::closed(0.0, 1e9));
        const std::string target = entry.string_or("target", "");
        const auto parsed = plant::injected_fault_kind(kind);
        if (parsed) {
          try {
            injections.push_back(resolve_injection(model.layout, *parsed, at_s, target));
          } catch (const std::invalid_argument& e) {
            entry.where(entry.has("target") ? "target" : "kind").error(e.what());
          }
        }
        entry.done();
      }
    }
  }
  if (interfaces.empty()) {
    // The emulated rig's servo carries no transport delay: the frames make it.
    const bool delayed = model.tables.xy_response.transport_delay_s != 0.0 ||
                         model.tables.hexa_response.transport_delay_s != 0.0;
    if (delayed) {
      root.where(root.has("tables") ? "tables" : "rig")
          .error(
              "tables: transport_delay_s must be 0 on the simulated (frame-based) back-end: "
              "the CAN frames make the 2-cycle latency (out in cycle k, latched at SYNC k+1, "
              "answered in k+2), which must not count twice");
    }
  }
  try {
    auto backend = std::make_unique<FrameRigBackend>(model, request.parts, std::move(interfaces));
    backend->set_injected_faults(std::move(injections));
    return backend;
  } catch (const std::exception& e) {
    root.where("rig").error(e.what());
    // The builder still reads its other keys before it returns on the error.
    return std::make_unique<SimulatedRigBackend>(SimulatedRigModel{model.tables, model.slave_rig},
                                                 request.parts);
  }
}

std::unique_ptr<RigBackend> make_simulated(config::Map& root, config::Map* rig,
                                           const config::Document& doc,
                                           const RigBackendRequest& request) {
  return make_frame(root, rig, doc, request, {});
}

std::unique_ptr<RigBackend> make_can(config::Map& root, config::Map* rig,
                                     const config::Document& doc,
                                     const RigBackendRequest& request) {
  if (can_interfaces().empty()) {
    root.where("rig").error(
        "back-end 'can' needs the CAN interfaces: moth run --can IF[,IF...] (one per bus of the "
        "rig file, in its order)");
    const FrameRigModel model = read_frame_model(root, rig, doc, request);
    return std::make_unique<SimulatedRigBackend>(SimulatedRigModel{model.tables, model.slave_rig},
                                                 request.parts);
  }
  return make_frame(root, rig, doc, request, can_interfaces());
}

// plant/rig stepped directly, no frames: for comparison, and for what frames cannot give (a
// rig without any delay). The servo model's transport_delay_s is its only latency, and the arm
// and the F/T sensor answer in the cycle they are commanded.
std::unique_ptr<RigBackend> make_direct(config::Map& root, config::Map* /*rig*/,
                                        const config::Document& doc,
                                        const RigBackendRequest& request) {
  return std::make_unique<SimulatedRigBackend>(read_models(root, doc, request), request.parts);
}

// Back-ends, the default first.
std::vector<RigBackendKind>& kinds() {
  static std::vector<RigBackendKind> list = {
      {"simulated", &make_simulated,
       "the rig's drivers over in-process CAN buses to plant/devices' emulated rig; has ground "
       "truth"},
      {"can", &make_can,
       "the rig's drivers on SocketCAN interfaces (moth run --can IF,...), moth devsim or the "
       "real rig behind them; no ground truth"},
      {"direct", &make_direct,
       "plant/rig's tables, slave arm and F/T sensor stepped directly, no frames (comparison); "
       "has ground truth"},
  };
  return list;
}

}  // namespace

void set_rig_can_interfaces(std::vector<std::string> interfaces) {
  can_interfaces() = std::move(interfaces);
}

const std::vector<RigBackendKind>& rig_backend_kinds() { return kinds(); }

void add_rig_backend(RigBackendKind kind) {
  for (const RigBackendKind& k : kinds()) {
    if (k.name == kind.name) throw std::logic_error("rig back-end '" + kind.name + "' exists");
  }
  kinds().push_back(std::move(kind));
}

std::unique_ptr<RigBackend> make_rig_backend(config::Map& root, const config::Document& doc,
                                             const RigBackendRequest& request) {
  std::vector<std::string> names;
  for (const RigBackendKind& k : kinds()) names.push_back(k.name);
  std::optional<config::Map> rig = root.map_if("rig");
  // A wrong value falls back to the default (reported once), so its keys are still read.
  // `--can` turns the default into `can`: the same scenario, real frames on real interfaces.
  const std::string fallback = can_interfaces().empty() ? names.front() : std::string("can");
  const std::string name = rig ? rig->choice_or("backend", fallback, names) : fallback;
  const auto kind = std::find_if(kinds().begin(), kinds().end(),
                                 [&](const RigBackendKind& k) { return k.name == name; });
  std::unique_ptr<RigBackend> backend = kind->make(root, rig ? &*rig : nullptr, doc, request);
  if (rig) rig->done();
  return backend;
}

const RigGroundTruth* require_ground_truth(const RigBackend& backend, const std::string& metric,
                                           const std::string& needs, config::Map& root) {
  const RigGroundTruth* truth = backend.ground_truth();
  if (truth == nullptr) {
    root.where("rig").error("metric " + metric + " needs the simulator's ground truth (" + needs +
                            "), which back-end '" + backend.name() +
                            "' does not have; run it with rig: {backend: simulated}");
  }
  return truth;
}

}  // namespace moth::hil
