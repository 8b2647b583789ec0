#include "hil/config/model_file.h"

#include <filesystem>
#include <fstream>
#include <initializer_list>

#include "hil/config/payload_reader.h"
#include "hil/config/reader.h"
#include "hil/config/rig_layout_reader.h"
#include "hil/config/slave_rig_reader.h"
#include "hil/config/table_delay_file.h"
#include "hil/config/tables_reader.h"
#include "hil/config/teleop_reader.h"
#include "rt/core/executive_config.h"

namespace moth::hil::config {
namespace {

bool has_any(Map& root, std::initializer_list<const char*> keys) {
  for (const char* key : keys) {
    if (root.has(key)) return true;
  }
  return false;
}

bool looks_like_urdf(const std::string& path) {
  if (std::filesystem::path(path).extension() == ".urdf") return true;
  std::ifstream in(path);
  std::string word;
  while (in >> word) {
    if (word.rfind("<robot", 0) == 0) return true;
    if (word.rfind("<?xml", 0) != 0 && word.rfind("<!--", 0) != 0) break;
  }
  return false;
}

FileKind kind_from_folder(const std::string& path) {
  const std::string folder = std::filesystem::path(path).parent_path().filename().string();
  if (folder == "payloads") return FileKind::kPayload;
  if (folder == "teleop") return FileKind::kTeleop;
  if (folder == "robots") return FileKind::kRobot;
  if (folder == "scenarios") return FileKind::kScenario;
  return FileKind::kUnknown;
}

}  // namespace

const char* kind_name(FileKind kind) {
  switch (kind) {
    case FileKind::kScenario:
      return "scenario";
    case FileKind::kRobot:
      return "robot";
    case FileKind::kPayload:
      return "payload";
    case FileKind::kTables:
      return "tables";
    case FileKind::kSlaveRig:
      return "slave rig";
    case FileKind::kTeleop:
      return "teleop gains";
    case FileKind::kTableDelay:
      return "table delay";
    case FileKind::kRig:
      return "rig";
    case FileKind::kUnknown:
      break;
  }
  return "unknown";
}

FileKind detect_file_kind(const std::string& path) {
  if (looks_like_urdf(path)) return FileKind::kRobot;
  Document doc = Document::load(path);
  Map root = doc.root();
  // A scenario that lacks its kind is still a scenario: load_scenario says what is missing.
  if (has_any(root, {"kind", "duration_s", "executive"})) return FileKind::kScenario;
  if (has_any(root, {"mass_kg", "inertia_kgm2"})) return FileKind::kPayload;
  if (is_rig_file(root)) return FileKind::kRig;
  if (has_any(root, {"xy_table", "hexa_table"})) return FileKind::kTables;
  if (has_any(root, {"slave_arm", "grip", "ft_sensor"})) return FileKind::kSlaveRig;
  if (has_any(root, {"force_scale", "force_feedback_gain_mps_per_N", "coupling_gain_per_s",
                     "damping", "contact_stiffness_N_per_m", "contact_damping_Ns_per_m",
                     "force_feedback", "delay_s"})) {
    return FileKind::kTeleop;
  }
  if (has_any(root, {"xy_delay_s", "hexa_delay_s"})) return FileKind::kTableDelay;
  return kind_from_folder(path);
}

std::vector<std::string> check_model_file(const std::string& path, FileKind kind) {
  Document doc = Document::load(path);
  Map root = doc.root();
  switch (kind) {
    case FileKind::kPayload:
      (void)read_payload(root, doc);
      break;
    case FileKind::kTables:
      (void)read_tables(root, doc);
      break;
    case FileKind::kSlaveRig:
      (void)read_slave_rig(root, doc);
      break;
    case FileKind::kTeleop:
      (void)read_teleop(root, doc, static_cast<double>(rt::ExecutiveConfig{}.period_ns) * 1e-9);
      break;
    case FileKind::kTableDelay:
      (void)read_table_delay(root);
      break;
    case FileKind::kRig: {
      const drivers::rig::RigLayout rig = read_rig_layout(root);
      root.done();
      if (!doc.has_errors()) {
        try {
          for (const std::string& m : check_budget(rig)) root.where().error(m);
        } catch (const std::exception& e) {
          root.where().error(e.what());
        }
      }
      return doc.errors();
    }
    case FileKind::kScenario:
    case FileKind::kRobot:
    case FileKind::kUnknown:
      root.where().error(std::string("not a model file this reader checks (") + kind_name(kind) +
                         ")");
      return doc.errors();
  }
  root.done();
  return doc.errors();
}

}  // namespace moth::hil::config
