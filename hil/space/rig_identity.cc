#include "hil/space/rig_identity.h"

#include <cstdint>
#include <cstdio>
#include <set>

#include "hil/space/frame_rig_backend.h"
#include "hil/space/simulated_rig_backend.h"

namespace moth::hil {
namespace {

std::string number(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.9g", v);
  return buffer;
}

const char* dynamics_name(plant::ServoResponseModel::Dynamics d) {
  switch (d) {
    case plant::ServoResponseModel::Dynamics::kNone:
      return "none";
    case plant::ServoResponseModel::Dynamics::kFirstOrder:
      return "first_order";
    case plant::ServoResponseModel::Dynamics::kSecondOrder:
      return "second_order";
  }
  return "?";
}

// The emulated (or directly stepped) tables' servo model: what makes an emulated rig's delay.
void add_servo_models(const plant::TableServoModel& tables, std::vector<std::string>& out) {
  const std::pair<const char*, const plant::ServoResponseModel*> responses[] = {
      {"xy", &tables.xy_response}, {"hexa", &tables.hexa_response}};
  for (const auto& [table, r] : responses) {
    const std::string p = std::string("tables.") + table + "_response.";
    out.push_back(p + "dynamics=" + dynamics_name(r->dynamics));
    out.push_back(p + "transport_delay_s=" + number(r->transport_delay_s));
    if (r->dynamics == plant::ServoResponseModel::Dynamics::kFirstOrder) {
      out.push_back(p + "time_constant_s=" + number(r->time_constant_s));
    } else if (r->dynamics == plant::ServoResponseModel::Dynamics::kSecondOrder) {
      out.push_back(p + "natural_frequency_hz=" + number(r->natural_frequency_hz));
      out.push_back(p + "damping_ratio=" + number(r->damping_ratio));
    }
  }
}

// FNV-1a, 64 bit: a stable fingerprint for a text (the same on every machine and build).
std::uint64_t fnv1a(std::uint64_t h, const void* data, std::size_t size) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) {
    h ^= bytes[i];
    h *= 1099511628211ULL;
  }
  return h;
}
constexpr std::uint64_t kFnvOffset = 14695981039346656037ULL;

std::string hex(std::uint64_t h) {
  char buffer[20];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(h));
  return buffer;
}

// Every arm's pivot, axis, zero direction, joint, lengths, limits and branch.
std::string geometry_text(const drivers::HexaGeometry& g) {
  std::string text;
  for (const drivers::HexaArm& a : g.arms) {
    for (const Eigen::Vector3d* v : {&a.pivot_B_m, &a.axis_B, &a.zero_dir_B, &a.joint_P_m}) {
      for (int k = 0; k < 3; ++k) text += number((*v)[k]) + ",";
    }
    text += number(a.crank_length_m) + "," + number(a.rod_length_m) + "," +
            number(a.angle_min_rad) + "," + number(a.angle_max_rad) + "," +
            (a.branch == drivers::CrankBranch::kPlus ? "+" : "-") + ";";
  }
  return text;
}

}  // namespace

