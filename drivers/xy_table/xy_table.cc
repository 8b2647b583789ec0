#include "drivers/xy_table/xy_table.h"

#include <stdexcept>

namespace moth::drivers {

void validate(const XyTableModel& model) {
  for (const CspAxisModel* axis : {&model.x, &model.y}) {
    validate(*axis);
    if (axis->unit != "m") {
      throw std::invalid_argument("xy table: axis " + axis->name +
                                  ": unit: expected \"m\", got \"" + axis->unit + "\"");
    }
  }
  if (model.x.node_id == model.y.node_id) {
    throw std::invalid_argument("xy table: axes x and y share node id " +
                                std::to_string(model.x.node_id));
  }
}

XyTable::XyTable(const XyTableModel& model) : x_((validate(model), model.x)), y_(model.y) {}

bool XyTable::on_frame(const can::CanFrame& frame, std::int64_t now_ns) noexcept {
  return x_.on_frame(frame, now_ns) || y_.on_frame(frame, now_ns);
}

rt::Status XyTable::fail(const CspAxis& axis) noexcept {
  if (reason_.empty()) reason_.set("xy table: %s", axis.fault_reason().text);
  return rt::Status::kFault;
}

rt::Status XyTable::update(std::int64_t now_ns, XyMeasurement& out) noexcept {
  AxisFeedback fx;
  AxisFeedback fy;
  const rt::Status sx = x_.update(now_ns, fx);
  const rt::Status sy = y_.update(now_ns, fy);
  out.position = {fx.position, fy.position};
  out.following_error = {fx.following_error, fy.following_error};
  out.fresh = fx.fresh && fy.fresh;
  if (sx != rt::Status::kOk) return fail(x_);
  if (sy != rt::Status::kOk) return fail(y_);
  return rt::Status::kOk;
}

rt::Status XyTable::command(const XyPosition& target,
                            std::array<can::CanFrame, 2>& frames) noexcept {
  if (x_.check_command(target.x_m) != rt::Status::kOk) return fail(x_);
  if (y_.check_command(target.y_m) != rt::Status::kOk) return fail(y_);
  std::array<can::CanFrame, 2> encoded{};
  if (x_.command(target.x_m, encoded[0]) != rt::Status::kOk) return fail(x_);
  if (y_.command(target.y_m, encoded[1]) != rt::Status::kOk) return fail(y_);
  frames = encoded;
  return rt::Status::kOk;
}

std::array<can::CanFrame, 2> XyTable::hold_frames() const noexcept {
  return {x_.hold_frame(), y_.hold_frame()};
}

std::array<can::CanFrame, 2> XyTable::disable_frames() const noexcept {
  return {x_.disable_frame(), y_.disable_frame()};
}

}  // namespace moth::drivers
