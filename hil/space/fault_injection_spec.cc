#include "hil/space/fault_injection_spec.h"

#include <cmath>
#include <stdexcept>

#include "hil/space/frame_rig_model.h"

namespace moth::hil {

plant::InjectedFault resolve_injection(const drivers::rig::RigLayout& layout,
                                       plant::InjectedFaultKind kind, double at_s,
                                       const std::string& target) {
  plant::InjectedFault fault;
  fault.kind = kind;
  fault.at_s = at_s;
  const std::string what = std::string("inject ") + plant::to_string(kind);
  if (!(std::isfinite(at_s) && at_s >= 0.0)) {
    throw std::invalid_argument(what + ": time: expected seconds >= 0, got " +
                                std::to_string(at_s));
  }
  if (plant::targets_drive(kind)) {
    const auto xy = nodes_of(layout, "xy_table.");
    const auto hexa = nodes_of(layout, "hexa_table.");
    std::string known;
    int index = 0;
    for (const auto* group : {&xy, &hexa}) {
      for (const auto* node : *group) {
        if (target.empty() || node->device == target) {
          fault.drive = index;
          return fault;
        }
        known += (known.empty() ? "" : ", ") + node->device;
        ++index;
      }
      index = 2;  // the emulator's HEXA drives are 2..7
    }
    throw std::invalid_argument(what + ": target: expected a drive of rig '" + layout.name + "' (" +
                                known + "), got '" + target + "'");
  }
  if (kind == plant::InjectedFaultKind::kBusOff) {
    std::string known;
    for (std::size_t b = 0; b < layout.buses.size(); ++b) {
      if (target.empty() || layout.buses[b].name == target) {
        fault.bus = b;
        return fault;
      }
      known += (known.empty() ? "" : ", ") + layout.buses[b].name;
    }
    throw std::invalid_argument(what + ": target: expected a bus of rig '" + layout.name + "' (" +
                                known + "), got '" + target + "'");
  }
  if (!target.empty()) {
    throw std::invalid_argument(what + ": target: expected none (the F/T sensor), got '" + target +
                                "'");
  }
  return fault;
}

plant::InjectedFault parse_injection(const drivers::rig::RigLayout& layout,
                                     const std::string& spec) {
  const std::string usage = "--inject '" + spec +
                            "': expected KIND@TIME_S[:TARGET] with KIND one of " +
                            plant::injected_fault_kinds();
  const std::size_t at = spec.find('@');
  if (at == std::string::npos) throw std::invalid_argument(usage);
  const auto kind = plant::injected_fault_kind(spec.substr(0, at));
  if (!kind) throw std::invalid_argument(usage);
  const std::size_t colon = spec.find(':', at);
  const std::string time =
      spec.substr(at + 1, colon == std::string::npos ? std::string::npos : colon - at - 1);
  std::size_t used = 0;
  double at_s = 0.0;
  try {
    at_s = std::stod(time, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (time.empty() || used != time.size()) throw std::invalid_argument(usage);
  const std::string target = colon == std::string::npos ? "" : spec.substr(colon + 1);
  try {
    return resolve_injection(layout, *kind, at_s, target);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("--inject '" + spec + "': " + e.what());
  }
}

}  // namespace moth::hil