std::vector<std::string> FrameRigBackend::identity() const {
  std::vector<std::string> out;
  // Out in cycle k, latched at SYNC k+1, answered in cycle k+2 (rig_backend.h, "Timing").
  out.emplace_back("latency_cycles=2");
  out.push_back("layout.name=" + model_.layout.name);
  out.push_back("layout.rate_hz=" + number(model_.layout.rate_hz));
  for (const drivers::rig::BusSpec& bus : model_.layout.buses) {
    out.push_back("bus." + bus.name + ".bitrate=" + number(bus.timing.nominal_bps) +
                  (bus.timing.data_bps > 0 ? "/" + number(bus.timing.data_bps) : ""));
  }
  for (const drivers::rig::NodeSpec& node : model_.layout.nodes) {
    out.push_back("node." + node.device + "=" + model_.layout.buses.at(node.bus).name + ":" +
                  std::to_string(node.node_id));
  }
  out.push_back("drives.xy_counts_per_m=" + number(model_.devices.xy_counts_per_m));
  out.push_back("drives.hexa_counts_per_rad=" + number(model_.devices.hexa_counts_per_rad));
  const std::string geometry = geometry_text(model_.devices.hexa_geometry);
  out.push_back("hexa.geometry_fnv=" + hex(fnv1a(kFnvOffset, geometry.data(), geometry.size())));
  if (interfaces_.empty()) {
    add_servo_models(model_.tables, out);  // the emulated drives
  } else {
    // Real drives (or moth devsim) behind these interfaces: their tuning is theirs.
    std::string list;
    for (const std::string& i : interfaces_) list += (list.empty() ? "" : ",") + i;
    out.push_back("can.interfaces=" + list);
  }
  return out;
}

std::vector<std::string> SimulatedRigBackend::identity() const {
  std::vector<std::string> out;
  out.emplace_back("latency_cycles=0");  // plant/rig stepped in write(), no frames
  add_servo_models(model_.tables, out);
  return out;
}

RigIdentity rig_identity(const RigBackend& rig, double period_s) {
  RigIdentity id;
  id.backend = rig.name();
  id.entries.push_back("period_s=" + number(period_s));
  for (std::string& e : rig.identity()) id.entries.push_back(std::move(e));
  return id;
}

std::string rig_hash(const RigIdentity& identity) {
  std::uint64_t h = fnv1a(kFnvOffset, identity.backend.data(), identity.backend.size());
  for (const std::string& e : identity.entries) {
    h = fnv1a(h, "\n", 1);
    h = fnv1a(h, e.data(), e.size());
  }
  return hex(h);
}

void stamp_rig(const RigIdentity& identity, config::TableDelayRecord& record) {
  record.rig_backend = identity.backend;
  record.rig_hash = rig_hash(identity);
  record.rig = identity.entries;
}

void check_delay_record(const config::TableDelayRecord& record, const std::string& path,
                        const RigIdentity& run, Scenario& out) {
  std::string message;
  if (record.rig_hash.empty()) {
    message = path +
              " records no rig (written before moth recorded it): its delay may belong to "
              "another rig; run table-delay-calibration on this one";
  } else if (record.rig_hash != rig_hash(run)) {
    message = path + " was identified on rig " + record.rig_hash + " (" + record.rig_backend +
              "), this run's rig is " + rig_hash(run) + " (" + run.backend + ")";
    if (record.rig_backend != run.backend) {
      message += "; back-end " + record.rig_backend + " -> " + run.backend;
    }
    // Name what differs, entry by entry, so the user sees which parameter moved (a few; a
    // different back-end differs in most).
    const std::set<std::string> theirs(record.rig.begin(), record.rig.end());
    const std::set<std::string> ours(run.entries.begin(), run.entries.end());
    const auto only_in = [](const std::set<std::string>& a, const std::set<std::string>& b) {
      constexpr std::size_t kNamed = 6;
      std::string list;
      std::size_t n = 0;
      for (const std::string& e : a) {
        if (b.count(e) != 0) continue;
        if (n++ < kNamed) list += (list.empty() ? "" : ", ") + e;
      }
      if (n > kNamed) list += " (+" + std::to_string(n - kNamed) + " more)";
      return list;
    };
    const std::string only_theirs = only_in(theirs, ours);
    const std::string only_ours = only_in(ours, theirs);
    if (!only_theirs.empty()) message += "; the file's: " + only_theirs;
    if (!only_ours.empty()) message += "; this run's: " + only_ours;
    message += ". The compensation's delay may be wrong: run table-delay-calibration on this rig";
  } else {
    return;
  }
  out.warnings.push_back(ScenarioWarning{kDelayRecordRigMismatch, message});
}

}  // namespace moth::hil
