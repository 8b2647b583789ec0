#include "drivers/hexa_table/hexa_table.h"

#include <Eigen/Geometry>
#include <cstdio>
#include <set>
#include <stdexcept>
#include <string>

namespace moth::drivers {

namespace {

std::array<CspAxis, kHexaArms> make_axes(const HexaTableModel& model) {
  validate(model);
  const auto& a = model.arms;
  return {CspAxis(a[0]), CspAxis(a[1]), CspAxis(a[2]), CspAxis(a[3]), CspAxis(a[4]), CspAxis(a[5])};
}

// "p (0.01, -0.02, 0.3229) m, rotation vector (0, 0.1, 0) rad" into fixed storage.
void describe_pose(const HexaPose& pose, char* out, std::size_t size) {
  const Eigen::AngleAxisd rotation(pose.R_BP);
  const Eigen::Vector3d rotation_vector = rotation.angle() * rotation.axis();
  std::snprintf(out, size, "p (%.6g, %.6g, %.6g) m, rotation vector (%.6g, %.6g, %.6g) rad",
                pose.p_BP_m.x(), pose.p_BP_m.y(), pose.p_BP_m.z(), rotation_vector.x(),
                rotation_vector.y(), rotation_vector.z());
}

}  // namespace

HexaTableModel make_hexa_table_model(const HexaGeometry& geometry, const CspAxisModel& base,
                                     std::uint8_t first_node_id) {
  HexaTableModel model;
  model.geometry = geometry;
  for (int i = 0; i < kHexaArms; ++i) {
    CspAxisModel& arm = model.arms[static_cast<std::size_t>(i)];
    arm = base;
    arm.name = "hexa" + std::to_string(i + 1);
    arm.unit = "rad";
    arm.node_id = static_cast<std::uint8_t>(first_node_id + i);
    arm.position_min = geometry.arms[static_cast<std::size_t>(i)].angle_min_rad;
    arm.position_max = geometry.arms[static_cast<std::size_t>(i)].angle_max_rad;
  }
  return model;
}

void validate(const HexaTableModel& model) {
  validate(model.geometry);
  std::set<int> nodes;
  for (int i = 0; i < kHexaArms; ++i) {
    const CspAxisModel& arm = model.arms[static_cast<std::size_t>(i)];
    const HexaArm& crank = model.geometry.arms[static_cast<std::size_t>(i)];
    validate(arm);
    const std::string where = "hexa table: arms[" + std::to_string(i) + "] (axis " + arm.name + ")";
    if (arm.unit != "rad") {
      throw std::invalid_argument(where + ": unit: expected \"rad\", got \"" + arm.unit + "\"");
    }
    if (!nodes.insert(arm.node_id).second) {
      throw std::invalid_argument(where + ": node id " + std::to_string(arm.node_id) +
                                  " used by another arm");
    }
    if (arm.position_min < crank.angle_min_rad || arm.position_max > crank.angle_max_rad) {
      throw std::invalid_argument(where + ": position limits [" + std::to_string(arm.position_min) +
                                  ", " + std::to_string(arm.position_max) +
                                  "] rad: expected within the crank travel [" +
                                  std::to_string(crank.angle_min_rad) + ", " +
                                  std::to_string(crank.angle_max_rad) + "] rad");
    }
  }
}

HexaTable::HexaTable(const HexaTableModel& model)
    : model_(model), axes_(make_axes(model)), pose_(model.geometry.home) {}

bool HexaTable::on_frame(const can::CanFrame& frame, std::int64_t now_ns) noexcept {
  for (CspAxis& axis : axes_) {
    if (axis.on_frame(frame, now_ns)) return true;
  }
  return false;
}

rt::Status HexaTable::fail_axis(const CspAxis& axis) noexcept {
  if (!faulted_) reason_.set("hexa table: %s", axis.fault_reason().text);
  faulted_ = true;
  return rt::Status::kFault;
}

rt::Status HexaTable::arm() noexcept {
  CrankAngles angles;
  for (int i = 0; i < kHexaArms; ++i) angles[i] = axes_[static_cast<std::size_t>(i)].last_target();
  HexaPose pose = model_.geometry.home;
  const FkResult fk = forward_kinematics(model_.geometry, angles, pose, model_.fk);
  if (!fk.status.ok()) {
    rt::FaultText what;
    describe(fk.status, what);
    reason_.set("hexa table: the measured crank angles give no platform pose (%s, residual %.3g m)",
                what.text, fk.residual_m);
    faulted_ = true;
    return rt::Status::kFault;
  }
  pose_ = pose;
  return rt::Status::kOk;
}

rt::Status HexaTable::update(std::int64_t now_ns, HexaMeasurement& out) noexcept {
  bool fresh = true;
  rt::Status status = rt::Status::kOk;
  for (int i = 0; i < kHexaArms; ++i) {
    CspAxis& axis = axes_[static_cast<std::size_t>(i)];
    AxisFeedback feedback;
    if (axis.update(now_ns, feedback) != rt::Status::kOk && status == rt::Status::kOk) {
      status = fail_axis(axis);
    }
    out.angles_rad[i] = feedback.position;
    fresh = fresh && feedback.fresh;
  }
  out.fresh = false;
  out.pose = pose_;
  if (status != rt::Status::kOk || faulted_) return rt::Status::kFault;
  if (!fresh) return rt::Status::kOk;  // a missing TPDO: the axes count it; keep the last pose
  HexaPose pose = pose_;
  const FkResult fk = forward_kinematics(model_.geometry, out.angles_rad, pose, model_.fk);
  out.fk_iterations = fk.iterations;
  out.fk_residual_m = fk.residual_m;
  if (!fk.status.ok()) {
    rt::FaultText what;
    describe(fk.status, what);
    reason_.set(
        "hexa table: forward kinematics failed on the measured crank angles (%s, "
        "residual %.3g m)",
        what.text, fk.residual_m);
    faulted_ = true;
    return rt::Status::kFault;
  }
  pose_ = pose;
  out.pose = pose;
  out.fresh = true;
  return rt::Status::kOk;
}

rt::Status HexaTable::command(const HexaPose& pose,
                              std::array<can::CanFrame, kHexaArms>& frames) noexcept {
  CrankAngles targets;
  const HexaStatus ik = inverse_kinematics(model_.geometry, pose, targets);
  if (!ik.ok()) {
    char where[160];
    describe_pose(pose, where, sizeof(where));
    rt::FaultText what;
    describe(ik, what);
    if (!faulted_) reason_.set("hexa table: pose %s refused: %s; not sent", where, what.text);
    faulted_ = true;
    return rt::Status::kFault;
  }
  for (int i = 0; i < kHexaArms; ++i) {
    CspAxis& axis = axes_[static_cast<std::size_t>(i)];
    if (axis.check_command(targets[i]) != rt::Status::kOk) return fail_axis(axis);
  }
  std::array<can::CanFrame, kHexaArms> encoded{};
  for (int i = 0; i < kHexaArms; ++i) {
    CspAxis& axis = axes_[static_cast<std::size_t>(i)];
    if (axis.command(targets[i], encoded[static_cast<std::size_t>(i)]) != rt::Status::kOk) {
      return fail_axis(axis);
    }
  }
  frames = encoded;
  return rt::Status::kOk;
}

std::array<can::CanFrame, kHexaArms> HexaTable::hold_frames() const noexcept {
  std::array<can::CanFrame, kHexaArms> frames{};
  for (std::size_t i = 0; i < frames.size(); ++i) frames[i] = axes_[i].hold_frame();
  return frames;
}

std::array<can::CanFrame, kHexaArms> HexaTable::disable_frames() const noexcept {
  std::array<can::CanFrame, kHexaArms> frames{};
  for (std::size_t i = 0; i < frames.size(); ++i) frames[i] = axes_[i].disable_frame();
  return frames;
}

}  // namespace moth::drivers
