#pragma once
// The X-Y table: two CiA 402 CSP axes (x, y) in metres, carrying the HEXA table ("Massive
// Object Transportation by Robots", ch. 2, §2.2). A command moves both axes or neither: both
// targets are checked (limits, speed) before either is encoded. Per cycle: on_frame() for the
// frames received, update() for the measured position, command() for the two RPDOs.
#include <array>
#include <cstdint>

#include "drivers/axis/axis_configure.h"
#include "drivers/axis/csp_axis.h"
#include "rt/core/status.h"

namespace moth::drivers {

struct XyTableModel {
  CspAxisModel x;  // unit "m"
  CspAxisModel y;
};

// Configure-time check (both axes linear, distinct node ids); throws std::invalid_argument.
void validate(const XyTableModel& model);

struct XyPosition {
  double x_m = 0.0;
  double y_m = 0.0;
};

struct XyMeasurement {
  XyPosition position;  // actual (the last received when not fresh)
  XyPosition following_error;
  bool fresh = false;  // both TPDOs came this cycle
};

class XyTable {
 public:
  explicit XyTable(const XyTableModel& model);

  // The axes, to put on their bus for configure_axes() (axis 0: x, 1: y).
  [[nodiscard]] CspAxis& axis(int i) { return i == 0 ? x_ : y_; }
  void add_to(AxisBus& bus) {
    bus.axes.push_back(&x_);
    bus.axes.push_back(&y_);
  }

  bool on_frame(const can::CanFrame& frame, std::int64_t now_ns) noexcept;
  rt::Status update(std::int64_t now_ns, XyMeasurement& out) noexcept;
  // Fills frames[0] (x) and frames[1] (y) to send; on kFault nothing is filled.
  rt::Status command(const XyPosition& target, std::array<can::CanFrame, 2>& frames) noexcept;
  // Safe stop of a faulted table: hold (enable operation, last target) or disable.
  [[nodiscard]] std::array<can::CanFrame, 2> hold_frames() const noexcept;
  [[nodiscard]] std::array<can::CanFrame, 2> disable_frames() const noexcept;

  [[nodiscard]] bool faulted() const noexcept { return x_.faulted() || y_.faulted(); }
  // "xy table: axis x (node 1): ..." (the first axis to fault).
  [[nodiscard]] const rt::FaultText& fault_reason() const noexcept { return reason_; }

 private:
  rt::Status fail(const CspAxis& axis) noexcept;

  CspAxis x_;
  CspAxis y_;
  rt::FaultText reason_;
};

}  // namespace moth::drivers
