#pragma once
// The HEXA table: six CiA 402 CSP axes (crank angles, rad) driving the 6-RSS parallel
// mechanism of drivers/hexa. A platform pose command goes through the closed-form IK, arm by
// arm, to six crank targets; an unreachable pose is refused with the pose and the arm, and no
// axis moves unless all six targets pass their checks. Measured crank angles go through the
// forward kinematics (Newton, warm-started from the last measured pose) to the measured
// platform pose. Fixed-size Eigen types only: nothing allocates after construction.
#include <array>
#include <cstdint>

#include "drivers/axis/axis_configure.h"
#include "drivers/axis/csp_axis.h"
#include "drivers/hexa/hexa_geometry.h"
#include "drivers/hexa/hexa_kinematics.h"
#include "rt/core/status.h"

namespace moth::drivers {

struct HexaTableModel {
  HexaGeometry geometry;
  std::array<CspAxisModel, kHexaArms> arms;  // arm i drives crank i; unit "rad"
  FkOptions fk;
};

// Six arms with `base` (counts per radian, speed and following-error limits, timeouts), named
// "hexa1".."hexa6", node ids first_node_id.., and the command limits of the geometry's crank
// travel.
HexaTableModel make_hexa_table_model(const HexaGeometry& geometry, const CspAxisModel& base,
                                     std::uint8_t first_node_id);

// Configure-time check: the geometry, each axis (unit "rad", distinct node ids), and axis
// limits within the crank travel; throws std::invalid_argument.
void validate(const HexaTableModel& model);

struct HexaMeasurement {
  HexaPose pose;           // from FK (the last good one when not fresh)
  CrankAngles angles_rad;  // actual crank angles
  bool fresh = false;      // all six TPDOs came and FK converged this cycle
  int fk_iterations = 0;
  double fk_residual_m = 0.0;
};

class HexaTable {
 public:
  explicit HexaTable(const HexaTableModel& model);

  [[nodiscard]] const HexaTableModel& model() const { return model_; }
  // The axes, to put on their buses for configure_axes() (arm i: axis(i)).
  [[nodiscard]] CspAxis& axis(int i) { return axes_[static_cast<std::size_t>(i)]; }

  bool on_frame(const can::CanFrame& frame, std::int64_t now_ns) noexcept;
  // After the axes are armed: the measured pose from the actual crank angles, FK from home.
  // kFault when FK does not converge there (the table is not where the geometry says).
  rt::Status arm() noexcept;
  rt::Status update(std::int64_t now_ns, HexaMeasurement& out) noexcept;
  // Fills frames[i] for arm i; on kFault nothing is filled and no axis records a target.
  rt::Status command(const HexaPose& pose, std::array<can::CanFrame, kHexaArms>& frames) noexcept;
  [[nodiscard]] std::array<can::CanFrame, kHexaArms> hold_frames() const noexcept;
  [[nodiscard]] std::array<can::CanFrame, kHexaArms> disable_frames() const noexcept;

  [[nodiscard]] bool faulted() const noexcept { return faulted_; }
  [[nodiscard]] const rt::FaultText& fault_reason() const noexcept { return reason_; }
  [[nodiscard]] const HexaPose& measured_pose() const noexcept { return pose_; }

 private:
  rt::Status fail_axis(const CspAxis& axis) noexcept;

  HexaTableModel model_;
  std::array<CspAxis, kHexaArms> axes_;
  HexaPose pose_;  // the last measured pose: FK's warm start
  bool faulted_ = false;
  rt::FaultText reason_;
};

}  // namespace moth::drivers
