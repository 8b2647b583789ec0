#pragma once
// A standalone model file (what `moth check-config` is given besides scenarios): which kind of
// file it is, and its check with the reader of that model.
//   payload      config/payloads/*.yaml   mass_kg, inertia_kgm2        (payload_reader.h)
//   tables       config/rig/tables.yaml   xy_table, hexa_table         (tables_reader.h)
//   slave rig    config/rig/slave-rig.yaml slave_arm, grip, ft_sensor  (slave_rig_reader.h)
//   teleop gains config/teleop/*.yaml     force_scale, damping, ...    (teleop_reader.h)
//   table delay  config/rig/table-delay.yaml xy_delay_s, hexa_delay_s  (table_delay_file.h)
//   rig          config/rig/space-rig.yaml buses, devices: the CAN layout, held to its bus-load
//                budget                                               (rig_layout_reader.h)
//   robot        *.urdf                   (control/rbd's URDF loader; checked by the caller)
//   scenario     kind:, duration_s, executive (hil/catalog's load_scenario; checked by the caller)
// The kind comes from the contents (a `kind:` key, else the model's own keys), then the folder
// (payloads/, teleop/, robots/, scenarios/) when the keys say nothing.
#include <string>
#include <vector>

namespace moth::hil::config {

enum class FileKind {
  kUnknown,
  kScenario,
  kRobot,
  kPayload,
  kTables,
  kSlaveRig,
  kTeleop,
  kTableDelay,
  kRig
};

[[nodiscard]] const char* kind_name(FileKind kind);  // "payload", "slave rig", ...

// Throws ConfigError when the file cannot be read or is not valid YAML (and is not a URDF).
[[nodiscard]] FileKind detect_file_kind(const std::string& path);

// Every error of a payload, tables, slave rig, teleop gains or table delay file (file:line:col).
// The teleop delay is checked against rt::ExecutiveConfig's default period. Throws ConfigError
// when the file cannot be read.
[[nodiscard]] std::vector<std::string> check_model_file(const std::string& path, FileKind kind);

}  // namespace moth::hil::config
